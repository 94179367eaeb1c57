// The wave runs' record (bpm/scenarios/wave_record.hpp): channel names and order, the
// sample times, which steps are sampled, and what a sample holds.
#include <gtest/gtest.h>

#include "bpm/scenarios/wave_record.hpp"

namespace {

bpm::Particles three_balls() {
  bpm::Particles p;
  p.resize(3);
  for (std::size_t i = 0; i < 3; ++i) {
    p.vx[i] = 1.0 + static_cast<double>(i);     // 1, 2, 3
    p.vy[i] = -10.0 - static_cast<double>(i);   // -10, -11, -12
  }
  return p;
}

TEST(WaveRecord, NamesEachProbesTwoChannelsThenTheInput) {
  const bpm::WaveRecord record{{{0, 2}, {1}}, 2};
  bpm::Traces t;
  record.start(t, 1e-7, 10, false);
  const std::vector<std::string> names = {"s0p0_vy", "s0p0_vx", "s0p1_vy", "s0p1_vx",
                                          "s1p0_vy", "s1p0_vx", "input_vy"};
  EXPECT_EQ(t.names, names);
  EXPECT_EQ(t.data.size(), names.size());
  EXPECT_DOUBLE_EQ(t.dt, 2e-7);    // every second step
  EXPECT_DOUBLE_EQ(t.t0, 0.5e-7);  // velocities at half steps
  bpm::Traces s;
  record.start(s, 1e-7, 10, true);
  EXPECT_EQ(s.names.back(), "input_vx");  // an S wave is injected along x
}

TEST(WaveRecord, SamplesEveryNthStepFromTheFirst) {
  const bpm::WaveRecord record{{{0}}, 3};
  std::vector<long> sampled;
  for (long k = 0; k < 10; ++k)
    if (record.due(k)) sampled.push_back(k);
  EXPECT_EQ(sampled, (std::vector<long>{0, 3, 6, 9}));
}

TEST(WaveRecord, ASampleHoldsEachProbesVelocityAndTheInput) {
  const bpm::WaveRecord record{{{0, 2}, {1}}, 1};
  bpm::Traces t;
  record.start(t, 1e-7, 4, false);
  const auto p = three_balls();
  record.take(t, p, 0.25);
  const std::vector<double> first = {p.vy[0], p.vx[0], p.vy[2], p.vx[2], p.vy[1], p.vx[1], 0.25};
  ASSERT_EQ(t.samples(), 1u);
  for (std::size_t c = 0; c < first.size(); ++c) EXPECT_EQ(t.data[c][0], first[c]) << t.names[c];
}

}  // namespace
