// Engine throughput on the paper scene (section 2): N = 9261 = 21^3 frictionless spheres,
// radii uniform in [0.5, 1.5] mm (w = 3), rho = 2000 kg/m^3, k = 1e8 kg/s^2, gamma = 1 kg/s,
// gamma_b = 0.1 kg/s, dt = t_c,min / 50, dense (nu = 0.70) under the undrained shear
// E_dot = 28.39 s^-1 diag(-1, +1, 0), on 1 and 2 threads. Variants: normal force only (no
// background damping) and with gravity, to show that effects cost only their own work.
//
// The dense state (bench/dense_packing.hpp) is prepared once per process.
// Reported counter: particle_steps_per_s. `--write-state=PATH` (before the benchmark flags)
// also writes that dense state, so that LAMMPS can run the same packing:
// bench/engine_vs_lammps.sh compares the two in one run (these machines are noisy).
#include <benchmark/benchmark.h>
#include <omp.h>

#include <algorithm>
#include <string_view>

#include "core/provenance.hpp"
#include "core/state_io.hpp"
#include "dense_packing.hpp"
#include "scene/paper_scene.hpp"

namespace anisogran {
namespace {

using paper_bench::kShearRate;
using paper_bench::paper_scene;

const PackingState& dense_state() {
  static const PackingState state = paper_bench::dense_packing(21);
  return state;
}

void shear(benchmark::State& bench, const Scene& scene, const SimulationOptions& options = {}) {
  const int threads = static_cast<int>(bench.range(0));
  omp_set_num_threads(threads);
  Simulation simulation(dense_state(), scene, options);
  simulation.set_strain_path(StrainPath::undrained_shear(kShearRate, 1.0));
  simulation.advance(200);  // warm caches and the list
  const std::int64_t builds = simulation.neighbor_list_builds();
  const std::int64_t steps_per_iteration = 100;
  for (auto _ : bench) simulation.advance(steps_per_iteration);
  const double particle_steps = static_cast<double>(simulation.size()) *
                                static_cast<double>(steps_per_iteration) *
                                static_cast<double>(bench.iterations());
  bench.counters["particle_steps_per_s"] =
      benchmark::Counter(particle_steps, benchmark::Counter::kIsRate);
  bench.counters["steps_per_list_build"] =
      static_cast<double>(steps_per_iteration * bench.iterations()) /
      static_cast<double>(std::max<std::int64_t>(1, simulation.neighbor_list_builds() - builds));
  bench.counters["pairs_per_particle"] =
      static_cast<double>(simulation.neighbor_pairs()) / static_cast<double>(simulation.size());
  bench.SetLabel(simulation.force_description());
}

void BM_PaperShear(benchmark::State& bench) { shear(bench, paper_scene(true, false)); }
void BM_NormalForceOnly(benchmark::State& bench) { shear(bench, paper_scene(false, false)); }
void BM_PaperShearWithGravity(benchmark::State& bench) { shear(bench, paper_scene(true, true)); }
// Skin scan: second argument is the skin in percent of <r> (the default, 15, is BM_PaperShear).
void BM_PaperShearSkin(benchmark::State& bench) {
  SimulationOptions options;
  options.skin_in_mean_radii = static_cast<double>(bench.range(1)) / 100.0;
  shear(bench, paper_scene(true, false), options);
}

BENCHMARK(BM_PaperShear)
    ->Arg(1)
    ->Arg(2)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond)
    ->MinTime(3.0);
BENCHMARK(BM_NormalForceOnly)
    ->Arg(1)
    ->Arg(2)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond)
    ->MinTime(3.0);
BENCHMARK(BM_PaperShearSkin)
    ->Args({1, 10})
    ->Args({1, 30})
    ->Args({1, 50})
    ->Args({1, 80})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond)
    ->MinTime(3.0);
BENCHMARK(BM_PaperShearWithGravity)
    ->Arg(1)
    ->Arg(2)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond)
    ->MinTime(3.0);

}  // namespace
}  // namespace anisogran

int main(int argc, char** argv) {
  // Our one flag, taken out before the benchmark library parses the rest.
  constexpr std::string_view kWriteState = "--write-state=";
  int kept = 1;
  for (int a = 1; a < argc; ++a) {
    const std::string_view arg = argv[a];
    if (arg.rfind(kWriteState, 0) == 0) {
      anisogran::PackingState state = anisogran::dense_state();
      state.scene_yaml = anisogran::paper_scene_yaml();  // the scene paper_scene(true, false) is
      state.provenance = anisogran::make_provenance("bench_engine", argc, argv, {});
      anisogran::write_state(std::string(arg.substr(kWriteState.size())), state);
    } else {
      argv[kept++] = argv[a];
    }
  }
  argc = kept;
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
