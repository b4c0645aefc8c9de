#include "scene/laws/hertz_tsuji.hpp"

#include <algorithm>
#include <sstream>

#include "core/types.hpp"
#include "scene/scene_reader.hpp"

namespace anisogran {

namespace {

constexpr double kScaledStep = 2e-4;  // RK4 step in tau: tau_c(0) to 1e-9 (tested)
// The collision in scaled units ends by tau ~ 3-10 for e >= 0.05; a longer one is a stuck pair.
constexpr double kLongestScaledCollision = 200.0;
constexpr double kSmallestRestitution = 0.05;

std::string text(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

}  // namespace

HeadOnCollision scaled_hertz_collision(double damping_ratio) {
  if (!(damping_ratio >= 0.0) || !std::isfinite(damping_ratio))
    throw Error("hertz: damping ratio alpha = " + text(damping_ratio) + "; expected >= 0");
  // The overlap may dip below 0 within the last step's stages; the law acts only in contact.
  const auto acceleration = [damping_ratio](double x, double v) {
    const double root = std::sqrt(std::max(x, 0.0));
    return -root * x - damping_ratio * std::sqrt(root) * v;
  };
  if (const auto collision =
          integrate_head_on_collision(acceleration, kScaledStep, kLongestScaledCollision))
    return *collision;
  throw Error("hertz: damping ratio alpha = " + text(damping_ratio) +
              ": the spheres do not separate (the restitution coefficient is ~0)");
}

double tsuji_damping_ratio(double restitution) {
  if (!(restitution >= kSmallestRestitution && restitution <= 1.0))
    throw Error("hertz: restitution coefficient e = " + text(restitution) + "; expected " +
                text(kSmallestRestitution) + " <= e <= 1");
  if (restitution == 1.0) return 0.0;
  // e(alpha) decreases from 1 at alpha = 0; bracket the root, then bisect.
  double low = 0.0, high = 0.25;
  while (scaled_hertz_collision(high).restitution > restitution) {
    low = high;
    high *= 2.0;
  }
  while (high - low > 1e-12 * high) {
    const double middle = 0.5 * (low + high);
    (scaled_hertz_collision(middle).restitution > restitution ? low : high) = middle;
  }
  return 0.5 * (low + high);
}

HertzTsuji::HertzTsuji(double youngs_modulus_, double poisson_ratio_, double restitution_,
                       double impact_speed_)
    : youngs_modulus(youngs_modulus_),
      poisson_ratio(poisson_ratio_),
      restitution(restitution_),
      impact_speed(impact_speed_) {
  if (!(youngs_modulus > 0.0) || !std::isfinite(youngs_modulus))
    throw Error("hertz: Young's modulus E = " + text(youngs_modulus) + " Pa; expected > 0");
  if (!(poisson_ratio > -1.0 && poisson_ratio < 0.5))
    throw Error("hertz: Poisson's ratio nu = " + text(poisson_ratio) + "; expected -1 < nu < 0.5");
  if (!(impact_speed > 0.0) || !std::isfinite(impact_speed))
    throw Error("hertz: impact speed v = " + text(impact_speed) + " m/s; expected > 0");
  // 1/E* = 2 (1 - nu^2) / E for two spheres of the same material.
  hertz_factor_ = 4.0 / 3.0 * youngs_modulus / (2.0 * (1.0 - poisson_ratio * poisson_ratio));
  damping_ratio_ = tsuji_damping_ratio(restitution);
  scaled_duration_ = scaled_hertz_collision(damping_ratio_).duration;
}

std::shared_ptr<const NormalLaw> HertzTsuji::parse(const SceneReader& reader,
                                                   const YAML::Node& normal,
                                                   const std::string& key) {
  reader.expect_mapping(
      normal, key,
      {"law", "youngs_modulus", "poisson_ratio", "restitution_coefficient", "impact_speed"});
  const double e_modulus = reader.required_number(
      normal, key, "youngs_modulus", "E, Pa", [](double value) { return value > 0.0; }, "E > 0 Pa");
  const double nu = reader.required_number(
      normal, key, "poisson_ratio", "nu", [](double value) { return value > -1.0 && value < 0.5; },
      "-1 < nu < 0.5");
  const double e = reader.required_number(
      normal, key, "restitution_coefficient", "e, sets Tsuji's damping",
      [](double value) { return value >= kSmallestRestitution && value <= 1.0; }, "0.05 <= e <= 1");
  const double speed = reader.required_number(
      normal, key, "impact_speed", "v, m/s: the collision speed whose t_c sets the time step",
      [](double value) { return value > 0.0; }, "v > 0 m/s");
  return std::make_shared<HertzTsuji>(e_modulus, nu, e, speed);
}

double HertzTsuji::contact_duration_at(const ContactPair& pair, double speed) const {
  const double mass = pair.reduced_mass(), radius = pair.effective_radius();
  if (!(mass > 0.0) || !std::isfinite(mass) || !(radius > 0.0) || !std::isfinite(radius) ||
      !(speed > 0.0) || !std::isfinite(speed))
    throw Error("contact duration: reduced mass " + text(mass) + " kg, effective radius " +
                text(radius) + " m, impact speed " + text(speed) +
                " m/s; expected finite values > 0");
  const double k_n = hertz_factor_ * std::sqrt(radius);  // N/m^(3/2)
  return scaled_duration_ * std::pow(mass / k_n, 0.4) * std::pow(speed, -0.2);
}

double HertzTsuji::stiffness_scale(double /*mean_radius*/) const { return effective_modulus(); }

namespace {

// LAMMPS' tsuji damping turns its restitution argument e_L into alpha by the polynomial fit of
// Tsuji's curve below, but multiplies alpha by sqrt(m' k_n) (our convention), where the fit's
// values are ours / sqrt(2): given e_L = e itself, LAMMPS' collision would rebound with 0.928
// instead of 0.9 (measured). So the argument is the e_L whose fitted alpha is the law's alpha
// (bisection; the fit decreases from 1.2728 at e_L = 0 to 0 at 1), which LAMMPS then turns back
// into that alpha, to the fit's 0.3 %.
double lammps_tsuji_argument(const HertzTsuji& law) {
  const auto fit = [](double e) {
    return 1.2728 - 4.2783 * e + 11.087 * e * e - 22.348 * std::pow(e, 3) +
           27.467 * std::pow(e, 4) - 18.022 * std::pow(e, 5) + 4.8218 * std::pow(e, 6);
  };
  const double alpha = law.damping_ratio();
  if (alpha == 0.0) return 1.0;
  if (alpha > fit(0.0))
    throw Error("LAMMPS commands: hertz e = " + exact_number(law.restitution) + " (alpha = " +
                exact_number(alpha) + ") is beyond LAMMPS' tsuji damping (alpha <= 1.2728)");
  double low = 0.0, high = 1.0;
  for (int iteration = 0; iteration < 60; ++iteration) {
    const double middle = 0.5 * (low + high);
    (fit(middle) > alpha ? low : high) = middle;
  }
  return 0.5 * (low + high);
}

}  // namespace

// hertz/material takes E, e and nu of one material (E* = E / (2 (1 - nu^2))) and computes
// k_n delta^(3/2) with k_n = (4/3) E* sqrt(R'), as the law does; tsuji's prefactor depends on
// the pair, so there is no constant velocity damping.
LammpsNormalModel HertzTsuji::lammps_model() const {
  return {"hertz/material " + exact_number(youngs_modulus) + " " +
              exact_number(lammps_tsuji_argument(*this)) + " " + exact_number(poisson_ratio),
          "tsuji", std::nullopt};
}

}  // namespace anisogran
