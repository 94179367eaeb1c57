// The DDT fit needs a band of at least three spectrum bins: one K fitted to
// one or two bins matches them exactly, and its residual of 0 would pass for
// a perfect fit. An input spectrum that is one bin wide above half its peak
// (a line) is refused; one whose band holds five bins is fitted.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <string>
#include <vector>

#include "bpm/analysis/ddt.hpp"
#include "bpm/analysis/joint_waves.hpp"
#include "bpm/core/stepper.hpp"

namespace {

// Spectra on 16 bins of 1 kHz: the input |I| = `input`, the joint passing
// |T| = 0.8 and reflecting |R| = 0.6 of it, the reference passing all of it.
bpm::JointWaves spectra(const std::vector<double>& input) {
  bpm::JointWaves w;
  w.dt = 1e-6;
  for (std::size_t k = 0; k < input.size(); ++k) {
    w.frequency.push_back(1e3 * static_cast<double>(k));
    w.input.emplace_back(input[k], 0.0);
    w.transmitted.emplace_back(0.8 * input[k], 0.0);
    w.reflected.emplace_back(0.6 * input[k], 0.0);
    w.reference_transmitted.emplace_back(input[k], 0.0);
    w.incident_at_reflected.emplace_back(input[k], 0.0);
  }
  return w;
}

TEST(DdtBand, ABandOfFewerThanThreeBinsIsRefused) {
  std::vector<double> line(16, 1e-3);
  line[6] = 1.0;  // above half the peak: bin 6 alone
  try {
    bpm::ddt::analyse(spectra(line), {2650.0, 4000.0, 0.5});
    ADD_FAILURE() << "a one-bin band was fitted";
  } catch (const bpm::SimulationError& e) {
    EXPECT_NE(std::string(e.what()).find("holds 1 spectrum bins"), std::string::npos) << e.what();
  }
  std::vector<double> broad(16, 1e-3);
  for (int k = 4; k <= 8; ++k) broad[k] = 1.0 - 0.05 * std::abs(k - 6);  // bins 4-8
  EXPECT_NO_THROW(bpm::ddt::analyse(spectra(broad), {2650.0, 4000.0, 0.5}));
}

}  // namespace
