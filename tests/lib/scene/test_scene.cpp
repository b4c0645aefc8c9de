// Scenes: the paper's time scales (section 2), the contact duration and
// restitution against a direct integration of one collision, and every way a
// scene file can be wrong (the Hertz law's keys too; its physics: test_hertz.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>

#include "scene/laws/hertz_tsuji.hpp"
#include "scene/laws/linear_spring_dashpot_coulomb.hpp"
#include "scene/scene.hpp"
#include "support/linear_law.hpp"
#include "support/test_support.hpp"

namespace anisogran {
namespace {

constexpr double kDensity = 2000.0;  // rho, kg/m^3

double sphere_mass(double radius) {
  return kDensity * 4.0 / 3.0 * std::numbers::pi * std::pow(radius, 3);
}

Scene paper() { return load_scene(testing::source_path("config/scenes/paper.yaml")); }

TEST(Scene, PaperFileHasThePaperParameters) {
  const Scene scene = paper();
  EXPECT_EQ(scene.name, "paper");
  EXPECT_EQ(testing::linear_law(scene).stiffness, 1e8);
  EXPECT_EQ(testing::linear_law(scene).damping, 1.0);
  ASSERT_NE(scene.effect<BackgroundDamping>(), nullptr);
  EXPECT_EQ(scene.effect<BackgroundDamping>()->coefficient, 0.1);
  EXPECT_EQ(scene.effect<Gravity>(), nullptr);
  EXPECT_EQ(scene.time_step_fraction, 0.02);
  std::ifstream in(testing::source_path("config/scenes/paper.yaml"));
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(scene.yaml, text);
}

// Section 2: average pair (<r> = 1 mm) and smallest pair (r_min = 0.5 mm for w = 3).
TEST(Scene, PaperTimeScales) {
  const Scene scene = paper();
  const ContactPair average = ContactPair::equal(1e-3, sphere_mass(1e-3));
  // The paper prints m_avg = 8.377 [ug]; rho 4/3 pi r^3 is 8.377 mg (the unit is
  // a misprint), and only 8.377e-6 kg gives the paper's t_c.
  EXPECT_NEAR(sphere_mass(1e-3), 8.377e-6, 0.005 * 8.377e-6);
  EXPECT_NEAR(scene.normal->contact_duration(average), 0.6431e-6, 0.005 * 0.6431e-6);
  EXPECT_NEAR(scene.normal->restitution_coefficient(average), 0.926, 0.005 * 0.926);
  const ContactPair smallest = ContactPair::equal(0.5e-3, sphere_mass(0.5e-3));
  EXPECT_NEAR(scene.normal->contact_duration(smallest), 0.2279e-6, 0.005 * 0.2279e-6);
  EXPECT_NEAR(scene.normal->restitution_coefficient(smallest), 0.804, 0.005 * 0.804);
  EXPECT_NEAR(time_step(scene, 0.5e-3, sphere_mass(0.5e-3)), 4.56e-9, 0.005 * 4.56e-9);
}

TEST(Scene, ReducedMass) {
  EXPECT_DOUBLE_EQ(reduced_mass(2.0, 2.0), 1.0);
  EXPECT_DOUBLE_EQ(reduced_mass(1.0, 3.0), 0.75);
}

TEST(Scene, UndampedSceneIsElastic) {
  const Scene scene = load_scene(testing::source_path("config/scenes/undamped.yaml"));
  EXPECT_EQ(testing::linear_law(scene).damping, 0.0);
  EXPECT_EQ(scene.effect<BackgroundDamping>(), nullptr);
  const double mass = 1e-6;
  const ContactPair pair = ContactPair::equal(1e-3, 2 * mass);  // m' = mass
  EXPECT_EQ(scene.normal->restitution_coefficient(pair), 1.0);
  EXPECT_DOUBLE_EQ(scene.normal->contact_duration(pair),
                   std::numbers::pi * std::sqrt(mass / testing::linear_law(scene).stiffness));
}

TEST(Scene, GravitySceneAddsGravity) {
  const Scene scene = load_scene(testing::source_path("config/scenes/gravity.yaml"));
  ASSERT_NE(scene.effect<Gravity>(), nullptr);
  EXPECT_EQ(scene.effect<Gravity>()->acceleration, Vec3(0.0, 0.0, -9.81));
  EXPECT_EQ(testing::linear_law(scene).stiffness, testing::linear_law(paper()).stiffness);
}

TEST(Scene, OverdampedPairIsAnError) {
  const LinearSpringDashpot law{1.0, 10.0};
  try {
    law.contact_duration(ContactPair::equal(1e-3, 2.0));  // m' = 1 kg
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("overdamped"), std::string::npos) << e.what();
  }
  EXPECT_THROW(time_step(paper(), 1e-3, 0.0), Error);
}

// ---- bad scene files

const char* const kValid = R"(name: t
contact:
  normal:
    law: linear_spring_dashpot
    stiffness: 1.0e8
    damping: 1.0
background_damping: 0.1
time_step:
  fraction_of_contact_duration: 0.02
)";

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

void expect_rejected(const std::string& yaml, const std::string& part) {
  try {
    parse_scene(yaml, "bad.yaml");
    ADD_FAILURE() << "accepted:\n" << yaml;
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind("bad.yaml: ", 0), 0u) << message;
    EXPECT_NE(message.find(part), std::string::npos)
        << "message: " << message << "\nexpected to contain: " << part;
  }
}

TEST(SceneFile, ValidTextParses) {
  const Scene scene = parse_scene(kValid, "good.yaml");
  EXPECT_EQ(scene.name, "t");
  EXPECT_EQ(scene.yaml, kValid);
}

TEST(SceneFile, UnknownKeysAreNamed) {
  expect_rejected(std::string(kValid) + "friction: 0.5\n", "unknown key 'friction'");
  expect_rejected(replaced(kValid, "    damping: 1.0\n", "    damping: 1.0\n    dampng: 2\n"),
                  "unknown key 'contact.normal.dampng' (expected one of: law, stiffness, damping)");
  expect_rejected(replaced(kValid, "  normal:\n", "  rolling: {}\n  normal:\n"),
                  "unknown key 'contact.rolling' (expected one of: normal, tangential)");
  expect_rejected(replaced(kValid, "  fraction_of_contact_duration: 0.02\n",
                           "  fraction_of_contact_duration: 0.02\n  fixed: 1e-9\n"),
                  "unknown key 'time_step.fixed'");
  expect_rejected(std::string(kValid) + "name: again\n", "key 'name' appears twice");
}

TEST(SceneFile, MissingParametersAreNamed) {
  expect_rejected(replaced(kValid, "    stiffness: 1.0e8\n", ""),
                  "missing required key 'contact.normal.stiffness'");
  expect_rejected(replaced(kValid, "    damping: 1.0\n", ""),
                  "missing required key 'contact.normal.damping'");
  expect_rejected(replaced(kValid, "    law: linear_spring_dashpot\n", ""),
                  "missing required key 'contact.normal.law'");
  expect_rejected(replaced(kValid, "name: t\n", ""), "missing required key 'name'");
  expect_rejected(replaced(kValid, "time_step:\n  fraction_of_contact_duration: 0.02\n", ""),
                  "missing required key 'time_step'");
}

TEST(SceneFile, NonPhysicalValuesAreNamedWithTheirRange) {
  expect_rejected(replaced(kValid, "stiffness: 1.0e8", "stiffness: 0"),
                  "contact.normal.stiffness = 0: expected k > 0 kg/s^2");
  expect_rejected(replaced(kValid, "stiffness: 1.0e8", "stiffness: -1e8"),
                  "contact.normal.stiffness = -1e8: expected k > 0");
  expect_rejected(replaced(kValid, "damping: 1.0", "damping: -0.5"),
                  "contact.normal.damping = -0.5: expected gamma >= 0 kg/s");
  expect_rejected(replaced(kValid, "background_damping: 0.1", "background_damping: -0.1"),
                  "background_damping = -0.1: expected gamma_b >= 0 kg/s");
  expect_rejected(replaced(kValid, "duration: 0.02", "duration: 0"),
                  "time_step.fraction_of_contact_duration = 0: expected a value in (0, 0.2]");
  expect_rejected(replaced(kValid, "duration: 0.02", "duration: 0.3"),
                  "time_step.fraction_of_contact_duration = 0.3: expected a value in (0, 0.2]");
  expect_rejected(replaced(kValid, "law: linear_spring_dashpot", "law: hooke"),
                  "contact.normal.law = hooke: unknown contact law (expected one of: "
                  "linear_spring_dashpot, hertz)");
  expect_rejected(replaced(kValid, "stiffness: 1.0e8", "stiffness: stiff"),
                  "contact.normal.stiffness = stiff: expected a number");
  expect_rejected(replaced(kValid, "stiffness: 1.0e8", "stiffness: .inf"),
                  "contact.normal.stiffness = .inf: expected a finite number");
  expect_rejected(std::string(kValid) + "gravity: [0, .nan, -9.81]\n",
                  "gravity[1] = .nan: expected a finite number");
  expect_rejected(std::string(kValid) + "gravity: [0, -9.81]\n",
                  "'gravity' must be a list of three numbers");
}

TEST(SceneFile, MalformedYamlAndMissingFile) {
  expect_rejected("name: [unclosed\n", "not valid YAML");
  expect_rejected("- a list\n", "the scene must be a mapping");
  try {
    load_scene("/nonexistent/scene.yaml");
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/scene.yaml"), std::string::npos);
  }
}

// ---- bad Hertz scene files

const char* const kValidHertz = R"(name: h
contact:
  normal:
    law: hertz
    youngs_modulus: 1.0e10
    poisson_ratio: 0.3
    restitution_coefficient: 0.8
    impact_speed: 1.0
time_step:
  fraction_of_contact_duration: 0.02
)";

TEST(HertzSceneFile, ValidTextParses) {
  const Scene scene = parse_scene(kValidHertz, "good.yaml");
  const auto& law = dynamic_cast<const HertzTsuji&>(*scene.normal);
  EXPECT_EQ(law.youngs_modulus, 1e10);
  EXPECT_EQ(law.poisson_ratio, 0.3);
  EXPECT_EQ(law.restitution, 0.8);
  EXPECT_EQ(law.impact_speed, 1.0);
}

TEST(HertzSceneFile, KeysAndValuesAreChecked) {
  expect_rejected(
      replaced(kValidHertz, "    impact_speed: 1.0\n", "    impact_speed: 1.0\n    stiffness: 1\n"),
      "unknown key 'contact.normal.stiffness' (expected one of: law, youngs_modulus, "
      "poisson_ratio, restitution_coefficient, impact_speed)");
  expect_rejected(replaced(kValidHertz, "    poisson_ratio: 0.3\n", ""),
                  "missing required key 'contact.normal.poisson_ratio'");
  expect_rejected(replaced(kValidHertz, "    impact_speed: 1.0\n", ""),
                  "missing required key 'contact.normal.impact_speed'");
  expect_rejected(replaced(kValidHertz, "youngs_modulus: 1.0e10", "youngs_modulus: -1"),
                  "contact.normal.youngs_modulus = -1: expected E > 0 Pa");
  expect_rejected(replaced(kValidHertz, "poisson_ratio: 0.3", "poisson_ratio: 0.5"),
                  "contact.normal.poisson_ratio = 0.5: expected -1 < nu < 0.5");
  expect_rejected(
      replaced(kValidHertz, "restitution_coefficient: 0.8", "restitution_coefficient: 1.2"),
      "contact.normal.restitution_coefficient = 1.2: expected 0.05 <= e <= 1");
  expect_rejected(replaced(kValidHertz, "impact_speed: 1.0", "impact_speed: 0"),
                  "contact.normal.impact_speed = 0: expected v > 0 m/s");
  expect_rejected(replaced(kValidHertz, "impact_speed: 1.0", "impact_speed: fast"),
                  "contact.normal.impact_speed = fast: expected a number");
}

// ---- the tangential law (contact.tangential)

const std::string kTangential = R"(  tangential:
    law: linear_spring_dashpot_coulomb
    stiffness: 2.0e7
    damping: 0.25
    friction_coefficient: 0.5
)";
const std::string kValidFrictional =
    replaced(kValid, "background_damping:", kTangential + "background_damping:");

TEST(FrictionalSceneFile, ValidTextParses) {
  const Scene scene = parse_scene(kValidFrictional, "good.yaml");
  ASSERT_TRUE(scene.tangential);
  const auto& law = dynamic_cast<const LinearSpringDashpotCoulomb&>(*scene.tangential);
  EXPECT_EQ(law.stiffness, 2e7);
  EXPECT_EQ(law.damping, 0.25);
  EXPECT_EQ(law.friction_coefficient(), 0.5);
  EXPECT_FALSE(parse_scene(kValid, "good.yaml").tangential);  // absent: frictionless
  // The shipped scene: k_t = (2/7) k gives the undamped normal period to the tangential
  // oscillation, so its step is the paper scene's but for the normal dashpot's lengthening of
  // t_c (0.25 % for this pair): the shorter, tangential, half period sets it.
  const Scene shipped = load_scene(testing::source_path("config/scenes/frictional.yaml"));
  ASSERT_TRUE(shipped.tangential);
  const double ratio = time_step(shipped, 0.5e-3, 1e-6) / time_step(paper(), 0.5e-3, 1e-6);
  EXPECT_LT(ratio, 1.0);
  EXPECT_GT(ratio, 0.995);
}

TEST(FrictionalSceneFile, KeysAndValuesAreChecked) {
  expect_rejected(replaced(kValidFrictional, "    friction_coefficient: 0.5\n",
                           "    friction_coefficient: 0.5\n    rolling: 1\n"),
                  "unknown key 'contact.tangential.rolling' (expected one of: law, stiffness, "
                  "damping, friction_coefficient)");
  expect_rejected(replaced(kValidFrictional, "    friction_coefficient: 0.5\n", ""),
                  "missing required key 'contact.tangential.friction_coefficient'");
  expect_rejected(
      replaced(kValidFrictional, "friction_coefficient: 0.5", "friction_coefficient: -1"),
      "contact.tangential.friction_coefficient = -1: expected mu >= 0");
  expect_rejected(replaced(kValidFrictional, "stiffness: 2.0e7", "stiffness: 0"),
                  "contact.tangential.stiffness = 0: expected k_t > 0 kg/s^2");
  expect_rejected(replaced(kValidFrictional, "law: linear_spring_dashpot_coulomb", "law: mindlin"),
                  "contact.tangential.law = mindlin: unknown contact law (expected one of: "
                  "linear_spring_dashpot_coulomb)");
}

}  // namespace
}  // namespace anisogran
