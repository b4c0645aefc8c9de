// calibrate()'s fits of the monotonic shear series (shear): s_dev^max, F_dev^max and beta_F of
// each volume fraction's curve, and their dependence on nu.
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/types.hpp"
#include "model/calibration_parts.hpp"

namespace anisogran::model {

namespace {

using Eigen::VectorXd;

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
}  // namespace

void fit_shear(const std::vector<SourcedSeries>& series, const CalibrationOptions& options,
               Calibration& calibration) {
  const auto groups = shear_groups(series, options.mode != CalibrationMode::free);
  for (const auto& group : groups) fit_shear_group(group, options, calibration);
  if (!groups.empty()) fit_evolution_vs_volume_fraction(options, calibration);
}

}  // namespace anisogran::model
