// calibrate()'s fits of the moduli tables (probe): Eq. (B) for B, Eqs. (A_1), (A_2) for A_1, A_2,
// Eqs. (iso_GB), (G) for Goct, with the compression branch's relations where they are known.
#include <algorithm>
#include <array>
#include <cmath>
#include <set>

#include "core/types.hpp"
#include "measures/invariants.hpp"
#include "model/calibration_parts.hpp"
#include "model/paper_values.hpp"

namespace anisogran::model {

namespace {

using Eigen::VectorXd;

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

}  // namespace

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

}  // namespace anisogran::model
