// Speed of one time step on the 90 x 600 mm hexagonal lattice (~35,000
// disks) with the full contact physics: normal, shear, rotation, bonds.
//   build/bin/bench_step --benchmark_counters_tabular=true
// reports ns per particle-step; OMP_NUM_THREADS=1 or 2 selects the threads.
// With BPM_BENCH_STATE=<state.bin> (a packing's state file, e.g. the BPM of
// results/paper/packing/bpm/), the same wave-test step on that model too.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <cstdlib>
#include <string>

#include "bpm/io.hpp"
#include "bpm/lattice.hpp"
#include "bpm/stepper.hpp"
#include "bpm/wave.hpp"

static bpm::Model paper_hex_lattice(double height = 0.6) {
  const bpm::LatticeParams lp{"hexagonal", 0.09, height, 0.665e-3, 2977.0,
                              {6.2e10, 2.48e10, 0.5, 1e30, 1e30}, 1e-3};
  return bpm::build_lattice(lp);
}

static void step_wave_test(benchmark::State& state, bpm::Model model) {
  omp_set_num_threads(static_cast<int>(state.range(0)));
  // a wave test's boundaries, so the step is the production step
  bpm::WaveTestParams w{1e4, 8.8e-3, 1.5, 5e-8, 1e-3, {0.006}, 1, 5815.0, 3000.0, 1};
  auto b = bpm::build_boundaries(model, bpm::wave_test_boundaries(model, w));
  bpm::Stepper stepper(model, {.dt = 5e-8}, std::move(b));
  stepper.run(200);  // warm up caches and the wave
  for (auto _ : state) stepper.step();
  const double n = static_cast<double>(model.particles.size());
  state.counters["particles"] = n;
  state.counters["ns_per_particle_step"] = benchmark::Counter(
      n * state.iterations() * 1e-9, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
static void BM_StepHexLattice(benchmark::State& state) { step_wave_test(state, paper_hex_lattice()); }
BENCHMARK(BM_StepHexLattice)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond)->UseRealTime();
// The same lattice 60 mm high (~3,500 disks), whose state fits in L2: the
// difference to the full lattice is the cost of moving bytes from L3.
static void BM_StepHexLatticeShort(benchmark::State& state) {
  step_wave_test(state, paper_hex_lattice(0.06));
}
BENCHMARK(BM_StepHexLatticeShort)->Arg(1)->Unit(benchmark::kMicrosecond)->UseRealTime();

int main(int argc, char** argv) {
  if (const char* path = std::getenv("BPM_BENCH_STATE")) {
    const std::string file = path;
    benchmark::RegisterBenchmark("BM_StepStateFile", [file](benchmark::State& state) {
      step_wave_test(state, bpm::load_state(file));
    })->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond)->UseRealTime();
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
