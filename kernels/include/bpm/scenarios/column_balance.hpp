// The load a compressed column carries through its height, and the
// correction that makes every section carry the applied load
// (docs/static_solver.md#the-column-balance).
//
// The mean force ratio of relax.hpp averages |F_unbalanced| over every ball.
// A residual that points the same way over a long stretch of the column (the
// slowest standing waves of a load step, which FIRE and local damping take
// out last) is small on each ball but adds up across a section: on the
// 45k-ball joint specimen at 120 MPa a ratio of 1e-5 left the held bottom
// carrying 0.2 MPa less than the top's load. Released with physical masses,
// such an error leaves as a plane wave of particle velocity error / (rho c_p),
// which the quiet transition of joint_dynamic.hpp has to wait out.
//
// The section error e(y) is the y force the part above height y receives
// beyond its load, over the width: the free balls' unbalanced y forces summed
// from the top down. The correction is the displacement of a 1D column that
// cancels it, with the compliance of the last load increment: in sections
// of height h, the strain change -e(y) du_path/dy / dsigma_path (du_path the
// increment's displacement, binned; dsigma_path its stress), integrated from
// the held bottom and interpolated to every ball's height. The moved state is
// relaxed again to the ratio (its local errors go in a few hundred steps),
// and the correction repeated until max |e| is below the tolerance.
#pragma once
#include <string>
#include <vector>

#include "bpm/core/boundary.hpp"
#include "bpm/scenarios/load_predictor.hpp"
#include "bpm/core/model.hpp"
#include "bpm/scenarios/relax.hpp"
#include "bpm/core/stepper.hpp"

namespace bpm {

// Pa, e at the bottoms of `sections` equal sections of the model's height
// (the last, at the top, is 0 and left out), at the present positions under
// `conditions`. Balls held in y are the column's support, not summed.
std::vector<double> section_errors(const Model& m, const std::vector<BoundaryCondition>& conditions,
                                   int sections);

struct BalanceResult {
  int corrections = 0;     // moves of the column
  long steps = 0;          // static steps relaxing after them
  double worst = 0.0;      // Pa, max |e| after the last
  bool converged = false;  // worst <= the tolerance
  bool relaxed = true;     // false: a relaxation after a correction did not converge
};

// The number of sections of the model: each about 16 mean ball diameters
// high (a few hundred balls to a mean, short against the column), at least 4.
int balance_sections(const Model& m);

// Balances `stepper`'s model, relaxed to `settings` under `conditions`, to
// max |e| <= tolerance (Pa) with at most `max_corrections` corrections.
// `path` is the displacement of the last increment, `path_stress` (Pa) its
// stress change.
BalanceResult balance_column(Stepper& stepper, const std::vector<BoundaryCondition>& conditions,
                             const Displacement& path, double path_stress,
                             RelaxSettings settings, double tolerance, int max_corrections,
                             const std::string& label);

}  // namespace bpm
