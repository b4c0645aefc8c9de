#include "scene/laws/linear_spring_dashpot.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

#include "core/types.hpp"
#include "scene/scene_reader.hpp"

namespace anisogran {

namespace {

// The mass of a pair the time scales divide by.
double checked_reduced_mass(const ContactPair& pair) {
  const double mass = pair.reduced_mass();
  if (!std::isfinite(mass) || mass <= 0.0)
    throw Error("contact duration: reduced mass = " + std::to_string(mass) +
                " kg, expected a finite mass > 0 kg");
  return mass;
}

}  // namespace

LinearSpringDashpot::LinearSpringDashpot(double stiffness_, double damping_)
    : stiffness(stiffness_), damping(damping_) {
  if (!(stiffness > 0.0) || !std::isfinite(stiffness))
    throw Error("linear_spring_dashpot: stiffness k = " + std::to_string(stiffness) +
                " kg/s^2; expected finite and > 0");
  if (!(damping >= 0.0) || !std::isfinite(damping))
    throw Error("linear_spring_dashpot: damping gamma = " + std::to_string(damping) +
                " kg/s; expected finite and >= 0");
}

std::shared_ptr<const NormalLaw> LinearSpringDashpot::parse(const SceneReader& reader,
                                                            const YAML::Node& normal,
                                                            const std::string& key) {
  reader.expect_mapping(normal, key, {"law", "stiffness", "damping"});
  const double k = reader.required_number(
      normal, key, "stiffness", "k, kg/s^2", [](double value) { return value > 0.0; },
      "k > 0 kg/s^2");
  const double gamma = reader.required_number(
      normal, key, "damping", "gamma, kg/s", [](double value) { return value >= 0.0; },
      "gamma >= 0 kg/s");
  return std::make_shared<LinearSpringDashpot>(k, gamma);
}

double LinearSpringDashpot::contact_duration(const ContactPair& pair) const {
  const double mass = checked_reduced_mass(pair);
  const double natural_frequency_squared = stiffness / mass;  // 1/s^2
  const double decay_rate = damping / (2.0 * mass);           // 1/s
  if (natural_frequency_squared <= decay_rate * decay_rate) {
    std::ostringstream message;
    message << "overdamped contact: k/m' = " << natural_frequency_squared
            << " s^-2 <= (gamma/(2 m'))^2 = " << decay_rate * decay_rate
            << " s^-2 (k = " << stiffness << " kg/s^2, gamma = " << damping
            << " kg/s, m' = " << mass
            << " kg): such a pair never rebounds; reduce the damping gamma";
    throw Error(message.str());
  }
  return std::numbers::pi / std::sqrt(natural_frequency_squared - decay_rate * decay_rate);
}

double LinearSpringDashpot::restitution_coefficient(const ContactPair& pair) const {
  return std::exp(-damping * contact_duration(pair) / (2.0 * pair.reduced_mass()));
}

double LinearSpringDashpot::stiffness_scale(double mean_radius) const {
  return stiffness / (2.0 * mean_radius);
}

LammpsNormalModel LinearSpringDashpot::lammps_model() const {
  return {"hooke " + exact_number(stiffness) + " " + exact_number(damping), "velocity", damping};
}

}  // namespace anisogran
