// Static stress of the contact network (section 2.2 of the paper, "Macroscopic (tensorial)
// quantities") and its non-dimensional scale k*.
#pragma once

#include <vector>

#include "measures/contact.hpp"
#include "scene/normal_law.hpp"

namespace anisogran {

// sigma = (1/V) sum_c l^c (x) f^c, Pa, with f^c = f^n n^c + f_t^c the force on i: compression
// positive, kinetic part excluded; sigma_ab = (1/V) sum l_a f_b. Exactly symmetric for central
// forces (frictionless); with tangential forces its antisymmetric part is the contacts' net
// torque density, zero at equilibrium and reported by measure (stress_antisymmetric_norm). Throws
// Error if volume is not positive or a contact has a degenerate branch vector or a non-finite
// force.
Mat3 contact_stress(const ContactList& contacts, double volume);

// Per-particle stress, Pa: sigma_i = (1 / (2 V_i)) sum_{c at i} l^c (x) f^c with V_i = 4/3 pi
// r_i^3, each contact shared half and half by its two particles, so that sum_i V_i sigma_i = V
// sigma (contact_stress). For viewers (docs/format.md, /particles/stress); zero for a particle
// without contacts. Throws Error like contact_stress, or if a contact names a particle outside
// radius.
std::vector<Mat3> particle_stress(const ContactList& contacts, const std::vector<double>& radius);

// The law's stress scale k*, Pa: P* = P / k*, sigma*_dev = sigma_dev / k* (the paper's
// k* = k / (2 <r>) for Eq. (contactmodel)). Throws Error unless <r> > 0.
double stiffness_scale(const NormalLaw& law, double mean_radius);

}  // namespace anisogran
