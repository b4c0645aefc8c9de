#include "scene/effects/background_damping.hpp"

#include <cmath>

#include "core/types.hpp"
#include "scene/scene_reader.hpp"

namespace anisogran {

BackgroundDamping::BackgroundDamping(double coefficient_) : coefficient(coefficient_) {
  if (!(coefficient >= 0.0) || !std::isfinite(coefficient))
    throw Error(std::string(kName) + ": gamma_b = " + exact_number(coefficient) +
                " kg/s; expected finite and >= 0");
}

std::shared_ptr<const BodyEffect> BackgroundDamping::parse(const SceneReader& reader,
                                                           const YAML::Node& value,
                                                           const std::string& key) {
  return std::make_shared<BackgroundDamping>(reader.number_in(
      value, key, [](double gamma_b) { return gamma_b >= 0.0; },
      "gamma_b >= 0 kg/s (omit the key to switch background damping off)"));
}

std::string BackgroundDamping::lammps_commands() const {
  return "fix background all viscous " + exact_number(coefficient) + "\n";
}

}  // namespace anisogran
