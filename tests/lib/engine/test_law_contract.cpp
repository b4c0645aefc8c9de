// The contract of every contact law, typed over the registered lists (scene/laws/registry.hpp),
// after LAMMPS' generic per-style tests: a law is tested by being listed. Each law's instance is
// its own kExample, parsed by its own keys. Beside the registered normal laws runs one that only
// this file defines, QuadraticSpring, listed by one line (TestNormalLaws): the scene parser, the
// force loop and these tests take it with no other change, which is what "a law is its files and
// one line" means (docs/contact_laws.md, "Adding a law").
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "engine/simulation.hpp"
#include "engine_fixtures.hpp"
#include "registry_fixtures.hpp"
#include "scene/scene.hpp"
#include "scene/scene_reader.hpp"
#include "support/shared_state.hpp"

namespace anisogran::testing {
namespace {

// A law for the tests only: f = c delta^2, elastic (beta = 2), whose head-on collision has a
// closed form: delta_max = (3 m' v^2 / (2 c))^(1/3) and
// t_c = (2 delta_max / v) int_0^1 du / sqrt(1 - u^3) = (2 delta_max / v) B(1/3, 1/2) / 3.
class QuadraticSpring final : public NormalLaw {
 public:
  static constexpr const char* kName = "quadratic_spring";
  static constexpr const char* kExample =
      "{law: quadratic_spring, coefficient: 1.0e13, impact_speed: 0.5}";

  QuadraticSpring(double coefficient_, double impact_speed_)
      : coefficient(coefficient_), impact_speed(impact_speed_) {}
  static std::shared_ptr<const NormalLaw> parse(const SceneReader& reader, const YAML::Node& normal,
                                                const std::string& key) {
    reader.expect_mapping(normal, key, {"law", "coefficient", "impact_speed"});
    const auto positive = [](double value) { return value > 0.0; };
    return std::make_shared<QuadraticSpring>(
        reader.required_number(normal, key, "coefficient", "c, N/m^2", positive, "c > 0"),
        reader.required_number(normal, key, "impact_speed", "v, m/s", positive, "v > 0"));
  }

  const double coefficient;   // c, N/m^2
  const double impact_speed;  // v, m/s

  const char* name() const final { return kName; }
  double force(double overlap, double /*overlap_rate*/, const ContactPair& /*pair*/) const final {
    return coefficient * overlap * overlap;
  }
  double elastic_force(double overlap, double /*effective_radius*/) const final {
    return coefficient * overlap * overlap;
  }
  double elastic_stiffness(double overlap, double /*effective_radius*/) const final {
    return 2.0 * coefficient * overlap;
  }
  double elastic_energy(double overlap, double /*effective_radius*/) const final {
    return coefficient * overlap * overlap * overlap / 3.0;
  }
  double elastic_exponent() const final { return 2.0; }
  double contact_duration(const ContactPair& pair) const final {
    const double deepest =
        std::cbrt(1.5 * pair.reduced_mass() * impact_speed * impact_speed / coefficient);
    const double beta = std::tgamma(1.0 / 3.0) * std::tgamma(0.5) / std::tgamma(5.0 / 6.0);
    return 2.0 * deepest / impact_speed * beta / 3.0;
  }
  double restitution_coefficient(const ContactPair& /*pair*/) const final { return 1.0; }
  double collision_speed() const final { return impact_speed; }
  double stiffness_scale(double /*mean_radius*/) const final { return coefficient; }
  LammpsNormalModel lammps_model() const final {
    throw Error("LAMMPS commands: no LAMMPS pair_coeff for the contact law 'quadratic_spring'");
  }
};

// The one line that lists it.
using TestNormalLaws = WithType<NormalLaws, QuadraticSpring>;
const SceneTable& test_laws() {
  static const SceneTable table = scene_table(TestNormalLaws{}, TangentialLaws{}, BodyEffects{});
  return table;
}

// A scene of the given laws' examples (flow mappings, so they fit as values); a frictional one
// with background damping, whose spin part the tangential pass applies.
Scene example_scene(const std::string& normal, const std::string& tangential = "") {
  const std::string text =
      "name: contract\ncontact:\n  normal: " + normal + "\n" +
      (tangential.empty() ? "" : "  tangential: " + tangential + "\nbackground_damping: 0.1\n") +
      "time_step: {fraction_of_contact_duration: 0.02}\n";
  return parse_scene(text, "the contract scene", test_laws());
}

// A pair of unequal spheres (R' = 0.455 mm) and the overlaps the tests take, relative to R'.
const ContactPair kPair{0.7e-3, 1.3e-3, sphere_mass(0.7e-3), sphere_mass(1.3e-3)};
constexpr double kRelativeOverlaps[] = {1e-4, 1e-3, 1e-2, 0.1};

template <class Law>
class NormalLawContract : public ::testing::Test {
 protected:
  Scene scene = example_scene(Law::kExample);
  const NormalLaw& law_ = *scene.normal;
};
using NormalLawTypes = GTestTypesOf<TestNormalLaws>::type;
TYPED_TEST_SUITE(NormalLawContract, NormalLawTypes);

TYPED_TEST(NormalLawContract, ExampleParsesToTheLawOfItsName) {
  EXPECT_STREQ(this->law_.name(), TypeParam::kName);
  EXPECT_NE(dynamic_cast<const TypeParam*>(&this->law_), nullptr);
  const bool registered =
      std::any_of(registered_parts().normal.begin(), registered_parts().normal.end(),
                  [](const auto& entry) { return std::string(entry.name) == TypeParam::kName; });
  EXPECT_EQ(registered, (!std::is_same_v<TypeParam, QuadraticSpring>));
}

// At rest the force is the elastic part; that is -dU/d(delta), its slope the stiffness of the
// linear response, and f(2 delta) = 2^beta f(delta); nothing without overlap.
TYPED_TEST(NormalLawContract, ForceIsTheEnergysSlopeAndTheStiffnessTheForcesSlope) {
  const NormalLaw& law = this->law_;
  const double radius = kPair.effective_radius();
  EXPECT_EQ(law.elastic_force(0.0, radius), 0.0);
  EXPECT_EQ(law.elastic_energy(0.0, radius), 0.0);
  for (const double relative : kRelativeOverlaps) {
    const double delta = relative * radius, h = 1e-4 * delta;
    const double f = law.elastic_force(delta, radius);
    ASSERT_GT(f, 0.0) << relative;
    EXPECT_EQ(law.force(delta, 0.0, kPair), f) << relative;
    const double energy_slope =
        (law.elastic_energy(delta + h, radius) - law.elastic_energy(delta - h, radius)) / (2 * h);
    EXPECT_NEAR(energy_slope / f, 1.0, 1e-7) << relative;
    const double force_slope =
        (law.elastic_force(delta + h, radius) - law.elastic_force(delta - h, radius)) / (2 * h);
    EXPECT_NEAR(force_slope / law.elastic_stiffness(delta, radius), 1.0, 1e-7) << relative;
    const double doubling = std::pow(2.0, law.elastic_exponent());
    EXPECT_NEAR(law.elastic_force(2 * delta, radius) / f, doubling, 1e-12 * doubling) << relative;
  }
  EXPECT_GT(law.stiffness_scale(1e-3), 0.0);
  EXPECT_TRUE(std::isfinite(law.stiffness_scale(1e-3)));
}

// t_c and e against the head-on collision of the pair at the law's collision speed, integrated
// with 20 000 RK4 steps per contact.
TYPED_TEST(NormalLawContract, DurationAndRestitutionAreThoseOfAFinelyIntegratedCollision) {
  const NormalLaw& law = this->law_;
  const double speed = law.collision_speed(), mass = kPair.reduced_mass();
  const double duration = law.contact_duration(kPair);
  // x = delta / v, so that x' = 1 at touch.
  const auto acceleration = [&](double x, double x_rate) {
    return -law.force(std::max(x, 0.0) * speed, x_rate * speed, kPair) / (mass * speed);
  };
  const auto collision =
      integrate_head_on_collision(acceleration, duration / 20000.0, 100.0 * duration);
  ASSERT_TRUE(collision.has_value());
  EXPECT_NEAR(collision->duration / duration, 1.0, 1e-5);
  EXPECT_NEAR(collision->restitution, law.restitution_coefficient(kPair), 1e-5);
}

// The force loop made from the list takes the law: on two overlapping spheres, equal and opposite
// forces of the law's magnitude along the line of centres; none once they are apart.
TYPED_TEST(NormalLawContract, ForceLoopOfTheListAppliesTheLaw) {
  for (const double gap : {-1e-2, 1e-9}) {  // overlap 1 % of R', then just apart
    PackingState state;
    state.box.lengths = Vec3::Constant(10e-3);
    const double separation = kPair.radius_i + kPair.radius_j + gap * kPair.effective_radius();
    add_particle(state, kPair.radius_i, Vec3(5e-3, 5e-3, 5e-3));
    add_particle(state, kPair.radius_j, Vec3(5e-3 + separation, 5e-3, 5e-3));
    const ForcesOfAState got =
        forces_of<TestNormalLaws, TangentialLaws, BodyEffects>(this->scene, state);
    const std::vector<double>& force = got.particles.force;
    const double expected =
        gap < 0 ? this->law_.force(-gap * kPair.effective_radius(), 0.0, kPair) : 0.0;
    // (not reordered: particle 0 is the left one, pushed towards -x)
    EXPECT_NEAR(force[0], -expected, 1e-12 * expected) << gap;
    EXPECT_EQ(force[0] + force[3], 0.0) << gap;
    EXPECT_EQ(got.contacts, gap < 0 ? 1u : 0u) << gap;
  }
}

// The registered force loop refuses a law it has no pass for, saying where to list it.
TEST(LawRegistry, ForceLoopOfTheRegisteredLawsRefusesAnUnlistedLaw) {
  const Scene scene = example_scene(QuadraticSpring::kExample);
  try {
    make_force_loop(scene);
    FAIL() << "no error";
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find("quadratic_spring"), std::string::npos);
    EXPECT_NE(std::string(error.what()).find("scene/laws/registry.hpp"), std::string::npos);
  }
  EXPECT_THROW(
      parse_scene("name: x\ncontact:\n  normal: " + std::string(QuadraticSpring::kExample) +
                      "\ntime_step: {fraction_of_contact_duration: 0.02}\n",
                  "a scene"),
      Error);  // nor does the registered parser know it
}

// Where LAMMPS has the law: a normal and a damping sub-model; where not, an Error that says so.
TYPED_TEST(NormalLawContract, LammpsFormOrAClearRefusal) {
  try {
    const LammpsNormalModel model = this->law_.lammps_model();
    EXPECT_FALSE(model.normal.empty());
    EXPECT_FALSE(model.damping.empty());
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find(TypeParam::kName), std::string::npos) << error.what();
  }
}

template <class Law>
class TangentialLawContract : public ::testing::Test {
 protected:
  Scene scene = example_scene(LinearSpringDashpot::kExample, Law::kExample);
  const Law& law_ = dynamic_cast<const Law&>(*scene.tangential);
};
using TangentialLawTypes = GTestTypesOf<TangentialLaws>::type;
TYPED_TEST_SUITE(TangentialLawContract, TangentialLawTypes);

TYPED_TEST(TangentialLawContract, ExampleParsesToTheLawOfItsName) {
  EXPECT_STREQ(this->scene.tangential->name(), TypeParam::kName);
  EXPECT_FALSE(this->law_.lammps_model(this->scene.normal->lammps_model()).empty());
}

// Sticking, the spring and dashpot with the energy's slope as stiffness; sliding, the force on
// the Coulomb limit mu |f^n| and the stretch the one that holds it.
TYPED_TEST(TangentialLawContract, CoulombLimitAndTheSpringsEnergy) {
  const TypeParam& law = this->law_;
  const double normal_force = 10.0;  // N
  const double limit = law.friction_coefficient() * normal_force;
  const double slip[3] = {1e-3, -2e-3, 0.0};  // m/s
  const double small = 1e-3 * limit / law.elastic_stiffness();
  double stretch[3] = {small, 0.0, 0.0}, force[3];
  law.force(stretch, slip, normal_force, force);
  EXPECT_EQ(stretch[0], small);  // sticking: the stretch is kept, the force below the limit
  EXPECT_LE(std::hypot(force[0], force[1], force[2]), limit);
  const double zero_slip[3] = {0.0, 0.0, 0.0};
  double spring[3];
  law.force(stretch, zero_slip, normal_force, spring);  // without slip: the spring alone
  EXPECT_NEAR(spring[0], -law.elastic_stiffness() * small, 1e-12 * limit);
  EXPECT_EQ(spring[1], 0.0);
  const double h = 1e-4 * small;
  const double slope = (law.elastic_energy((small + h) * (small + h)) -
                        law.elastic_energy((small - h) * (small - h))) /
                       (2 * h);
  EXPECT_NEAR(slope / (law.elastic_stiffness() * small), 1.0, 1e-7);
  double far[3] = {100.0 * limit / law.elastic_stiffness(), 0.0, 0.0};
  law.force(far, slip, normal_force, force);
  EXPECT_NEAR(std::hypot(force[0], force[1], force[2]) / limit, 1.0, 1e-12);
  double again[3] = {far[0], far[1], far[2]}, held[3];
  law.force(again, slip, normal_force, held);  // the reset stretch holds exactly the limit
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(held[a], force[a], 1e-12 * limit);
  EXPECT_GT(law.contact_duration(kPair), 0.0);
}

// The history is keyed by the pair's ids: the skin (how often the list is rebuilt) and the
// reordering change only the summation order, so the runs agree to round-off; a history lost at
// a rebuild would change them at once.
TYPED_TEST(TangentialLawContract, HistorySurvivesListRebuilds) {
  // a jammed packing (shared with test_friction's), moving and spinning
  PackingState start =
      *shared_state("friction_jammed", [] { return dense_packing(150, 3.0, 0.66, 11, 8000); });
  randomise_velocities(start, 0.05, 12);
  for (std::size_t i = 0; i < start.particles.size(); ++i)
    start.particles.angular_velocity.push_back(Vec3(10.0 * static_cast<double>(i % 3), -20.0, 5.0));
  const auto run = [&](double skin, int reorder_interval) {
    SimulationOptions options;
    options.skin_in_mean_radii = skin;
    options.reorder_interval = reorder_interval;
    Simulation simulation(start, this->scene, options);
    simulation.advance(1500);
    return simulation.state();
  };
  const PackingState often = run(0.02, 1), rarely = run(1.0, 0);
  ASSERT_GT(often.contact_history.size(), 50u);
  EXPECT_EQ(often.contact_history.ids, rarely.contact_history.ids);
  double moved = 0;
  for (std::size_t i = 0; i < often.particles.size(); ++i)
    moved = std::max(
        moved,
        often.box.minimum_image(often.particles.position[i] - rarely.particles.position[i]).norm());
  EXPECT_LT(moved, 1e-12 * kMeanRadius);
  double stretch = 0, difference = 0;
  for (std::size_t c = 0; c < often.contact_history.size(); ++c) {
    stretch = std::max(stretch, often.contact_history.tangential_displacement[c].norm());
    difference = std::max(difference, (often.contact_history.tangential_displacement[c] -
                                       rarely.contact_history.tangential_displacement[c])
                                          .norm());
  }
  EXPECT_GT(stretch, 0.0);
  EXPECT_LT(difference, 1e-8 * stretch);
}

}  // namespace
}  // namespace anisogran::testing
