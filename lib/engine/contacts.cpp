#include "engine/contacts.hpp"

#include <algorithm>
#include <sstream>

#include "engine/contact_history.hpp"
#include "engine/force_loop.hpp"
#include "engine/neighbor_list.hpp"

namespace anisogran {

ContactList find_contacts(const PackingState& state, const Scene& scene) {
  ParticleArrays particles = ParticleArrays::from(state.particles);
  if (scene.tangential) particles.enable_rotation(flat_vectors(state.particles.angular_velocity));
  NeighborList list(0.0);  // no skin: only pairs that touch now
  list.build(particles, state.box.lengths, /*reorder=*/true);
  ForceInput input{list, NeighborList::image_shifts(state.box.lengths), Vec3::Zero()};
  std::vector<double> history;
  if (scene.tangential) {
    history = listed_history(state.contact_history, list, particles);
    input.tangential_displacement = &history;
  }
  ContactList contacts = make_force_loop(scene)->contacts(input, particles);
  require_distinct_centres(contacts, particles.id, particles.radius);
  return in_input_order(std::move(contacts), particles);
}

void require_distinct_centres(const ContactList& contacts, const std::vector<std::int64_t>& id,
                              const std::vector<double>& radius) {
  for (const Contact& contact : contacts) {
    const auto i = static_cast<std::size_t>(contact.i), j = static_cast<std::size_t>(contact.j);
    const double distance = contact.branch.norm();
    const double reach = radius[i] + radius[j];
    if (distance > 1e-12 * reach) continue;
    std::ostringstream message;
    message << "particles id " << id[i] << " and id " << id[j] << " coincide: centres " << distance
            << " m apart (radii " << radius[i] << ", " << radius[j]
            << " m), so their contact normal is undefined; expected distinct centres";
    throw Error(message.str());
  }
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
