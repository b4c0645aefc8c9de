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
// packing. Reported counter: particle_steps_per_s (compare with LAMMPS gran/hooke on the same
// machine, in the same run: these machines are noisy). BM_FrictionalShear: the same packing and
// shear in config/scenes/frictional.yaml's scene (tangential spring-dashpot with history, mu = 0.3,
// rotations), beside LAMMPS pair granular `tangential linear_history` by
// bench/lammps_frictional.sh, which takes the dense state this program writes when
// ANISOGRAN_BENCH_STATE names a file (a LAMMPS data file, convert's format).
#include <benchmark/benchmark.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <numbers>
#include <random>

#include "engine/relax.hpp"
#include "engine/simulation.hpp"
#include "interchange/lammps.hpp"
#include "measures/packing.hpp"
#include "scene/laws/linear_spring_dashpot_coulomb.hpp"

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

// config/scenes/frictional.yaml: k_t = (2/7) k, gamma_t = (2/7) gamma, mu = 0.3.
Scene frictional_scene() {
  Scene scene = paper_scene(true, false);
  scene.name = "frictional";
  scene.tangential = std::make_shared<LinearSpringDashpotCoulomb>(2.0 / 7.0 * 1e8, 2.0 / 7.0, 0.3);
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
    PackingState out = simulation.state();
    if (const char* path = std::getenv("ANISOGRAN_BENCH_STATE")) {
      // For bench/lammps_frictional.sh: the state, and beside it the frictional scene's LAMMPS
      // commands with this engine's time step.
      PackingState exported = out;
      exported.scene_yaml.clear();
      write_lammps_data(path, exported);
      const Scene friction = frictional_scene();
      const std::size_t lightest = static_cast<std::size_t>(
          std::min_element(out.particles.mass.begin(), out.particles.mass.end()) -
          out.particles.mass.begin());
      std::ofstream commands(std::string(path) + ".scene");
      commands.precision(17);
      commands << lammps_scene_commands(friction) << "timestep "
               << time_step(friction, out.particles.radius[lightest], out.particles.mass[lightest])
               << "\n";
    }
    return out;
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
void BM_FrictionalShear(benchmark::State& bench) { shear(bench, frictional_scene()); }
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

}  // namespace
}  // namespace anisogran

BENCHMARK_MAIN();
