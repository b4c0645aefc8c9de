// Fitted parameters on disk: YAML for people and for predict, a Series (HDF5)
// for tools, and Table moduli_param beside the paper's values. docs/model.md
// describes the YAML layout (format "anisogran-model-parameters").
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/series.hpp"
#include "core/state.hpp"
#include "model/calibration.hpp"

namespace anisogran::model {

inline constexpr int kParametersFormatVersion = 1;

// Every calibration of one run of fit; `model` is the first's, the one predict reads, and
// `calibrations` holds each (its model, the rows each relation used and left out, the shear
// curves' peaks and plateaus).
std::string calibration_yaml(const std::vector<Calibration>& calibrations,
                             const Provenance& provenance);
// Reads the "model" section. Error naming the file and the key for a missing
// or malformed entry, or a file of another format.
ModelParameters read_parameters_yaml(const std::string& path);

// One row per fitted parameter of every calibration (columns value, standard_error, n_points,
// dof, reduced_chi2, r_squared, condition_number, flag, volume_fraction); the row names in
// attribute "rows" ("calibration:fit/parameter;..."), the YAML in "parameters_yaml".
Series calibration_series(const std::vector<Calibration>& calibrations, const std::string& yaml);

// A value of the paper to compare with: a number (its ±, or "≈") or the range [value, high].
struct PaperReference {
  double value = 0;
  std::optional<double> error;
  bool approximate = false;
  std::optional<double> high;
};

// "yes" where ours agrees with the paper's: the distance is at most twice the combined standard
// error (ours and the paper's ±, in quadrature), or at most 10 % of the paper's value where the
// paper writes "≈"; else "no (+5.2 %)", the deviation from the nearest end, relative to it.
std::string paper_verdict(double value, double standard_error, const PaperReference& reference);

// Table moduli_param and the other numbers the paper states, beside each calibration's.
struct ComparisonRow {
  std::string quantity;
  std::string calibration;  // to_string(CalibrationMode)
  std::optional<double> value, standard_error;
  std::string fitted;       // as shown: "value ± standard error", "... (held: ...)", "not fitted"
  bool held = false;        // an input of this calibration, not a result: no verdict
  bool counted = false;     // one of Table 1's quantities (not an extra reading beside one)
  std::string paper_table;  // Table moduli_param
  std::string paper_text;   // the value the text states
  std::optional<PaperReference> reference;
  std::string verdict;  // paper_verdict, "input" where held, "" where nothing to compare
};
std::vector<ComparisonRow> paper_comparison(const std::vector<Calibration>& calibrations);
// "Agree with the paper ...: paper 9 of 17; ours 8 of 18."
std::string agreement_count(const std::vector<ComparisonRow>& rows);
// One row per quantity, two columns (value, verdict) per calibration, the count below.
std::string comparison_markdown(const std::vector<ComparisonRow>& rows);
// One row per quantity and calibration, the numbers in their own columns.
std::string comparison_csv(const std::vector<ComparisonRow>& rows);

}  // namespace anisogran::model
