// The engine's own copy of the particles, in its internal (cell) order, laid out for the force
// loop: flat arrays, x_i = position[3 i + a]. Ids and the index in the input state travel with
// each particle, so reordering never changes what is written to a file.
#pragma once

#include <cstdint>
#include <vector>

#include "core/state.hpp"

namespace anisogran {

// 3 values per vector, in order (empty for none).
std::vector<double> flat_vectors(const std::vector<Vec3>& vectors);

struct ParticleArrays {
  std::vector<double> position;  // 3N, m; wrapped into the box at each neighbour-list build
  std::vector<double> velocity;  // 3N, m/s, PECULIAR velocity (see engine/simulation.hpp)
  // 3N, m/s: v(t + dt) predicted as v(t) + dt f(t)/m, what velocity-dependent forces see
  // during a step (engine/simulation.hpp).
  std::vector<double> predicted_velocity;
  std::vector<double> force;              // 3N, N, total force of the listed effects
  std::vector<double> radius;             // N, m
  std::vector<double> mass;               // N, kg
  std::vector<double> inverse_mass;       // N, 1/kg
  std::vector<std::int64_t> id;           // N, the file's particle ids
  std::vector<std::int32_t> input_index;  // N, index of the particle in the input state
  // Rotation, only for a scene with a tangential law (all empty otherwise, and never touched):
  // 3N rad/s (with its predicted full-step value, as for the velocity), 3N N m, N 1/(kg m^2)
  // of a solid sphere, I = (2/5) m r^2.
  std::vector<double> angular_velocity, predicted_angular_velocity, torque;
  std::vector<double> inverse_inertia;

  std::size_t size() const { return radius.size(); }
  bool rotates() const { return !inverse_inertia.empty(); }
  // Allocates the rotation arrays, with the particles' angular velocities (3 per particle, in
  // the current order) or zero where `angular_velocity` is empty.
  void enable_rotation(const std::vector<double>& angular_velocity);

  // Copies the particles of `particles` in their order (input_index = 0, 1, ...). Throws Error
  // on inconsistent array sizes or non-positive radius or mass.
  static ParticleArrays from(const Particles& particles);
  // Writes position/velocity (etc.) back in input order; the angular velocities where the
  // particles rotate.
  void to(Particles& particles) const;
  // Reorders every array: new particle k is old particle order[k].
  void permute(const std::vector<std::int32_t>& order);

 private:
  // The last arrays permute() replaced, kept so that the next reorder (at every neighbour-list
  // build) reuses their memory instead of allocating, zeroing and page-faulting new arrays.
  std::vector<double> spare_vectors_, spare_scalars_;  // 3N and N
  std::vector<std::int64_t> spare_ids_;
  std::vector<std::int32_t> spare_indices_;
};

}  // namespace anisogran
