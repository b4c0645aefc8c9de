// The column registry: the constants the build generates (anisogran/columns.hpp) are the entries
// of lib/core/columns.yaml, read here independently with yaml-cpp and expanded by the rule at the
// file's top; and a series a tool writes holds registry columns only (tests/tools use
// expect_registry_columns).
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <map>
#include <regex>
#include <string>
#include <vector>

#include "anisogran/columns.hpp"
#include "support/test_support.hpp"

using namespace anisogran;

namespace {

struct Entry {
  std::string name, unit, description;
};

std::vector<Entry> read_registry() {
  const YAML::Node root = YAML::LoadFile(anisogran::testing::source_path("lib/core/columns.yaml"));
  const std::regex pattern("([a-z0-9_]*)<([a-z][a-z0-9_]*)>([a-z0-9_]*)");
  std::vector<Entry> entries;
  std::map<std::string, Entry> by_name;
  std::map<std::string, std::vector<std::string>> sets;
  for (const auto& item : root) {
    const std::string key = item.first.as<std::string>();
    const YAML::Node value = item.second;
    std::smatch m;
    if (!std::regex_match(key, m, pattern)) {
      entries.push_back(
          {key, value["unit"].as<std::string>(), value["description"].as<std::string>()});
      by_name[key] = entries.back();
    } else if (value["members"]) {
      for (const auto& member : value["members"]) sets[m[2]].push_back(member.as<std::string>());
    } else {
      const std::string prefix = m[1], suffix = m[3];
      for (const std::string& member : sets.at(m[2])) {
        const Entry& of = by_name.at(member);
        entries.push_back({prefix + member + suffix, of.unit,
                           value["description"].as<std::string>() + ": " + of.description});
      }
    }
  }
  return entries;
}

}  // namespace

TEST(Columns, GeneratedConstantsAreTheRegistrysEntries) {
  const std::vector<Entry> entries = read_registry();
  ASSERT_EQ(entries.size(), column::all.size());
  for (std::size_t i = 0; i < entries.size(); ++i) {
    EXPECT_EQ(entries[i].name, column::all[i].name) << i;
    EXPECT_EQ(entries[i].unit, column::all[i].unit) << entries[i].name;
    EXPECT_EQ(entries[i].description, column::all[i].description) << entries[i].name;
  }
}

TEST(Columns, FindAndCompareByName) {
  ASSERT_NE(column::find(column::scaled_pressure.name), nullptr);
  EXPECT_EQ(std::string(column::find(column::scaled_pressure.name)->unit), "1");
  EXPECT_EQ(column::find("no_such_column"), nullptr);
  const std::string name = column::delta_scaled_pressure;
  EXPECT_TRUE(name == column::delta_scaled_pressure);
  EXPECT_FALSE(name == column::scaled_pressure);
  EXPECT_EQ(std::string(column::strain_rate.unit), "1/s");
  // The families follow their set's order.
  ASSERT_EQ(column::family::delta_response.size(), column::set::response.size());
  for (std::size_t k = 0; k < column::set::response.size(); ++k)
    EXPECT_EQ(std::string(column::family::delta_response[k].name),
              "delta_" + std::string(column::set::response[k].name));
}
