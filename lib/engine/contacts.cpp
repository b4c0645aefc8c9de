#include "engine/contacts.hpp"

#include <algorithm>

#include "engine/force_loop.hpp"
#include "engine/neighbor_list.hpp"

namespace anisogran {

ContactList find_contacts(const PackingState& state, const Scene& scene) {
  ParticleArrays particles = ParticleArrays::from(state.particles);
  NeighborList list(0.0);  // no skin: only pairs that touch now
  list.build(particles, state.box.lengths, /*reorder=*/true);
  const ForceInput input{list, NeighborList::image_shifts(state.box.lengths), Vec3::Zero()};
  return in_input_order(make_force_loop(scene)->contacts(input, particles), particles);
}

ContactList in_input_order(ContactList contacts, const ParticleArrays& particles) {
  for (Contact& contact : contacts) {
    contact.i = particles.input_index[static_cast<std::size_t>(contact.i)];
    contact.j = particles.input_index[static_cast<std::size_t>(contact.j)];
    if (contact.i > contact.j) {
      std::swap(contact.i, contact.j);
      contact.branch = -contact.branch;
    }
  }
  std::sort(contacts.begin(), contacts.end(),
            [](const Contact& a, const Contact& b) { return a.i != b.i ? a.i < b.i : a.j < b.j; });
  return contacts;
}

}  // namespace anisogran
