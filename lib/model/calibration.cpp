#include "model/calibration.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>

#include "core/types.hpp"
#include "measures/invariants.hpp"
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

namespace {

VectorXd as_vector(const std::vector<double>& values) {
  return Eigen::Map<const VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
}

VectorXd pick(const std::vector<double>& values, const std::vector<std::size_t>& rows) {
  VectorXd out(static_cast<Eigen::Index>(rows.size()));
  for (std::size_t i = 0; i < rows.size(); ++i) out[static_cast<Eigen::Index>(i)] = values[rows[i]];
  return out;
}

void require_several_volume_fractions(const VectorXd& nu, const std::string& what) {
  if (nu.size() > 0 && nu.maxCoeff() - nu.minCoeff() <= 1e-6)
    throw Error(
        what + ": all " + std::to_string(nu.size()) + " points are at one volume fraction (" +
        format_number(nu[0]) +
        "), which cannot determine a dependence on nu; give data at several volume fractions");
}

// Initial guess for a model that is linear in some parameters once the others
// are fixed: the grid candidate whose linear sub-problem has the least residual.
template <typename Candidates, typename Evaluate>
auto best_candidate(const Candidates& candidates, Evaluate evaluate) {
  double best_rss = std::numeric_limits<double>::infinity();
  VectorXd best;
  for (const auto& candidate : candidates) {
    auto [parameters, rss] = evaluate(candidate);
    if (std::isfinite(rss) && parameters.allFinite() && rss < best_rss) {
      best_rss = rss;
      best = parameters;
    }
  }
  return best;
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

// Every parameter of `names`: the fitted value where `r` fitted it, the start where it was held.
VectorXd full_values(const std::vector<std::string>& names, const VectorXd& start,
                     const FitResult& r) {
  VectorXd out = start;
  for (std::size_t i = 0; i < names.size(); ++i)
    if (std::find(r.names.begin(), r.names.end(), names[i]) != r.names.end())
      out[static_cast<Eigen::Index>(i)] = r[names[i]];
  return out;
}

// The problem with the parameters named in `held` kept at their initial values: a fit of the
// others, whose result names only them. The calibrations that take an input from the paper or
// from another relation (nu_c of Eq. (B), F_v^min of Eq. (iso_GB)) fit the same model this way.
FitResult fit_holding(const FitProblem& full, const std::set<std::string>& held) {
  std::vector<Eigen::Index> free_index;
  FitProblem reduced{full.what, {}, {}, full.y, full.weights, {}};
  for (std::size_t i = 0; i < full.names.size(); ++i)
    if (!held.count(full.names[i])) {
      free_index.push_back(static_cast<Eigen::Index>(i));
      reduced.names.push_back(full.names[i]);
    }
  reduced.initial = full.initial(free_index);
  reduced.model = [free_index, base = VectorXd(full.initial),
                   model = full.model](const VectorXd& p) {
    VectorXd q = base;
    for (std::size_t k = 0; k < free_index.size(); ++k)
      q[free_index[k]] = p[static_cast<Eigen::Index>(k)];
    return model(q);
  };
  return fit_nonlinear(reduced);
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

VectorXd rows_where(const VectorXd& values, const std::vector<bool>& keep) {
  std::vector<double> out;
  for (Eigen::Index i = 0; i < values.size(); ++i)
    if (keep[static_cast<std::size_t>(i)]) out.push_back(values[i]);
  return Eigen::Map<VectorXd>(out.data(), static_cast<Eigen::Index>(out.size()));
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

struct ModuliData {
  VectorXd strain, nu, fabric, deviatoric_fabric, deviatoric_stress, bulk, first, second, shear;
  // The components along the shear path, dev(Q):H0/|H0| (measures/invariants), of the fabric and
  // of sigma* = sigma/k*; present where every table holds the tensors (the workflow's path tables
  // carry the probed state's measurement), empty otherwise.
  VectorXd path_fabric, path_stress;
  std::string description;
};

// The six components xx, yy, zz, xy, yz, zx of a symmetric tensor's columns.
using TensorColumns = std::array<Column, 6>;
const TensorColumns kFabricColumns{column::fabric_xx, column::fabric_yy, column::fabric_zz,
                                   column::fabric_xy, column::fabric_yz, column::fabric_zx};
const TensorColumns kStressColumns{column::stress_xx, column::stress_yy, column::stress_zz,
                                   column::stress_xy, column::stress_yz, column::stress_zx};

// dev(Q):H0/|H0| of every row, Q from the tensor's columns (divided by the column `scale`, if
// given). Empty when a column is missing.
std::vector<double> path_components(const SourcedSeries& table, const TensorColumns& columns,
                                    const std::string& unit, const std::string& scale) {
  const auto& names = table.series.names;
  std::vector<std::vector<double>> q;
  for (const Column& c : columns) {
    if (std::find(names.begin(), names.end(), c.name) == names.end()) return {};
    q.push_back(checked_column(table, c.name, unit));
  }
  std::vector<double> divisor(q[0].size(), 1.0);
  if (!scale.empty()) {
    if (std::find(names.begin(), names.end(), scale) == names.end()) return {};
    divisor = checked_column(table, scale, unit);
  }
  std::vector<double> out;
  for (std::size_t i = 0; i < q[0].size(); ++i) {
    Mat3 tensor;
    tensor << q[0][i], q[3][i], q[5][i], q[3][i], q[1][i], q[4][i], q[5][i], q[4][i], q[2][i];
    out.push_back(path_component(tensor) / divisor[i]);
  }
  return out;
}

ModuliData read_moduli(const std::vector<SourcedSeries>& tables) {
  std::vector<double> strain, nu, fabric, deviatoric_fabric, deviatoric_stress, bulk, first, second,
      shear, path_fabric, path_stress;
  std::string description;
  bool with_path = true;
  for (const auto& table : tables) {
    const auto append = [&](std::vector<double>& to, const std::string& name) {
      const auto values = checked_column(table, name);
      to.insert(to.end(), values.begin(), values.end());
    };
    append(strain, column::deviatoric_strain);
    append(nu, column::volume_fraction);
    append(fabric, column::isotropic_fabric);
    append(deviatoric_fabric, column::deviatoric_fabric);
    append(deviatoric_stress, column::scaled_deviatoric_stress);
    append(bulk, column::bulk_modulus);
    append(first, column::first_anisotropy_modulus);
    append(second, column::second_anisotropy_modulus);
    append(shear, column::octahedral_shear_modulus);
    const auto fabric_path = path_components(table, kFabricColumns, "1", "");
    const auto stress_path = path_components(table, kStressColumns, "Pa", column::stiffness_scale);
    with_path = with_path && !fabric_path.empty() && !stress_path.empty();
    path_fabric.insert(path_fabric.end(), fabric_path.begin(), fabric_path.end());
    path_stress.insert(path_stress.end(), stress_path.begin(), stress_path.end());
    description += (description.empty() ? "" : ", ") + table.source;
  }
  if (!with_path) path_fabric.clear(), path_stress.clear();
  for (std::size_t i = 0; i < bulk.size(); ++i)
    if (!(bulk[i] > 0))
      throw Error("moduli tables (" + description + "): row " + std::to_string(i) + " has " +
                  column::bulk_modulus.name + " " + format_number(bulk[i]) +
                  ", expected > 0 (a jammed state); the ratios A/B, G/B need it");
  return {as_vector(strain),
          as_vector(nu),
          as_vector(fabric),
          as_vector(deviatoric_fabric),
          as_vector(deviatoric_stress),
          as_vector(bulk),
          as_vector(first),
          as_vector(second),
          as_vector(shear),
          as_vector(path_fabric),
          as_vector(path_stress),
          description + " (" + std::to_string(bulk.size()) + " rows)"};
}

// d ln F_v / d(-eps_v) at every probed state from the compression relations (analytic): the
// probed states lie on one nu each, so the data alone give no derivative.
VectorXd fabric_log_slopes(const ModuliData& d, const std::string& what,
                           const CompressionRelations& compression) {
  VectorXd slope(d.nu.size());
  for (Eigen::Index i = 0; i < d.nu.size(); ++i) {
    slope[i] = isotropic_fabric_log_slope(compression, d.nu[i]);
    if (!std::isfinite(slope[i]))
      throw Error(what + ": row " + std::to_string(i) + " at volume fraction " +
                  format_number(d.nu[i]) + " is not above the compression branch's nu_c = " +
                  format_number(compression.jamming_volume_fraction) +
                  ", where Eq. (Fveqn) is defined");
  }
  return slope;
}

// Eq. (B) over all probed states; nu_c held at bulk_jamming where given.
void fit_bulk_modulus(const ModuliData& d, const std::string& what,
                      const CompressionRelations& compression,
                      const std::optional<double>& bulk_jamming, const CalibrationOptions& options,
                      Calibration& calibration) {
  require_several_volume_fractions(d.nu, what + ", bulk modulus Eq. (B)");
  const VectorXd slope = fabric_log_slopes(d, what, compression);
  const double g3 = compression.g3, beta = options.pressure_exponent;
  const auto bulk_model = [&](const VectorXd& p) {
    const BulkParameters b{p[0], p[1], p[2], g3, beta};
    VectorXd out(d.nu.size());
    for (Eigen::Index i = 0; i < d.nu.size(); ++i)
      out[i] = bulk_modulus(b, d.fabric[i], d.nu[i], slope[i]);
    return out;
  };
  // Linear in p0 and p0 gamma_p once nu_c is set: the start of the fit, from the best nu_c on a
  // grid below the rows when nu_c is free.
  const auto linear_start = [&](double nu_c) {
    Eigen::MatrixXd design(d.nu.size(), 2);
    for (Eigen::Index i = 0; i < d.nu.size(); ++i) {
      const double x = strain_from_jamming(d.nu[i], nu_c);
      const double scale = d.fabric[i] / (g3 * nu_c);
      const double growth = strain_power(x, beta) / x;  // x^(beta - 1)
      design(i, 0) = scale * growth * (beta + x * slope[i]);
      design(i, 1) = -scale * growth * ((beta + 1) * x + x * x * slope[i]);
    }
    const LinearSolution linear = solve_linear(design, d.bulk);
    const double p0 = linear.coefficients[0];
    return std::pair{VectorXd(Eigen::Vector3d(p0, linear.coefficients[1] / p0, nu_c)), linear.rss};
  };
  if (bulk_jamming && !(d.nu.minCoeff() > *bulk_jamming))
    throw Error(what + ": the probed states reach down to nu = " + format_number(d.nu.minCoeff()) +
                ", not above nu_c = " + format_number(*bulk_jamming) + " of Eq. (B)");
  const VectorXd initial =
      bulk_jamming
          ? linear_start(*bulk_jamming).first
          : best_candidate(linear_grid(0.5, d.nu.minCoeff() * (1 - 1e-6), 200), linear_start);
  const FitProblem problem{what + ": B vs F_v, nu (Eq. (B))",
                           {"p0", "gamma_p", "nu_c"},
                           initial,
                           d.bulk,
                           {},
                           bulk_model};
  std::string equation = beta == 1.0
                             ? std::string("Eq. (B)")
                             : "Eq. (B) for P* ~ x^" + format_number(beta) + " (--scene's law)";
  if (bulk_jamming)
    equation += std::string(", nu_c = ") + format_number(*bulk_jamming) +
                (options.mode == CalibrationMode::paper ? " (the paper's)"
                                                        : " (the compression branch's)") +
                " and g3 = " + format_number(g3) + " held";
  NamedFit fit{column::bulk_modulus,
               equation,
               d.description,
               bulk_jamming ? fit_holding(problem, {"nu_c"}) : fit_nonlinear(problem),
               {}};
  calibration.model.bulk =
      BulkParameters{fit.result["p0"], fit.result["gamma_p"],
                     bulk_jamming ? *bulk_jamming : fit.result["nu_c"], g3, beta};
  calibration.fits.push_back(fit);
}

// F_dev and sigma*_dev of Eqs. (A_1), (A_2), (G) as the fits read them.
struct DeviatoricReading {
  bool along_path = false;
  const VectorXd& fabric;
  const VectorXd& stress;
  std::string text;  // " along the path" or empty, for the fits' descriptions
};

// F_dev and sigma*_dev of Eqs. (A_1), (A_2), (G): in modes paper and ours their components
// along the shear path, the reading of the probes' delta sigma*_dev, where the tables hold the
// tensors; the magnitude Fsgn sqrt(2 J2) otherwise (and in mode free). At small N the
// magnitude carries the preparation's random anisotropy off the path (docs/model.md).
DeviatoricReading deviatoric_reading(const ModuliData& d, const std::string& what,
                                     bool fixed_inputs, Calibration& calibration) {
  const bool path = fixed_inputs && d.path_fabric.size() == d.bulk.size();
  if (fixed_inputs && !path)
    calibration.notes.push_back(
        what + ": the tables hold no fabric and stress tensors (" + column::fabric_xx.name +
        " ..., " + column::stress_xx.name + " ..., " + column::stiffness_scale.name +
        "); a_I, a_II and g_I read the magnitudes F_dev and sigma*_dev instead of the path "
        "components");
  return {path, path ? d.path_fabric : d.deviatoric_fabric,
          path ? d.path_stress : d.deviatoric_stress, path ? " along the path" : ""};
}

// a_I of Eq. (A_1) and a_II of Eq. (A_2) with F_dev as `reading` reads it; along the path, the
// fits with the magnitude beside them, for the table only.
void fit_anisotropy_moduli(const ModuliData& d, const std::string& what,
                           const DeviatoricReading& reading, Calibration& calibration) {
  const auto fit_anisotropy = [&](const Column& name, const std::string& coefficient,
                                  const std::string& equation, const VectorXd& modulus,
                                  bool magnitude) {
    const VectorXd& fabric = magnitude ? d.deviatoric_fabric : reading.fabric;
    const std::string how = magnitude || !reading.along_path
                                ? " with F_dev = Fsgn sqrt(2 J2)"
                                : " with F_dev along the path, dev(F):H0/|H0|";
    NamedFit fit{std::string(name.name) + (magnitude ? kMagnitudeSuffix : ""),
                 equation + how,
                 d.description,
                 fit_proportional(what + ": " + std::string(name.name) + " vs B F_dev" + how +
                                      " (" + equation + ")",
                                  coefficient, VectorXd(d.bulk.array() * fabric.array()), modulus),
                 {}};
    calibration.fits.push_back(fit);
    return fit.result[coefficient];
  };
  ModelParameters& model = calibration.model;
  model.a_I = fit_anisotropy(column::first_anisotropy_modulus, "a_I", "Eq. (A_1)", d.first, false);
  model.a_II =
      fit_anisotropy(column::second_anisotropy_modulus, "a_II", "Eq. (A_2)", d.second, false);
  if (reading.along_path) {
    fit_anisotropy(column::first_anisotropy_modulus, "a_I", "Eq. (A_1)", d.first, true);
    fit_anisotropy(column::second_anisotropy_modulus, "a_II", "Eq. (A_2)", d.second, true);
  }
}

// The parameters of Eqs. (iso_GB) and (G) in the order of ShearModulusParameters; the first
// three are those of Eq. (iso_GB).
const std::vector<std::string> kShearModulusNames{"ratio_max", "fabric_min", "fabric_scale", "g_I"};
const std::vector<std::string> kInitialRatioNames(kShearModulusNames.begin(),
                                                  kShearModulusNames.begin() + 3);

// G/B of Eq. (G) with (G/B)_ini of Eq. (iso_GB) at every row, for the parameters p (in the order
// of kShearModulusNames; g_I = 0 when p holds the first three only).
VectorXd shear_to_bulk_ratios(const VectorXd& p, const VectorXd& fabric,
                              const VectorXd& stress_fabric) {
  const ShearModulusParameters g{p[0], p[1], p[2], p.size() > 3 ? p[3] : 0.0};
  VectorXd out(fabric.size());
  for (Eigen::Index i = 0; i < fabric.size(); ++i)
    out[i] = octahedral_shear_modulus(g, 1.0, fabric[i], stress_fabric[i], 1.0);
  return out;
}

// F_v^min of Eq. (iso_GB), held in modes paper and ours: the jamming fabric with the
// calibration's g3 and nu_c (the paper's in mode paper) and C0, phi_c of the compression branch.
// None where it is fitted.
std::optional<double> held_fabric_min(const std::optional<CompressionRelations>& compression,
                                      const std::optional<double>& bulk_jamming, bool fixed_inputs,
                                      const std::string& what, Calibration& calibration) {
  if (fixed_inputs && compression)
    return jamming_fabric(*compression,
                          bulk_jamming.value_or(compression->jamming_volume_fraction));
  if (fixed_inputs)
    calibration.notes.push_back(what +
                                ": F_v^min of Eq. (iso_GB) fitted, not the jamming fabric: that "
                                "needs the compression branch (--compression)");
  return std::nullopt;
}

// The near-isotropic states that Eq. (iso_GB) is fitted to: |eps_dev| <= initial_strain_limit.
struct InitialStates {
  VectorXd fabric, ratio;  // F_v and G/B
  std::string what;        // names them in errors and fits
};

InitialStates initial_states(const ModuliData& d, const VectorXd& ratio, const std::string& what,
                             const std::optional<double>& fabric_min,
                             const CalibrationOptions& options) {
  std::vector<bool> initial_rows(static_cast<std::size_t>(d.strain.size()));
  for (Eigen::Index i = 0; i < d.strain.size(); ++i)
    initial_rows[static_cast<std::size_t>(i)] =
        std::abs(d.strain[i]) <= options.initial_strain_limit;
  InitialStates states{rows_where(d.fabric, initial_rows), rows_where(ratio, initial_rows), {}};
  states.what = what + ", " + std::to_string(states.fabric.size()) +
                " states with |eps_dev| <= " + format_number(options.initial_strain_limit);
  require_several_volume_fractions(rows_where(d.nu, initial_rows), states.what + ", Eq. (iso_GB)");
  if (fabric_min && !(states.fabric.minCoeff() > *fabric_min))
    throw Error(states.what + ": F_v reaches down to " + format_number(states.fabric.minCoeff()) +
                ", not above the jamming fabric F_v^min = " + format_number(*fabric_min));
  return states;
}

// The start of the Eq. (iso_GB) fit: the best F_v^min (held, or on a grid below the states) and
// F_v^alpha on a grid, (G/B)_max linear there.
VectorXd initial_ratio_start(const InitialStates& states, const std::optional<double>& fabric_min) {
  std::vector<std::pair<double, double>> candidates;
  const std::vector<double> lows =
      fabric_min ? std::vector<double>{*fabric_min}
                 : linear_grid(states.fabric.minCoeff() - 5.0, states.fabric.minCoeff() - 1e-3, 40);
  for (double low : lows)
    for (double scale : log_grid(0.05, 50.0, 40)) candidates.emplace_back(low, scale);
  return best_candidate(candidates, [&](const std::pair<double, double>& c) {
    Eigen::MatrixXd design(states.fabric.size(), 1);
    design.col(0) = 1.0 - (-(states.fabric.array() - c.first) / c.second).exp();
    const LinearSolution linear = solve_linear(design, states.ratio);
    return std::pair{VectorXd(Eigen::Vector3d(linear.coefficients[0], c.first, c.second)),
                     linear.rss};
  });
}

// Eq. (G) with (G/B)_ini of Eq. (iso_GB) over all states from `start`, the parameters `held` kept
// there: the calibration's shear modulus. `problem` names the data in errors.
void fit_shear_modulus_jointly(const ModuliData& d, const std::string& problem,
                               const std::string& equation, const VectorXd& start,
                               const VectorXd& ratio, const VectorXd& product,
                               const std::set<std::string>& held, Calibration& calibration) {
  NamedFit fit{
      column::octahedral_shear_modulus,
      equation,
      d.description,
      fit_holding({problem,
                   kShearModulusNames,
                   start,
                   ratio,
                   {},
                   [&](const VectorXd& p) { return shear_to_bulk_ratios(p, d.fabric, product); }},
                  held),
      {}};
  const VectorXd p = full_values(kShearModulusNames, start, fit.result);
  calibration.model.shear_modulus = ShearModulusParameters{p[0], p[1], p[2], p[3]};
  calibration.fits.push_back(fit);
}

// The paper fits Eq. (iso_GB) to the near-isotropic states, then g_I of
// Eq. (G) with (G/B)_ini fixed (Fig. shear_all c, d). Those two steps start a
// joint fit of Eq. (G) over all states: states with eps_dev <= 0.0065 already
// carry a small sigma*_dev F_dev, which biases the first step otherwise. In modes paper and
// ours F_v^min is the jamming fabric, held: five nearly isotropic states determine the curve
// of Eq. (iso_GB), not its three parameters each.
void fit_shear_modulus(const ModuliData& d, const std::string& what,
                       const DeviatoricReading& reading, const std::optional<double>& fabric_min,
                       const CalibrationOptions& options, Calibration& calibration) {
  const VectorXd ratio = d.shear.array() / d.bulk.array();
  const VectorXd product = reading.stress.array() * reading.fabric.array();
  const InitialStates states = initial_states(d, ratio, what, fabric_min, options);
  const VectorXd initial = initial_ratio_start(states, fabric_min);
  const VectorXd no_product = VectorXd::Zero(states.fabric.size());
  std::set<std::string> held;
  if (fabric_min) held.insert("fabric_min");
  const std::string held_text =
      fabric_min ? "; F_v^min = " + format_number(*fabric_min) + " held (the jamming fabric)" : "";
  FitResult iso;
  try {
    iso = fit_holding(
        {states.what + ": (G/B)_ini vs F_v (Eq. (iso_GB))",
         kInitialRatioNames,
         initial,
         states.ratio,
         {},
         [&](const VectorXd& p) { return shear_to_bulk_ratios(p, states.fabric, no_product); }},
        held);
  } catch (const Error& degenerate) {
    // Few, scattered initial states (small N) need not show the saturation of Eq. (iso_GB):
    // F_v^min and F_v^alpha are then held at the best values of the grid search and only
    // (G/B)_max and g_I are fitted, with a note, instead of no shear modulus at all.
    const double fabric_scale = initial[2];
    calibration.notes.push_back(std::string(degenerate.what()) +
                                "; reduced Eq. (G) fit: F_v^min = " + format_number(initial[1]) +
                                " and F_v^alpha = " + format_number(fabric_scale) +
                                " held at the grid-search values, only (G/B)_max and g_I fitted");
    VectorXd start(4);
    start << initial, 0.0;
    fit_shear_modulus_jointly(
        d, what + ": G/B vs sigma*_dev F_dev" + reading.text + ", F_v^min and F_v^alpha held",
        "Eq. (G) with (G/B)_ini from Eq. (iso_GB); F_v^min, F_v^alpha held (see notes)", start,
        ratio, product, {"fabric_min", "fabric_scale"}, calibration);
    return;
  }
  const VectorXd iso_full = full_values(kInitialRatioNames, initial, iso);
  const VectorXd reduction =
      shear_to_bulk_ratios(iso_full, d.fabric, VectorXd::Zero(d.fabric.size())) - ratio;
  const FitResult g_I =
      fit_proportional(what + ": (G/B)_ini - G/B vs sigma*_dev F_dev" + reading.text + " (Eq. (G))",
                       "g_I", product, reduction);
  VectorXd start(4);
  start << iso_full, g_I.value;
  fit_shear_modulus_jointly(
      d, what + ": G/B vs F_v and sigma*_dev F_dev" + reading.text + " (Eqs. (iso_GB), (G))",
      "Eq. (G) with (G/B)_ini from Eq. (iso_GB)" + held_text, start, ratio, product, held,
      calibration);
}

void fit_moduli(const std::vector<SourcedSeries>& tables,
                const std::optional<CompressionRelations>& compression,
                const CalibrationOptions& options, Calibration& calibration) {
  const ModuliData d = read_moduli(tables);
  const std::string what = "moduli tables (" + d.description + ")";
  const bool fixed_inputs = options.mode != CalibrationMode::free;
  // nu_c of Eq. (B): the paper's (footnote 5: "We use a similar nu_c = 0.658 here"), ours (the
  // compression branch's), or fitted.
  std::optional<double> bulk_jamming;
  if (compression && options.mode == CalibrationMode::paper)
    bulk_jamming = paper_value("nu_c").value;
  else if (compression && options.mode == CalibrationMode::ours)
    bulk_jamming = compression->jamming_volume_fraction;

  if (compression)
    fit_bulk_modulus(d, what, *compression, bulk_jamming, options, calibration);
  else
    calibration.notes.push_back(
        std::string(column::bulk_modulus.name) +
        " (Eq. (B)) not fitted: it needs d ln F_v / d(-eps_v) from the compression branch "
        "(--compression)");
  const DeviatoricReading reading = deviatoric_reading(d, what, fixed_inputs, calibration);
  fit_anisotropy_moduli(d, what, reading, calibration);
  const std::optional<double> fabric_min =
      held_fabric_min(compression, bulk_jamming, fixed_inputs, what, calibration);
  fit_shear_modulus(d, what, reading, fabric_min, options, calibration);
}

FitResult fit_growth(const VectorXd& strain, const VectorXd& values, const std::string& what,
                     const std::vector<std::string>& names) {
  const auto model = [&](const VectorXd& p) {
    VectorXd out(strain.size());
    for (Eigen::Index i = 0; i < strain.size(); ++i)
      out[i] = saturating_growth({p[0], p[1], p[2]}, strain[i]);
    return out;
  };
  const VectorXd initial = best_candidate(log_grid(0.1, 1e4, 60), [&](double rate) {
    Eigen::MatrixXd design(strain.size(), 2);
    design.col(1) = (-rate * strain.array()).exp();
    design.col(0) = 1.0 - design.col(1).array();
    const LinearSolution linear = solve_linear(design, values);
    return std::pair{
        VectorXd(Eigen::Vector3d(linear.coefficients[0], linear.coefficients[1], rate)),
        linear.rss};
  });
  return fit_nonlinear({what, names, initial, values, {}, model});
}

// One monotonic shear series, checked: strictly increasing eps_dev, one volume fraction.
struct ShearCurve {
  std::string source;
  double volume_fraction = 0;
  VectorXd strain, ratio, fabric;
};

ShearCurve read_shear(const SourcedSeries& s) {
  const auto strain = checked_column(s, column::deviatoric_strain);
  const auto nu = checked_column(s, column::volume_fraction);
  const auto ratio = checked_column(s, column::stress_ratio);
  const auto fabric = checked_column(s, column::deviatoric_fabric);
  for (std::size_t i = 1; i < strain.size(); ++i)
    if (!(strain[i] > strain[i - 1]))
      throw Error(s.source + ": column '" + column::deviatoric_strain.name +
                  "' must increase strictly along a monotonic shear series, but row " +
                  std::to_string(i) + " has " + format_number(strain[i]) + " after " +
                  format_number(strain[i - 1]));
  const auto [low, high] = std::minmax_element(nu.begin(), nu.end());
  if (nu.empty() || *high - *low > 1e-6 * *high)
    throw Error(s.source + ": column '" + column::volume_fraction.name + "' varies from " +
                format_number(*low) + " to " + format_number(*high) +
                "; expected one isochoric shear series");
  return {s.source, nu.front(), as_vector(strain), as_vector(ratio), as_vector(fabric)};
}

// y(x) at x_at by linear interpolation; x strictly increasing and x_at within its range.
double interpolate(const VectorXd& x, const VectorXd& y, double x_at) {
  const auto* upper = std::lower_bound(x.data(), x.data() + x.size(), x_at);
  const Eigen::Index j = std::clamp<Eigen::Index>(upper - x.data(), 1, x.size() - 1);
  const double t = (x_at - x[j - 1]) / (x[j] - x[j - 1]);
  return y[j - 1] + t * (y[j] - y[j - 1]);
}

// The realizations' series at one volume fraction as one curve: their mean at the strains of
// the first that every series reaches (the others interpolated linearly). Averaging before the
// fit, not the fits after, keeps one realization's noisy rise from setting its own rate.
ShearCurve mean_curve(const std::vector<ShearCurve>& curves) {
  if (curves.size() == 1) return curves.front();
  double reach = std::numeric_limits<double>::infinity();
  for (const auto& c : curves) reach = std::min(reach, c.strain[c.strain.size() - 1]);
  ShearCurve mean{curves.front().source, curves.front().volume_fraction, {}, {}, {}};
  for (std::size_t k = 1; k < curves.size(); ++k) mean.source += ", " + curves[k].source;
  std::vector<double> strain, ratio, fabric;
  for (Eigen::Index i = 0; i < curves.front().strain.size(); ++i) {
    const double e = curves.front().strain[i];
    bool inside = true;
    for (const auto& c : curves) inside = inside && e >= c.strain[0] && e <= reach;
    if (!inside) continue;
    double r = 0, f = 0;
    for (const auto& c : curves) {
      r += interpolate(c.strain, c.ratio, e);
      f += interpolate(c.strain, c.fabric, e);
    }
    strain.push_back(e);
    ratio.push_back(r / double(curves.size()));
    fabric.push_back(f / double(curves.size()));
  }
  mean.strain = as_vector(strain);
  mean.ratio = as_vector(ratio);
  mean.fabric = as_vector(fabric);
  return mean;
}

CurveShape curve_shape(const ShearCurve& c, const VectorXd& values, double plateau_from,
                       const std::string& what) {
  CurveShape shape;
  Eigen::Index peak = 0;
  shape.peak = values.maxCoeff(&peak);
  shape.peak_strain = c.strain[peak];
  std::vector<double> plateau;
  for (Eigen::Index i = 0; i < c.strain.size(); ++i)
    if (c.strain[i] >= plateau_from) plateau.push_back(values[i]);
  if (plateau.size() < 2)
    throw Error(c.source + ": " + std::to_string(plateau.size()) + " rows of " + what +
                " at eps_dev >= " + format_number(plateau_from) +
                " (the plateau), at least 2 needed; the series ends at eps_dev = " +
                format_number(c.strain[c.strain.size() - 1]));
  const VectorXd p = Eigen::Map<const VectorXd>(plateau.data(), Eigen::Index(plateau.size()));
  shape.plateau = p.mean();
  shape.plateau_standard_error = std::sqrt((p.array() - shape.plateau).square().sum() /
                                           double(p.size() - 1) / double(p.size()));
  return shape;
}

// The shear series as the fits take them: in mode free each series alone, otherwise the series
// of one volume fraction (within 5e-4, the realizations) together.
std::vector<std::vector<ShearCurve>> shear_groups(const std::vector<SourcedSeries>& series,
                                                  bool over_the_rise) {
  std::vector<std::vector<ShearCurve>> groups;
  for (const auto& s : series) {
    ShearCurve curve = read_shear(s);
    auto same = std::find_if(groups.begin(), groups.end(), [&](const auto& group) {
      return over_the_rise &&
             std::abs(group.front().volume_fraction - curve.volume_fraction) <= 5e-4;
    });
    if (same == groups.end())
      groups.push_back({std::move(curve)});
    else
      same->push_back(std::move(curve));
  }
  return groups;
}

// s_dev^max, F_dev^max and beta_F of one group's mean curve, with its shape beside them in
// modes paper and ours.
void fit_shear_group(const std::vector<ShearCurve>& group, const CalibrationOptions& options,
                     Calibration& calibration) {
  const bool over_the_rise = options.mode != CalibrationMode::free;
  const ShearCurve all = mean_curve(group);
  std::vector<Eigen::Index> rise, whole;
  for (Eigen::Index i = 0; i < all.strain.size(); ++i) {
    whole.push_back(i);
    if (all.strain[i] <= options.rise_strain_limit) rise.push_back(i);
  }
  const std::string source =
      all.source +
      (group.size() > 1 ? " (mean of " + std::to_string(group.size()) + " series)" : std::string());
  // Over the rise, then, where the rise does not determine the saturation, over the whole series:
  // a curve that has not bent within the window (rate x window < 2, less than 86 % of the way
  // to saturation; at N = 1000 a noisy rise can be nearly straight) or a fit that does not
  // converge leaves the saturation and the rate unidentified, and extrapolates them anywhere.
  const auto fit_evolution = [&](const std::string& name, const std::string& quantity,
                                 const VectorXd& values,
                                 const std::vector<std::string>& parameters) {
    const std::string equation = quantity + " = " + quantity + "^max - (" + quantity + "^max - " +
                                 quantity + "^0) exp(-" + parameters[2] + " eps_dev)";
    const auto over = [&](const std::vector<Eigen::Index>& rows, const std::string& window) {
      return NamedFit{name, equation + window,
                      source + ", " + std::to_string(rows.size()) + " of " +
                          std::to_string(all.strain.size()) + " rows" + window,
                      fit_growth(all.strain(rows), values(rows),
                                 all.source + ": " + quantity + " vs eps_dev" + window, parameters),
                      all.volume_fraction};
    };
    if (!over_the_rise) return over(whole, "");
    NamedFit fit =
        over(rise, " (the rise, eps_dev <= " + format_number(options.rise_strain_limit) + ")");
    const double bend = fit.result.value[2] * options.rise_strain_limit;
    if (fit.result.flag == FitFlag::not_converged || !(bend >= 2.0)) {
      calibration.notes.push_back(
          source + ": " + quantity + " over the rise eps_dev <= " +
          format_number(options.rise_strain_limit) + " does not determine its saturation (" +
          parameters[2] + " x window = " + format_number(bend) + ", flag " +
          to_string(fit.result.flag) + "); fitted over the whole series instead");
      fit = over(whole, " (the whole series: the rise did not bend, see notes)");
    }
    return fit;
  };
  const NamedFit stress = fit_evolution("stress_ratio_evolution", "s_dev", all.ratio,
                                        {"s_dev_max", "s_dev_initial", "beta_s"});
  const NamedFit structure = fit_evolution("deviatoric_fabric_evolution", "F_dev", all.fabric,
                                           {"F_dev_max", "F_dev_initial", "beta_F"});
  const ShearEvolution evolution{all.volume_fraction, stress.result["s_dev_max"],
                                 structure.result["F_dev_max"], structure.result["beta_F"]};
  if (over_the_rise)
    calibration.curves.push_back(
        {all.volume_fraction, group.size(),
         curve_shape(all, all.ratio, options.plateau_strain_from, "s_dev"),
         curve_shape(all, all.fabric, options.plateau_strain_from, "F_dev")});
  calibration.model.evolution.push_back(evolution);
  calibration.fits.push_back(stress);
  calibration.fits.push_back(structure);
}

// q = q_c exp(-b (nu/nu_c - 1)) of one member of the per-series values, y = nu/nu_c - 1: started
// from the straight line ln q = ln q_c - b y where every q > 0.
VolumeFractionDecay fit_decay(const std::string& name, double ShearEvolution::*member,
                              const VectorXd& y, double nu_c, Calibration& calibration) {
  const std::vector<ShearEvolution>& evolution = calibration.model.evolution;
  VectorXd values(y.size());
  for (std::size_t i = 0; i < evolution.size(); ++i)
    values[static_cast<Eigen::Index>(i)] = evolution[i].*member;
  const auto decay_model = [&](const VectorXd& p) {
    return VectorXd(p[0] * (-p[1] * y.array()).exp());
  };
  Eigen::Vector2d initial(values.mean(), 0.0);
  if ((values.array() > 0).all()) {
    Eigen::MatrixXd design(y.size(), 2);
    design.col(0).setOnes();
    design.col(1) = -y;
    const LinearSolution linear = solve_linear(design, VectorXd(values.array().log()));
    initial = Eigen::Vector2d(std::exp(linear.coefficients[0]), linear.coefficients[1]);
  }
  NamedFit fit{name + "_vs_volume_fraction",
               "q = q_c exp(-b (nu/nu_c - 1))",
               "per-series fits above, nu_c = " + format_number(nu_c),
               fit_nonlinear({name + " vs nu",
                              {name + "_at_jamming", name + "_decay"},
                              initial,
                              values,
                              {},
                              decay_model}),
               {}};
  calibration.fits.push_back(fit);
  return VolumeFractionDecay{fit.result.value[0], fit.result.value[1], nu_c};
}

// The nu-dependence of s_dev^max, F_dev^max, beta_F over the per-series values, where there are
// enough of them and nu_c is known (from Eq. (B), else the compression branch); a note otherwise.
void fit_evolution_vs_volume_fraction(const CalibrationOptions& options, Calibration& calibration) {
  ModelParameters& model = calibration.model;
  if (model.evolution.size() < options.min_series_for_volume_fraction_fit) {
    calibration.notes.push_back(
        "s_dev^max, F_dev^max, beta_F vs nu not fitted: " + std::to_string(model.evolution.size()) +
        " shear series, at least " + std::to_string(options.min_series_for_volume_fraction_fit) +
        " needed; predict uses the per-series values");
    return;
  }
  std::optional<double> nu_c;
  if (model.bulk)
    nu_c = model.bulk->jamming_volume_fraction;
  else if (model.compression)
    nu_c = model.compression->jamming_volume_fraction;
  if (!nu_c) {
    calibration.notes.push_back(
        "s_dev^max, F_dev^max, beta_F vs nu not fitted: nu_c unknown (needs --compression)");
    return;
  }
  VectorXd nu(static_cast<Eigen::Index>(model.evolution.size()));
  for (std::size_t i = 0; i < model.evolution.size(); ++i)
    nu[static_cast<Eigen::Index>(i)] = model.evolution[i].volume_fraction;
  require_several_volume_fractions(nu, "shear series, s_dev^max, F_dev^max, beta_F vs nu");
  const VectorXd y = nu.array() / *nu_c - 1.0;
  model.stress_ratio_max_vs_nu =
      fit_decay("s_dev_max", &ShearEvolution::stress_ratio_max, y, *nu_c, calibration);
  model.fabric_max_vs_nu =
      fit_decay("F_dev_max", &ShearEvolution::deviatoric_fabric_max, y, *nu_c, calibration);
  model.fabric_rate_vs_nu =
      fit_decay("beta_F", &ShearEvolution::fabric_rate, y, *nu_c, calibration);
}

void fit_shear(const std::vector<SourcedSeries>& series, const CalibrationOptions& options,
               Calibration& calibration) {
  const auto groups = shear_groups(series, options.mode != CalibrationMode::free);
  for (const auto& group : groups) fit_shear_group(group, options, calibration);
  if (!groups.empty()) fit_evolution_vs_volume_fraction(options, calibration);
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
