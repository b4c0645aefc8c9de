// One contact between particles i and j as the measures see it (section 2.2).
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "core/types.hpp"

namespace anisogran {

struct Contact {
  std::int32_t i = 0, j = 0;  // particle indices
  Vec3 branch;                // l^c = r_i - r_j through the nearest periodic image, m
  double overlap = 0;         // delta > 0, m
  double normal_force = 0;    // f^n on i along n = branch/|branch|, N (positive: repulsive)
  // With a tangential law only (zero otherwise): f_t on i, normal to n, N; and the tangential
  // spring's energy, J.
  Vec3 tangential_force = Vec3::Zero();
  double tangential_energy = 0;
};

using ContactList = std::vector<Contact>;

// Checks on a contact that the measures rely on; `index` (its place in the list) is named in the
// Error thrown. Inline because they run once per contact in every measure.
[[noreturn]] void throw_degenerate_branch(const Contact& contact, std::size_t index);
[[noreturn]] void throw_bad_particles(const Contact& contact, std::size_t index,
                                      std::size_t particle_count);

// |l^c|, m. Throws unless the branch vector is finite and non-zero (n = l/|l| must exist).
inline double branch_length(const Contact& contact, std::size_t index) {
  const double length = contact.branch.norm();
  if (!(length > 0.0 && length <= std::numeric_limits<double>::max()))
    throw_degenerate_branch(contact, index);
  return length;
}

// Throws unless i and j are two different particle indices in [0, particle_count).
inline void check_contact_particles(const Contact& contact, std::size_t index,
                                    std::size_t particle_count) {
  const auto n = static_cast<std::int64_t>(particle_count);
  if (contact.i < 0 || contact.i >= n || contact.j < 0 || contact.j >= n || contact.i == contact.j)
    throw_bad_particles(contact, index, particle_count);
}

}  // namespace anisogran
