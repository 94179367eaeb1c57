// No allocation in the step loop: a run's heap allocations must not grow
// with its number of steps. Each case runs the library's own loop twice from
// the same state, once for n and once for 2n steps, and counts every call of
// the global operator new (replaced below, in this executable only); the
// two counts must be equal. Everything a run sets up once (its traces,
// sized for the whole run; its progress label; the first contact layout)
// is in both counts and cancels; anything the loop allocates per step or per
// check would appear n times more in the longer run.
//
// The cases:
//  - a P-wave run (run_wave_test: the Ricker input at the bottom, the
//    absorbing top, the held sides, the record of every probe each step);
//  - a P-wave run across a compressed joint (run_joint_inject: its
//    transition, the same in both runs, then the injection, whose length
//    differs), on the small jointed BPM of the joint tests;
//  - a static relaxation under load with FIRE and with local damping
//    (relax: the equilibrium checks and the density rescaling every
//    check_every steps), on a lattice large enough for two chunks, so the
//    sweep runs its OpenMP team.
// Neither moves a ball by a quarter of the neighbour skin, so neither
// rebuilds its contact list, which allocates by design
// (docs/step_loop.md#allocations).
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "bpm/build/joint.hpp"
#include "bpm/scenarios/relax.hpp"
#include "bpm/scenarios/joint_compress.hpp"
#include "bpm/scenarios/wave.hpp"
#include "../unit/joint_run_helpers.hpp"
#include "../unit/physics_helpers.hpp"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t size, std::align_val_t align) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  const auto a = static_cast<std::size_t>(align);
  if (void* p = std::aligned_alloc(a, (size + a - 1) / a * a)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

namespace {

using namespace bpm;

constexpr double kKn = 6.2e10, kKs = 2.48e10;  // N/m
constexpr double kRho = 2977.0, kRadius = 6.65e-4;  // kg/m^3, m

// 60 x 300 mm: about 11,700 balls, two chunks of the sweep (N / 4096 = 2).
Model rock() { return test::lattice("hexagonal", 0.06, 0.3, kRadius, kKn, kKs, kRho); }

template <class Run>
long allocations_of(Run run) {
  const long before = g_allocations.load();
  run();
  return g_allocations.load() - before;
}

WaveTestParams wave(double duration) {
  WaveTestParams w;
  w.frequency = 1e5;
  w.amplitude = 8.8e-3;
  w.shift_periods = 1.5;
  w.dt = 5e-8;
  w.duration = duration;
  w.sections = {0.004, 0.1};
  w.probes_per_section = 5;
  w.absorb_cp = lattice_cp("hexagonal", kKn, kKs, kRho);
  w.absorb_cs = lattice_cs("hexagonal", kKn, kKs, kRho);
  w.record_every = 1;
  return w;
}

TEST(StepAllocations, WaveRunAllocatesNothingPerStep) {
  const Model start = rock();
  auto run = [&](long steps) {
    Model m = start;
    const auto w = wave(steps * 5e-8);
    return allocations_of([&] { (void)run_wave_test(m, w, false); });
  };
  const long short_run = run(500), long_run = run(1000);
  EXPECT_GT(short_run, 0);  // the count works: the set-up allocates
  EXPECT_EQ(long_run, short_run) << "500 more steps allocated " << long_run - short_run << " times";
}

TEST(StepAllocations, JointWaveRunAllocatesNothingPerStep) {
  Model start = test::small_bpm(0.015, 0.045, 5);
  const json cut = {{"height_fraction", 0.5}, {"band_half_width_m", 0.6e-3},
                    {"wall_gap_m", 1.33e-3}, {"deletion", "nearer"}, {"d_ki", 0.01},
                    {"d_kf", 1.0}, {"d_radius", 0.1}, {"friction", 0.5}};
  cut_joint(start, JointParams::from_json(cut, start));
  compress_normal(start, test::joint_compression(5e6));
  auto run = [&](double duration_s) {
    Model m = start;
    const auto p = test::small_joint_inject_params(duration_s);
    const auto probes = joint_probe_positions(m, p);
    return allocations_of([&] { (void)run_joint_inject(m, p, probes, {}, {}, false); });
  };
  const long short_run = run(10e-6), long_run = run(20e-6);  // 200 and 400 steps
  EXPECT_GT(short_run, 0);
  EXPECT_EQ(long_run, short_run) << "200 more steps allocated " << long_run - short_run << " times";
}

void expect_static_loop_allocates_nothing(StaticSolver solver) {
  const Model start = rock();
  auto run = [&](long steps) {
    Model m = start;
    auto boundaries = build_boundaries(m, compression_boundaries(m, 1e6));
    Stepper s(m, static_step_settings(), std::move(boundaries));
    RelaxSettings r;
    r.solver = solver;
    r.ratio = 0.0;  // never met: the run takes max_steps, with a check every 100
    r.max_steps = steps;
    r.check_every = 100;
    return allocations_of([&] { EXPECT_FALSE(relax(s, r, "allocation test").converged); });
  };
  const long short_run = run(1000), long_run = run(2000);
  EXPECT_GT(short_run, 0);
  EXPECT_EQ(long_run, short_run) << "1000 more steps allocated " << long_run - short_run << " times";
}

TEST(StepAllocations, FireRelaxationAllocatesNothingPerStep) {
  expect_static_loop_allocates_nothing(StaticSolver::kFire);
}

TEST(StepAllocations, LocalDampingRelaxationAllocatesNothingPerStep) {
  expect_static_loop_allocates_nothing(StaticSolver::kLocalDamping);
}

}  // namespace
