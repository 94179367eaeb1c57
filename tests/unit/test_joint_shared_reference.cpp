// One intact record shared by two joints cut into the same specimen
// (docs/roughness_study.md#one-intact-run): joint B recording at joint A's
// probe balls takes A's intact record, and gets what its own intact run
// from the settled state would have written: the same meta to the bit and
// the same samples to rounding. Records of another kind of run are refused.
#include <gtest/gtest.h>

#include <string>

#include "bpm/build/genesis.hpp"
#include "bpm/build/joint.hpp"
#include "bpm/scenarios/joint_compress.hpp"
#include "bpm/scenarios/joint_dynamic.hpp"
#include "bpm/scenarios/joint_shared_reference.hpp"
#include "io_test_helpers.hpp"
#include "joint_run_helpers.hpp"
#include "physics_helpers.hpp"

namespace {

bpm::JointCompressParams compression(double stress) { return bpm::test::joint_compression(stress); }

bpm::JointInjectParams inject_params() { return bpm::test::small_joint_inject_params(20e-6); }

// A joint cut at `fraction` of the height, compressed to the runs' stress.
bpm::Model joint_at(const bpm::Model& rock, double fraction) {
  bpm::Model m = rock;
  const bpm::json jp = {{"height_fraction", fraction}, {"band_half_width_m", 0.6e-3},
                        {"wall_gap_m", 1.33e-3},     {"deletion", "nearer"},
                        {"d_ki", 0.01},              {"d_kf", 1.0},
                        {"d_radius", 0.1},           {"friction", 0.5}};
  bpm::cut_joint(m, bpm::JointParams::from_json(jp, m));
  bpm::compress_normal(m, compression(inject_params().stress));
  return m;
}

std::vector<double> probe_heights(const bpm::Traces& joint_traces) {
  std::vector<double> h;
  for (const auto& s : joint_traces.meta["sections"]) h.push_back(s["probe_height_m"]);
  return h;
}

}  // namespace

TEST(JointSharedReference, AnotherJointsIntactRecordIsTheOneItsOwnRunWouldWrite) {
  const bpm::Model rock = bpm::test::small_bpm(0.015, 0.045, 5);
  bpm::Model intact = rock;
  bpm::compress_normal(intact, compression(inject_params().stress));
  bpm::Model a = joint_at(rock, 0.5), b = joint_at(rock, 0.52);
  const auto p = inject_params();
  io_test::TempDir dir;

  // joint A: its own probes; its intact run settles the intact copy and keeps it
  const auto probes_a = bpm::joint_probe_positions(a, p);
  const auto run_a = bpm::run_joint_inject(a, p, probes_a, {}, {}, false);
  const auto ref_a = bpm::run_joint_inject(intact, p, probes_a, probe_heights(run_a.traces), {},
                                           false, {false, dir / "settled.bin"});
  // joint B at A's balls, and B's own intact run from the settled copy
  const auto probes_b = bpm::probes_from_record(b, run_a.traces, "a.bin");
  EXPECT_EQ(probes_b.ids, probes_a.ids);
  const auto run_b = bpm::run_joint_inject(b, p, probes_b, {}, {}, false);
  auto settled = bpm::load_state(dir / "settled.bin");
  const auto own = bpm::run_joint_inject(settled, p, probes_b, probe_heights(run_b.traces), {},
                                         false, {true, ""});
  const auto shared = bpm::shared_reference(ref_a.traces, bpm::load_state(dir / "settled.bin"), p,
                                            probes_b, run_b.traces,
                                            bpm::joint_line_height(b), "a.bin");
  auto own_meta = own.traces.meta;
  own_meta["joint_height_m"] = bpm::joint_line_height(b);  // as dynamic-inject writes it
  EXPECT_EQ(shared.meta, own_meta);
  EXPECT_EQ(shared.names, own.traces.names);
  EXPECT_EQ(shared.dt, own.traces.dt);
  EXPECT_EQ(shared.t0, own.traces.t0);
  ASSERT_EQ(shared.data.size(), own.traces.data.size());
  // the settled run's round-off, as in JointDynamic.ARunFromTheSettledStateRecordsTheSameWave
  double worst = 0.0;
  for (std::size_t c = 0; c < shared.data.size(); ++c)
    worst = std::max(worst, bpm::test::max_abs_difference(shared.data[c], own.traces.data[c]));
  EXPECT_LT(worst, 1e-6 * p.amplitude);

  auto refused = [&](const bpm::JointInjectParams& q, const bpm::Traces& joint_traces,
                     const std::string& needle) {
    try {
      bpm::shared_reference(ref_a.traces, bpm::load_state(dir / "settled.bin"), q, probes_b,
                            joint_traces, 0.0, "a.bin");
      ADD_FAILURE() << "accepted; expected a refusal naming " << needle;
    } catch (const bpm::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).rfind("a.bin: ", 0), 0u) << e.what();
    }
  };
  // a run at another stress: its settled state would not be this one
  auto other = p;
  other.stress *= 2;
  refused(other, run_b.traces, "'stress_Pa' = 5000000.0");
  // a joint run at other balls: the record is not of them
  auto elsewhere = run_b.traces;
  elsewhere.meta["sections"][1]["ball_ids"][0] = 0xFFFFFFFFu;
  refused(p, elsewhere, "sections[1].ball_ids");
  // a record of probe balls the joint does not have (cut away, or another specimen)
  auto foreign = run_a.traces;
  foreign.meta["sections"][0]["ball_ids"][0] = 0xFFFFFFFFu;
  try {
    bpm::probes_from_record(b, foreign, "a.bin");
    ADD_FAILURE() << "a record of a ball the joint lacks was accepted";
  } catch (const bpm::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("a.bin: probe ball 4294967295 is not in --state"),
              std::string::npos) << e.what();
  }
  // a record made after another transition (the one A's jointed run settled)
  try {
    bpm::shared_reference(run_a.traces, bpm::load_state(dir / "settled.bin"), p, probes_b,
                          run_b.traces, 0.0, "a.bin");
    ADD_FAILURE() << "the joint run's own record was accepted as the intact one";
  } catch (const bpm::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'transition'"), std::string::npos) << e.what();
  }
}
