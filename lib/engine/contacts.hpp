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
ContactList find_contacts(const PackingState& state, const Scene& scene);

// Contacts found on the engine's internal order, renumbered to the input order of `particles`
// (i < j, branch flipped where needed) and sorted by (i, j).
ContactList in_input_order(ContactList contacts, const ParticleArrays& particles);

}  // namespace anisogran
