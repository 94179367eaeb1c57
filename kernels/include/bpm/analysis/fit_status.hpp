// Whether a Levenberg-Marquardt fit (Eigen's, unsupported/Eigen/LevenbergMarquardt)
// ended at a minimum, for the fits whose result is written: the DDT stiffness
// (ddt.cpp) and the Bandis hyperbola (joint_closure.cpp). No wrong number
// with exit 0: a fit that stopped on its evaluation limit, on bad input or
// on request has not found its parameters, and the stage stops and says so.
#pragma once
#include <string>

#include <eigen3/unsupported/Eigen/LevenbergMarquardt>

#include "bpm/core/stepper.hpp"

namespace bpm {

// Eigen's statuses 1-4 are its convergence tests (relative reduction, error,
// both, gradient cosine); 6-8 say the tolerance asked for is below what the
// arithmetic can resolve, so the fit is at its minimum to round-off. The
// rest (not started, running, improper input, too many evaluations, user
// asked) are refused.
inline bool fit_converged(Eigen::LevenbergMarquardtSpace::Status s) {
  using namespace Eigen::LevenbergMarquardtSpace;
  switch (s) {
    case RelativeReductionTooSmall:
    case RelativeErrorTooSmall:
    case RelativeErrorAndReductionTooSmall:
    case CosinusTooSmall:
    case FtolTooSmall:
    case XtolTooSmall:
    case GtolTooSmall:
      return true;
    default:
      return false;
  }
}

inline void require_fit_converged(Eigen::LevenbergMarquardtSpace::Status s, long evaluations,
                                  const std::string& what) {
  if (fit_converged(s)) return;
  throw SimulationError(what + ": the least-squares fit did not converge (Levenberg-Marquardt "
                        "status " + std::to_string(static_cast<int>(s)) + " after " +
                        std::to_string(evaluations) + " evaluations); no parameters to report");
}

}  // namespace bpm
