// The paper scene and its dense packing as the engine benchmarks prepare them (bench_engine,
// bench_scaling): N = side^3 frictionless spheres, radii uniform in [0.5, 1.5] mm (w = 3),
// rho = 2000 kg/m^3, k = 1e8 kg/s^2, gamma = 1 kg/s, gamma_b = 0.1 kg/s, dt = t_c,min / 50.
// The dense state is prepared the way a LAMMPS run of the same scene is set up for the speed
// comparison: a gas on a cubic lattice (spacing 3.2 mm, random velocities) compressed
// isotropically to nu = 0.70 in 8000 steps and settled by FIRE to a loose equilibrium (at most
// 5000 steps), so that the contact network and the neighbour-list rebuild rate are those of a
// dense packing.
#pragma once

#include <cmath>
#include <memory>
#include <numbers>
#include <random>

#include "engine/relax.hpp"
#include "engine/simulation.hpp"
#include "measures/packing.hpp"

namespace anisogran::paper_bench {

inline constexpr double kDensity = 2000.0;   // kg/m^3
inline constexpr double kShearRate = 28.39;  // 1/s (docs/paper_notes.md)

inline Scene paper_scene(bool background = true, bool gravity = false) {
  Scene scene;
  scene.name = "paper";
  scene.normal = std::make_shared<LinearSpringDashpot>(1e8, 1.0);
  if (background) scene.set_effect(std::make_shared<BackgroundDamping>(0.1));
  if (gravity) scene.set_effect(std::make_shared<Gravity>(Vec3(0.0, 0.0, -9.81)));
  return scene;
}

inline PackingState lattice_gas(int side) {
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

inline PackingState dense_packing(int side) {
  const PackingState gas = lattice_gas(side);
  Simulation simulation(gas, paper_scene());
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
}

}  // namespace anisogran::paper_bench
