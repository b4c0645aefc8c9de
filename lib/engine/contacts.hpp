// Contacts of a packing state, for lib/measures (coordination, stress, fabric).
#pragma once

#include "core/state.hpp"
#include "engine/particle_arrays.hpp"
#include "measures/contact.hpp"
#include "scene/scene.hpp"

namespace anisogran {

// Every touching pair (overlap > 0) of the state, indices into state.particles, i < j, sorted
// by (i, j), with branch l = r_i - r_j through the nearest periodic image, overlap and the
// scene's normal force. A state carries no strain rate, so the box is taken as held: the
// dashpot part of the force sees the stored (peculiar) velocities only. For a running
// simulation use Simulation::contacts(), which includes the box's streaming velocity.
// Throws Error (require_distinct_centres) when two touching spheres coincide.
ContactList find_contacts(const PackingState& state, const Scene& scene);

// Two spheres whose centres coincide to round-off (|l| <= 1e-12 (r_i + r_j)) have no contact
// normal n = l/|l|: their force, stress and fabric are undefined (0/0). Throws Error naming the
// two particle ids and the distance; `id` and `radius` are indexed like the contacts.
void require_distinct_centres(const ContactList& contacts, const std::vector<std::int64_t>& id,
                              const std::vector<double>& radius);

// Contacts found on the engine's internal order, renumbered to the input order of `particles`
// (i < j, branch flipped where needed) and sorted by (i, j).
ContactList in_input_order(ContactList contacts, const ParticleArrays& particles);

}  // namespace anisogran
