// generate_gas: no overlaps, exact volume fraction, radius moments, determinism, refusals.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "packing/gas.hpp"

namespace anisogran {
namespace {

double total_sphere_volume(const Particles& particles) {
  double volume = 0.0;
  for (double r : particles.radius) volume += 4.0 / 3.0 * std::numbers::pi * r * r * r;
  return volume;
}

// O(N^2) reference: the smallest gap between any two spheres (negative = overlap).
double smallest_gap(const PackingState& state) {
  const auto& p = state.particles;
  double gap = INFINITY;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j)
      gap = std::min(gap, state.box.minimum_image(p.position[i] - p.position[j]).norm() -
                              p.radius[i] - p.radius[j]);
  return gap;
}

TEST(Gas, NoOverlapsAndExactVolumeFractionAcrossPolydispersities) {
  for (double w : {1.0, 3.0, 10.0}) {
    GasParameters parameters;
    parameters.particle_count = 1500;
    parameters.polydispersity = w;
    parameters.volume_fraction = 0.3;
    const PackingState state = generate_gas(parameters);
    EXPECT_GT(smallest_gap(state), 0.0) << "w = " << w;
    const double nu = total_sphere_volume(state.particles) / state.box.volume();
    EXPECT_NEAR(nu, 0.3, 1e-12) << "w = " << w;
    for (std::size_t i = 0; i < state.particles.size(); ++i)
      for (int a = 0; a < 3; ++a) {
        EXPECT_GE(state.particles.position[i][a], 0.0);
        EXPECT_LT(state.particles.position[i][a], state.box.lengths[a]);
      }
  }
}

TEST(Gas, RadiusMomentsWithinSamplingError) {
  GasParameters parameters;
  parameters.particle_count = 20000;
  parameters.volume_fraction = 0.2;
  const PackingState state = generate_gas(parameters);
  const double r_min = smallest_radius(1e-3, 3.0), r_max = largest_radius(1e-3, 3.0);
  EXPECT_DOUBLE_EQ(r_min, 0.5e-3);
  EXPECT_DOUBLE_EQ(r_max, 1.5e-3);
  const double n = static_cast<double>(parameters.particle_count);
  double mean = 0, mean_square = 0;
  for (double r : state.particles.radius) {
    EXPECT_GE(r, r_min);
    EXPECT_LE(r, r_max);
    mean += r / n;
    mean_square += r * r / n;
  }
  // Uniform on [a, b]: mean (a+b)/2, variance (b-a)^2/12; sampling errors sigma/sqrt(n).
  const double variance = (r_max - r_min) * (r_max - r_min) / 12.0;
  EXPECT_NEAR(mean, 1e-3, 4.0 * std::sqrt(variance / n));
  const double expected_square = variance + 1e-6;
  // Var(r^2) for uniform r: E[r^4] - E[r^2]^2.
  const double fourth = (std::pow(r_max, 5) - std::pow(r_min, 5)) / (5.0 * (r_max - r_min));
  EXPECT_NEAR(mean_square, expected_square,
              4.0 * std::sqrt((fourth - expected_square * expected_square) / n));
}

TEST(Gas, MassFromDensityAndZeroMomentum) {
  GasParameters parameters;
  parameters.particle_count = 500;
  parameters.density = 2500.0;
  const PackingState state = generate_gas(parameters);
  Vec3 momentum = Vec3::Zero();
  double speed_scale = 0;
  for (std::size_t i = 0; i < state.particles.size(); ++i) {
    const double r = state.particles.radius[i];
    EXPECT_DOUBLE_EQ(state.particles.mass[i], 2500.0 * 4.0 / 3.0 * std::numbers::pi * r * r * r);
    momentum += state.particles.mass[i] * state.particles.velocity[i];
    speed_scale += state.particles.mass[i] * state.particles.velocity[i].norm();
  }
  EXPECT_LT(momentum.norm(), 1e-12 * speed_scale);
  EXPECT_GT(speed_scale, 0.0);
}

TEST(Gas, SameSeedSameStateDifferentSeedDifferent) {
  GasParameters parameters;
  parameters.particle_count = 300;
  const PackingState a = generate_gas(parameters);
  const PackingState b = generate_gas(parameters);
  parameters.seed = 2;
  const PackingState c = generate_gas(parameters);
  EXPECT_EQ(a.particles.radius, b.particles.radius);
  for (std::size_t i = 0; i < a.particles.size(); ++i) {
    EXPECT_EQ(a.particles.position[i], b.particles.position[i]);
    EXPECT_EQ(a.particles.velocity[i], b.particles.velocity[i]);
  }
  EXPECT_NE(a.particles.radius, c.particles.radius);
}

TEST(Gas, ExtremesOfTheRange) {
  GasParameters two;
  two.particle_count = 2;
  two.volume_fraction = 0.01;
  const PackingState pair = generate_gas(two);
  EXPECT_EQ(pair.particles.size(), 2u);
  EXPECT_GT(smallest_gap(pair), 0.0);

  GasParameters wide;
  wide.particle_count = 3000;
  wide.polydispersity = 10.0;
  wide.volume_fraction = 0.35;  // beyond the monodisperse RSA limit is fine for w = 10
  EXPECT_GT(smallest_gap(generate_gas(wide)), 0.0);
}

TEST(Gas, RefusesWhatCannotBePlaced) {
  GasParameters dense;
  dense.particle_count = 2000;
  dense.polydispersity = 1.0;
  dense.volume_fraction = 0.45;  // above random sequential addition's jamming limit (0.38)
  dense.max_attempts_per_particle = 2000;
  try {
    generate_gas(dense);
    FAIL() << "nu = 0.45 for monodisperse spheres cannot be placed by random addition";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("too high"), std::string::npos) << e.what();
  }
  GasParameters tiny;
  tiny.particle_count = 2;
  tiny.volume_fraction = 0.3;  // box edge ~3 r: a sphere would meet two images
  EXPECT_THROW(generate_gas(tiny), Error);
  GasParameters bad_w;
  bad_w.polydispersity = 0.5;
  EXPECT_THROW(generate_gas(bad_w), Error);
  GasParameters bad_nu;
  bad_nu.volume_fraction = -0.1;
  EXPECT_THROW(generate_gas(bad_nu), Error);
}

}  // namespace
}  // namespace anisogran
