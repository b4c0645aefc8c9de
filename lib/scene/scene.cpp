#include "scene/scene.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>

#include "scene/scene_reader.hpp"

namespace anisogran {

namespace {

// The law of `node` (contact.normal or contact.tangential) from the entries of one kind.
template <class Entry>
auto parse_law(const SceneReader& reader, const YAML::Node& node, const std::string& key,
               const std::vector<Entry>& registry) {
  std::string names;
  for (const Entry& entry : registry)
    names += (names.empty() ? "" : ", ") + std::string(entry.name);
  if (!node.IsMap()) reader.fail("'" + key + "' must be a mapping of keys to values");
  const YAML::Node law = reader.require(node, key, "law", "one of: " + names);
  const std::string name = law.IsScalar() ? law.Scalar() : std::string("?");
  for (const Entry& entry : registry)
    if (name == entry.name) return entry.parse(reader, node, key);
  reader.fail(key + ".law = " + name + ": unknown contact law (expected one of: " + names + ")");
}

}  // namespace

const SceneTable& registered_parts() {
  static const SceneTable table = scene_table(NormalLaws{}, TangentialLaws{}, BodyEffects{});
  return table;
}

void Scene::set_effect(std::shared_ptr<const BodyEffect> effect) {
  remove_effect(effect->name());
  effects.push_back(std::move(effect));
}

void Scene::remove_effect(const std::string& effect_name) {
  std::erase_if(effects, [&](const auto& listed) { return effect_name == listed->name(); });
}

bool Scene::driven_by_effects() const {
  return std::any_of(effects.begin(), effects.end(),
                     [](const auto& listed) { return listed->drives(); });
}

double Scene::spin_drag() const {
  double drag = 0.0;
  for (const auto& listed : effects) drag += listed->spin_drag();
  return drag;
}

Scene parse_scene(const std::string& yaml_text, const std::string& source,
                  const SceneTable& parts) {
  const SceneReader reader(source);
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    reader.fail("not valid YAML: " + e.msg + " (line " + std::to_string(e.mark.line + 1) + ")");
  }
  std::vector<std::string> keys = {"name", "contact"};
  for (const auto& entry : parts.effects) keys.push_back(entry.name);
  keys.push_back("time_step");
  reader.expect_mapping(root, "", keys);

  Scene scene;
  scene.yaml = yaml_text;
  const YAML::Node name = reader.require(root, "", "name", "a short name of the scene");
  if (!name.IsScalar() || name.Scalar().empty()) reader.fail("'name' must be a non-empty string");
  scene.name = name.Scalar();

  const YAML::Node contact = reader.require(root, "", "contact", "the contact law");
  reader.expect_mapping(contact, "contact", {"normal", "tangential"});
  const YAML::Node normal = reader.require(contact, "contact", "normal", "the normal contact law");
  scene.normal = parse_law(reader, normal, "contact.normal", parts.normal);
  if (const YAML::Node tangential = contact["tangential"])
    scene.tangential = parse_law(reader, tangential, "contact.tangential", parts.tangential);

  for (const auto& entry : parts.effects)
    if (const YAML::Node value = root[entry.name])
      scene.effects.push_back(entry.parse(reader, value, entry.name));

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

double time_step(const Scene& scene, double smallest_radius, double smallest_mass) {
  const ContactPair pair = ContactPair::equal(smallest_radius, smallest_mass);
  double duration = scene.normal->contact_duration(pair);
  if (scene.tangential) duration = std::min(duration, scene.tangential->contact_duration(pair));
  return scene.time_step_fraction * duration;
}

}  // namespace anisogran
