// Unconfined (uniaxial) compression of a specimen (Resende et al. 2010,
// Sect. 2.3, Fig. 4):
//   - bottom strip: zero velocity (x, y and rotation fixed);
//   - top strip: no rotation, no horizontal motion, loaded by downward ball
//     forces F = bf_depth * sigma * 2 r t (Eq. 7, bf_depth of the top strip);
//   - lateral strips free.
// The stress goes up in the listed increments; at each one the model is
// relaxed to static equilibrium (relax.hpp). Strains come from the mean
// displacements of the strips:
//   eps_y = -(dy_top - dy_bottom) / H0,  eps_x = (dx_right - dx_left) / W0,
// with H0, W0 the bounding box before loading and lateral balls that are
// also in the top or bottom strip left out. E_secant = sigma / eps_y,
// E_tangent = d sigma / d eps_y between increments, nu = eps_x / eps_y
// (eps_y is compression positive, eps_x extension positive).
#pragma once
#include <vector>

#include "bpm/core/model.hpp"
#include "bpm/scenarios/relax.hpp"

namespace bpm {

struct UniaxialParams {
  std::vector<double> stresses;  // Pa, increasing, compression positive
  RelaxSettings relax;
  // An increment that does not reach the ratio stops the run (SimulationError)
  // unless this is set; the run then goes on and marks every metric.
  bool allow_unconverged = false;
  static UniaxialParams from_json(const json& j);
};

// Loads `m` in place; returns the curve and "metrics" as JSON.
json run_uniaxial(Model& m, const UniaxialParams& p);

}  // namespace bpm
