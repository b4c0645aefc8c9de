#include "scene/scene.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <set>
#include <sstream>
#include <vector>

namespace anisogran {

namespace {

// Walks the YAML tree of one scene; every message names the source file and
// the dotted key ("contact.normal.stiffness").
class SceneReader {
 public:
  explicit SceneReader(const std::string& source) : source_(source) {}

  [[noreturn]] void fail(const std::string& message) const {
    throw Error(source_ + ": " + message);
  }

  // A mapping whose keys are all among allowed (each at most once).
  void expect_mapping(const YAML::Node& node, const std::string& key,
                      const std::vector<std::string>& allowed) const {
    if (!node.IsMap())
      fail((key.empty() ? std::string("the scene") : "'" + key + "'") +
           " must be a mapping of keys to values");
    std::set<std::string> seen;
    for (const auto& entry : node) {
      const std::string name = entry.first.Scalar();
      const std::string full = key.empty() ? name : key + "." + name;
      if (std::find(allowed.begin(), allowed.end(), name) == allowed.end()) {
        std::string expected;
        for (const auto& each : allowed) {
          if (!expected.empty()) expected += ", ";
          expected += each;
        }
        fail("unknown key '" + full + "' (expected one of: " + expected + ")");
      }
      if (!seen.insert(name).second) fail("key '" + full + "' appears twice");
    }
  }

  YAML::Node require(const YAML::Node& map, const std::string& key, const std::string& name,
                     const std::string& meaning) const {
    const YAML::Node node = map[name];
    if (!node) fail("missing required key '" + join(key, name) + "' (" + meaning + ")");
    return node;
  }

  double number(const YAML::Node& node, const std::string& key) const {
    if (!node.IsScalar()) fail("'" + key + "' must be a number");
    try {
      const double value = node.as<double>();
      if (!std::isfinite(value)) fail(key + " = " + node.Scalar() + ": expected a finite number");
      return value;
    } catch (const YAML::BadConversion&) {
      fail(key + " = " + node.Scalar() + ": expected a number");
    }
  }

  // A number within the range that the caller's test accepts.
  double number_in(const YAML::Node& node, const std::string& key, bool (*accept)(double),
                   const std::string& expected) const {
    const double value = number(node, key);
    if (!accept(value)) fail(key + " = " + node.Scalar() + ": expected " + expected);
    return value;
  }

  static std::string join(const std::string& key, const std::string& name) {
    return key.empty() ? name : key + "." + name;
  }

 private:
  std::string source_;
};

}  // namespace

Scene parse_scene(const std::string& yaml_text, const std::string& source) {
  const SceneReader reader(source);
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    reader.fail("not valid YAML: " + e.msg + " (line " + std::to_string(e.mark.line + 1) + ")");
  }
  reader.expect_mapping(root, "",
                        {"name", "contact", "background_damping", "gravity", "time_step"});

  Scene scene;
  scene.yaml = yaml_text;
  const YAML::Node name = reader.require(root, "", "name", "a short name of the scene");
  if (!name.IsScalar() || name.Scalar().empty()) reader.fail("'name' must be a non-empty string");
  scene.name = name.Scalar();

  const YAML::Node contact = reader.require(root, "", "contact", "the contact law");
  reader.expect_mapping(contact, "contact", {"normal"});
  const YAML::Node normal = reader.require(contact, "contact", "normal", "the normal contact law");
  reader.expect_mapping(normal, "contact.normal", {"law", "stiffness", "damping"});
  const YAML::Node law = reader.require(normal, "contact.normal", "law", "linear_spring_dashpot");
  if (!law.IsScalar() || law.Scalar() != "linear_spring_dashpot")
    reader.fail("contact.normal.law = " + (law.IsScalar() ? law.Scalar() : std::string("?")) +
                ": unknown contact law (expected linear_spring_dashpot)");
  scene.normal.stiffness = reader.number_in(
      reader.require(normal, "contact.normal", "stiffness", "k, kg/s^2"),
      "contact.normal.stiffness", [](double k) { return k > 0.0; }, "k > 0 kg/s^2");
  scene.normal.damping = reader.number_in(
      reader.require(normal, "contact.normal", "damping", "gamma, kg/s"), "contact.normal.damping",
      [](double gamma) { return gamma >= 0.0; }, "gamma >= 0 kg/s");

  if (const YAML::Node damping = root["background_damping"])
    scene.background_damping = reader.number_in(
        damping, "background_damping", [](double gamma_b) { return gamma_b >= 0.0; },
        "gamma_b >= 0 kg/s (omit the key to switch background damping off)");

  if (const YAML::Node gravity = root["gravity"]) {
    if (!gravity.IsSequence() || gravity.size() != 3)
      reader.fail("'gravity' must be a list of three numbers [g_x, g_y, g_z] in m/s^2");
    Vec3 g;
    for (int a = 0; a < 3; ++a)
      g[a] =
          reader.number(gravity[static_cast<std::size_t>(a)], "gravity[" + std::to_string(a) + "]");
    scene.gravity = g;
  }

  const YAML::Node step = reader.require(root, "", "time_step", "the integration time step");
  reader.expect_mapping(step, "time_step", {"fraction_of_contact_duration"});
  // Above ~t_c/5 velocity Verlet no longer resolves a contact (a few steps per collision).
  scene.time_step_fraction = reader.number_in(
      reader.require(step, "time_step", "fraction_of_contact_duration",
                     "dt / t_c of the smallest pair, e.g. 0.02"),
      "time_step.fraction_of_contact_duration",
      [](double fraction) { return fraction > 0.0 && fraction <= 0.2; }, "a value in (0, 0.2]");
  return scene;
}

Scene load_scene(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot read the scene file (no such readable file)");
  std::stringstream text;
  text << in.rdbuf();
  return parse_scene(text.str(), path);
}

double reduced_mass(double mass_1, double mass_2) { return mass_1 * mass_2 / (mass_1 + mass_2); }

double contact_duration(const LinearSpringDashpot& law, double reduced_mass) {
  if (!std::isfinite(reduced_mass) || reduced_mass <= 0.0)
    throw Error("contact duration: reduced mass = " + std::to_string(reduced_mass) +
                " kg, expected a finite mass > 0 kg");
  const double natural_frequency_squared = law.stiffness / reduced_mass;  // 1/s^2
  const double decay_rate = law.damping / (2.0 * reduced_mass);           // 1/s
  if (natural_frequency_squared <= decay_rate * decay_rate) {
    std::ostringstream message;
    message << "overdamped contact: k/m' = " << natural_frequency_squared
            << " s^-2 <= (gamma/(2 m'))^2 = " << decay_rate * decay_rate
            << " s^-2 (k = " << law.stiffness << " kg/s^2, gamma = " << law.damping
            << " kg/s, m' = " << reduced_mass
            << " kg): such a pair never rebounds; reduce the damping gamma";
    throw Error(message.str());
  }
  return std::numbers::pi / std::sqrt(natural_frequency_squared - decay_rate * decay_rate);
}

double restitution_coefficient(const LinearSpringDashpot& law, double reduced_mass) {
  return std::exp(-law.damping * contact_duration(law, reduced_mass) / (2.0 * reduced_mass));
}

double time_step(const Scene& scene, double smallest_particle_mass) {
  return scene.time_step_fraction *
         contact_duration(scene.normal,
                          reduced_mass(smallest_particle_mass, smallest_particle_mass));
}

}  // namespace anisogran
