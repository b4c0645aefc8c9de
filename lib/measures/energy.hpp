// Energies of a packing state: kinetic (from the stored velocities) and elastic (contact-law
// specific, so one function per normal law).
#pragma once

#include "core/state.hpp"
#include "measures/contact.hpp"
#include "scene/scene.hpp"

namespace anisogran {

// sum_P (1/2) m v^2, J. Throws Error if masses and velocities are not one per particle.
double kinetic_energy(const Particles& particles);

// Energy stored in the springs of Eq. (contactmodel): sum_c (1/2) k delta^2, J (the dashpot
// stores none).
double elastic_energy(const ContactList& contacts, const LinearSpringDashpot& law);

}  // namespace anisogran
