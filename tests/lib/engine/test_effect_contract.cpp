// The contract of every body effect, typed over the registered list (scene/effects/
// registry.hpp): a scene naming the effect's kExample parses to it, the force loop made from the
// list applies its force and only its force, a scene without it computes none, and its LAMMPS
// form is a fix or nothing. Beside the registered effects runs one that only this file defines,
// UniformForce, listed by one line (TestEffects): the parser, the force loop and these tests take
// it with no other change, which is what "an effect is its file and one line" means
// (docs/engine.md, "Adding an effect").
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <string>

#include "engine_fixtures.hpp"
#include "registry_fixtures.hpp"
#include "scene/scene.hpp"
#include "scene/scene_reader.hpp"

namespace anisogran::testing {
namespace {

// An effect for the tests only: the same force F on every particle (LAMMPS' fix addforce).
class UniformForce final : public BodyEffect {
 public:
  static constexpr const char* kName = "uniform_force";
  static constexpr const char* kExample = "[0.0, 1.0e-3, -2.0e-3]";

  explicit UniformForce(const Vec3& force_) : force{force_[0], force_[1], force_[2]} {}
  static std::shared_ptr<const BodyEffect> parse(const SceneReader& reader, const YAML::Node& value,
                                                 const std::string& key) {
    return std::make_shared<UniformForce>(reader.vector(value, key, "[F_x, F_y, F_z] in N"));
  }

  const char* name() const final { return kName; }
  bool drives() const final { return true; }
  std::string lammps_commands() const final {
    return "fix uniform all addforce " + exact_number(force[0]) + " " + exact_number(force[1]) +
           " " + exact_number(force[2]) + "\n";
  }
  void add_force(double /*mass*/, const double* /*velocity*/, double* out) const {
    for (int a = 0; a < 3; ++a) out[a] += force[a];
  }

  double force[3];  // F, N
};

// The one line that lists it.
using TestEffects = WithType<BodyEffects, UniformForce>;
const SceneTable& test_parts() {
  static const SceneTable table = scene_table(NormalLaws{}, TangentialLaws{}, TestEffects{});
  return table;
}

// The paper's contact law, the effect's example as its key, nothing else.
Scene scene_with(const std::string& key, const std::string& value) {
  return parse_scene(
      "name: contract\ncontact:\n  normal: " + std::string(LinearSpringDashpot::kExample) + "\n" +
          key + ": " + value + "\ntime_step: {fraction_of_contact_duration: 0.02}\n",
      "the contract scene", test_parts());
}

// The force the force loop made from TestEffects gives one free particle of mass m, velocity v.
Vec3 force_on_a_free_particle(const Scene& scene, const Vec3& velocity) {
  PackingState state;
  state.box.lengths = Vec3::Constant(10e-3);
  add_particle(state, 1e-3, Vec3(5e-3, 5e-3, 5e-3), velocity);
  const std::vector<double> force =
      forces_of<NormalLaws, TangentialLaws, TestEffects>(scene, state).particles.force;
  return Vec3(force[0], force[1], force[2]);
}

template <class Effect>
class EffectContract : public ::testing::Test {
 protected:
  Scene scene = scene_with(Effect::kName, Effect::kExample);
};
using EffectTypes = GTestTypesOf<TestEffects>::type;
TYPED_TEST_SUITE(EffectContract, EffectTypes);

TYPED_TEST(EffectContract, ExampleParsesToTheEffectOfItsName) {
  ASSERT_EQ(this->scene.effects.size(), 1u);
  const TypeParam* effect = this->scene.template effect<TypeParam>();
  ASSERT_NE(effect, nullptr);
  EXPECT_STREQ(effect->name(), TypeParam::kName);
  EXPECT_GE(effect->spin_drag(), 0.0);
  const std::string lammps = effect->lammps_commands();
  EXPECT_TRUE(lammps.empty() || lammps.rfind("fix ", 0) == 0) << lammps;
}

// The force loop of the list adds exactly the effect's force to a free particle (no contact),
// and a scene without it adds nothing.
TYPED_TEST(EffectContract, ForceLoopOfTheListAppliesTheEffectAndOnlyIt) {
  const Vec3 velocity(0.3, -0.2, 0.1);
  const TypeParam& effect = *this->scene.template effect<TypeParam>();
  const double mass = sphere_mass(1e-3);
  double expected[3] = {0.0, 0.0, 0.0};
  effect.add_force(mass, velocity.data(), expected);
  const Vec3 got = force_on_a_free_particle(this->scene, velocity);
  for (int a = 0; a < 3; ++a) EXPECT_EQ(got[a], expected[a]) << a;
  EXPECT_GT(Vec3(expected[0], expected[1], expected[2]).norm(), 0.0);
  Scene without = this->scene;
  without.remove_effect(TypeParam::kName);
  EXPECT_EQ(force_on_a_free_particle(without, velocity), Vec3::Zero());
  EXPECT_EQ(without.spin_drag(), 0.0);
  EXPECT_FALSE(without.driven_by_effects());
}

TEST(EffectRegistry, TheRegisteredParserAndForceLoopDoNotKnowTheTestEffect) {
  const std::string text =
      "name: x\ncontact:\n  normal: " + std::string(LinearSpringDashpot::kExample) +
      "\nuniform_force: [0, 1, 0]\ntime_step: {fraction_of_contact_duration: "
      "0.02}\n";
  try {
    parse_scene(text, "a scene");
    FAIL() << "parsed";
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find("uniform_force"), std::string::npos) << error.what();
  }
  const Scene scene = scene_with(UniformForce::kName, UniformForce::kExample);
  try {
    make_force_loop(scene);  // an effect its list lacks: an error, not dropped physics
    FAIL() << "no error";
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find("scene/effects/registry.hpp"), std::string::npos)
        << error.what();
  }
  const auto extended =
      force_passes::make_force_loop_of<NormalLaws, TangentialLaws, TestEffects>(scene);
  EXPECT_EQ(extended->description(), "linear_spring_dashpot + uniform_force");
}

}  // namespace
}  // namespace anisogran::testing
