// Fitted parameters on disk: YAML for people and for predict, a Series (HDF5)
// for tools, and Table moduli_param beside the paper's values. docs/model.md
// describes the YAML layout (format "anisogran-model-parameters").
#pragma once

#include <string>

#include "core/series.hpp"
#include "core/state.hpp"
#include "model/calibration.hpp"

namespace anisogran::model {

inline constexpr int kParametersFormatVersion = 1;

std::string calibration_yaml(const Calibration& calibration, const Provenance& provenance);
// Reads the "model" section. Error naming the file and the key for a missing
// or malformed entry, or a file of another format.
ModelParameters read_parameters_yaml(const std::string& path);

// One row per fitted parameter (columns value, standard_error, n_points, dof,
// reduced_chi2, r_squared, condition_number, flag, volume_fraction); the row
// names in attribute "rows" ("fit/parameter;..."), the YAML in "parameters_yaml".
Series calibration_series(const Calibration& calibration, const std::string& yaml);

// Table moduli_param and the other numbers the paper states, beside ours.
struct ComparisonRow {
  std::string quantity;
  std::string fitted;       // "value ± standard error", or "not fitted"
  std::string paper_table;  // Table moduli_param
  std::string paper_text;   // the value the text states
};
std::vector<ComparisonRow> paper_comparison(const Calibration& calibration);
std::string comparison_markdown(const std::vector<ComparisonRow>& rows);
std::string comparison_csv(const std::vector<ComparisonRow>& rows);

}  // namespace anisogran::model
