#include "measures/stress.hpp"

#include <cmath>
#include <string>

namespace anisogran {

Mat3 contact_stress(const ContactList& contacts, double volume) {
  if (!(volume > 0.0) || !std::isfinite(volume))
    throw Error("stress: volume " + std::to_string(volume) + " m^3; expected finite and > 0");
  // l (x) f = (f^n / |l|) l (x) l: accumulate the upper triangle only, so sigma is symmetric to
  // the last bit rather than to round-off.
  double xx = 0, yy = 0, zz = 0, xy = 0, yz = 0, zx = 0;
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    const Contact& contact = contacts[c];
    if (!std::isfinite(contact.normal_force))
      throw Error("stress: contact " + std::to_string(c) + " has normal force " +
                  std::to_string(contact.normal_force) + " N; expected a finite value");
    const Vec3 scaled = (contact.normal_force / branch_length(contact, c)) * contact.branch;
    const Vec3& l = contact.branch;
    xx += scaled.x() * l.x();
    yy += scaled.y() * l.y();
    zz += scaled.z() * l.z();
    xy += scaled.x() * l.y();
    yz += scaled.y() * l.z();
    zx += scaled.z() * l.x();
  }
  Mat3 sigma;
  sigma << xx, xy, zx, xy, yy, yz, zx, yz, zz;
  return sigma / volume;
}

double stiffness_scale(const LinearSpringDashpot& law, double mean_radius) {
  if (!(mean_radius > 0.0) || !std::isfinite(mean_radius))
    throw Error("stiffness scale: mean radius " + std::to_string(mean_radius) +
                " m; expected finite and > 0");
  return law.stiffness / (2.0 * mean_radius);
}

}  // namespace anisogran
