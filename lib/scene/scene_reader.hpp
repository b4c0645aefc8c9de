// Reading a scene's YAML with one clear error per mistake: every message names the source file
// and the dotted key ("contact.normal.stiffness"). Shared by the scene parser and the contact
// laws, each of which reads its own keys.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "core/types.hpp"

namespace anisogran {

class SceneReader {
 public:
  explicit SceneReader(const std::string& source) : source_(source) {}

  [[noreturn]] void fail(const std::string& message) const;

  // A mapping whose keys are all among allowed (each at most once).
  void expect_mapping(const YAML::Node& node, const std::string& key,
                      const std::vector<std::string>& allowed) const;

  // map[name], or an Error naming the missing key and what it means.
  YAML::Node require(const YAML::Node& map, const std::string& key, const std::string& name,
                     const std::string& meaning) const;

  // A finite number.
  double number(const YAML::Node& node, const std::string& key) const;
  // Three finite numbers, e.g. gravity: [0, 0, -9.81]; `components` says what they are, as in
  // "[g_x, g_y, g_z] in m/s^2".
  Vec3 vector(const YAML::Node& node, const std::string& key, const std::string& components) const;
  // A number within the range that the caller's test accepts ("expected <expected>" otherwise).
  double number_in(const YAML::Node& node, const std::string& key, bool (*accept)(double),
                   const std::string& expected) const;
  // The required number map[name] within the accepted range: require, then number_in.
  double required_number(const YAML::Node& map, const std::string& key, const std::string& name,
                         const std::string& meaning, bool (*accept)(double),
                         const std::string& expected) const;

  static std::string join(const std::string& key, const std::string& name) {
    return key.empty() ? name : key + "." + name;
  }

 private:
  std::string source_;
};

}  // namespace anisogran
