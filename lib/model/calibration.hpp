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

// A column by name, checked: present, non-dimensional (unit "1": every
// quantity the model reads is scaled by k* or a pure number) and finite.
// Error naming the file, the column, the value and the expectation otherwise.
std::vector<double> checked_column(const SourcedSeries& s, const std::string& name);

struct CalibrationOptions {
  std::optional<double> g3;  // given: not fitted from Eq. (Fveqn)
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

// One fit, as reported: which equation, on which data, and its result.
struct NamedFit {
  std::string name;      // e.g. "bulk_modulus"
  std::string equation;  // e.g. "Eq. (B)"
  std::string data;      // the files and the rows used
  FitResult result;
  std::optional<double> volume_fraction;  // for the per-shear-series fits
};

// The saturation values and rate of one monotonic shear series.
struct ShearEvolution {
  double volume_fraction = 0;
  double stress_ratio_max = 0;       // s_dev^max
  double deviatoric_fabric_max = 0;  // F_dev^max
  double fabric_rate = 0;            // beta_F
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

struct Calibration {
  std::vector<NamedFit> fits;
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
