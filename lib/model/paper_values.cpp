#include "model/paper_values.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>

#include "core/types.hpp"
#include "model/calibration.hpp"

namespace anisogran::model {

const char* paper_values_yaml();  // generated from config/paper_values.yaml (lib/CMakeLists.txt)

namespace {

// The scalar of `node` as T; Error naming the entry, the text and the type expected.
template <typename T>
T scalar(const YAML::Node& node, const std::string& where, const char* expected) {
  try {
    return node.as<T>();
  } catch (const YAML::Exception&) {
    throw Error(where + " '" + YAML::Dump(node) + "' is not " + expected);
  }
}

}  // namespace

std::map<std::string, PaperValue> parse_paper_values(const std::string& yaml_text,
                                                     const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw Error(source + ": not YAML (" + e.what() + ")");
  }
  if (!root.IsMap()) throw Error(source + ": expected a map of named values");
  std::map<std::string, PaperValue> values;
  for (const auto& entry : root) {
    const std::string key_of_entry = entry.first.as<std::string>();
    const std::string name = source + ": " + key_of_entry;
    const YAML::Node& node = entry.second;
    if (!node.IsMap()) throw Error(name + ": expected {value: ..., where: ...}");
    if (!node["value"]) throw Error(name + ": no value");
    PaperValue v;
    for (const auto& field : node) {
      const std::string key = field.first.as<std::string>();
      const std::string where = name + ": " + key;
      if (key == "value") {
        v.value = scalar<double>(field.second, where, "a number");
        if (!std::isfinite(v.value)) throw Error(where + " must be finite");
      } else if (key == "error") {
        v.error = scalar<double>(field.second, where, "a number");
        if (!(*v.error >= 0) || !std::isfinite(*v.error))
          throw Error(where + " must be finite and >= 0");
      } else if (key == "approximate") {
        v.approximate = scalar<bool>(field.second, where, "true or false");
      } else if (key == "where") {
        v.where = scalar<std::string>(field.second, where, "a text");
      } else {
        throw Error(where + ": unknown key (expected value, error, approximate, where)");
      }
    }
    values[key_of_entry] = v;
  }
  return values;
}

const PaperValue& paper_value(const std::string& name) {
  static const std::map<std::string, PaperValue> values =
      parse_paper_values(paper_values_yaml(), "config/paper_values.yaml");
  const auto it = values.find(name);
  if (it == values.end()) throw Error("config/paper_values.yaml has no value '" + name + "'");
  return it->second;
}

std::string shown(const PaperValue& v) {
  std::string text = (v.approximate ? "≈ " : "") + format_number(v.value);
  if (v.error) text += " ± " + format_number(*v.error);
  return text;
}

}  // namespace anisogran::model
