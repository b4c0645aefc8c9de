#include "scene/scene_reader.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "core/types.hpp"

namespace anisogran {

void SceneReader::fail(const std::string& message) const { throw Error(source_ + ": " + message); }

void SceneReader::expect_mapping(const YAML::Node& node, const std::string& key,
                                 const std::vector<std::string>& allowed) const {
  if (!node.IsMap())
    fail((key.empty() ? std::string("the scene") : "'" + key + "'") +
         " must be a mapping of keys to values");
  std::set<std::string> seen;
  for (const auto& entry : node) {
    const std::string name = entry.first.Scalar();
    const std::string full = join(key, name);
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

YAML::Node SceneReader::require(const YAML::Node& map, const std::string& key,
                                const std::string& name, const std::string& meaning) const {
  const YAML::Node node = map[name];
  if (!node) fail("missing required key '" + join(key, name) + "' (" + meaning + ")");
  return node;
}

Vec3 SceneReader::vector(const YAML::Node& node, const std::string& key,
                         const std::string& components) const {
  if (!node.IsSequence() || node.size() != 3)
    fail("'" + key + "' must be a list of three numbers " + components);
  Vec3 v;
  for (int a = 0; a < 3; ++a)
    v[a] = number(node[static_cast<std::size_t>(a)], key + "[" + std::to_string(a) + "]");
  return v;
}

double SceneReader::number(const YAML::Node& node, const std::string& key) const {
  if (!node.IsScalar()) fail("'" + key + "' must be a number");
  try {
    const double value = node.as<double>();
    if (!std::isfinite(value)) fail(key + " = " + node.Scalar() + ": expected a finite number");
    return value;
  } catch (const YAML::BadConversion&) {
    fail(key + " = " + node.Scalar() + ": expected a number");
  }
}

double SceneReader::number_in(const YAML::Node& node, const std::string& key,
                              bool (*accept)(double), const std::string& expected) const {
  const double value = number(node, key);
  if (!accept(value)) fail(key + " = " + node.Scalar() + ": expected " + expected);
  return value;
}

double SceneReader::required_number(const YAML::Node& map, const std::string& key,
                                    const std::string& name, const std::string& meaning,
                                    bool (*accept)(double), const std::string& expected) const {
  return number_in(require(map, key, name, meaning), join(key, name), accept, expected);
}

}  // namespace anisogran
