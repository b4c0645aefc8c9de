// The incremental model, Eq. (delevolutionprop): order of the integrator,
// elastic response at reversal, steady states, sign symmetry, volumetric legs.
#include <gtest/gtest.h>

#include <cmath>

#include "core/types.hpp"
#include "lib/model/synthetic_data.hpp"
#include "model/incremental.hpp"

namespace anisogran::model {
namespace {

const testing::SyntheticTruth truth;

IncrementalParameters parameters() {
  return {truth.compression, truth.bulk,  truth.a_I,
          truth.a_II,        truth.shear, ShearEvolution{0.711, 0.167, 0.124, 40.04}};
}

ModelState isotropic_state() {
  const double nu = 0.711;
  const double fv = isotropic_fabric(truth.compression, nu);
  return {compression_pressure(truth.bulk, fv, nu), 0.0, 0.0, fv, nu};
}

std::vector<PathPoint> integrate(const std::string& path, double steps, double tolerance,
                                 const ModelState& start = isotropic_state()) {
  IncrementalModel model(parameters(), {steps, tolerance, 1e-3});
  return integrate_path(model, start, parse_path(path));
}

TEST(Incremental, HeunConvergesWithOrderTwo) {
  const std::string path = "dev:+0.1,dev:-0.15";
  const ModelState reference = integrate(path, 51200, 0).back().state;
  std::vector<double> errors;
  for (double steps : {200.0, 400.0, 800.0, 1600.0}) {
    const ModelState s = integrate(path, steps, 0).back().state;
    errors.push_back(std::abs(s.scaled_deviatoric_stress - reference.scaled_deviatoric_stress) +
                     std::abs(s.deviatoric_fabric - reference.deviatoric_fabric));
  }
  for (std::size_t i = 0; i + 1 < errors.size(); ++i) {
    const double order = std::log2(errors[i] / errors[i + 1]);
    EXPECT_NEAR(order, 2.0, 0.15) << "halving step " << i;
  }
}

TEST(Incremental, ErrorControlMatchesAFineReference) {
  const std::string path = "dev:+0.3,dev:-0.5";
  const ModelState reference = integrate(path, 25600, 0).back().state;
  const ModelState controlled = integrate(path, 100, 1e-8).back().state;
  EXPECT_NEAR(controlled.scaled_deviatoric_stress, reference.scaled_deviatoric_stress,
              1e-5 * std::abs(reference.scaled_deviatoric_stress));
  EXPECT_NEAR(controlled.deviatoric_fabric, reference.deviatoric_fabric,
              1e-5 * std::abs(reference.deviatoric_fabric));
}

TEST(Incremental, ResponseRightAfterReversalIsElastic) {
  const ModelState steady = integrate("dev:+0.4", 1000, 1e-8).back().state;
  IncrementalModel model(parameters(), {1000, 1e-8, 1e-3});
  model.set_direction(isotropic_state(), +1);
  const Moduli m = moduli_at(model.parameters(), steady);
  // Continued loading at (near) steady state is plastic: S_sigma -> 0.
  EXPECT_LT(std::abs(model.tangent_stiffness(steady)(1, 1)), 0.02 * m.octahedral_shear);
  // Reversal resets S_sigma^I: the stiffness is exactly Eq. (G) and Eq. (A_1).
  model.set_direction(steady, -1);
  EXPECT_EQ(model.stress_isotropy(steady), 1.0);
  EXPECT_EQ(model.fabric_isotropy(steady), 1.0);
  EXPECT_EQ(model.tangent_stiffness(steady)(1, 1), m.octahedral_shear);
  EXPECT_EQ(model.tangent_stiffness(steady)(0, 1), m.first_anisotropy);
  // The integrated first step after reversal has the same slope, to O(step).
  const auto points = integrate("dev:-0.001", 1e6, 0, steady);
  const PathPoint& at = points[0];
  const PathPoint& next = points[1];
  const double slope = (next.state.scaled_deviatoric_stress - at.state.scaled_deviatoric_stress) /
                       (next.deviatoric_strain - at.deviatoric_strain);
  EXPECT_NEAR(slope, at.moduli.octahedral_shear, 1e-4 * at.moduli.octahedral_shear);
}

TEST(Incremental, SteadyStateStartIsFiniteAndPlastic) {
  ModelState start = isotropic_state();
  start.scaled_deviatoric_stress = 0.167 * start.scaled_pressure;
  start.deviatoric_fabric = 0.124;
  const auto points = integrate("dev:+0.1,dev:-0.8", 1000, 1e-8, start);
  for (const PathPoint& p : points) {
    ASSERT_TRUE(std::isfinite(p.state.scaled_pressure));
    ASSERT_TRUE(std::isfinite(p.state.scaled_deviatoric_stress));
    ASSERT_TRUE(std::isfinite(p.state.deviatoric_fabric));
    ASSERT_TRUE(std::isfinite(p.moduli.octahedral_shear));
    if (p.deviatoric_strain > 0 && p.deviatoric_strain <= 0.1 + 1e-12 && &p < &points[101]) {
      // S = S^I = 0 (floored): no change while loading on.
      // S = 0 is a stiff attractor (S_sigma = S / 1e-3): held to the
      // integration tolerance (1e-8 relative per step).
      EXPECT_NEAR(p.state.scaled_deviatoric_stress, start.scaled_deviatoric_stress,
                  1e-7 * start.scaled_deviatoric_stress);
      EXPECT_NEAR(p.state.deviatoric_fabric, 0.124, 1e-12);
    }
  }
  // After reversal both go to the negative steady state.
  const ModelState end = points.back().state;
  EXPECT_NEAR(end.scaled_deviatoric_stress / end.scaled_pressure, -0.167, 2e-3);
  EXPECT_NEAR(end.deviatoric_fabric, -0.124, 1e-3);
}

TEST(Incremental, NegativeShearIsTheMirrorImage) {
  const auto plus = integrate("dev:+0.3,dev:-0.5", 200, 1e-8);
  const auto minus = integrate("dev:-0.3,dev:+0.5", 200, 1e-8);
  ASSERT_EQ(plus.size(), minus.size());
  for (std::size_t i = 0; i < plus.size(); ++i) {
    EXPECT_DOUBLE_EQ(minus[i].deviatoric_strain, -plus[i].deviatoric_strain);
    EXPECT_NEAR(minus[i].state.scaled_deviatoric_stress, -plus[i].state.scaled_deviatoric_stress,
                1e-14);
    EXPECT_NEAR(minus[i].state.deviatoric_fabric, -plus[i].state.deviatoric_fabric, 1e-14);
    EXPECT_NEAR(minus[i].state.scaled_pressure, plus[i].state.scaled_pressure, 1e-14);
  }
  // Loading saturates at +s_dev^max, F_dev^max; the reverse leg at the negatives.
  const std::size_t peak = 60;
  EXPECT_NEAR(plus[peak].state.deviatoric_fabric, 0.124, 2e-3);
  EXPECT_NEAR(plus.back().state.deviatoric_fabric, -0.124, 2e-3);
}

TEST(Incremental, VolumetricLegFollowsTheCompressionBranch) {
  const ModelState start = isotropic_state();
  const auto points = integrate("vol:+0.02", 1000, 1e-9);
  const ModelState end = points.back().state;
  EXPECT_NEAR(end.volume_fraction, start.volume_fraction * std::exp(0.02), 1e-12);
  const double expected_fabric = start.isotropic_fabric *
                                 isotropic_fabric(truth.compression, end.volume_fraction) /
                                 isotropic_fabric(truth.compression, start.volume_fraction);
  EXPECT_NEAR(end.isotropic_fabric, expected_fabric, 1e-7 * expected_fabric);
  // With F_v on the branch, P* follows its integral form, whose derivative is Eq. (B).
  EXPECT_NEAR(end.scaled_pressure,
              compression_pressure(truth.bulk, end.isotropic_fabric, end.volume_fraction),
              1e-6 * end.scaled_pressure);
  // Isochoric legs keep F_v and nu exactly (the paper's assumption).
  const ModelState sheared = integrate("dev:+0.2", 100, 1e-8).back().state;
  EXPECT_DOUBLE_EQ(sheared.isotropic_fabric, start.isotropic_fabric);
  EXPECT_DOUBLE_EQ(sheared.volume_fraction, start.volume_fraction);
}

TEST(Incremental, BadPathsAreErrors) {
  for (const std::string bad : {"", "dev:abc", "shear:+0.1", "dev+0.1", "dev:0", "dev:0.1,",
                                "dev:0.1,,vol:1", "dev:1e999"}) {
    try {
      parse_path(bad);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("--path"), std::string::npos) << e.what();
    }
  }
  const auto path = parse_path("dev:+0.4,vol:-0.01,dev:-8e-1");
  ASSERT_EQ(path.size(), 3u);
  EXPECT_EQ(path[1].kind, PathSegment::Kind::volumetric);
  EXPECT_DOUBLE_EQ(path[2].strain, -0.8);
}

TEST(Incremental, UnjammedStartIsAnError) {
  ModelState start = isotropic_state();
  start.scaled_pressure = 0;
  EXPECT_THROW(integrate("dev:+0.1", 100, 1e-8, start), Error);
}

}  // namespace
}  // namespace anisogran::model
