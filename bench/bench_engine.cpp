// Engine throughput on the paper scene (section 2): N = 9261 = 21^3 frictionless spheres,
// radii uniform in [0.5, 1.5] mm (w = 3), rho = 2000 kg/m^3, k = 1e8 kg/s^2, gamma = 1 kg/s,
// gamma_b = 0.1 kg/s, dt = t_c,min / 50, dense (nu = 0.70) under the undrained shear
// E_dot = 28.39 s^-1 diag(-1, +1, 0), on 1 and 2 threads. Variants: normal force only (no
// background damping) and with gravity, to show that effects cost only their own work.
//
// The dense state is prepared once per process, the way a LAMMPS run of the same scene is set up
// for the speed comparison: a gas on a cubic lattice (spacing 3.2 mm, random velocities) compressed
// isotropically to nu = 0.70 in 8000 steps and settled by FIRE to a loose equilibrium (at most 5000
// steps), so that the contact network and the neighbour-list rebuild rate are those of a dense
// packing. Reported counter: particle_steps_per_s. `--write-state PATH` (before the benchmark
// flags) also writes that dense state, so that LAMMPS can run the same packing:
// bench/engine_vs_lammps.sh compares the two in one run (these machines are noisy).
#include <benchmark/benchmark.h>
#include <omp.h>

#include <cmath>
#include <numbers>
#include <random>
#include <string_view>

#include "core/provenance.hpp"
#include "core/state_io.hpp"
#include "engine/relax.hpp"
#include "engine/simulation.hpp"
#include "measures/packing.hpp"
#include "scene/paper_scene.hpp"

namespace anisogran {
namespace {

constexpr double kDensity = 2000.0;   // kg/m^3
constexpr double kShearRate = 28.39;  // 1/s (docs/paper_notes.md)

Scene paper_scene(bool background, bool gravity) {
  Scene scene;
  scene.name = "paper";
  scene.normal = std::make_shared<LinearSpringDashpot>(1e8, 1.0);
  if (background) scene.background_damping = 0.1;
  if (gravity) scene.gravity = Vec3(0.0, 0.0, -9.81);
  return scene;
}

PackingState lattice_gas() {
  constexpr int side = 21;
  constexpr double spacing = 3.2e-3;  // m: no overlap for r <= 1.5 mm
  std::mt19937_64 rng(2014);
  std::uniform_real_distribution<double> radius(0.5e-3, 1.5e-3), velocity(-0.1, 0.1);
  PackingState state;
  state.box.lengths = Vec3::Constant(side * spacing);
  Particles& p = state.particles;
  for (int a = 0; a < side; ++a)
    for (int b = 0; b < side; ++b)
      for (int c = 0; c < side; ++c) {
        const double r = radius(rng);
        p.id.push_back(static_cast<std::int64_t>(p.id.size()));
        p.radius.push_back(r);
        p.mass.push_back(kDensity * 4.0 / 3.0 * std::numbers::pi * r * r * r);
        p.position.push_back(spacing * Vec3(a + 0.5, b + 0.5, c + 0.5));
        p.velocity.push_back(Vec3(velocity(rng), velocity(rng), velocity(rng)));
      }
  return state;
}

const PackingState& dense_state() {
  static const PackingState state = [] {
    const PackingState gas = lattice_gas();
    Simulation simulation(gas, paper_scene(true, false));
    const double strain = std::log(0.70 / volume_fraction(gas.particles, gas.box)) / 3.0;
    const double duration = 8000 * simulation.time_step();
    simulation.set_strain_path(StrainPath::isotropic(strain / duration, duration));
    simulation.advance_path();
    // Settle with FIRE to a loose equilibrium (LAMMPS relaxes 20000 damped steps instead).
    RelaxCriteria criteria;
    criteria.kinetic_ratio = 1e-4;
    criteria.force_ratio = 1e-2;
    criteria.check_interval = 250;
    criteria.max_steps = 5000;
    relax(simulation, RelaxMethod::fire, criteria);
    return simulation.state();
  }();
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
