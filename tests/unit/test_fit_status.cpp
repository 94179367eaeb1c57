// The fits whose parameters are written (the DDT stiffness, the Bandis
// hyperbola) stop when Eigen's Levenberg-Marquardt did not converge
// (bpm/analysis/fit_status.hpp). Here on a fit whose answer is known: the
// exponential y = exp(-b x) sampled at b = 0.7, from b = 3. With room to
// iterate it converges to 0.7 and passes; held to 2 evaluations it stops on
// its evaluation limit, which is refused.
#include <gtest/gtest.h>

#include <cmath>

#include "bpm/analysis/fit_status.hpp"

namespace {

struct Decay : Eigen::DenseFunctor<double> {
  Decay() : Eigen::DenseFunctor<double>(1, 8) {}
  int operator()(const InputType& b, ValueType& r) const {
    for (int k = 0; k < 8; ++k) r(k) = std::exp(-b(0) * k) - std::exp(-0.7 * k);
    return 0;
  }
  int df(const InputType& b, JacobianType& j) const {
    for (int k = 0; k < 8; ++k) j(k, 0) = -k * std::exp(-b(0) * k);
    return 0;
  }
};

TEST(FitStatus, AConvergedFitPassesAndAnExhaustedOneIsRefused) {
  Decay f;
  Eigen::VectorXd b(1);
  b << 3.0;
  Eigen::LevenbergMarquardt<Decay> converging(f);
  const auto done = converging.minimize(b);
  EXPECT_NEAR(b(0), 0.7, 1e-10);
  EXPECT_NO_THROW(bpm::require_fit_converged(done, converging.nfev(), "decay"));

  b << 3.0;
  Eigen::LevenbergMarquardt<Decay> held(f);
  held.setMaxfev(2);
  const auto stopped = held.minimize(b);
  EXPECT_EQ(stopped, Eigen::LevenbergMarquardtSpace::TooManyFunctionEvaluation);
  EXPECT_GT(std::abs(b(0) - 0.7), 1e-3);  // it had not got there
  EXPECT_THROW(bpm::require_fit_converged(stopped, held.nfev(), "decay"), bpm::SimulationError);
}

}  // namespace
