#include "measures/coordination.hpp"

#include <string>

namespace anisogran {

std::vector<std::int32_t> contacts_per_particle(std::size_t particle_count,
                                                const ContactList& contacts) {
  std::vector<std::int32_t> counts(particle_count, 0);
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    check_contact_particles(contacts[c], c, particle_count);
    ++counts[static_cast<std::size_t>(contacts[c].i)];
    ++counts[static_cast<std::size_t>(contacts[c].j)];
  }
  return counts;
}

Coordination coordination(const std::vector<std::int32_t>& contact_counts) {
  if (contact_counts.empty()) throw Error("coordination: no particles; expected N >= 1");
  Coordination result;
  result.particles = static_cast<std::int64_t>(contact_counts.size());
  std::int64_t by_count[4] = {0, 0, 0, 0};  // total contacts of particles with 0..3 contacts
  for (const std::int32_t count : contact_counts) {
    if (count < 0)
      throw Error("coordination: a particle has " + std::to_string(count) +
                  " contacts; expected a count >= 0");
    result.contacts += count;
    if (count < 4) {
      by_count[count] += count;
    } else {
      ++result.non_rattlers;
      result.contacts_of_non_rattlers += count;
    }
  }
  result.contacts_of_one = by_count[1];
  result.contacts_of_two = by_count[2];
  result.contacts_of_three = by_count[3];
  const std::int64_t rattler_contacts = by_count[1] + by_count[2] + by_count[3];
  result.reduced_contacts = result.contacts - 2 * rattler_contacts;

  const auto n = static_cast<double>(result.particles);
  result.coordination_number = static_cast<double>(result.contacts) / n;
  result.rattler_fraction = static_cast<double>(result.particles - result.non_rattlers) / n;
  if (result.non_rattlers > 0) {
    const auto n4 = static_cast<double>(result.non_rattlers);
    result.corrected_coordination_number =
        static_cast<double>(result.contacts_of_non_rattlers) / n4;
    result.reduced_coordination_number = static_cast<double>(result.reduced_contacts) / n4;
  }
  return result;
}

}  // namespace anisogran
