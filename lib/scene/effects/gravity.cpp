#include "scene/effects/gravity.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>

#include "scene/scene_reader.hpp"

namespace anisogran {

Gravity::Gravity(const Vec3& g) : acceleration{g[0], g[1], g[2]} {
  if (!g.allFinite())
    throw Error(std::string(kName) + ": g = (" + exact_number(g[0]) + ", " + exact_number(g[1]) +
                ", " + exact_number(g[2]) + ") m/s^2; expected finite components");
}

std::shared_ptr<const BodyEffect> Gravity::parse(const SceneReader& reader, const YAML::Node& value,
                                                 const std::string& key) {
  if (!value.IsSequence() || value.size() != 3)
    reader.fail("'" + key + "' must be a list of three numbers [g_x, g_y, g_z] in m/s^2");
  Vec3 g;
  for (int a = 0; a < 3; ++a)
    g[a] = reader.number(value[static_cast<std::size_t>(a)], key + "[" + std::to_string(a) + "]");
  return std::make_shared<Gravity>(g);
}

std::string Gravity::lammps_commands() const {
  const Vec3 g = vector();
  if (!(g.norm() > 0)) return "";
  const Vec3 direction = g / g.norm();
  return "fix gravity all gravity " + exact_number(g.norm()) + " vector " +
         exact_number(direction.x()) + " " + exact_number(direction.y()) + " " +
         exact_number(direction.z()) + "\n";
}

}  // namespace anisogran
