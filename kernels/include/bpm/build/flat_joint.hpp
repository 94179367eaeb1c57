// A flat joint of known stiffness in the hexagonal lattice (rows
// horizontal): every contact that crosses one horizontal plane between two
// ball rows gets the bilinear joint law (Resende et al. 2010, Sect. 2.5)
// and stays on its first branch. The closed form of its specific stiffness,
// and why the column below is an exact strip of the infinite lattice, are
// derived in docs/flat_joint.md:
//   K_layer = (3 kn + ks) / (4 r t)         one row-pair layer, Pa/m
//   K       = K_layer d_ki / (1 - d_ki)     the joint's excess compliance
// It verifies the static closure measure and the DDT fit on a joint whose
// contacts are joint-law contacts, as the linear interface (joint_waves.hpp)
// does with bonded springs in the rectangular lattice.
#pragma once
#include <cstddef>

#include "bpm/build/lattice.hpp"
#include "bpm/core/model.hpp"

namespace bpm {

// Specific stiffness (Pa/m) of one layer between two ball rows of the
// hexagonal lattice: each ball has two contacts at 60 degrees to the row
// below, over a width 2r and the thickness t.
double hexagonal_layer_stiffness(double kn, double ks, double radius);

// The flat joint's specific stiffness in the infinite lattice (Pa/m).
double flat_joint_stiffness(double kn, double ks, double radius, double d_ki);

// A hexagonal column whose side walls are mirror planes of the infinite
// lattice (docs/flat_joint.md): the outer balls of the long rows sit on the
// planes, so each is half a ball: half its mass, and its rotation held (a
// ball on a mirror plane cannot turn) by an inertia kHeldInertiaFactor times
// its own. Under a vertical plane wave the column then moves exactly like a
// strip of the infinite lattice W - 2r wide, each row rigidly.
// Requires long rows of N balls and short rows of N - 1 (width 2rN), side
// and end strips one ball deep (strip_depth below r), and an even number
// of rows, so that the top strip is a short row whose balls each rest on
// two contacts (the uniform load of install_uniaxial_prestress).
inline constexpr double kHeldInertiaFactor = 1e12;
Model build_mirror_column(const LatticeParams& lp);

struct FlatJointParams {
  double d_ki, d_kf, d_radius;  // 1, the joint law's (laws.hpp)
  double friction;              // 1
  double joint_height;          // m above the bottom; the nearest row gap is used
};

struct FlatJoint {
  double joint_height = 0;          // m above the bottom, midway between two rows
  std::size_t contacts = 0;         // joint-law contacts, 2 (N - 1)
  std::size_t long_row_balls = 0;   // N
  double chain_width_fraction = 0;  // (W - 2r) / W = (N - 1) / N
  double K = 0;                     // Pa/m, infinite lattice (and the waves' K)
  double K_nominal = 0;             // Pa/m, closure under the nominal stress F / (W t)
};

// build_mirror_column, then the contacts across the row gap nearest to
// joint_height switch to law 1 = JointBilinearLaw{kn, ks of the rock, the
// joint's parameters}, unbonded; a PairRule {above, below} -> 1 gives the
// law to contacts that form there. Groups: "above", "below" (the halves),
// "joint_upper", "joint_lower" (the two rows at the plane).
Model build_flat_joint_lattice(const LatticeParams& lp, const FlatJointParams& fj,
                               FlatJoint* info);

// Puts a model from build_mirror_column or build_flat_joint_lattice,
// unloaded and at rest, into the exact static equilibrium under a vertical
// compression `stress` (Pa) on the top strip (Eq. 7 ball forces, as
// compress_normal and joint_wave_boundaries apply them), bottom strip
// fixed, walls held in x: rows stay rigid and horizontal, each layer's gap
// solves its contacts' force balance exactly (geometry included), and each
// contact's shear history is the one the loading leaves (docs/flat_joint.md).
// Throws if a joint contact would leave the law's first branch.
struct Prestress {
  double contact_vertical_force = 0;  // N, carried by each layer contact
  double max_joint_overlap_ratio = 0; // 1, joint overlap over d_radius * r (< 1)
};
Prestress install_uniaxial_prestress(Model& m, double stress);

}  // namespace bpm
