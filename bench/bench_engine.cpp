// Engine throughput on the paper scene (section 2): N = 9261 = 21^3 frictionless spheres,
// radii uniform in [0.5, 1.5] mm (w = 3), rho = 2000 kg/m^3, k = 1e8 kg/s^2, gamma = 1 kg/s,
// gamma_b = 0.1 kg/s, dt = t_c,min / 50, dense (nu = 0.70) under the undrained shear
// E_dot = 28.39 s^-1 diag(-1, +1, 0), on 1 and 2 threads. Variants: normal force only (no
// background damping) and with gravity, to show that effects cost only their own work.
//
// The dense state (bench/dense_packing.hpp) is prepared once per process. Reported counter:
// particle_steps_per_s. BM_FrictionalShear: the same packing and shear in
// config/scenes/frictional.yaml's scene (tangential spring-dashpot with history, mu = 0.3,
// rotations). `--write-lammps=PATH` (before the benchmark flags) also writes that dense state as
// a LAMMPS data file, and beside it PATH.scene, the frictional scene's LAMMPS commands with this
// engine's time step, so that LAMMPS runs the same packing: bench/engine_vs_lammps.sh (gran/hooke)
// and bench/lammps_frictional.sh (pair granular, tangential linear_history) compare the two in
// one run (these machines are noisy).
#include <benchmark/benchmark.h>
#include <omp.h>

#include <algorithm>
#include <fstream>
#include <string_view>

#include "dense_packing.hpp"
#include "engine/neighbor_list.hpp"
#include "interchange/lammps.hpp"
#include "measures/packing.hpp"
#include "scene/laws/linear_spring_dashpot_coulomb.hpp"

namespace anisogran {
namespace {

using paper_bench::kShearRate;
using paper_bench::paper_scene;

// config/scenes/frictional.yaml: k_t = (2/7) k, gamma_t = (2/7) gamma, mu = 0.3.
Scene frictional_scene() {
  Scene scene = paper_scene(true, false);
  scene.name = "frictional";
  scene.tangential = std::make_shared<LinearSpringDashpotCoulomb>(2.0 / 7.0 * 1e8, 2.0 / 7.0, 0.3);
  return scene;
}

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
// The same on the cluster layout (--pair-layout cluster; docs/engine.md "Cluster pairs").
void BM_PaperShearCluster(benchmark::State& bench) {
  SimulationOptions options;
  options.pair_layout = PairLayout::cluster;
  shear(bench, paper_scene(true, false), options);
}
void BM_NormalForceOnly(benchmark::State& bench) { shear(bench, paper_scene(false, false)); }
void BM_PaperShearWithGravity(benchmark::State& bench) { shear(bench, paper_scene(true, true)); }
void BM_FrictionalShear(benchmark::State& bench) { shear(bench, frictional_scene()); }
// Skin scan: second argument is the skin in percent of <r> (the default, 15, is BM_PaperShear).
void shear_with_skin(benchmark::State& bench, PairLayout layout) {
  SimulationOptions options;
  options.skin_in_mean_radii = static_cast<double>(bench.range(1)) / 100.0;
  options.pair_layout = layout;
  shear(bench, paper_scene(true, false), options);
}
void BM_PaperShearSkin(benchmark::State& bench) { shear_with_skin(bench, PairLayout::list); }
// The same scan on the cluster layout, whose pair pass costs less per listed pair.
void BM_PaperShearClusterSkin(benchmark::State& bench) {
  shear_with_skin(bench, PairLayout::cluster);
}

// One neighbour-list build of the dense packing at the default skin, in cell order (the first
// build reorders, the timed ones find the particles already sorted, as most builds of a run do).
void BM_NeighborListBuild(benchmark::State& bench) {
  omp_set_num_threads(static_cast<int>(bench.range(0)));
  const PackingState& state = dense_state();
  ParticleArrays particles = ParticleArrays::from(state.particles);
  NeighborList list(SimulationOptions{}.skin() * mean_radius(state.particles));
  list.build(particles, state.box.lengths, /*reorder=*/true);
  for (auto _ : bench) list.build(particles, state.box.lengths, /*reorder=*/false);
  bench.counters["pairs_per_particle"] =
      static_cast<double>(list.pair_count()) / static_cast<double>(particles.size());
}

BENCHMARK(BM_NeighborListBuild)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PaperShear)
    ->Arg(1)
    ->Arg(2)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond)
    ->MinTime(3.0);
BENCHMARK(BM_PaperShearCluster)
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
    ->ArgsProduct({{1}, {10, 30, 50, 80}})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond)
    ->MinTime(3.0);
BENCHMARK(BM_PaperShearClusterSkin)
    ->ArgsProduct({{1, 2}, {15, 30, 40, 50, 60}})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond)
    ->MinTime(3.0);
BENCHMARK(BM_FrictionalShear)
    ->Arg(1)
    ->Arg(2)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond)
    ->MinTime(3.0);
BENCHMARK(BM_PaperShearWithGravity)
    ->Arg(1)
    ->Arg(2)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond)
    ->MinTime(3.0);

// The dense state as a LAMMPS data file at `path`, and at path + ".scene" the frictional scene's
// LAMMPS commands with this engine's time step (LAMMPS commands of the frictionless scene differ
// only in their tangential model).
void write_lammps_files(const std::string& path) {
  PackingState exported = dense_state();
  exported.scene_yaml.clear();
  write_lammps_data(path, exported);
  const Scene friction = frictional_scene();
  const Particles& p = exported.particles;
  const std::size_t lightest =
      static_cast<std::size_t>(std::min_element(p.mass.begin(), p.mass.end()) - p.mass.begin());
  std::ofstream commands(path + ".scene");
  commands.precision(17);
  commands << lammps_scene_commands(friction) << "timestep "
           << time_step(friction, p.radius[lightest], p.mass[lightest]) << "\n";
  if (!commands) throw Error("bench_engine: cannot write " + path + ".scene");
}

}  // namespace
}  // namespace anisogran

int main(int argc, char** argv) {
  // Our one flag, taken out before the benchmark library parses the rest.
  constexpr std::string_view kWriteLammps = "--write-lammps=";
  int kept = 1;
  for (int a = 1; a < argc; ++a) {
    const std::string_view arg = argv[a];
    if (arg.rfind(kWriteLammps, 0) == 0)
      anisogran::write_lammps_files(std::string(arg.substr(kWriteLammps.size())));
    else
      argv[kept++] = argv[a];
  }
  argc = kept;
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
