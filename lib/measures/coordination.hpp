// Coordination number and fraction of rattlers (section 2.1 of the paper, "Coordination number
// and fraction of rattlers"). Frictionless particles with fewer than 4 contacts are rattlers.
#pragma once

#include <cstdint>
#include <vector>

#include "measures/contact.hpp"

namespace anisogran {

struct Coordination {
  std::int64_t particles = 0;                 // N
  std::int64_t contacts = 0;                  // M: each contact counted at both particles (2 N_c)
  std::int64_t contacts_of_one = 0;           // M1: contacts of the particles with exactly 1
  std::int64_t contacts_of_two = 0;           // M2: ... exactly 2
  std::int64_t contacts_of_three = 0;         // M3: ... exactly 3
  std::int64_t non_rattlers = 0;              // N4: particles with at least 4 contacts
  std::int64_t contacts_of_non_rattlers = 0;  // M4: contacts of those N4 particles
  // M4^p = M - 2 (M1 + M2 + M3): a rattler's contacts removed at both ends. As the paper writes
  // it, a contact between two rattlers is removed twice at each end, so M4^p < M4 - M1 - M2 - M3
  // is possible and M4^p may even be negative in a loose packing.
  std::int64_t reduced_contacts = 0;
  double coordination_number = 0;            // C = M / N
  double corrected_coordination_number = 0;  // C* = M4 / N4 (0 when N4 = 0)
  double reduced_coordination_number = 0;    // C*_p = M4^p / N4 (0 when N4 = 0)
  double rattler_fraction = 0;               // phi_r = (N - N4) / N
};

// Number of contacts of each of the particle_count particles. Throws Error if a contact names a
// particle outside [0, particle_count) or a particle in contact with itself.
std::vector<std::int32_t> contacts_per_particle(std::size_t particle_count,
                                                const ContactList& contacts);

// C, C*, C*_p and phi_r from the per-particle contact counts. Throws Error if there are no
// particles. With no particle of at least 4 contacts, C* = C*_p = 0 (nothing is jammed).
// Note that the paper's C = C* (1 - phi_r) holds exactly only when every rattler has no contact:
// in general C* (1 - phi_r) = M4 / N = C - (M1 + M2 + M3) / N.
Coordination coordination(const std::vector<std::int32_t>& contact_counts);

}  // namespace anisogran
