#include "engine/particle_arrays.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "engine/parallel.hpp"

namespace anisogran {

std::vector<double> flat_vectors(const std::vector<Vec3>& vectors) {
  std::vector<double> flat;
  flat.reserve(3 * vectors.size());
  for (const Vec3& v : vectors) flat.insert(flat.end(), {v[0], v[1], v[2]});
  return flat;
}

ParticleArrays ParticleArrays::from(const Particles& particles) {
  const std::size_t n = particles.size();
  if (particles.id.size() != n || particles.mass.size() != n || particles.position.size() != n ||
      particles.velocity.size() != n)
    throw Error("engine: particle arrays have different lengths (" + std::to_string(n) +
                " radii, " + std::to_string(particles.mass.size()) + " masses, " +
                std::to_string(particles.position.size()) + " positions, " +
                std::to_string(particles.velocity.size()) + " velocities)");
  if (n > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
    throw Error("engine: " + std::to_string(n) + " particles; at most 2^31 - 1 supported");
  ParticleArrays p;
  p.position.resize(3 * n);
  p.velocity.resize(3 * n);
  p.predicted_velocity.resize(3 * n);
  p.force.assign(3 * n, 0.0);
  p.radius = particles.radius;
  p.mass = particles.mass;
  p.inverse_mass.resize(n);
  p.id = particles.id;
  p.input_index.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (!(particles.radius[i] > 0) || !(particles.mass[i] > 0) ||
        !std::isfinite(particles.radius[i]) || !std::isfinite(particles.mass[i]))
      throw Error("engine: particle id " + std::to_string(particles.id[i]) + " has radius " +
                  std::to_string(particles.radius[i]) + " m and mass " +
                  std::to_string(particles.mass[i]) + " kg; expected finite positive values");
    if (!particles.position[i].allFinite() || !particles.velocity[i].allFinite())
      throw Error("engine: particle id " + std::to_string(particles.id[i]) +
                  " has a non-finite position or velocity");
    p.inverse_mass[i] = 1.0 / particles.mass[i];
    p.input_index[i] = static_cast<std::int32_t>(i);
    for (int a = 0; a < 3; ++a) {
      p.position[3 * i + a] = particles.position[i][a];
      p.velocity[3 * i + a] = particles.velocity[i][a];
    }
  }
  return p;
}

void ParticleArrays::to(Particles& particles) const {
  const std::size_t n = size();
  particles.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = static_cast<std::size_t>(input_index[k]);
    particles.id[i] = id[k];
    particles.radius[i] = radius[k];
    particles.mass[i] = mass[k];
    particles.position[i] = Vec3(position[3 * k], position[3 * k + 1], position[3 * k + 2]);
    particles.velocity[i] = Vec3(velocity[3 * k], velocity[3 * k + 1], velocity[3 * k + 2]);
  }
  particles.angular_velocity.clear();
  if (!rotates()) return;
  particles.angular_velocity.resize(n);
  for (std::size_t k = 0; k < n; ++k)
    particles.angular_velocity[static_cast<std::size_t>(input_index[k])] =
        Vec3(angular_velocity[3 * k], angular_velocity[3 * k + 1], angular_velocity[3 * k + 2]);
}

void ParticleArrays::enable_rotation(const std::vector<double>& initial) {
  const std::size_t n = size();
  if (!initial.empty() && initial.size() != 3 * n)
    throw Error("engine: " + std::to_string(initial.size() / 3) + " angular velocities for " +
                std::to_string(n) + " particles");
  angular_velocity = initial.empty() ? std::vector<double>(3 * n, 0.0) : initial;
  predicted_angular_velocity = angular_velocity;
  torque.assign(3 * n, 0.0);
  inverse_inertia.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    inverse_inertia[i] = 1.0 / (0.4 * mass[i] * radius[i] * radius[i]);
}

namespace {
// values = values reordered by order (new k = old order[k]), written into `spare` (whose memory
// is reused), which then holds the old values.
template <class T>
void permute_into(std::vector<T>& values, const std::vector<std::int32_t>& order,
                  std::vector<T>& spare, int per_particle) {
  spare.resize(values.size());
  const T* __restrict in = values.data();
  T* __restrict out = spare.data();
  const std::int32_t* __restrict from = order.data();
  for_each_particle(static_cast<std::int64_t>(order.size()), [=](std::size_t k) {
    const std::size_t source = static_cast<std::size_t>(from[k]);
    for (int a = 0; a < per_particle; ++a)
      out[per_particle * k + a] = in[per_particle * source + a];
  });
  values.swap(spare);
}
}  // namespace

void ParticleArrays::permute(const std::vector<std::int32_t>& order) {
  for (std::vector<double>* vector : {&position, &velocity, &predicted_velocity, &force})
    permute_into(*vector, order, spare_vectors_, 3);
  for (std::vector<double>* scalar : {&radius, &mass, &inverse_mass})
    permute_into(*scalar, order, spare_scalars_, 1);
  permute_into(id, order, spare_ids_, 1);
  permute_into(input_index, order, spare_indices_, 1);
  if (!rotates()) return;
  for (std::vector<double>* vector : {&angular_velocity, &predicted_angular_velocity, &torque})
    permute_into(*vector, order, spare_vectors_, 3);
  permute_into(inverse_inertia, order, spare_scalars_, 1);
}

}  // namespace anisogran
