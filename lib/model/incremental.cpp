#include "model/incremental.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "core/types.hpp"

namespace anisogran::model {

namespace {

// The integrated variables: P*, sigma*_dev, F_dev, ln nu, ln F_v.
using Vector = Eigen::Matrix<double, 5, 1>;

Vector to_vector(const ModelState& s) {
  Vector y;
  y << s.scaled_pressure, s.scaled_deviatoric_stress, s.deviatoric_fabric,
      std::log(s.volume_fraction), std::log(s.isotropic_fabric);
  return y;
}

ModelState to_state(const Vector& y) { return {y[0], y[1], y[2], std::exp(y[4]), std::exp(y[3])}; }

void require_valid(const ModelState& s, const std::string& where) {
  const auto fail = [&](const std::string& what, double value, const std::string& expected) {
    throw Error(where + ": " + what + " = " + format_number(value) + ", expected " + expected);
  };
  if (!std::isfinite(s.scaled_pressure) || s.scaled_pressure <= 0)
    fail("scaled pressure P*", s.scaled_pressure, "> 0 (a jammed state)");
  if (!std::isfinite(s.scaled_deviatoric_stress))
    fail("scaled deviatoric stress", s.scaled_deviatoric_stress, "a finite number");
  if (!std::isfinite(s.deviatoric_fabric)) fail("deviatoric fabric", s.deviatoric_fabric, "finite");
  if (!std::isfinite(s.isotropic_fabric) || s.isotropic_fabric <= 0)
    fail("isotropic fabric F_v", s.isotropic_fabric, "> 0");
  if (!std::isfinite(s.volume_fraction) || s.volume_fraction <= 0 || s.volume_fraction >= 1)
    fail("volume fraction", s.volume_fraction, "in (0, 1)");
}

}  // namespace

IncrementalParameters incremental_parameters(const ModelParameters& model, double volume_fraction) {
  std::string missing;
  const auto need = [&](bool present, const std::string& what) {
    if (!present) missing += (missing.empty() ? "" : ", ") + what;
  };
  need(model.compression.has_value(), "compression relations (C*, phi_r: --compression)");
  need(model.bulk.has_value(), "bulk modulus Eq. (B)");
  need(model.a_I.has_value(), "a_I Eq. (A_1)");
  need(model.a_II.has_value(), "a_II Eq. (A_2)");
  need(model.shear_modulus.has_value(), "Eq. (iso_GB) and g_I Eq. (G)");
  if (!missing.empty())
    throw Error("the parameters lack what the incremental model needs: " + missing +
                " (fit them with compression, moduli and shear data)");
  return {*model.compression, *model.bulk,          *model.a_I,
          *model.a_II,        *model.shear_modulus, evolution_at(model, volume_fraction)};
}

Moduli moduli_at(const IncrementalParameters& p, const ModelState& s) {
  Moduli m;
  m.bulk = bulk_modulus(p.bulk, s.isotropic_fabric, s.volume_fraction,
                        isotropic_fabric_log_slope(p.compression, s.volume_fraction));
  m.first_anisotropy = anisotropy_modulus(p.a_I, m.bulk, s.deviatoric_fabric);
  m.second_anisotropy = anisotropy_modulus(p.a_II, m.bulk, s.deviatoric_fabric);
  m.octahedral_shear = octahedral_shear_modulus(p.shear_modulus, m.bulk, s.isotropic_fabric,
                                                s.scaled_deviatoric_stress, s.deviatoric_fabric);
  return m;
}

std::vector<PathSegment> parse_path(const std::string& text) {
  std::vector<PathSegment> path;
  std::stringstream pieces(text);
  std::string piece;
  const auto fail = [&](const std::string& why) {
    throw Error("--path '" + text + "': segment '" + piece + "' " + why +
                " (expected comma-separated dev:AMOUNT or vol:AMOUNT, e.g. dev:+0.4,dev:-0.8)");
  };
  while (std::getline(pieces, piece, ',')) {
    const auto colon = piece.find(':');
    if (colon == std::string::npos) fail("has no ':'");
    const std::string kind = piece.substr(0, colon);
    const std::string amount = piece.substr(colon + 1);
    PathSegment segment;
    if (kind == "dev")
      segment.kind = PathSegment::Kind::deviatoric;
    else if (kind == "vol")
      segment.kind = PathSegment::Kind::volumetric;
    else
      fail("has kind '" + kind + "'");
    char* end = nullptr;
    segment.strain = std::strtod(amount.c_str(), &end);
    if (amount.empty() || end != amount.c_str() + amount.size() || !std::isfinite(segment.strain))
      fail("has amount '" + amount + "', not a number");
    if (segment.strain == 0) fail("has a zero amount");
    path.push_back(segment);
  }
  if (path.empty() || (!text.empty() && text.back() == ','))
    throw Error("--path '" + text + "': no segments (expected e.g. dev:+0.4,dev:-0.8,dev:+0.4)");
  return path;
}

IncrementalModel::IncrementalModel(IncrementalParameters parameters, IntegrationOptions options)
    : parameters_(parameters), options_(options) {
  const auto positive = [](double value, const std::string& name) {
    if (!(value > 0) || !std::isfinite(value))
      throw Error(name + " = " + format_number(value) + ", expected a positive number");
  };
  positive(parameters_.evolution.stress_ratio_max, "s_dev^max");
  positive(parameters_.evolution.deviatoric_fabric_max, "F_dev^max");
  positive(parameters_.evolution.fabric_rate, "beta_F");
  positive(options_.steps_per_unit_strain, "steps per unit strain");
  positive(options_.isotropy_floor, "isotropy floor");
  if (!(options_.tolerance >= 0)) throw Error("tolerance must be >= 0");
}

double IncrementalModel::raw_stress_isotropy(const ModelState& s) const {
  // Read with the sign of the current direction: loading towards -s_dev^max
  // (negative shear) saturates where s_dev = -s_dev^max (docs/model.md).
  const double stress_ratio = s.scaled_deviatoric_stress / s.scaled_pressure;
  return 1.0 - direction_ * stress_ratio / parameters_.evolution.stress_ratio_max;
}

double IncrementalModel::raw_fabric_isotropy(const ModelState& s) const {
  return 1.0 - direction_ * s.deviatoric_fabric / parameters_.evolution.deviatoric_fabric_max;
}

void IncrementalModel::set_direction(const ModelState& state, int direction) {
  if (direction != 1 && direction != -1)
    throw Error("deviatoric direction " + std::to_string(direction) + ", expected +1 or -1");
  if (direction == direction_) return;
  direction_ = direction;
  stress_reference_ = std::max(raw_stress_isotropy(state), options_.isotropy_floor);
  fabric_reference_ = std::max(raw_fabric_isotropy(state), options_.isotropy_floor);
}

double IncrementalModel::stress_isotropy(const ModelState& s) const {
  return raw_stress_isotropy(s) / stress_reference_;
}

double IncrementalModel::fabric_isotropy(const ModelState& s) const {
  return raw_fabric_isotropy(s) / fabric_reference_;
}

Eigen::Matrix2d IncrementalModel::tangent_stiffness(const ModelState& s) const {
  const Moduli m = moduli_at(parameters_, s);
  const double isotropy = direction_ == 0 ? 1.0 : stress_isotropy(s);
  Eigen::Matrix2d k;
  // Eq. (delevolutionprop), stress rows; A_1 and A_2 kept apart (Eq. (eqnarray:hypo)).
  k << m.bulk, m.first_anisotropy * isotropy, m.second_anisotropy, m.octahedral_shear * isotropy;
  return k;
}

double lowest_volume_fraction(const IncrementalParameters& p) {
  return std::max(p.compression.jamming_volume_fraction, p.bulk.jamming_volume_fraction);
}

std::string describe(const PathSegment& segment) {
  return std::string(segment.kind == PathSegment::Kind::deviatoric ? "dev:" : "vol:") +
         (segment.strain > 0 ? "+" : "") + format_number(segment.strain);
}

namespace {

// The volume fractions where the model has moduli, above the larger nu_c, as errors name them.
struct JammedRange {
  double lowest_volume_fraction = 0;
  std::string text;  // "the fitted nu_c = ... (compression branch ..., Eq. (B) ...)"

  // Whether the integrated variables y lie inside: nu above the range's bottom and P* > 0.
  bool holds(const Vector& y) const { return std::exp(y[3]) > lowest_volume_fraction && y[0] > 0; }
};

JammedRange jammed_range(const IncrementalParameters& p) {
  const double lowest_nu = lowest_volume_fraction(p);
  return {lowest_nu, "the fitted nu_c = " + format_number(lowest_nu) + " (compression branch " +
                         format_number(p.compression.jamming_volume_fraction) + ", Eq. (B) " +
                         format_number(p.bulk.jamming_volume_fraction) + ")"};
}

// Every segment's output points are counted before any work, so an absurd amount is refused
// at once instead of overflowing the step count.
void require_output_points_within_limit(const std::vector<PathSegment>& path,
                                        const IntegrationOptions& options) {
  for (std::size_t k = 0; k < path.size(); ++k) {
    const double points = std::ceil(std::abs(path[k].strain) * options.steps_per_unit_strain);
    if (!(points <= options.max_output_points))
      throw Error("--path segment " + std::to_string(k + 1) + " '" + describe(path[k]) +
                  "' needs " + format_number(points) +
                  " output points at --steps-per-unit-strain " +
                  format_number(options.steps_per_unit_strain) + ", more than the limit " +
                  format_number(options.max_output_points) +
                  " (expected a smaller amount or fewer steps per unit strain)");
  }
}

// The Heun-Euler estimate of a step's local error: the largest over the variables, relative to
// the tolerance and to max(|y|, scale); the step is accepted at relative <= 1.
struct LocalError {
  double relative = 0;
  bool finite = true;  // no variable's estimate is NaN or infinite
};

// Heun's method along a path with the error control of IntegrationOptions::tolerance: the
// integrated variables, the step that the control tries next, and the count of steps against
// IntegrationOptions::max_steps.
class HeunIntegration {
 public:
  HeunIntegration(const IncrementalModel& model, JammedRange range, const ModelState& initial)
      : model_(model), options_(model.options()), range_(std::move(range)), y_(to_vector(initial)) {
    const ShearEvolution& evolution = model.parameters().evolution;
    scale_ << std::abs(initial.scaled_pressure),
        std::abs(initial.scaled_pressure) * evolution.stress_ratio_max,
        evolution.deviatoric_fabric_max, 1.0, 1.0;
  }

  ModelState state() const { return to_state(y_); }

  // Each segment's first step is its output step.
  void start_segment(double output_step) { step_ = output_step; }

  // Advances the state by output_step of the segment's strain magnitude (sign: its direction)
  // in as many steps as the error control needs; `where` names the position in errors.
  void advance(const PathSegment& segment, int sign, double output_step, const std::string& where) {
    double done = 0;
    while (done < output_step) {
      if (++heun_steps_ > options_.max_steps)
        throw Error(where + ": more than " + std::to_string(options_.max_steps) +
                    " integration steps in all (expected a shorter path, fewer "
                    "--steps-per-unit-strain or a looser --tolerance)");
      const double h = std::min(step_, output_step - done);
      const bool smallest_step = !(h > 1e-12 * output_step);
      // Heun (explicit trapezoidal rule, order 2); its difference to the
      // Euler predictor estimates the local error.
      const Vector k1 = rate(y_, segment, sign);
      const Vector predictor = y_ + h * k1;
      // A volumetric leg that would carry the predictor out of the jammed range: the step is
      // shortened (the rates have no value there); if the state itself is at the edge, the
      // segment unjams it.
      if (!range_.holds(predictor)) {
        if (smallest_step) fail_unjamming(where);
        step_ = 0.5 * h;
        continue;
      }
      const Vector k2 = rate(predictor, segment, sign);
      const Vector next = y_ + 0.5 * h * (k1 + k2);
      const LocalError error = local_error(h, k1, k2);
      const bool next_outside = !range_.holds(next);
      if (!next.allFinite() || !error.finite || !(error.relative <= 1.0) || next_outside) {
        if (next_outside && smallest_step) fail_unjamming(where);
        if (smallest_step || options_.tolerance == 0)
          throw Error(where +
                      ": the step cannot be made small enough for a finite, accurate "
                      "state (step " +
                      format_number(h) + ")");
        step_ = h * (error.finite && std::isfinite(error.relative) && error.relative > 0
                         ? std::max(0.1, 0.9 / std::sqrt(error.relative))
                         : 0.1);
        continue;
      }
      y_ = next;
      done += h;
      if (options_.tolerance > 0 && h == step_)
        step_ = h * std::min(2.0, error.relative > 0 ? 0.9 / std::sqrt(error.relative) : 2.0);
      require_valid(to_state(y_), where);
    }
  }

 private:
  // Rates with respect to the magnitude of the strain along a segment.
  Vector rate(const Vector& y, const PathSegment& segment, int sign) const {
    const IncrementalParameters& p = model_.parameters();
    const ModelState s = to_state(y);
    const Eigen::Matrix2d k = model_.tangent_stiffness(s);
    Vector dy = Vector::Zero();
    if (segment.kind == PathSegment::Kind::deviatoric) {
      dy[0] = k(0, 1) * sign;
      dy[1] = k(1, 1) * sign;
      // Eq. (delevolutionprop), fabric row: delta F_dev = beta_F F_dev^max S_F delta eps_dev,
      // S_F signed with the direction (docs/model.md).
      dy[2] = p.evolution.fabric_rate * p.evolution.deviatoric_fabric_max *
              model_.fabric_isotropy(s) * sign;
    } else {
      dy[0] = k(0, 0) * sign;
      dy[1] = k(1, 0) * sign;
      dy[3] = sign;  // d ln nu = 3 d eps_v (true strain)
      dy[4] = isotropic_fabric_log_slope(p.compression, s.volume_fraction) * sign;  // Eq. (Fveqn)
    }
    return dy;
  }

  LocalError local_error(double h, const Vector& k1, const Vector& k2) const {
    LocalError error;
    if (options_.tolerance > 0)
      for (int i = 0; i < 5; ++i) {
        const double e = 0.5 * h * std::abs(k2[i] - k1[i]) /
                         (options_.tolerance * std::max(std::abs(y_[i]), scale_[i]));
        error.finite = error.finite && std::isfinite(e);
        error.relative = std::max(error.relative, e);
      }
    return error;
  }

  [[noreturn]] void fail_unjamming(const std::string& where) const {
    throw Error(where + ": the state unjams (nu = " + format_number(std::exp(y_[3])) +
                ", P* = " + format_number(y_[0]) + " reaching " + range_.text +
                " or P* <= 0); the model describes jammed states only (expected a "
                "smaller amount)");
  }

  const IncrementalModel& model_;
  const IntegrationOptions& options_;
  JammedRange range_;
  Vector y_;
  Vector scale_;  // the typical size of each variable, the error control's floor on |y|
  double step_ = 0;
  long heun_steps_ = 0;
};

}  // namespace

std::vector<PathPoint> integrate_path(IncrementalModel& model, const ModelState& initial,
                                      const std::vector<PathSegment>& path) {
  const IncrementalParameters& p = model.parameters();
  JammedRange range = jammed_range(p);
  // Below jamming C* = C0 + C1 (nu/nu_c - 1)^alpha has no real value: no moduli, no model.
  if (!(initial.volume_fraction > range.lowest_volume_fraction))
    throw Error("initial state: volume fraction nu = " + format_number(initial.volume_fraction) +
                ", expected above " + range.text +
                ": the model describes jammed states only (--volume-fraction or --in)");
  require_valid(initial, "initial state");
  require_output_points_within_limit(path, model.options());

  HeunIntegration integration(model, std::move(range), initial);
  std::vector<PathPoint> points;
  double deviatoric = 0, volumetric = 0;
  const auto record = [&]() {
    const ModelState s = integration.state();
    points.push_back({deviatoric, volumetric, s, moduli_at(p, s)});
  };
  record();
  for (std::size_t k = 0; k < path.size(); ++k) {
    const PathSegment& segment = path[k];
    const std::string name =
        "--path segment " + std::to_string(k + 1) + " '" + describe(segment) + "'";
    const int sign = segment.strain > 0 ? 1 : -1;
    if (segment.kind == PathSegment::Kind::deviatoric)
      model.set_direction(integration.state(), sign);
    const double length = std::abs(segment.strain);
    const auto steps = std::max(
        1L, static_cast<long>(std::ceil(length * model.options().steps_per_unit_strain - 1e-9)));
    const double output_step = length / static_cast<double>(steps);
    integration.start_segment(output_step);
    for (long n = 0; n < steps; ++n) {
      integration.advance(segment, sign, output_step,
                          name + " at eps_dev = " + format_number(deviatoric) +
                              ", 3 eps_v = " + format_number(volumetric));
      const double advanced = output_step * sign;
      if (segment.kind == PathSegment::Kind::deviatoric)
        deviatoric += advanced;
      else
        volumetric += advanced;
      record();
    }
  }
  return points;
}

Series path_series(const std::vector<PathPoint>& points) {
  Series series;
  const Column names[] = {column::deviatoric_strain,
                          column::volumetric_strain,
                          column::volume_fraction,
                          column::scaled_pressure,
                          column::scaled_deviatoric_stress,
                          column::stress_ratio,
                          column::isotropic_fabric,
                          column::deviatoric_fabric,
                          column::bulk_modulus,
                          column::first_anisotropy_modulus,
                          column::second_anisotropy_modulus,
                          column::octahedral_shear_modulus};
  for (const Column& name : names) series.add_column(name);
  for (const PathPoint& point : points) {
    const ModelState& s = point.state;
    series.append_row({point.deviatoric_strain, point.volumetric_strain, s.volume_fraction,
                       s.scaled_pressure, s.scaled_deviatoric_stress,
                       s.scaled_deviatoric_stress / s.scaled_pressure, s.isotropic_fabric,
                       s.deviatoric_fabric, point.moduli.bulk, point.moduli.first_anisotropy,
                       point.moduli.second_anisotropy, point.moduli.octahedral_shear});
  }
  return series;
}

}  // namespace anisogran::model
