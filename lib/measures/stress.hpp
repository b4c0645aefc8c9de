// Static stress of the contact network (section 2.2 of the paper, "Macroscopic (tensorial)
// quantities") and its non-dimensional scale k*.
#pragma once

#include "measures/contact.hpp"
#include "scene/scene.hpp"

namespace anisogran {

// sigma = (1/V) sum_c l^c (x) f^c, Pa, with f^c = f^n n^c the force on i: compression positive,
// kinetic part excluded. Exactly symmetric for these central forces. Throws Error if volume is
// not positive or a contact has a degenerate branch vector or a non-finite force.
Mat3 contact_stress(const ContactList& contacts, double volume);

// k* = k / (2 <r>), Pa: P* = P / k*, sigma*_dev = sigma_dev / k*. Throws Error unless <r> > 0.
double stiffness_scale(const LinearSpringDashpot& law, double mean_radius);

}  // namespace anisogran
