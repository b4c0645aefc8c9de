// The tangential (frictional) contact law as a unit, beside NormalLaw (scene/normal_law.hpp):
// a scene that names contact.tangential gets one; a scene without it is frictionless and the
// engine then computes and stores nothing of friction (no angular velocities, no contact
// history, no extra file datasets). Each law is one final class in scene/laws/
// (docs/contact_laws.md, "Tangential law"), listed once in scene/laws/registry.hpp; the engine's
// tangential pass is instantiated once per law, so laws add instantiations, never multiply.
#pragma once

#include "scene/normal_law.hpp"

namespace anisogran {

// Effective tangential mass of a pair of solid spheres, kg: the tangential relative velocity at
// the contact point responds to an impulse J as dv_t = J (1/m_i + 1/m_j + r_i^2/I_i + r_j^2/I_j)
// with I = (2/5) m r^2, i.e. dv_t = (7/2) J / m'. So m_t = (2/7) m'.
inline double tangential_mass(const ContactPair& pair) { return 2.0 / 7.0 * pair.reduced_mass(); }

// A tangential law with per-contact history: the tangential spring's stretch xi (3 doubles,
// the displacement of i's contact point relative to j's, accumulated while the contact lasts and
// kept on the tangent plane) is the contact's history. Implementations are final and give an
// inline `force` that the engine's tangential pass calls directly (see
// LinearSpringDashpotCoulomb).
class TangentialLaw {
 public:
  virtual ~TangentialLaw() = default;
  // The scene's contact.tangential.law, e.g. "linear_spring_dashpot_coulomb".
  virtual const char* name() const = 0;
  // mu: |f_t| <= mu |f^n| (Coulomb).
  virtual double friction_coefficient() const = 0;
  // d|f_t|/d|xi| of a sticking contact, N/m.
  virtual double elastic_stiffness() const = 0;
  // The tangential spring's energy at stretch |xi|^2 = stretch_squared (m^2), J.
  virtual double elastic_energy(double stretch_squared) const = 0;
  // Half period of the sticking tangential oscillation of a pair (spring against the effective
  // tangential mass m_t, rotation included), s: the time step resolves it like t_c.
  virtual double contact_duration(const ContactPair& pair) const = 0;
  // `tangential <model>` of LAMMPS' pair granular beside the normal law's model; throws Error
  // where LAMMPS has no equivalent.
  virtual std::string lammps_model(const LammpsNormalModel& normal) const = 0;
};

}  // namespace anisogran
