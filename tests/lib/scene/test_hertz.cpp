// Hertz's normal law with Tsuji's damping (scene/laws/hertz_tsuji.hpp) against closed forms: the
// elastic collision's duration (Gamma functions), the force, energy and dashpot, Tsuji's alpha(e)
// inverting the integrated collision and agreeing with the published fit, and the time scales of
// config/scenes/hertz.yaml (its keys' errors: test_scene.cpp; what every law owes:
// tests/lib/engine/test_law_contract.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "scene/laws/hertz_tsuji.hpp"
#include "scene/scene.hpp"
#include "support/test_support.hpp"

namespace anisogran {
namespace {

constexpr double kDensity = 2000.0;  // rho, kg/m^3

double sphere_mass(double radius) {
  return kDensity * 4.0 / 3.0 * std::numbers::pi * std::pow(radius, 3);
}

// The elastic collision xi'' = -xi^(3/2) from xi' = 1 lasts
// tau_c = 2 (5/4)^(2/5) int_0^1 du / sqrt(1 - u^(5/2)) = 2 (5/4)^(2/5) (2/5) B(2/5, 1/2).
double elastic_scaled_duration() {
  const double beta = std::tgamma(0.4) * std::tgamma(0.5) / std::tgamma(0.9);
  return 2.0 * std::pow(1.25, 0.4) * 0.4 * beta;
}

const HertzTsuji& hertz_of(const Scene& scene) {
  return dynamic_cast<const HertzTsuji&>(*scene.normal);
}

TEST(HertzCollision, ElasticScaledCollisionMatchesTheClosedForm) {
  const HeadOnCollision elastic = scaled_hertz_collision(0.0);
  EXPECT_NEAR(elastic.duration, elastic_scaled_duration(), 1e-7 * elastic_scaled_duration());
  EXPECT_NEAR(elastic.duration, 3.21807, 1e-5);
  EXPECT_NEAR(elastic.restitution, 1.0, 1e-9);
}

// The classical t_c = 2.868 (m'^2 / (R' E*^2 v))^(1/5) of an elastic Hertz collision.
TEST(HertzCollision, ElasticContactDurationIsTheClassicalFormula) {
  const HertzTsuji law(1.36e12, 0.2, 1.0, 0.2);
  const ContactPair pair{0.7e-3, 1.3e-3, sphere_mass(0.7e-3), sphere_mass(1.3e-3)};
  const double m = pair.reduced_mass(), r = pair.effective_radius(),
               e_star = law.effective_modulus();
  const double classical = elastic_scaled_duration() * std::pow(0.75, 0.4) *
                           std::pow(m * m / (r * e_star * e_star * 0.2), 0.2);
  EXPECT_NEAR(law.contact_duration(pair), classical, 1e-7 * classical);
  EXPECT_NEAR(elastic_scaled_duration() * std::pow(0.75, 0.4), 2.868, 1e-3);
  EXPECT_NEAR(law.contact_duration_at(pair, 0.2 * 32.0), classical / 2.0, 1e-7 * classical);
  EXPECT_EQ(law.restitution_coefficient(pair), 1.0);
  EXPECT_EQ(law.damping_ratio(), 0.0);
}

TEST(HertzCollision, TsujiDampingRatioGivesTheRestitution) {
  for (const double e : {0.05, 0.3, 0.5, 0.7, 0.9, 0.99}) {
    const double alpha = tsuji_damping_ratio(e);
    EXPECT_GT(alpha, 0.0);
    EXPECT_NEAR(scaled_hertz_collision(alpha).restitution, e, 1e-9) << "e = " << e;
  }
  EXPECT_EQ(tsuji_damping_ratio(1.0), 0.0);
  EXPECT_LT(tsuji_damping_ratio(0.5), tsuji_damping_ratio(0.3));
}

// The law's t_c and e are those of the scaled collision integrated at RK4's step 2e-4: against the
// same collision at a 16 times smaller step, tau_c agrees to 2e-7 and e to 2e-6 (measured), so
// alpha(e) is exact for the 0.5 % to which the engine's collisions are held.
TEST(HertzCollision, ScaledCollisionIsConvergedAtItsStep) {
  for (const double e : {0.9, 0.5, 0.1}) {
    const double alpha = tsuji_damping_ratio(e);
    const HeadOnCollision at_step = scaled_hertz_collision(alpha);
    const auto fine = integrate_head_on_collision(
        [alpha](double x, double v) {
          const double root = std::sqrt(std::max(x, 0.0));
          return -root * x - alpha * std::sqrt(root) * v;
        },
        2e-4 / 16, 200.0);
    ASSERT_TRUE(fine.has_value());
    EXPECT_NEAR(at_step.duration / fine->duration, 1.0, 1e-6) << "e = " << e;
    EXPECT_NEAR(at_step.restitution / fine->restitution, 1.0, 1e-5) << "e = " << e;
    RecordProperty("restitution_error_e" + std::to_string(e),
                   std::to_string(at_step.restitution / fine->restitution - 1));
  }
}

// Tsuji et al. (1992) gave alpha(e) as a curve; the polynomial fit of it (the one LAMMPS' tsuji
// damping uses) is sqrt(2) times smaller than ours at every e, to 0.3 %: its alpha multiplies
// sqrt(m k_n) with m the mass of one of two equal spheres, m = 2 m'.
TEST(HertzCollision, DampingRatioAgreesWithThePublishedFit) {
  for (const double e : {0.3, 0.5, 0.7, 0.9}) {
    const double fit = 1.2728 - 4.2783 * e + 11.087 * e * e - 22.348 * std::pow(e, 3) +
                       27.467 * std::pow(e, 4) - 18.022 * std::pow(e, 5) + 4.8218 * std::pow(e, 6);
    EXPECT_NEAR(tsuji_damping_ratio(e) / (std::numbers::sqrt2 * fit), 1.0, 3e-3) << "e = " << e;
  }
}

// Hertz's closed forms (the consistency of force, energy and stiffness, which every law owes, is
// the contract test's: tests/lib/engine/test_law_contract.cpp).
TEST(HertzLaw, ForceAndDashpotAreHertzAndTsuji) {
  const HertzTsuji law(1.36e12, 0.2, 0.7, 1.0);
  const ContactPair pair{0.5e-3, 1.5e-3, sphere_mass(0.5e-3), sphere_mass(1.5e-3)};
  const double r = pair.effective_radius();
  const double k_n = 4.0 / 3.0 * law.effective_modulus() * std::sqrt(r);
  EXPECT_DOUBLE_EQ(law.effective_modulus(), 1.36e12 / (2.0 * (1.0 - 0.04)));
  for (const double delta : {1e-7, 3e-6, 2e-5}) {
    EXPECT_NEAR(law.elastic_force(delta, r), k_n * std::pow(delta, 1.5), 1e-12 * k_n * delta);
    EXPECT_NEAR(law.elastic_energy(delta, r), 0.4 * k_n * std::pow(delta, 2.5),
                1e-12 * k_n * delta * delta);
    // Tsuji's dashpot: alpha sqrt(m' k_n) delta^(1/4) d(delta)/dt.
    const double rate = -0.3;
    const double dashpot =
        law.damping_ratio() * std::sqrt(pair.reduced_mass() * k_n) * std::pow(delta, 0.25) * rate;
    EXPECT_NEAR(law.force(delta, rate, pair) - law.elastic_force(delta, r), dashpot,
                1e-9 * std::fabs(dashpot));
  }
  EXPECT_EQ(law.stiffness_scale(1e-3), law.effective_modulus());
  EXPECT_EQ(law.elastic_exponent(), 1.5);
}

TEST(HertzLaw, RejectsNonPhysicalParameters) {
  EXPECT_THROW(HertzTsuji(0.0, 0.2, 0.9, 1.0), Error);
  EXPECT_THROW(HertzTsuji(1e9, 0.5, 0.9, 1.0), Error);
  EXPECT_THROW(HertzTsuji(1e9, 0.2, 0.01, 1.0), Error);
  EXPECT_THROW(HertzTsuji(1e9, 0.2, 1.1, 1.0), Error);
  EXPECT_THROW(HertzTsuji(1e9, 0.2, 0.9, 0.0), Error);
  EXPECT_THROW(scaled_hertz_collision(-1.0), Error);
}

TEST(HertzScene, FileHasTheDocumentedTimeScales) {
  const Scene scene = load_scene(testing::source_path("config/scenes/hertz.yaml"));
  EXPECT_EQ(scene.name, "hertz");
  EXPECT_STREQ(scene.normal->name(), "hertz");
  const HertzTsuji& law = hertz_of(scene);
  EXPECT_EQ(law.restitution, 0.9);
  // The stiffness of the average pair at delta = 1 % <r> is the paper's k.
  EXPECT_NEAR(law.elastic_stiffness(1e-5, 0.5e-3), 1e8, 0.005 * 1e8);
  EXPECT_NEAR(law.damping_ratio(), 0.07495, 1e-5);
  const ContactPair smallest = ContactPair::equal(0.5e-3, sphere_mass(0.5e-3));
  EXPECT_NEAR(law.contact_duration(smallest), 0.23e-6, 0.005e-6);
  // The collision at the law's speed reaches delta = 10 % of r_min (energy m' v^2 / 2 = U).
  const double peak = 0.05e-3;
  EXPECT_NEAR(0.5 * smallest.reduced_mass() * law.impact_speed * law.impact_speed /
                  law.elastic_energy(peak, smallest.effective_radius()),
              1.0, 1e-3);
  EXPECT_EQ(law.restitution_coefficient(smallest), 0.9);
  EXPECT_DOUBLE_EQ(time_step(scene, 0.5e-3, sphere_mass(0.5e-3)),
                   0.02 * law.contact_duration(smallest));
}

}  // namespace
}  // namespace anisogran
