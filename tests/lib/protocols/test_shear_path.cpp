// shear_undrained on tiny systems: the volume is constant to round-off along the whole path,
// legs and turning points are met exactly, snapshots come in travel order (each the first time
// the path reaches it), and the plans it refuses.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "measures/invariants.hpp"
#include "measures/packing.hpp"
#include "protocols/compression.hpp"
#include "protocols/shear.hpp"
#include "scene/paper_scene.hpp"
#include "scene/scene.hpp"

namespace anisogran {
namespace {

Scene scene() { return parse_scene(paper_scene_yaml(), "paper scene"); }

double eps_dev(const PackingState& state) {
  return deviatoric_magnitude(Mat3(state.box.strain.asDiagonal()));
}

// 40 spheres (w = 2) placed at nu = 0.3 and compressed quickly to nu = 0.55 (no relaxation):
// a dense, moving packing with contacts.
const PackingState& packing() {
  static const PackingState state = [] {
    std::mt19937_64 rng(11);
    const double w = 2.0, r_min = 2e-3 / (1.0 + w);
    std::uniform_real_distribution<double> draw(r_min, w * r_min), unit(0.0, 1.0);
    PackingState gas;
    double solid = 0;
    for (int i = 0; i < 40; ++i) {
      const double r = draw(rng);
      gas.particles.id.push_back(i);
      gas.particles.radius.push_back(r);
      gas.particles.mass.push_back(2000.0 * 4.0 / 3.0 * std::numbers::pi * r * r * r);
      gas.particles.velocity.push_back(Vec3::Zero());
      solid += sphere_volume(r);
    }
    gas.box.lengths = Vec3::Constant(std::cbrt(solid / 0.3));
    for (int i = 0; i < 40; ++i) {
      for (;;) {
        const Vec3 x = Vec3(unit(rng), unit(rng), unit(rng)).cwiseProduct(gas.box.lengths);
        bool free = true;
        for (int j = 0; free && j < i; ++j)
          free = gas.box.minimum_image(x - gas.particles.position[j]).norm() >
                 gas.particles.radius[i] + gas.particles.radius[j];
        if (free) {
          gas.particles.position.push_back(x);
          break;
        }
      }
    }
    gas.scene_yaml = paper_scene_yaml();
    CompressionOptions options;
    options.target_volume_fraction = 0.55;
    options.volumetric_strain_rate = 5000;
    options.quiet = true;
    return compress_isotropically(gas, scene(), options).state;
  }();
  return state;
}

ShearOptions path(std::vector<double> turning_points) {
  ShearOptions options;
  options.strain_rate = 2000;
  options.turning_points = std::move(turning_points);
  options.quiet = true;
  return options;
}

TEST(ShearUndrained, VolumeIsConstantToRoundOffAlongACyclicPath) {
  const PackingState& start = packing();
  ASSERT_EQ(eps_dev(start), 0.0);  // isotropically compressed
  ShearOptions options = path({0.05, -0.03, 0.02});
  options.series_interval = 25;
  const ShearResult result = shear_undrained(start, scene(), options);
  const double v0 = start.box.volume();
  const auto& volume = result.series.column(column::box_volume);
  ASSERT_GT(volume.size(), 200u);
  for (std::size_t i = 0; i < volume.size(); ++i)
    ASSERT_NEAR(volume[i], v0, 1e-12 * v0) << "row " << i;
  EXPECT_NEAR(result.state.box.volume(), v0, 1e-12 * v0);
  EXPECT_NEAR(volume_fraction(result.state.particles, result.state.box),
              volume_fraction(start.particles, start.box), 1e-12);
  EXPECT_EQ(result.state.box.lengths[2], start.box.lengths[2]);
  EXPECT_EQ(result.state.box.strain[2], start.box.strain[2]);
  EXPECT_NEAR(eps_dev(result.state), 0.02, 1e-12);

  // Legs 0, 1, 2 in order, turning exactly at the turning points.
  const auto& leg = result.series.column(column::leg);
  const auto& eps = result.series.column(column::deviatoric_strain);
  EXPECT_EQ(leg.front(), 0.0);
  EXPECT_EQ(leg.back(), 2.0);
  for (std::size_t i = 1; i < leg.size(); ++i) {
    EXPECT_TRUE(leg[i] == leg[i - 1] || leg[i] == leg[i - 1] + 1) << "row " << i;
    if (leg[i] == leg[i - 1]) {
      if (leg[i] == 1.0)
        EXPECT_LE(eps[i], eps[i - 1] + 1e-15) << "row " << i;
      else
        EXPECT_GE(eps[i], eps[i - 1] - 1e-15) << "row " << i;
    }
  }
  // Rows are taken every 25 steps, so the extremes lie within 25 steps' strain of the turning
  // points and never beyond them.
  const double per_row = 25 * std::sqrt(2.0) * 2000 * (result.state.time - start.time) /
                         static_cast<double>(result.state.step - start.step);
  EXPECT_LE(*std::max_element(eps.begin(), eps.end()), 0.05 + 1e-12);
  EXPECT_GE(*std::max_element(eps.begin(), eps.end()), 0.05 - per_row);
  EXPECT_GE(*std::min_element(eps.begin(), eps.end()), -0.03 - 1e-12);
  EXPECT_LE(*std::min_element(eps.begin(), eps.end()), -0.03 + per_row);
  // Steps follow the rate: path length 0.05 + 0.08 + 0.05 at d eps_dev/dt = sqrt(2) rate.
  const double step_time =
      (result.state.time - start.time) / static_cast<double>(result.state.step - start.step);
  EXPECT_NEAR(static_cast<double>(result.state.step - start.step),
              0.18 / (std::sqrt(2.0) * 2000) / step_time, 3.0);
}

TEST(ShearUndrained, SnapshotsComeInTravelOrderEachTheFirstTimeItIsReached) {
  ShearOptions options = path({0.05, -0.03});
  // 0.01 and 0.03 are reached on the way out (and again on the way back: taken once), 0.05 at
  // the turn, 0.0 and -0.02 on the way back (0.0 is the start, not "reached" before leg 1).
  options.snapshot_strains = {-0.02, 0.03, 0.0, 0.05, 0.01};
  std::vector<std::pair<double, PackingState>> taken;
  const ShearResult result =
      shear_undrained(packing(), scene(), options,
                      [&](double s, const PackingState& state) { taken.emplace_back(s, state); });
  const std::vector<double> order{0.01, 0.03, 0.05, 0.0, -0.02};
  ASSERT_EQ(taken.size(), order.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    EXPECT_EQ(taken[k].first, order[k]);
    EXPECT_NEAR(eps_dev(taken[k].second), order[k], 1e-12) << k;
    EXPECT_NEAR(taken[k].second.box.volume(), packing().box.volume(),
                1e-12 * packing().box.volume());
    if (k > 0) {
      EXPECT_GT(taken[k].second.step, taken[k - 1].second.step) << k;
    }
  }
  EXPECT_NEAR(eps_dev(result.state), -0.03, 1e-12);
  EXPECT_GT(result.state.step, taken.back().second.step);
}

TEST(ShearUndrained, ContinuesFromAShearedState) {
  const ShearResult first = shear_undrained(packing(), scene(), path({0.03}));
  ASSERT_NEAR(eps_dev(first.state), 0.03, 1e-12);
  // Turning points are values of eps_dev, so a sheared state goes on from where it is.
  const ShearResult second = shear_undrained(first.state, scene(), path({0.05}));
  EXPECT_NEAR(second.series.column(column::deviatoric_strain).front(), 0.03, 1e-12);
  EXPECT_NEAR(eps_dev(second.state), 0.05, 1e-12);
  EXPECT_NEAR(second.state.box.volume(), packing().box.volume(), 1e-12 * packing().box.volume());
}

void expect_refused(const ShearOptions& options, const std::string& fragment) {
  int called = 0;
  try {
    shear_undrained(packing(), scene(), options, [&](double, const PackingState&) { ++called; });
    ADD_FAILURE() << "accepted; expected an error with '" << fragment << "'";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
  EXPECT_EQ(called, 0) << "a refused plan must not run";
}

TEST(ShearUndrained, RefusesPlansItCannotFollow) {
  expect_refused(path({0.05, 0.05}), "turning point 2");  // a repeated turning point
  expect_refused(path({0.0}), "turning point 1");         // the start: a leg of no length
  expect_refused(path({0.05, -0.03, -0.03}), "repeats");
  expect_refused(path({}), "no turning point");
  ShearOptions unreachable = path({0.05});
  unreachable.snapshot_strains = {0.02, 0.06};
  expect_refused(unreachable, "eps_dev = 0.06");
  ShearOptions behind = path({0.05, -0.03});
  behind.snapshot_strains = {-0.04};
  expect_refused(behind, "never reached");
  ShearOptions at_start = path({0.05});
  at_start.snapshot_strains = {0.0};  // the start is not reached by a path that leaves it
  expect_refused(at_start, "never reached");
  for (double rate : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN()}) {
    ShearOptions options = path({0.05});
    options.strain_rate = rate;
    expect_refused(options, "--rate");
  }
}

}  // namespace
}  // namespace anisogran
