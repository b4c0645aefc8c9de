#include "scene/laws/linear_spring_dashpot_coulomb.hpp"

#include <numbers>

#include "core/types.hpp"
#include "scene/scene_reader.hpp"

namespace anisogran {

LinearSpringDashpotCoulomb::LinearSpringDashpotCoulomb(double stiffness_, double damping_,
                                                       double friction_coefficient_)
    : stiffness(stiffness_), damping(damping_), coefficient(friction_coefficient_) {
  if (!(stiffness > 0.0) || !std::isfinite(stiffness))
    throw Error(std::string(kName) + ": stiffness k_t = " + std::to_string(stiffness) +
                " kg/s^2; expected finite and > 0");
  if (!(damping >= 0.0) || !std::isfinite(damping))
    throw Error(std::string(kName) + ": damping gamma_t = " + std::to_string(damping) +
                " kg/s; expected finite and >= 0");
  if (!(coefficient >= 0.0) || !std::isfinite(coefficient))
    throw Error(std::string(kName) + ": friction coefficient mu = " + std::to_string(coefficient) +
                "; expected finite and >= 0");
}

std::shared_ptr<const TangentialLaw> LinearSpringDashpotCoulomb::parse(const SceneReader& reader,
                                                                       const YAML::Node& tangential,
                                                                       const std::string& key) {
  reader.expect_mapping(tangential, key, {"law", "stiffness", "damping", "friction_coefficient"});
  const double k = reader.required_number(
      tangential, key, "stiffness", "k_t, kg/s^2", [](double value) { return value > 0.0; },
      "k_t > 0 kg/s^2");
  const double gamma = reader.required_number(
      tangential, key, "damping", "gamma_t, kg/s", [](double value) { return value >= 0.0; },
      "gamma_t >= 0 kg/s");
  const double mu = reader.required_number(
      tangential, key, "friction_coefficient", "mu, |f_t| <= mu |f^n|",
      [](double value) { return value >= 0.0; }, "mu >= 0");
  return std::make_shared<LinearSpringDashpotCoulomb>(k, gamma, mu);
}

double LinearSpringDashpotCoulomb::contact_duration(const ContactPair& pair) const {
  const double mass = tangential_mass(pair);
  if (!std::isfinite(mass) || mass <= 0.0)
    throw Error(std::string(kName) + ": tangential mass = " + std::to_string(mass) +
                " kg, expected a finite mass > 0 kg");
  return std::numbers::pi * std::sqrt(mass / stiffness);
}

// |f_t| <= mu |f^n| with the total normal force, as the law; the dashpot is given as a multiple
// x_gamma_t of the normal damping prefactor, gamma_n for `damping velocity`.
std::string LinearSpringDashpotCoulomb::lammps_model(const LammpsNormalModel& normal) const {
  double ratio = 0.0;
  if (damping > 0.0) {
    if (!normal.velocity_damping || !(*normal.velocity_damping > 0.0))
      throw Error(std::string("LAMMPS commands: the tangential damping gamma_t = ") +
                  exact_number(damping) +
                  " kg/s has no LAMMPS form with this normal law: linear_history scales the "
                  "normal damping prefactor, a constant only for a damped linear_spring_dashpot");
    ratio = damping / *normal.velocity_damping;
  }
  return "linear_history " + exact_number(stiffness) + " " + exact_number(ratio) + " " +
         exact_number(coefficient);
}

}  // namespace anisogran
