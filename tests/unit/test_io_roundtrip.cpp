// Artefact formats: BPMSTATE and BPMTRACE round trips.
#include <limits>
#include <string>

#include "bpm/core/stepper.hpp"
#include "io_test_helpers.hpp"

using namespace io_test;

// ---------------------------------------------------------------- round trips

TEST(StateFile, RoundTripKeepsEveryStoredField) {
  TempDir dir;
  const auto m = rich_model();
  bpm::save_state(dir / "a.state", m);
  const auto back = bpm::load_state(dir / "a.state");
  expect_same_model(m, back);
  // not stored: forces start at zero and the integrator has physical inertia
  const auto& q = back.particles;
  ASSERT_EQ(q.fx.size(), q.size());
  for (std::size_t i = 0; i < q.size(); ++i) {
    EXPECT_EQ(q.fx[i], 0.0);
    EXPECT_EQ(q.fy[i], 0.0);
    EXPECT_EQ(q.moment[i], 0.0);
    EXPECT_EQ(q.inv_mass[i], 1.0 / q.mass[i]);
    EXPECT_EQ(q.inv_inertia[i], 1.0 / q.inertia[i]);
  }
  // the joint law keeps its parameters and the law of each contact survives
  const auto& jl = std::get<bpm::JointBilinearLaw>(back.laws[1]);
  EXPECT_EQ(jl.p.d_ki, 0.1);
  EXPECT_EQ(jl.p.d_kf, 0.8);
  EXPECT_EQ(jl.p.d_radius, 0.05);
  EXPECT_EQ(jl.p.friction, 0.6);
  EXPECT_EQ(back.law_for_pair(1, 2), 1);
  // saving what was loaded writes the same bytes
  bpm::save_state(dir / "b.state", back);
  EXPECT_EQ(read_bytes(dir / "a.state"), read_bytes(dir / "b.state"));
}

TEST(StateFile, RoundTripOfALattice) {
  TempDir dir;
  const bpm::LatticeParams lp{"hexagonal", 0.02,  0.05, 0.000665, 2977.0,
                              {6.2e10, 6.2e10, 0.5, 1e30, 1e30}, 0.001};
  const auto m = bpm::build_lattice(lp);
  bpm::save_state(dir / "hex.state", m);
  expect_same_model(m, bpm::load_state(dir / "hex.state"));
}

TEST(StateFile, EmptyContactListRoundTrips) {
  TempDir dir;
  auto m = rich_model();
  m.edit_contacts().clear();
  bpm::save_state(dir / "a.state", m);
  expect_same_model(m, bpm::load_state(dir / "a.state"));
}

TEST(TraceFile, RoundTripKeepsEverything) {
  TempDir dir;
  const auto t = rich_traces();
  bpm::save_traces(dir / "a.trace", t);
  const auto back = bpm::load_traces(dir / "a.trace");
  EXPECT_EQ(back.names, t.names);
  EXPECT_EQ(back.t0, t.t0);
  EXPECT_EQ(back.dt, t.dt);
  EXPECT_EQ(back.meta, t.meta);
  ASSERT_EQ(back.data.size(), t.data.size());
  for (std::size_t c = 0; c < t.data.size(); ++c) {
    ASSERT_EQ(back.data[c].size(), t.data[c].size());
    EXPECT_EQ(0, std::memcmp(back.data[c].data(), t.data[c].data(),
                             t.data[c].size() * sizeof(double)))
        << "channel " << t.names[c] << " differs bitwise";
  }
  EXPECT_TRUE(std::signbit(back.data[2][7]));
  EXPECT_EQ(&back.channel("s1p0_vy"), &back.data[2]);
  EXPECT_TRUE(throws_input_error([&] { back.channel("nope"); }, {"nope"}));
  bpm::save_traces(dir / "b.trace", back);
  EXPECT_EQ(read_bytes(dir / "a.trace"), read_bytes(dir / "b.trace"));
}

TEST(TraceFile, ZeroSamplesRoundTrip) {
  TempDir dir;
  bpm::Traces t;
  t.names = {"a", "b"};
  t.data.resize(2);
  bpm::save_traces(dir / "a.trace", t);
  const auto back = bpm::load_traces(dir / "a.trace");
  EXPECT_EQ(back.names, t.names);
  ASSERT_EQ(back.data.size(), 2u);
  EXPECT_EQ(back.samples(), 0u);
}

TEST(TraceFile, ChannelsOfDifferentLengthAreNotWritten) {
  TempDir dir;
  auto t = rich_traces();
  t.data[1].pop_back();
  EXPECT_THROW(bpm::save_traces(dir / "a.trace", t), std::logic_error);
  EXPECT_TRUE(dir.listing().empty());
}

// No wrong number with exit 0: a run whose values went bad (a NaN velocity in
// its last steps, before the next health check) is not saved; the writer
// refuses with the file, the item, the field and the value, and writes nothing.
TEST(TraceFile, ASampleThatIsNotFiniteIsNotWritten) {
  TempDir dir;
  auto t = rich_traces();
  t.data[1].back() = std::numeric_limits<double>::quiet_NaN();
  try {
    bpm::save_traces(dir / "a.trace", t);
    FAIL() << "a NaN sample was written";
  } catch (const bpm::SimulationError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("not writing '" + dir / "a.trace" + "'"), std::string::npos) << m;
    EXPECT_NE(m.find("channel '" + t.names[1] + "' sample " + std::to_string(t.samples() - 1)),
              std::string::npos) << m;
    EXPECT_NE(m.find("allowed a finite number"), std::string::npos) << m;
  }
  EXPECT_TRUE(dir.listing().empty());
}

TEST(StateFile, APositionThatIsNotFiniteIsNotWritten) {
  TempDir dir;
  auto m = rich_model();
  m.particles.x[2] = std::numeric_limits<double>::infinity();
  EXPECT_THROW(bpm::save_state(dir / "a.state", m), bpm::SimulationError);
  EXPECT_TRUE(dir.listing().empty());
}
