// Packings and scenes shared by the engine tests (built directly, without files).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

#include "core/state.hpp"
#include "engine/simulation.hpp"
#include "scene/laws/hertz_tsuji.hpp"
#include "scene/scene.hpp"
#include "support/test_support.hpp"

namespace anisogran::testing {

inline constexpr double kDensity = 2000.0;   // rho, kg/m^3
inline constexpr double kMeanRadius = 1e-3;  // <r>, m

inline double sphere_mass(double radius) {
  return kDensity * 4.0 / 3.0 * std::numbers::pi * radius * radius * radius;
}

// The paper's scene: k = 1e8 kg/s^2, gamma = 1 kg/s, gamma_b = 0.1 kg/s (optional).
inline Scene paper_scene(bool contact_damping = true, bool background = true) {
  Scene scene;
  scene.name = "paper";
  scene.normal = std::make_shared<LinearSpringDashpot>(1e8, contact_damping ? 1.0 : 0.0);
  if (background) scene.set_effect(std::make_shared<BackgroundDamping>(0.1));
  return scene;
}

// config/scenes/hertz.yaml with another restitution coefficient, with or without its background
// damping.
inline Scene hertz_scene(double restitution, bool background = true) {
  Scene scene = load_scene(source_path("config/scenes/hertz.yaml"));
  const auto& law = dynamic_cast<const HertzTsuji&>(*scene.normal);
  scene.normal = std::make_shared<HertzTsuji>(law.youngs_modulus, law.poisson_ratio, restitution,
                                              law.impact_speed);
  if (!background) scene.remove_effect(BackgroundDamping::kName);
  return scene;
}

// Adds one particle of the given radius at a position, at rest.
inline void add_particle(PackingState& state, double radius, const Vec3& position,
                         const Vec3& velocity = Vec3::Zero()) {
  Particles& p = state.particles;
  p.id.push_back(static_cast<std::int64_t>(p.id.size()) + 100);  // ids differ from indices
  p.radius.push_back(radius);
  p.mass.push_back(sphere_mass(radius));
  p.position.push_back(position);
  p.velocity.push_back(velocity);
}

// Radii uniform in [r_min, w r_min] with mean <r> = 1 mm.
inline double draw_radius(std::mt19937_64& rng, double w) {
  const double r_min = 2.0 * kMeanRadius / (1.0 + w);
  return std::uniform_real_distribution<double>(r_min, w * r_min)(rng);
}

// n spheres placed uniformly at random in a cubic box at volume fraction nu; overlaps allowed
// unless `separated` (then random sequential addition: keep nu low).
inline PackingState random_packing(int n, double w, double nu, std::uint64_t seed, bool separated) {
  std::mt19937_64 rng(seed);
  std::vector<double> radius(static_cast<std::size_t>(n));
  double volume = 0;
  for (double& r : radius) {
    r = draw_radius(rng, w);
    volume += 4.0 / 3.0 * std::numbers::pi * r * r * r;
  }
  if (separated) std::sort(radius.rbegin(), radius.rend());  // large first: RSA fills up
  PackingState state;
  state.box.lengths = Vec3::Constant(std::cbrt(volume / nu));
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (double r : radius) {
    for (int attempt = 0;; ++attempt) {
      const Vec3 x(unit(rng) * state.box.lengths[0], unit(rng) * state.box.lengths[1],
                   unit(rng) * state.box.lengths[2]);
      bool free = true;
      for (std::size_t k = 0; separated && free && k < state.particles.size(); ++k)
        free = state.box.minimum_image(x - state.particles.position[k]).norm() >
               r + state.particles.radius[k];
      if (free) {
        add_particle(state, r, x);
        break;
      }
      if (attempt > 100000) throw Error("random_packing: cannot place a particle");
    }
  }
  return state;
}

// Random velocities of about `speed` m/s per component, total momentum removed.
inline void randomise_velocities(PackingState& state, double speed, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, speed);
  Vec3 momentum = Vec3::Zero();
  double mass = 0;
  for (std::size_t i = 0; i < state.particles.size(); ++i) {
    state.particles.velocity[i] = Vec3(normal(rng), normal(rng), normal(rng));
    momentum += state.particles.mass[i] * state.particles.velocity[i];
    mass += state.particles.mass[i];
  }
  for (Vec3& v : state.particles.velocity) v -= momentum / mass;
}

// A dense, jammed packing: a separated gas at nu = 0.25 compressed isotropically to nu_target
// in the paper's scene in `steps` steps, then given steps / 4 to settle. Overlaps are ~1e-2 of
// a radius.
inline PackingState dense_packing(int n, double w, double nu_target, std::uint64_t seed,
                                  std::int64_t steps = 20000) {
  PackingState gas = random_packing(n, w, 0.25, seed, /*separated=*/true);
  Simulation simulation(gas, paper_scene());
  const double strain = std::log(nu_target / 0.25) / 3.0;  // per axis
  simulation.set_strain_path(
      StrainPath::isotropic(strain / (static_cast<double>(steps) * simulation.time_step()),
                            static_cast<double>(steps) * simulation.time_step()));
  simulation.advance_path();
  simulation.set_strain_path(StrainPath());
  simulation.advance(steps / 4);
  return simulation.state();
}

}  // namespace anisogran::testing
