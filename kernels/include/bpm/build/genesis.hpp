// Genesis of the unorganised bonded-particle model (BPM), after Potyondy &
// Cundall (2004, Sect. 3.1) as adapted by Resende et al. (2010, Sect. 2.1).
// The procedure and why each step is there: docs/genesis.md.
//
// Method "radius_scaling" (the default, Potyondy & Cundall's order):
//   1. compact: N disks, radii uniform in [r_min, r_max], placed at random
//      without overlap at half size inside the fixed W x H vessel, grown to
//      full size and cycled to equilibrium without friction. N follows from
//      the initial porosity n0, which counts overlaps:
//      N = (1 - n0) W H / (pi <r^2>);
//   2. install the isotropic stress sigma0 by multiplying every radius by
//      one common factor (the vessel stays W x H); the factor is reported;
//   3. reduce floaters (balls with fewer than 3 ball-ball contacts): each
//      moves to a point of its cage where a disk with radius in the scaled
//      range touches 3 balls, and takes that radius;
//   4. bond every pair whose gap is below the bond gap tolerance, and delete
//      every ball outside the largest bonded cluster (reported);
//   5. remove the vessel and relax to static equilibrium (relax.hpp).
// Method "vessel_servo" (the earlier one, kept to regenerate old results):
// N from the final porosity, the radii stay as drawn and step 2 moves the
// walls until sigma0 is reached, so the vessel grows.
//
// The vessel walls are four frictionless straight segments (the sides of the
// W x H rectangle) with normal stiffness kn. The kernel has no walls, so
// steps 1-4 run in a small translation-only integrator of their own
// (genesis_vessel.cpp): frictionless disks need no rotation. Step 5 uses the
// kernel's Stepper with the bonded rock law.
#pragma once
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "bpm/core/model.hpp"
#include "bpm/scenarios/relax.hpp"

namespace bpm {

enum class GenesisMethod { radius_scaling, vessel_servo };

struct GenesisParams {
  GenesisMethod method = GenesisMethod::radius_scaling;
  double width, height;          // m, vessel
  double r_min, r_max;           // m, nominal radius range (uniform distribution)
  // 1, 1 - (sum of disk areas at the nominal radii) / (W H): the initial
  // porosity n0 of radius_scaling, the final porosity of vessel_servo
  double porosity;
  double rho_ball;               // kg/m^3
  // the rock's contact law (its keys, bpm/laws/); its friction acts on the
  // contacts that form after genesis
  LinearBondedLaw::Params rock;
  double isotropic_stress;       // Pa, sigma0 of step 2 (compression positive)
  double bond_gap;               // m, pairs closer than this (gap) get a bond
  int floater_contacts = 3;      // a ball with fewer ball-ball contacts floats
  double strip_depth;            // m, minimum depth of the boundary strips
  double equilibrium_ratio;      // 1, mean unbalanced / mean contact force
  StaticSolver static_solver = RelaxSettings{}.solver;  // of the release (docs/static_solver.md)
  std::uint64_t seed;
  static GenesisParams from_json(const json& j);  // kind "bpm"
  std::size_t particle_count() const;
};

// What the genesis did, for the packing report.
struct GenesisLog {
  json steps = json::array();  // one entry per stage: name, cycles, ratio, stress
  // step 2: the common radius factor (radius_scaling; 1 for vessel_servo),
  // and the final vessel and its area / (W H) (vessel_servo moves the walls)
  double radius_scale_factor = 1.0;
  double vessel_area_factor = 1.0, vessel_width = 0.0, vessel_height = 0.0;
  std::size_t floaters_grown = 0;
  std::size_t floaters_before = 0, floaters_after = 0;  // by contacts, steps 3
  std::size_t balls_deleted = 0;  // step 4b: outside the largest bonded cluster
  double seconds = 0.0;
};

// "radius_scaling" or "vessel_servo", as the config names it.
const char* genesis_method_name(GenesisMethod m);

// Runs steps 1-5. Writes progress on stderr when `progress` is set.
Model build_bpm(const GenesisParams& p, GenesisLog* log = nullptr, bool progress = false);

// A fixed-algorithm random stream: std::mt19937_64 with our own mapping to
// [0, 1), so the same seed gives the same numbers with every standard library.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : g_(seed) {}
  double uniform() { return static_cast<double>(g_() >> 11) * 0x1.0p-53; }
  double uniform(double a, double b) { return a + (b - a) * uniform(); }
 private:
  std::mt19937_64 g_;
};

// Boundary strips of an unorganised packing: bottom, top, left, right. A
// ball belongs to a side's strip when the gap between its edge and that side
// of the bounding box is below the strip depth. The depth of each side is at
// least `min_depth` and deep enough to hold every ball exposed to that side
// (seen from outside along the side's normal), so no boundary ball is left
// out. A depth is never more than max(min_depth, 2 largest diameters): an
// outlier ball must not turn a strip into a slab. Returns the depth used per
// side {bottom, top, left, right}, m.
std::vector<double> assign_bpm_strips(Model& m, double min_depth);

// Packing report of the BPM (adds to packing_report): radius histogram,
// floaters, coordination, residual (locked-in) stress, strip sizes and
// bf_depth per strip, all also as "metrics".
json bpm_packing_report(const Model& m, const GenesisLog& log);

// Average stress tensor of the assembly from its contact forces,
//   sigma_ab = -(1/A) sum_c f_a^c d_b^c   (compression positive),
// with d the branch vector i->j, f the force on j, A the bounding-box area.
// Returns {s_xx, s_yy, s_xy} in Pa.
std::vector<double> average_stress(const Model& m);

}  // namespace bpm
