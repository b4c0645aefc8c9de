#include "scene/effects/gravity.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>

#include "scene/scene_reader.hpp"

namespace anisogran {

Gravity::Gravity(const Vec3& g) : acceleration(g) {
  if (!g.allFinite())
    throw Error(std::string(kName) + ": g = (" + exact_number(g[0]) + ", " + exact_number(g[1]) +
                ", " + exact_number(g[2]) + ") m/s^2; expected finite components");
}

std::shared_ptr<const BodyEffect> Gravity::parse(const SceneReader& reader, const YAML::Node& value,
                                                 const std::string& key) {
  return std::make_shared<Gravity>(reader.vector(value, key, "[g_x, g_y, g_z] in m/s^2"));
}

std::string Gravity::lammps_commands() const {
  const Vec3& g = acceleration;
  if (!(g.norm() > 0)) return "";
  const Vec3 direction = g / g.norm();
  return "fix gravity all gravity " + exact_number(g.norm()) + " vector " +
         exact_number(direction.x()) + " " + exact_number(direction.y()) + " " +
         exact_number(direction.z()) + "\n";
}

}  // namespace anisogran
