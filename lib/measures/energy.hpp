// Energies of a packing state: kinetic (from the stored velocities) and elastic (from the
// scene's normal law).
#pragma once

#include "core/state.hpp"
#include "measures/contact.hpp"
#include "scene/normal_law.hpp"

namespace anisogran {

// sum_P (1/2) m v^2 (+ (1/2) I w^2 where the state has angular velocities), J. Throws Error if
// masses and velocities are not one per particle.
double kinetic_energy(const Particles& particles);

// Energy stored in the contacts, sum_c U(delta_c, R'_c) (+ the tangential springs'), J (a dashpot
// stores none; for the paper's Eq. (contactmodel) sum_c (1/2) k delta^2). radius: one per particle;
// throws Error if a contact names a particle outside it.
double elastic_energy(const ContactList& contacts, const std::vector<double>& radius,
                      const NormalLaw& law);

}  // namespace anisogran
