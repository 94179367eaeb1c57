// Organized packings of equal disks (Resende et al. 2010, Table 1), all
// touching neighbours bonded, and the boundary strips they share with the
// unorganized rock: bottom, top, left, right.
#pragma once
#include <string>

#include "bpm/core/model.hpp"

namespace bpm {

struct LatticeParams {
  std::string kind;            // "rectangular" or "hexagonal"
  double width, height;        // m, container the lattice is fitted into
  double radius;               // m
  double rho_ball;             // kg/m^3
  LinearBondedLaw::Params rock;  // the contact law of every pair (its keys, bpm/laws/)
  double strip_depth;          // m, see assign_strips
  // x-periodic with period width (docs/periodic_boundaries.md#lattices):
  // width must then be a whole number n >= 4 of diameters, and every row
  // holds n disks
  bool periodic_x = false;
  static LatticeParams from_json(const json& j);
};

Model build_lattice(const LatticeParams& p);

// A ball belongs to a strip when the gap between its outer edge and that
// edge of the specimen's bounding box is below `depth` (m). An x-periodic
// model has no sides: its left and right strips are empty.
void assign_strips(Model& m, double depth);

// Long-wave speeds of a lattice under affine strain (docs/paper.md):
//   rectangular: c_p = sqrt(4 kn / (pi rho)),  c_s = sqrt(4 ks / (pi rho)) (rotations held)
//   hexagonal:   c_p = sqrt((9 kn + 3 ks) / (2 pi rho)),  c_s = sqrt(3 (kn + ks) / (2 pi rho))
double lattice_cp(const std::string& kind, double kn, double ks, double rho_ball);
double lattice_cs(const std::string& kind, double kn, double ks, double rho_ball);

// Packing report: counts, porosity (1 - disk area / bounding-box area),
// continuum density, analytic speeds, as JSON with a "metrics" list.
json packing_report(const Model& m);

}  // namespace bpm
