// Test-only packings and an O(N^2) contact finder for the measures tests (the real neighbour
// search lives in lib/engine and is tested there).
#pragma once

#include <cmath>
#include <numbers>
#include <vector>

#include "core/state.hpp"
#include "measures/contact.hpp"
#include "scene/scene.hpp"

namespace anisogran::testing {

inline constexpr double kDensity = 2000.0;  // kg/m^3, the paper's

// A state of spheres at the given positions (wrapped into the box), at rest.
inline PackingState make_state(const Vec3& lengths, const std::vector<Vec3>& positions,
                               const std::vector<double>& radii) {
  PackingState state;
  state.box.lengths = lengths;
  state.particles.resize(positions.size());
  for (std::size_t p = 0; p < positions.size(); ++p) {
    state.particles.id[p] = static_cast<std::int64_t>(p);
    state.particles.radius[p] = radii[p];
    state.particles.mass[p] = kDensity * 4.0 / 3.0 * std::numbers::pi * std::pow(radii[p], 3);
    state.particles.position[p] = state.box.wrap(positions[p]);
    state.particles.velocity[p] = Vec3::Zero();
  }
  return state;
}

// Every overlapping pair, with the linear spring-dashpot f = k delta + gamma d(delta)/dt and
// d(delta)/dt = -(v_i - v_j) . n (approach increases the overlap).
inline ContactList brute_force_contacts(const PackingState& state, const LinearSpringDashpot& law) {
  const Particles& p = state.particles;
  ContactList contacts;
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      const Vec3 branch = state.box.minimum_image(p.position[i] - p.position[j]);
      const double distance = branch.norm();
      const double overlap = p.radius[i] + p.radius[j] - distance;
      if (overlap <= 0.0) continue;
      const Vec3 normal = branch / distance;
      const double overlap_rate = -(p.velocity[i] - p.velocity[j]).dot(normal);
      contacts.push_back({static_cast<std::int32_t>(i), static_cast<std::int32_t>(j), branch,
                          overlap, law.stiffness * overlap + law.damping * overlap_rate});
    }
  }
  return contacts;
}

// cells^3 equal spheres of the given radius on a simple cubic lattice of spacing 2r - overlap.
inline PackingState simple_cubic(int cells, double radius, double overlap) {
  const double spacing = 2.0 * radius - overlap;
  std::vector<Vec3> positions;
  for (int x = 0; x < cells; ++x)
    for (int y = 0; y < cells; ++y)
      for (int z = 0; z < cells; ++z)
        positions.push_back(spacing * Vec3(x + 0.5, y + 0.5, z + 0.5));
  return make_state(Vec3::Constant(cells * spacing), positions,
                    std::vector<double>(positions.size(), radius));
}

// cells^3 conventional cubes of an FCC lattice (4 spheres each) whose nearest neighbours,
// at distance 2r - overlap, overlap by `overlap`.
inline PackingState face_centred_cubic(int cells, double radius, double overlap) {
  const double side = std::sqrt(2.0) * (2.0 * radius - overlap);
  const Vec3 basis[4] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
  std::vector<Vec3> positions;
  for (int x = 0; x < cells; ++x)
    for (int y = 0; y < cells; ++y)
      for (int z = 0; z < cells; ++z)
        for (const Vec3& b : basis)
          positions.push_back(side * (Vec3(x + 0.25, y + 0.25, z + 0.25) + b));
  return make_state(Vec3::Constant(cells * side), positions,
                    std::vector<double>(positions.size(), radius));
}

}  // namespace anisogran::testing
