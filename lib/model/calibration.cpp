#include "model/calibration.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/types.hpp"
#include "model/calibration_parts.hpp"
#include "model/paper_values.hpp"

namespace anisogran::model {

namespace {

using Eigen::VectorXd;

}  // namespace

std::string format_number(double value) {
  std::ostringstream out;
  out.precision(6);
  out << value;
  return out.str();
}

std::string to_string(CalibrationMode mode) {
  switch (mode) {
    case CalibrationMode::paper:
      return "paper";
    case CalibrationMode::ours:
      return "ours";
    case CalibrationMode::free:
      return "free";
  }
  return "free";
}

CalibrationMode calibration_mode(const std::string& name) {
  for (CalibrationMode mode :
       {CalibrationMode::paper, CalibrationMode::ours, CalibrationMode::free})
    if (to_string(mode) == name) return mode;
  throw Error("unknown calibration '" + name + "': expected paper, ours or free");
}

std::string selection_text(const RowSelection& selection) {
  std::string text = std::to_string(selection.used) + " rows used";
  for (const auto& [reason, rows] : selection.dropped)
    if (rows > 0) text += ", " + std::to_string(rows) + " left out (" + reason + ")";
  return text;
}

std::vector<double> checked_column(const SourcedSeries& s, const std::string& name,
                                   const std::string& expected_unit) {
  const Series& series = s.series;
  const auto it = std::find(series.names.begin(), series.names.end(), name);
  if (it == series.names.end()) {
    std::string present;
    for (const auto& n : series.names) present += (present.empty() ? "" : ", ") + n;
    throw Error(s.source + ": missing column '" + name + "' (the file has: " + present + ")");
  }
  const auto index = static_cast<std::size_t>(it - series.names.begin());
  const std::string unit = index < series.units.size() ? series.units[index] : "";
  if (unit != expected_unit)
    throw Error(
        s.source + ": column '" + name + "' has unit '" + unit + "', expected '" + expected_unit +
        "'" + (expected_unit == "1" ? " (non-dimensional; stresses and moduli scaled by k*)" : ""));
  const std::vector<double>& values = series.columns[index];
  for (std::size_t row = 0; row < values.size(); ++row)
    if (!std::isfinite(values[row]))
      throw Error(s.source + ": column '" + name + "' row " + std::to_string(row) +
                  " is not finite (" + format_number(values[row]) + ")");
  return values;
}

VectorXd as_vector(const std::vector<double>& values) {
  return Eigen::Map<const VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
}

VectorXd rows_where(const VectorXd& values, const std::vector<bool>& keep) {
  std::vector<double> out;
  for (Eigen::Index i = 0; i < values.size(); ++i)
    if (keep[static_cast<std::size_t>(i)]) out.push_back(values[i]);
  return Eigen::Map<VectorXd>(out.data(), static_cast<Eigen::Index>(out.size()));
}

void require_several_volume_fractions(const VectorXd& nu, const std::string& what) {
  if (nu.size() > 0 && nu.maxCoeff() - nu.minCoeff() <= 1e-6)
    throw Error(
        what + ": all " + std::to_string(nu.size()) + " points are at one volume fraction (" +
        format_number(nu[0]) +
        "), which cannot determine a dependence on nu; give data at several volume fractions");
}

std::vector<double> linear_grid(double low, double high, int n) {
  std::vector<double> grid;
  for (int i = 0; i < n; ++i) grid.push_back(low + (high - low) * i / (n - 1));
  return grid;
}

std::vector<double> log_grid(double low, double high, int n) {
  std::vector<double> grid;
  for (int i = 0; i < n; ++i) grid.push_back(low * std::pow(high / low, double(i) / (n - 1)));
  return grid;
}

namespace {

VectorXd pick(const std::vector<double>& values, const std::vector<std::size_t>& rows) {
  VectorXd out(static_cast<Eigen::Index>(rows.size()));
  for (std::size_t i = 0; i < rows.size(); ++i) out[static_cast<Eigen::Index>(i)] = values[rows[i]];
  return out;
}

// Returns rows from the unloading branch when the series holds one: the
// "branch" attribute says so, or the volume fraction rises to a maximum and
// falls after it (a loading and an unloading branch in one file).
std::vector<std::size_t> unloading_rows(const SourcedSeries& s, const std::vector<double>& nu,
                                        std::string& description) {
  std::vector<std::size_t> rows;
  const auto branch = s.series.attributes.find("branch");
  const std::size_t peak =
      static_cast<std::size_t>(std::max_element(nu.begin(), nu.end()) - nu.begin());
  const bool labelled = branch != s.series.attributes.end() &&
                        (branch->second == "unloading" || branch->second == "loading");
  const std::size_t first = (!labelled && peak + 1 < nu.size()) ? peak : 0;
  for (std::size_t i = first; i < nu.size(); ++i) rows.push_back(i);
  description =
      s.source +
      (first > 0 ? " rows " + std::to_string(first) + ".." + std::to_string(nu.size() - 1) +
                       " (unloading: after the maximum volume fraction)"
                 : std::string(labelled ? " (branch: " + branch->second + ")" : " (all rows)"));
  return rows;
}

struct CompressionData {
  VectorXd nu, pressure, coordination, rattlers, fabric;
  std::string description;
};

CompressionData read_compression(const SourcedSeries& s, const CalibrationOptions& options,
                                 Calibration& calibration) {
  const auto nu = checked_column(s, column::volume_fraction);
  const auto pressure = checked_column(s, column::scaled_pressure);
  const auto coordination = checked_column(s, column::corrected_coordination_number);
  const auto rattlers = checked_column(s, column::rattler_fraction);
  const auto fabric = checked_column(s, column::isotropic_fabric);
  const auto kinetic = checked_column(s, column::kinetic_energy, "J");
  const auto elastic = checked_column(s, column::elastic_energy, "J");
  std::string description;
  std::vector<std::size_t> rows;
  RowSelection selection{"compression branch", s.source, 0, {}};
  std::size_t unjammed = 0, moving = 0;
  // Only jammed states carry the relations (P* > 0 and a load-bearing network), and only
  // equilibrium states: the one criterion of every calibration (CalibrationOptions).
  for (std::size_t i : unloading_rows(s, nu, description)) {
    if (!(pressure[i] > 0 && coordination[i] > 0 && rattlers[i] < 1))
      ++unjammed;
    else if (!(kinetic[i] <= options.max_kinetic_ratio * elastic[i]))
      ++moving;
    else
      rows.push_back(i);
  }
  selection.used = rows.size();
  selection.dropped = {
      {"not jammed: P* <= 0, C* = 0 or phi_r = 1", unjammed},
      {"not in equilibrium: E_kin/E_el > " + format_number(options.max_kinetic_ratio), moving}};
  calibration.selections.push_back(selection);
  CompressionData data{pick(nu, rows),           pick(pressure, rows),
                       pick(coordination, rows), pick(rattlers, rows),
                       pick(fabric, rows),       description + ", " + selection_text(selection)};
  require_several_volume_fractions(data.nu, s.source + " (compression)");
  return data;
}

// Relative weights 1/(s^2 y^2) for a block whose scatter grows with its value
// (C*, phi_r, P* span decades along the branch); s^2 from a first, unweighted
// fit of the block alone, so that blocks of different quantities can share one fit.
VectorXd relative_weights(const VectorXd& y, const FitResult& alone) {
  const double floor = 1e-3 * y.cwiseAbs().maxCoeff();
  const VectorXd residual_scale = y.cwiseAbs().cwiseMax(floor);
  double mean_square =
      (alone.chi2 / static_cast<double>(alone.dof)) / residual_scale.array().square().mean();
  if (!(mean_square > 0)) mean_square = 1.0;  // exact data: any common scale will do
  return (1.0 / (mean_square * residual_scale.array().square())).matrix();
}

// g3 of Eq. (Fveqn): the paper's in mode paper, given by --g3, fitted otherwise.
double isotropic_fabric_scale(const std::string& source, const CompressionData& d,
                              const CalibrationOptions& options, Calibration& calibration) {
  if (options.mode == CalibrationMode::paper) {
    const double g3 = paper_value("g3").value;
    calibration.notes.push_back("g3 = " + format_number(g3) +
                                " the paper's (section 4.3, w = 3), not fitted");
    return g3;
  }
  if (options.g3) {
    calibration.notes.push_back("g3 = " + format_number(*options.g3) + " given (--g3), not fitted");
    return *options.g3;
  }
  // Eq. (Fveqn) is linear in g3.
  const VectorXd x = d.nu.array() * d.coordination.array() * (1.0 - d.rattlers.array());
  NamedFit fit{"isotropic_fabric_scale",
               "Eq. (Fveqn)",
               d.description,
               fit_proportional(source + ": F_v vs nu C* (1 - phi_r)", "g3", x, d.fabric),
               {}};
  calibration.fits.push_back(fit);
  return fit.result["g3"];
}

// The rows of the compression branch with g3 and beta set: the three relations at those rows,
// as functions of the parameters each fit varies.
struct CompressionBranch {
  CompressionData rows;
  std::string source;
  double g3 = 0;
  double beta = 1;  // CalibrationOptions::pressure_exponent

  // P* of the integral of Eq. (B).
  VectorXd pressure(double p0, double gamma_p, double nu_c) const {
    VectorXd out(rows.nu.size());
    for (Eigen::Index i = 0; i < rows.nu.size(); ++i)
      out[i] = compression_pressure({p0, gamma_p, nu_c, g3, beta}, rows.fabric[i], rows.nu[i]);
    return out;
  }
  VectorXd coordination(double c0, double c1, double alpha, double nu_c) const {
    CompressionRelations c{nu_c, c0, c1, alpha, 0, 0, g3};
    VectorXd out(rows.nu.size());
    for (Eigen::Index i = 0; i < rows.nu.size(); ++i)
      out[i] = corrected_coordination_number(c, rows.nu[i]);
    return out;
  }
  VectorXd rattlers(double phi_c, double phi_v, double nu_c) const {
    CompressionRelations c{nu_c, 0, 0, 0, phi_c, phi_v, g3};
    VectorXd out(rows.nu.size());
    for (Eigen::Index i = 0; i < rows.nu.size(); ++i) out[i] = rattler_fraction(c, rows.nu[i]);
    return out;
  }
};

// P* alone on the branch's rows: started from the best nu_c on a grid below the rows (linear in
// p0 and p0 gamma_p there).
FitResult fit_pressure_alone(const CompressionBranch& b) {
  const CompressionData& d = b.rows;
  const Eigen::Index n = d.nu.size();
  const VectorXd pressure_start =
      best_candidate(linear_grid(0.5, d.nu.minCoeff() * (1 - 1e-6), 200), [&](double nu_c) {
        Eigen::MatrixXd design(n, 2);
        for (Eigen::Index i = 0; i < n; ++i) {
          const double x = strain_from_jamming(d.nu[i], nu_c);
          const double scale = d.fabric[i] / (b.g3 * nu_c);
          design(i, 0) = scale * strain_power(x, b.beta);
          design(i, 1) = -scale * strain_power(x, b.beta) * x;
        }
        const LinearSolution linear = solve_linear(design, d.pressure);
        const double p0 = linear.coefficients[0];
        return std::pair{VectorXd(Eigen::Vector3d(p0, linear.coefficients[1] / p0, nu_c)),
                         linear.rss};
      });
  return fit_nonlinear({b.source + ": P* vs nu on the compression branch",
                        {"p0", "gamma_p", "nu_c"},
                        pressure_start,
                        d.pressure,
                        {},
                        [&](const VectorXd& p) { return b.pressure(p[0], p[1], p[2]); }});
}

// C* and phi_r are defined above jamming only (their laws have (nu/nu_c - 1)^alpha): rows at
// or below the fitted nu_c, whose small P* > 0 is marginal, leave the branch, with a note.
// P* alone is fitted again on the rows kept, so that the start and the weights of the joint
// fit (relative_weights) describe those rows; repeated while its nu_c leaves rows behind.
// Returns the last fit of P* alone.
FitResult fit_pressure_above_jamming(CompressionBranch& b, Calibration& calibration) {
  CompressionData& d = b.rows;
  FitResult pressure_alone = fit_pressure_alone(b);
  double nu_c = pressure_alone["nu_c"];
  Eigen::Index dropped = 0;
  for (;;) {
    const Eigen::Index n = d.nu.size();
    std::vector<Eigen::Index> above;
    for (Eigen::Index i = 0; i < n; ++i)
      if (d.nu[i] > nu_c) above.push_back(i);
    if (static_cast<Eigen::Index>(above.size()) == n) break;
    dropped += n - static_cast<Eigen::Index>(above.size());
    d = CompressionData{d.nu(above),       d.pressure(above), d.coordination(above),
                        d.rattlers(above), d.fabric(above),   d.description};
    require_several_volume_fractions(d.nu, b.source + " (compression, above nu_c)");
    pressure_alone = fit_pressure_alone(b);
    nu_c = pressure_alone["nu_c"];
  }
  if (dropped > 0)
    calibration.notes.push_back(
        b.source + ": " + std::to_string(dropped) + " jammed rows at or below the fitted nu_c = " +
        format_number(nu_c) + " left out of the C*, phi_r and joint compression fits");
  return pressure_alone;
}

// C* alone at the fitted nu_c, y = nu/nu_c - 1: started from the best alpha on a grid (linear in
// C0 and C1 there).
FitResult fit_coordination_alone(const CompressionBranch& b, double nu_c, const VectorXd& y) {
  const CompressionData& d = b.rows;
  const VectorXd coordination_start = best_candidate(log_grid(0.05, 2.0, 40), [&](double alpha) {
    Eigen::MatrixXd design(d.nu.size(), 2);
    design.col(0).setOnes();
    design.col(1) = y.array().pow(alpha);
    const LinearSolution linear = solve_linear(design, d.coordination);
    return std::pair{
        VectorXd(Eigen::Vector3d(linear.coefficients[0], linear.coefficients[1], alpha)),
        linear.rss};
  });
  return fit_nonlinear({b.source + ": C* vs nu",
                        {"C0", "C1", "alpha"},
                        coordination_start,
                        d.coordination,
                        {},
                        [&](const VectorXd& p) { return b.coordination(p[0], p[1], p[2], nu_c); }});
}

// phi_r alone at the fitted nu_c, y = nu/nu_c - 1.
FitResult fit_rattlers_alone(const CompressionBranch& b, double nu_c, const VectorXd& y) {
  const CompressionData& d = b.rows;
  // Start from the straight line ln phi_r = ln phi_c - phi_v y (rows with phi_r > 0).
  std::vector<bool> positive(static_cast<std::size_t>(d.nu.size()));
  for (Eigen::Index i = 0; i < d.nu.size(); ++i)
    positive[static_cast<std::size_t>(i)] = d.rattlers[i] > 0;
  const VectorXd y_positive = rows_where(y, positive);
  Eigen::Vector2d rattler_start(d.rattlers.maxCoeff(), 0.0);
  if (y_positive.size() >= 2) {
    Eigen::MatrixXd design(y_positive.size(), 2);
    design.col(0).setOnes();
    design.col(1) = -y_positive;
    const LinearSolution linear =
        solve_linear(design, VectorXd(rows_where(d.rattlers, positive).array().log()));
    rattler_start = Eigen::Vector2d(std::exp(linear.coefficients[0]), linear.coefficients[1]);
  }
  return fit_nonlinear({b.source + ": phi_r vs nu",
                        {"phi_c", "phi_v"},
                        rattler_start,
                        d.rattlers,
                        {},
                        [&](const VectorXd& p) { return b.rattlers(p[0], p[1], nu_c); }});
}

// P*, C* and phi_r together, started from their fits alone and weighted by their scatter there.
NamedFit fit_compression_jointly(const CompressionBranch& b, const FitResult& pressure_alone,
                                 const FitResult& coordination_alone,
                                 const FitResult& rattler_alone) {
  const CompressionData& d = b.rows;
  const Eigen::Index n = d.nu.size();
  VectorXd stacked(3 * n), weights(3 * n), start(8);
  stacked << d.pressure, d.coordination, d.rattlers;
  weights << relative_weights(d.pressure, pressure_alone),
      relative_weights(d.coordination, coordination_alone),
      relative_weights(d.rattlers, rattler_alone);
  start << pressure_alone.value, coordination_alone.value, rattler_alone.value;
  return {"compression_branch",
          "P* = p0 F_v/(g3 nu_c) " +
              (b.beta == 1.0 ? std::string("x") : "x^" + format_number(b.beta)) +
              " (1 - gamma_p x) (integral of Eq. (B)); "
              "C* = C0 + C1 (nu/nu_c - 1)^alpha; phi_r = phi_c exp(-phi_v (nu/nu_c - 1))",
          d.description,
          fit_nonlinear({b.source + ": P*, C*, phi_r vs nu on the compression branch",
                         {"p0", "gamma_p", "nu_c", "C0", "C1", "alpha", "phi_c", "phi_v"},
                         start,
                         stacked,
                         weights,
                         [&](const VectorXd& p) {
                           VectorXd out(3 * n);
                           out << b.pressure(p[0], p[1], p[2]),
                               b.coordination(p[3], p[4], p[5], p[2]), b.rattlers(p[6], p[7], p[2]);
                           return out;
                         }}),
          {}};
}

CompressionRelations fit_compression(const SourcedSeries& s, const CalibrationOptions& options,
                                     Calibration& calibration) {
  CompressionData rows = read_compression(s, options, calibration);
  const double g3 = isotropic_fabric_scale(s.source, rows, options, calibration);
  CompressionBranch branch{std::move(rows), s.source, g3, options.pressure_exponent};
  // The three relations share nu_c; each is first fitted alone (P* determines
  // nu_c, where it vanishes), then all together so that the uncertainty of
  // nu_c enters the errors of C0, C1, alpha, phi_c, phi_v.
  const FitResult pressure_alone = fit_pressure_above_jamming(branch, calibration);
  const double nu_c = pressure_alone["nu_c"];
  const VectorXd y = branch.rows.nu.array() / nu_c - 1.0;
  const FitResult coordination_alone = fit_coordination_alone(branch, nu_c, y);
  const FitResult rattler_alone = fit_rattlers_alone(branch, nu_c, y);
  const NamedFit fit =
      fit_compression_jointly(branch, pressure_alone, coordination_alone, rattler_alone);
  const FitResult& r = fit.result;
  CompressionRelations relations;
  relations.jamming_volume_fraction = r["nu_c"];
  relations.coordination_at_jamming = r["C0"];
  relations.coordination_growth = r["C1"];
  relations.coordination_exponent = r["alpha"];
  relations.rattlers_at_jamming = r["phi_c"];
  relations.rattler_decay = r["phi_v"];
  relations.g3 = g3;
  calibration.fits.push_back(fit);
  return relations;
}

}  // namespace

const NamedFit* Calibration::find(const std::string& name) const {
  for (const auto& fit : fits)
    if (fit.name == name) return &fit;
  return nullptr;
}

Calibration calibrate(const std::optional<SourcedSeries>& compression,
                      const std::vector<SourcedSeries>& moduli,
                      const std::vector<SourcedSeries>& shear, const CalibrationOptions& options) {
  if (!compression && moduli.empty() && shear.empty())
    throw Error("nothing to fit: give a compression series, moduli tables or shear series");
  Calibration calibration;
  calibration.mode = options.mode;
  if (compression)
    calibration.model.compression = fit_compression(*compression, options, calibration);
  if (!moduli.empty()) fit_moduli(moduli, calibration.model.compression, options, calibration);
  fit_shear(shear, options, calibration);
  return calibration;
}

ShearEvolution evolution_at(const ModelParameters& model, double volume_fraction) {
  if (model.stress_ratio_max_vs_nu && model.fabric_max_vs_nu && model.fabric_rate_vs_nu)
    return {volume_fraction, volume_fraction_decay(*model.stress_ratio_max_vs_nu, volume_fraction),
            volume_fraction_decay(*model.fabric_max_vs_nu, volume_fraction),
            volume_fraction_decay(*model.fabric_rate_vs_nu, volume_fraction)};
  std::string available;
  for (const auto& e : model.evolution) {
    if (std::abs(e.volume_fraction - volume_fraction) <= 5e-4) return e;
    available += (available.empty() ? "" : ", ") + format_number(e.volume_fraction);
  }
  throw Error("no s_dev^max, F_dev^max, beta_F for volume fraction " +
              format_number(volume_fraction) +
              ": the parameters hold no nu-relation and shear fits at nu = [" + available +
              "] only (give them on the command line, or fit >= 3 shear series)");
}

}  // namespace anisogran::model
