// The paper's stated values: config/paper_values.yaml compiled in, read, shown as printed.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "core/types.hpp"
#include "model/moduli_at_states.hpp"
#include "model/paper_values.hpp"
#include "model/parameters.hpp"
#include "support/test_support.hpp"

namespace anisogran::model {
namespace {

std::map<std::string, PaperValue> values_on_disk() {
  const std::string path = std::string(ANISOGRAN_SOURCE_DIR) + "/config/paper_values.yaml";
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return parse_paper_values(text.str(), path);
}

TEST(PaperValues, CompiledInValuesAreThoseOfTheFile) {
  // A stale build (the file edited, CMake not rerun) would fail here.
  const auto on_disk = values_on_disk();
  ASSERT_FALSE(on_disk.empty());
  for (const auto& [name, v] : on_disk) {
    const PaperValue& compiled = paper_value(name);
    EXPECT_EQ(compiled.value, v.value) << name;
    EXPECT_EQ(compiled.error, v.error) << name;
    EXPECT_EQ(compiled.approximate, v.approximate) << name;
    EXPECT_FALSE(compiled.where.empty()) << name << ": every value says where the paper states it";
  }
}

TEST(PaperValues, TableParametersComeFromTheNamedEntries) {
  const ModelParameters p = paper_table_parameters();
  EXPECT_EQ(p.bulk->p0, paper_value("p0").value);
  EXPECT_EQ(p.bulk->gamma_p, paper_value("gamma_p").value);
  EXPECT_EQ(p.bulk->jamming_volume_fraction, paper_value("nu_c").value);
  EXPECT_EQ(p.bulk->g3, paper_value("g3").value);
  EXPECT_EQ(*p.a_I, paper_value("a_I").value);  // Table moduli_param, not the text's 0.66
  EXPECT_EQ(p.shear_modulus->g_I, paper_value("g_I").value);
  EXPECT_EQ(p.shear_modulus->ratio_max, paper_value("shear_to_bulk_ratio_max").value);
  EXPECT_NE(paper_value("a_I").value,
            paper_value("a_I_text").value);  // docs/paper_notes.md, a_I and g_I
}

TEST(PaperValues, ComparisonTableNamesOnlyExistingValues) {
  // paper_comparison looks every paper value up by name; an unknown name throws.
  const std::vector<ComparisonRow> rows = paper_comparison({Calibration{}});
  ASSERT_FALSE(rows.empty());
  bool table_with_error = false;
  for (const ComparisonRow& r : rows) {
    EXPECT_EQ(r.fitted, "not fitted") << r.quantity;
    EXPECT_FALSE(r.paper_table.empty() && r.paper_text.empty()) << r.quantity;
    table_with_error |= r.paper_table == "1 ± 0.01";
  }
  EXPECT_TRUE(table_with_error) << "a_I of Table moduli_param is printed with its error";
}

TEST(PaperValues, ShownAsThePaperPrintsThem) {
  EXPECT_EQ(shown(PaperValue{0.0425, std::nullopt, false, "t"}), "0.0425");
  EXPECT_EQ(shown(PaperValue{0.2, std::nullopt, true, "t"}), "≈ 0.2");
  EXPECT_EQ(shown(PaperValue{1.0, 0.01, false, "t"}), "1 ± 0.01");
  EXPECT_EQ(shown(PaperValue{40.04, std::nullopt, false, "t"}), "40.04");
}

TEST(PaperValues, MalformedEntriesNameTheEntryAndTheProblem) {
  const auto error_of = [](const std::string& text) {
    try {
      parse_paper_values(text, "v.yaml");
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error_of("p0: {where: t}"), "v.yaml: p0: no value");
  EXPECT_EQ(error_of("p0: 0.0425"), "v.yaml: p0: expected {value: ..., where: ...}");
  EXPECT_EQ(error_of("p0: {value: abc}"), "v.yaml: p0: value 'abc' is not a number");
  EXPECT_EQ(error_of("p0: {value: .nan}"), "v.yaml: p0: value must be finite");
  EXPECT_EQ(error_of("p0: {value: 1, error: -0.1}"), "v.yaml: p0: error must be finite and >= 0");
  EXPECT_EQ(error_of("p0: {value: 1, approximate: maybe}"),
            "v.yaml: p0: approximate 'maybe' is not true or false");
  EXPECT_EQ(error_of("p0: {value: 1, unit: Pa}"),
            "v.yaml: p0: unit: unknown key (expected value, error, approximate, where)");
  EXPECT_EQ(error_of("- 1\n- 2"), "v.yaml: expected a map of named values");
  EXPECT_EQ(error_of("p0: {value: 1").rfind("v.yaml: not YAML", 0), 0u);
}

TEST(PaperValues, UnknownNameIsAnError) { EXPECT_THROW(paper_value("no_such_value"), Error); }

}  // namespace
}  // namespace anisogran::model
