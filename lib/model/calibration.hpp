// Fitting the relations of lib/model/relations.hpp to the measured series of
// the other tools (compress, probe, shear): Table moduli_param and the
// parameters s_dev^max, F_dev^max, beta_F of section 5. docs/model.md lists
// which rows each fit uses and why.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/series.hpp"
#include "model/least_squares.hpp"
#include "model/relations.hpp"

namespace anisogran::model {

// A Series with the file it came from, so that every error names the file.
struct SourcedSeries {
  std::string source;
  Series series;
};

// A number as the error messages print it (6 significant digits).
std::string format_number(double value);

// A column by name, checked: present, in `unit` (default "1", non-dimensional: every
// quantity the model reads is scaled by k* or a pure number) and finite.
// Error naming the file, the column, the value and the expectation otherwise.
std::vector<double> checked_column(const SourcedSeries& s, const std::string& name,
                                   const std::string& unit = "1");

// How a calibration takes the inputs that the data identify badly (docs/model.md, "The
// calibrations"). Every mode uses only equilibrium rows (CalibrationOptions::max_kinetic_ratio).
enum class CalibrationMode {
  // The paper's way: nu_c of Eq. (B) and g3 are the paper's (config/paper_values.yaml, footnote 5
  // and section 4.3), F_v^min of Eq. (iso_GB) is the jamming fabric, a_I, a_II and g_I read the
  // fabric's and the stress's components along the shear path, s_dev^max, F_dev^max and beta_F
  // are fitted over the rise of the realizations' mean series.
  paper,
  // The same relations with our own measured inputs: nu_c of the compression branch, g3 of
  // Eq. (Fveqn), our jamming fabric; no number of the paper.
  ours,
  // Every parameter fitted: nu_c of Eq. (B), g3, F_v^min free, the fabric's magnitude, one
  // exponential over each whole shear series.
  free,
};
std::string to_string(CalibrationMode mode);
// "paper", "ours" or "free"; Error naming the value otherwise.
CalibrationMode calibration_mode(const std::string& name);

struct CalibrationOptions {
  CalibrationMode mode = CalibrationMode::free;
  std::optional<double> g3;  // given: not fitted from Eq. (Fveqn) (modes ours and free)
  // The equilibrium criterion, applied to every compression row before any relation sees it:
  // E_kin <= max_kinetic_ratio E_el. The unloading branch is recorded during a continuous
  // decompression, and its last rows near nu_c are far from equilibrium (E_kin/E_el ~ 3 at
  // N = 1000); the relaxed states have E_kin/E_el < 1e-8. 1e-2 keeps every row of a branch
  // whose kinetic energy is a small perturbation of the network's.
  double max_kinetic_ratio = 1e-2;
  // Modes paper and ours: s_dev^max, F_dev^max and beta_F are fitted over the rise,
  // 0 <= eps_dev <= rise_strain_limit ("at smaller strains", section 5), and the later plateau is
  // the mean over eps_dev >= plateau_strain_from (the workflow's steady state, states.steady_from).
  double rise_strain_limit = 0.1;
  double plateau_strain_from = 0.2;
  // Probed states with eps_dev at most this are "initial" (near isotropic) and
  // fit Eq. (iso_GB); the paper averages over eps_dev <= 0.0065.
  double initial_strain_limit = 0.0065;
  // The nu-dependence of s_dev^max, F_dev^max, beta_F is fitted only from at
  // least this many shear series (two parameters each).
  std::size_t min_series_for_volume_fraction_fit = 3;
  // beta of P* ~ x^beta and of Eq. (B): the contact law's elastic_exponent() (1 for the paper's
  // linear springs, 3/2 for Hertz); fit --scene sets it.
  double pressure_exponent = 1.0;
};

// The name suffix of the a_I, a_II fits against the fabric's magnitude that modes paper and ours
// report beside their path-component fits ("first_anisotropy_modulus_magnitude").
inline constexpr const char* kMagnitudeSuffix = "_magnitude";

// One fit, as reported: which equation, on which data, and its result.
struct NamedFit {
  std::string name;      // e.g. "bulk_modulus"
  std::string equation;  // e.g. "Eq. (B)"
  std::string data;      // the files and the rows used
  FitResult result;
  std::optional<double> volume_fraction;  // for the per-shear-series fits
};

// The shape of a measured shear curve beyond what the exponential describes: its largest value
// (the overshoot) and the mean of its later plateau.
struct CurveShape {
  double peak = 0;
  double peak_strain = 0;  // eps_dev of the peak
  double plateau = 0;
  double plateau_standard_error = 0;  // of the plateau's rows (their standard deviation / sqrt n)
};

// The saturation values and rate of the monotonic shear series at one volume fraction.
struct ShearEvolution {
  double volume_fraction = 0;
  double stress_ratio_max = 0;       // s_dev^max
  double deviatoric_fabric_max = 0;  // F_dev^max
  double fabric_rate = 0;            // beta_F
};

// Modes paper and ours: the measured curves at one volume fraction beside their fits.
struct ShearCurveReport {
  double volume_fraction = 0;
  std::size_t series = 1;  // shear series averaged (the realizations) before the fit
  CurveShape stress_ratio, fabric;
};

// Which rows of a relation's data were used, and how many each criterion left out.
struct RowSelection {
  std::string relation;  // e.g. "compression branch"
  std::string source;    // the file(s)
  std::size_t used = 0;
  std::vector<std::pair<std::string, std::size_t>> dropped;  // (reason, rows)
};

// Everything the incremental model (lib/model/incremental.hpp) may use; each
// group is present when the data that determine it were given.
struct ModelParameters {
  std::optional<CompressionRelations> compression;
  std::optional<BulkParameters> bulk;
  std::optional<double> a_I;
  std::optional<double> a_II;
  std::optional<ShearModulusParameters> shear_modulus;  // needs (G/B)_ini and g_I
  std::vector<ShearEvolution> evolution;                // one per shear series
  std::optional<VolumeFractionDecay> stress_ratio_max_vs_nu;
  std::optional<VolumeFractionDecay> fabric_max_vs_nu;
  std::optional<VolumeFractionDecay> fabric_rate_vs_nu;
};

// "186 rows used, 4 left out (not in equilibrium: E_kin/E_el > 0.01)".
std::string selection_text(const RowSelection& selection);

struct Calibration {
  CalibrationMode mode = CalibrationMode::free;
  std::vector<NamedFit> fits;
  std::vector<RowSelection> selections;
  std::vector<ShearCurveReport> curves;
  std::vector<std::string> notes;  // fits skipped and why
  ModelParameters model;

  const NamedFit* find(const std::string& name) const;
};

// Fits everything the given data determine. Throws Error naming the file and
// column for missing columns, wrong units, non-monotonic strain, or data that
// cannot determine a fit (too few points, one volume fraction, F_dev = 0, ...).
Calibration calibrate(const std::optional<SourcedSeries>& compression,
                      const std::vector<SourcedSeries>& moduli,
                      const std::vector<SourcedSeries>& shear,
                      const CalibrationOptions& options = {});

// s_dev^max, F_dev^max, beta_F at a volume fraction: from the nu-relations if
// fitted, else from a shear series at that nu (within 5e-4). Error otherwise.
ShearEvolution evolution_at(const ModelParameters& model, double volume_fraction);

}  // namespace anisogran::model
