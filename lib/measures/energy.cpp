#include "measures/energy.hpp"

#include <string>

namespace anisogran {

double kinetic_energy(const Particles& particles) {
  if (particles.mass.size() != particles.size() || particles.velocity.size() != particles.size())
    throw Error("kinetic energy: " + std::to_string(particles.mass.size()) + " masses and " +
                std::to_string(particles.velocity.size()) +
                " velocities; expected one per particle (" + std::to_string(particles.size()) +
                ")");
  double twice = 0;
  for (std::size_t p = 0; p < particles.size(); ++p)
    twice += particles.mass[p] * particles.velocity[p].squaredNorm();
  // A frictional state's rotation, I = (2/5) m r^2 (absent in a frictionless one).
  if (particles.angular_velocity.size() == particles.size())
    for (std::size_t p = 0; p < particles.size(); ++p)
      twice += 0.4 * particles.mass[p] * particles.radius[p] * particles.radius[p] *
               particles.angular_velocity[p].squaredNorm();
  return 0.5 * twice;
}

double elastic_energy(const ContactList& contacts, const std::vector<double>& radius,
                      const NormalLaw& law) {
  double sum = 0;
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    const Contact& contact = contacts[c];
    check_contact_particles(contact, c, radius.size());
    sum += law.elastic_energy(contact.overlap,
                              effective_radius(radius[static_cast<std::size_t>(contact.i)],
                                               radius[static_cast<std::size_t>(contact.j)]));
    sum += contact.tangential_energy;  // zero without a tangential law
  }
  return sum;
}

}  // namespace anisogran
