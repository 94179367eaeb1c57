// The secant predictor of a load path (docs/static_solver.md#the-load-predictor).
//
// A static stage that loads in increments (the joint compression, the
// uniaxial test) relaxes each new load from the last equilibrium. Without a
// guess the new load starts at the boundary strip and has to travel through
// the whole specimen, and settling takes a few periods of its slowest
// standing wave. The predictor moves every ball first, by the last
// increment's displacement scaled to the new one:
//   u_pred = u_k + (s_new - s_k) / (s_k - s_(k-1)) (u_k - u_(k-1)),
// which is exact for a linear specimen; what is left to relax is the
// curvature of the load path (the joint stiffening, contacts that form) and
// the equilibrium error of the two states it is built from.
#pragma once
#include <vector>

#include "bpm/core/model.hpp"

namespace bpm {

struct Displacement {
  std::vector<double> x, y, theta;  // m, m, rad, per ball
};

// The positions of `m` minus those in `from`; with an empty `from`, the
// positions themselves (a state to measure a later displacement from).
Displacement displacement_since(const Model& m, const Displacement& from);

class LoadPredictor {
 public:
  // The model is in equilibrium with `load` (any unit, the same throughout).
  void record(const Model& m, double load);
  // The displacement from the last recorded equilibrium to `load`, or null
  // before two equilibria are recorded. Valid until the next call.
  const Displacement* predict(double load);
  double last_load() const { return load_last_; }

 private:
  Displacement last_, before_, step_;
  double load_last_ = 0.0, load_before_ = 0.0;
  int recorded_ = 0;
};

}  // namespace bpm
