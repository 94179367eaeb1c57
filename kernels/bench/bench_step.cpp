// Speed of one time step on the 90 x 600 mm hexagonal lattice (~35,000
// disks) with the full contact physics: normal, shear, rotation, bonds.
//   build/bin/bench_step --benchmark_counters_tabular=true
// reports ns per particle-step; OMP_NUM_THREADS=1 or 2 selects the threads.
// With BPM_BENCH_STATE=<state.bin> (a packing's state file, e.g. the BPM of
// results/paper/packing/bpm/), the same wave-test step on that model too.
// BM_StepHexLatticeSize/<threads>/<scale> is the same lattice scaled in width
// and height to about 35k x scale disks (bench/size_scan.sh), and BM_Copy a
// STREAM-like copy, the bandwidth those steps can be compared with.
// With BPM_BENCH_DUMP=<file>, bench_step only writes the 90 x 600 mm lattice
// (balls and bonded pairs, as text) for other codes to run the same lattice
// (bench/compare_lammps.sh), and exits.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "bpm/core/io.hpp"
#include "bpm/build/lattice.hpp"
#include "bpm/core/stepper.hpp"
#include "bpm/scenarios/wave.hpp"

static bpm::Model paper_hex_lattice(double height = 0.6, double width = 0.09) {
  const bpm::LatticeParams lp{"hexagonal", width, height, 0.665e-3, 2977.0,
                              {6.2e10, 2.48e10, 0.5, 1e30, 1e30}, 1e-3};
  return bpm::build_lattice(lp);
}

// A wave test's boundaries, so the step is the production step.
static bpm::Stepper wave_test_stepper(bpm::Model& model) {
  bpm::WaveTestParams w{1e4, 8.8e-3, 1.5, 5e-8, 1e-3, {0.006}, 1, 5815.0, 3000.0, 1};
  auto b = bpm::build_boundaries(model, bpm::wave_test_boundaries(model, w));
  return bpm::Stepper(model, {.dt = 5e-8}, std::move(b));
}

// ns per particle-step, and the shares of the contacts the sweep computes
// in octet groups and in eight-lane groups (docs/step_loop.md#the-paths).
static void set_counters(benchmark::State& state, const bpm::Stepper& stepper, double n) {
  state.counters["particles"] = n;
  state.counters["ns_per_particle_step"] = benchmark::Counter(
      n * state.iterations() * 1e-9, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  const bpm::SweepPaths paths = stepper.sweep_paths();
  const double contacts = static_cast<double>(paths.octet + paths.grouped + paths.single);
  state.counters["octet_share"] = contacts > 0 ? paths.octet / contacts : 0.0;
  state.counters["grouped_share"] = contacts > 0 ? paths.grouped / contacts : 0.0;
}

static void step_wave_test(benchmark::State& state, bpm::Model model) {
  omp_set_num_threads(static_cast<int>(state.range(0)));
  bpm::Stepper stepper = wave_test_stepper(model);
  stepper.run(200);  // warm up caches and the wave
  for (auto _ : state) stepper.step();
  set_counters(state, stepper, static_cast<double>(model.particles.size()));
}
static void BM_StepHexLattice(benchmark::State& state) { step_wave_test(state, paper_hex_lattice()); }
BENCHMARK(BM_StepHexLattice)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond)->UseRealTime();
// The same lattice 60 mm high (~3,500 disks), whose state fits in L2: the
// difference to the full lattice is the cost of moving bytes from L3.
static void BM_StepHexLatticeShort(benchmark::State& state) {
  step_wave_test(state, paper_hex_lattice(0.06));
}
BENCHMARK(BM_StepHexLatticeShort)->Arg(1)->Unit(benchmark::kMicrosecond)->UseRealTime();

// Width and height factors of the scaled lattices: scale = area factor.
static std::pair<double, double> scale_factors(long scale) {
  switch (scale) {
    case 1: return {1, 1};
    case 4: return {2, 2};
    case 16: return {4, 4};
    case 32: return {4, 8};
    default: throw std::invalid_argument("scale " + std::to_string(scale) + " not one of 1 4 16 32");
  }
}

// Google Benchmark calls a benchmark several times while it finds its
// iteration count; building a million-disk lattice each time would take
// longer than timing it. So the scaled models are built once per process
// and stepped on from call to call (the step's cost does not depend on
// how far the wave has gone, nor on the thread count it last ran with).
struct ScaledRun {
  bpm::Model model;
  std::unique_ptr<bpm::Stepper> stepper;
};
static ScaledRun& scaled_run(long scale) {
  static std::map<long, std::unique_ptr<ScaledRun>> runs;
  auto& run = runs[scale];
  if (!run) {
    const auto [fw, fh] = scale_factors(scale);
    run = std::make_unique<ScaledRun>();
    run->model = paper_hex_lattice(0.6 * fh, 0.09 * fw);
    run->stepper = std::make_unique<bpm::Stepper>(wave_test_stepper(run->model));
    run->stepper->run(200);
  }
  return *run;
}
static void BM_StepHexLatticeSize(benchmark::State& state) {
  omp_set_num_threads(static_cast<int>(state.range(0)));
  ScaledRun& run = scaled_run(state.range(1));
  run.stepper->run(5);  // the pages and caches of this thread count
  for (auto _ : state) run.stepper->step();
  set_counters(state, *run.stepper, static_cast<double>(run.model.particles.size()));
}
BENCHMARK(BM_StepHexLatticeSize)
    ->ArgsProduct({{1, 2}, {1, 4, 16, 32}})
    ->ArgNames({"threads", "scale"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// STREAM "copy", b[i] = a[i], over two arrays of `mib` MiB each, split over
// the threads as the step splits its balls (static schedule, first touch by
// the same thread). bytes_per_second counts 16 B per element, as STREAM does
// (the write-allocate read of b is not counted).
static void BM_Copy(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  const long n = state.range(1) * (1L << 20) / 8;
  std::unique_ptr<double[]> a(new double[n]), b(new double[n]);
  double *pa = a.get(), *pb = b.get();
#pragma omp parallel for schedule(static) num_threads(threads)
  for (long i = 0; i < n; ++i) pa[i] = pb[i] = 1.0 + static_cast<double>(i % 7);
  for (auto _ : state) {
#pragma omp parallel for schedule(static) num_threads(threads)
    for (long i = 0; i < n; ++i) pb[i] = pa[i];
    benchmark::DoNotOptimize(pb);
    benchmark::ClobberMemory();
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) * n * 16);
}
// 8 MiB arrays sit in L3 (the 35k lattice's step moves about 10 MB), 512 MiB
// ones in DRAM (the 1.1M lattice's moves about 330 MB).
BENCHMARK(BM_Copy)
    ->ArgsProduct({{1, 2}, {8, 512}})
    ->ArgNames({"threads", "MiB"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// Balls "x y radius mass" then bonded pairs "i j" (0-based, i < j), with a
// header line "balls N bonds M". Plain text, so that any code can read it.
static int dump_lattice(const char* path) {
  const bpm::Model m = paper_hex_lattice();
  const auto& p = m.particles;
  const auto& c = m.contacts();
  std::size_t bonds = 0;
  for (auto b : c.bonded) bonds += b;
  FILE* f = std::fopen(path, "w");
  if (!f) {
    std::perror(path);
    return 1;
  }
  std::fprintf(f, "balls %zu bonds %zu\n", p.size(), bonds);
  for (std::size_t q = 0; q < p.size(); ++q)
    std::fprintf(f, "%.17g %.17g %.17g %.17g\n", p.x[q], p.y[q], p.radius[q], p.mass[q]);
  for (std::size_t k = 0; k < c.size(); ++k)
    if (c.bonded[k]) std::fprintf(f, "%u %u\n", c.i[k], c.j[k]);
  return std::fclose(f) == 0 ? 0 : 1;
}

int main(int argc, char** argv) {
  if (const char* path = std::getenv("BPM_BENCH_DUMP")) return dump_lattice(path);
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
