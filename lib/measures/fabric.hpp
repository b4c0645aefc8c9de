// Fabric (structure) tensors of the contact network (section 2.2 of the paper) and the factor
// g3 relating the isotropic fabric to volume fraction and coordination.
#pragma once

#include "core/state.hpp"
#include "measures/contact.hpp"

namespace anisogran {

// Eq. (fabriceq): F = (1/V) sum_P V_P sum_{c in P} n^c (x) n^c, 1. Each contact enters at both
// of its particles, weighted by V_i + V_j (V_P = (4/3) pi r^3). Throws Error if volume is not
// positive or a contact names a particle outside the list or has a degenerate branch vector.
Mat3 fabric_tensor(const Particles& particles, const ContactList& contacts, double volume);

// Eq. (scaledFabricdefn): F^o = (1/N_c) sum_c n^c (x) n^c over the N_c contacts (pairs), so
// tr F^o = 1; the zero tensor when there is no contact.
Mat3 orientation_fabric(const ContactList& contacts);

// Eq. (fabricrelation): the approximation of F^o from F. The paper prints 3F/tr(F), whose trace
// is 3, against tr(F^o) = 1 stated beside it; F/tr(F) is the form that is exact for monodisperse
// packings (as the paper says it is), so that is what is returned. Zero when tr F = 0.
Mat3 normalized_fabric(const Mat3& fabric);

// Eq. (Fveqn): g3 = F_v / (nu C), with C = M/N (contacts counted at both particles); exactly 1
// for equal spheres. 0 when nu C = 0 (no contacts).
double g3_factor(double isotropic_fabric, double volume_fraction, double coordination_number);

}  // namespace anisogran
