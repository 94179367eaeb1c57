#include "bpm/scenarios/load_predictor.hpp"

namespace bpm {

void LoadPredictor::record(const Model& m, double load) {
  std::swap(before_, last_);
  last_.x = m.particles.x;
  last_.y = m.particles.y;
  last_.theta = m.particles.theta;
  load_before_ = load_last_;
  load_last_ = load;
  ++recorded_;
}

const Displacement* LoadPredictor::predict(double load) {
  const double previous = load_last_ - load_before_;
  if (recorded_ < 2 || previous == 0.0 || before_.x.size() != last_.x.size()) return nullptr;
  const double scale = (load - load_last_) / previous;
  const std::size_t n = last_.x.size();
  step_.x.resize(n);
  step_.y.resize(n);
  step_.theta.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    step_.x[i] = scale * (last_.x[i] - before_.x[i]);
    step_.y[i] = scale * (last_.y[i] - before_.y[i]);
    step_.theta[i] = scale * (last_.theta[i] - before_.theta[i]);
  }
  return &step_;
}

Displacement displacement_since(const Model& m, const Displacement& from) {
  const auto& p = m.particles;
  Displacement d{p.x, p.y, p.theta};
  if (from.x.empty()) return d;
  for (std::size_t i = 0; i < p.size(); ++i) {
    d.x[i] -= from.x[i];
    d.y[i] -= from.y[i];
    d.theta[i] -= from.theta[i];
  }
  return d;
}

}  // namespace bpm
