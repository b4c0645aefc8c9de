// Body effect: gravity m_i g of Eq. (force); the paper neglects it, a scene may list it (scene
// key gravity: [g_x, g_y, g_z] in m/s^2).
#pragma once

#include <memory>
#include <string>

#include "core/types.hpp"
#include "scene/body_effect.hpp"

namespace YAML {
class Node;
}

namespace anisogran {

class SceneReader;

class Gravity final : public BodyEffect {
 public:
  static constexpr const char* kName = "gravity";
  static constexpr const char* kExample = "[0.0, 0.0, -9.81]";

  // Throws Error unless every component is finite.
  explicit Gravity(const Vec3& acceleration);
  static std::shared_ptr<const BodyEffect> parse(const SceneReader& reader, const YAML::Node& value,
                                                 const std::string& key);

  const char* name() const final { return kName; }
  bool drives() const final { return true; }
  // fix gravity with the field's magnitude and direction (none for a zero field).
  std::string lammps_commands() const final;

  void add_force(double mass, const double* /*velocity*/, double* force) const {
    for (int a = 0; a < 3; ++a) force[a] += mass * acceleration[a];
  }

  const Vec3 acceleration;  // g, m/s^2
};

}  // namespace anisogran
