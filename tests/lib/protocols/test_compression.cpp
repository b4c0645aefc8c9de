// compress_isotropically on tiny systems: the exact target volume fraction, the branch, the
// snapshots in travel order at their volume fractions, and the requests it refuses.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "measures/packing.hpp"
#include "protocols/compression.hpp"
#include "scene/paper_scene.hpp"
#include "scene/scene.hpp"

namespace anisogran {
namespace {

// n spheres (radii uniform, w = 2, <r> = 1 mm), placed without overlap at random in a cubic box
// at volume fraction nu, at rest.
PackingState small_gas(int n, double nu, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const double w = 2.0, r_min = 2e-3 / (1.0 + w);
  std::uniform_real_distribution<double> draw(r_min, w * r_min), unit(0.0, 1.0);
  PackingState state;
  double solid = 0;
  for (int i = 0; i < n; ++i) {
    const double r = draw(rng);
    state.particles.id.push_back(i);
    state.particles.radius.push_back(r);
    state.particles.mass.push_back(2000.0 * 4.0 / 3.0 * std::numbers::pi * r * r * r);
    state.particles.velocity.push_back(Vec3::Zero());
    solid += sphere_volume(r);
  }
  state.box.lengths = Vec3::Constant(std::cbrt(solid / nu));
  for (int i = 0; i < n; ++i) {
    const double r = state.particles.radius[i];
    for (int attempt = 0;; ++attempt) {
      const Vec3 x = Vec3(unit(rng), unit(rng), unit(rng)).cwiseProduct(state.box.lengths);
      bool free = true;
      for (int j = 0; free && j < i; ++j)
        free = state.box.minimum_image(x - state.particles.position[j]).norm() >
               r + state.particles.radius[j];
      if (free) {
        state.particles.position.push_back(x);
        break;
      }
      if (attempt > 100000) throw Error("small_gas: cannot place a particle");
    }
  }
  state.scene_yaml = paper_scene_yaml();
  return state;
}

Scene scene() { return parse_scene(paper_scene_yaml(), "paper scene"); }

double nu_of(const PackingState& state) { return volume_fraction(state.particles, state.box); }

CompressionOptions fast(double target) {
  CompressionOptions options;
  options.target_volume_fraction = target;
  options.volumetric_strain_rate = 5000;
  options.quiet = true;
  // Unjammed states do not reach the kinetic/elastic criterion; cap the snapshot relaxations
  // (this tests the protocol, not the relaxation).
  options.relax_criteria.max_steps = 100;
  options.relax_criteria.check_interval = 50;
  return options;
}

TEST(CompressIsotropically, ReachesTheTargetExactlyOnTheLoadingBranch) {
  const PackingState gas = small_gas(40, 0.3, 1);
  ASSERT_NEAR(nu_of(gas), 0.3, 1e-14);
  const CompressionResult result = compress_isotropically(gas, scene(), fast(0.5));
  EXPECT_NEAR(nu_of(result.state), 0.5, 1e-12);
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(result.state.box.strain[a], std::log(0.5 / 0.3) / 3.0, 1e-13);
    EXPECT_EQ(result.state.box.lengths[a], result.state.box.lengths[0]);  // isotropic
  }
  EXPECT_GT(result.state.step, 0);
  EXPECT_EQ(result.state.particles.id, gas.particles.id);
  EXPECT_TRUE(result.relaxations.empty());
  EXPECT_EQ(result.series.attributes.at("branch"), "loading");
  ASSERT_TRUE(result.series.has_column(column::relaxed));
  for (double r : result.series.column(column::relaxed)) EXPECT_EQ(r, 0.0);
  const auto& nu = result.series.column(column::volume_fraction);
  ASSERT_GE(nu.size(), 100u);  // about 200 rows by default
  EXPECT_LE(nu.size(), 210u);
  EXPECT_NEAR(nu.front(), 0.3, 1e-14);
  EXPECT_NEAR(nu.back(), 0.5, 1e-12);
  for (std::size_t i = 1; i < nu.size(); ++i) EXPECT_GE(nu[i], nu[i - 1] - 1e-15);
  // Steps follow the rate: |ln(0.5/0.3)| / rate / dt, to one step.
  const double dt =
      result.series.column(column::time).back() / static_cast<double>(result.state.step);
  EXPECT_NEAR(static_cast<double>(result.state.step), std::log(0.5 / 0.3) / 5000 / dt, 1.0);

  // A given series interval is honoured.
  CompressionOptions every = fast(0.35);
  every.series_interval = 100;
  const CompressionResult short_run = compress_isotropically(gas, scene(), every);
  const auto& steps = short_run.series.column(column::step);
  for (std::size_t i = 1; i + 1 < steps.size(); ++i) EXPECT_EQ(steps[i], 100.0 * double(i));
}

struct Taken {
  double requested, volume_fraction;
  std::int64_t step;
};

std::vector<Taken> run_with_snapshots(const PackingState& start, CompressionOptions options,
                                      CompressionResult& result) {
  std::vector<Taken> taken;
  result =
      compress_isotropically(start, scene(), options, [&](double nu, const PackingState& state) {
        taken.push_back({nu, nu_of(state), state.step});
      });
  return taken;
}

TEST(CompressIsotropically, SnapshotsComeInTravelOrderAtTheirVolumeFractions) {
  const PackingState gas = small_gas(40, 0.3, 2);
  CompressionOptions up = fast(0.5);
  up.snapshot_volume_fractions = {0.45, 0.35, 0.40};
  CompressionResult loaded;
  const auto taken = run_with_snapshots(gas, up, loaded);
  ASSERT_EQ(taken.size(), 3u);
  const double expected_up[3] = {0.35, 0.40, 0.45};
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(taken[k].requested, expected_up[k]);
    EXPECT_NEAR(taken[k].volume_fraction, expected_up[k], 1e-12);
    if (k > 0) {
      EXPECT_GT(taken[k].step, taken[k - 1].step);
    }
  }
  EXPECT_EQ(loaded.relaxations.size(), 3u);  // one per snapshot, none at the end
  EXPECT_NEAR(nu_of(loaded.state), 0.5, 1e-12);
  const auto& relaxed = loaded.series.column(column::relaxed);
  EXPECT_EQ(std::count(relaxed.begin(), relaxed.end(), 1.0), 3);

  // Back down: the unloading branch, snapshots in decreasing order; relax at the end too.
  CompressionOptions down = fast(0.3);
  down.snapshot_volume_fractions = {0.35, 0.45, 0.40};
  down.relax_at_end = true;
  CompressionResult unloaded;
  const auto back = run_with_snapshots(loaded.state, down, unloaded);
  ASSERT_EQ(back.size(), 3u);
  const double expected_down[3] = {0.45, 0.40, 0.35};
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(back[k].requested, expected_down[k]);
    EXPECT_NEAR(back[k].volume_fraction, expected_down[k], 1e-12);
  }
  EXPECT_EQ(unloaded.series.attributes.at("branch"), "unloading");
  EXPECT_EQ(unloaded.relaxations.size(), 4u);
  EXPECT_NEAR(nu_of(unloaded.state), 0.3, 1e-12);
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(unloaded.state.box.strain[a], 0.0, 1e-13);
  const auto& nu = unloaded.series.column(column::volume_fraction);
  for (std::size_t i = 1; i < nu.size(); ++i) EXPECT_LE(nu[i], nu[i - 1] + 1e-15);
  EXPECT_GT(unloaded.state.step, loaded.state.step);
}

TEST(CompressIsotropically, StartAtTheTargetNeedsNoDeformation) {
  const PackingState gas = small_gas(20, 0.3, 3);
  const double nu = nu_of(gas);
  const CompressionResult result = compress_isotropically(gas, scene(), fast(nu));
  EXPECT_EQ(result.state.step, gas.step);
  EXPECT_EQ(result.state.box.lengths, gas.box.lengths);
  EXPECT_EQ(result.state.particles.position, gas.particles.position);
}

TEST(CompressIsotropically, RefusesImpossibleRequestsBeforeRunning) {
  const PackingState gas = small_gas(20, 0.3, 4);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  int called = 0;
  const SnapshotCallback count = [&](double, const PackingState&) { ++called; };
  for (double target : {0.0, 1.0, 1.5, -0.2, nan})
    EXPECT_THROW(compress_isotropically(gas, scene(), fast(target), count), Error) << target;
  for (double rate : {0.0, -10.0, nan, inf}) {
    CompressionOptions options = fast(0.4);
    options.volumetric_strain_rate = rate;
    EXPECT_THROW(compress_isotropically(gas, scene(), options, count), Error) << rate;
  }
  // Snapshots must lie strictly between the start and the target, on the way.
  for (double snapshot : {0.5, 0.4, nu_of(gas), 0.2, nan}) {
    CompressionOptions options = fast(0.4);
    options.snapshot_volume_fractions = {0.35, snapshot};
    try {
      compress_isotropically(gas, scene(), options, count);
      ADD_FAILURE() << "snapshot " << snapshot << " accepted";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("--snapshot"), std::string::npos) << e.what();
    }
  }
  CompressionOptions down = fast(0.25);
  down.snapshot_volume_fractions = {0.35};  // above the start on an unloading run
  EXPECT_THROW(compress_isotropically(gas, scene(), down, count), Error);
  EXPECT_EQ(called, 0);
}

}  // namespace
}  // namespace anisogran
