#include "measures/stress.hpp"

#include <cmath>
#include <string>

#include "measures/packing.hpp"

namespace anisogran {

namespace {

// l^c (x) f^c, N m: for a central force (f^n / |l|) l (x) l, exactly symmetric (the upper
// triangle, mirrored); with a tangential force l (x) (f^n n + f_t), not symmetric.
Mat3 contact_dyad(const Contact& contact, std::size_t index) {
  if (!std::isfinite(contact.normal_force) || !contact.tangential_force.allFinite())
    throw Error("stress: contact " + std::to_string(index) + " has normal force " +
                std::to_string(contact.normal_force) + " N and tangential force (" +
                std::to_string(contact.tangential_force.x()) + ", " +
                std::to_string(contact.tangential_force.y()) + ", " +
                std::to_string(contact.tangential_force.z()) + ") N; expected finite values");
  const Vec3 scaled = (contact.normal_force / branch_length(contact, index)) * contact.branch;
  const Vec3& l = contact.branch;
  if (contact.tangential_force != Vec3::Zero())
    return l * (scaled + contact.tangential_force).transpose();
  const double xy = scaled.x() * l.y(), yz = scaled.y() * l.z(), zx = scaled.z() * l.x();
  Mat3 dyad;
  dyad << scaled.x() * l.x(), xy, zx, xy, scaled.y() * l.y(), yz, zx, yz, scaled.z() * l.z();
  return dyad;
}

}  // namespace

Mat3 contact_stress(const ContactList& contacts, double volume) {
  if (!(volume > 0.0) || !std::isfinite(volume))
    throw Error("stress: volume " + std::to_string(volume) + " m^3; expected finite and > 0");
  Mat3 sigma = Mat3::Zero();
  for (std::size_t c = 0; c < contacts.size(); ++c) sigma += contact_dyad(contacts[c], c);
  return sigma / volume;
}

std::vector<Mat3> particle_stress(const ContactList& contacts, const std::vector<double>& radius) {
  std::vector<Mat3> stress(radius.size(), Mat3::Zero());
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    check_contact_particles(contacts[c], c, radius.size());
    const Mat3 half = 0.5 * contact_dyad(contacts[c], c);
    stress[static_cast<std::size_t>(contacts[c].i)] += half;
    stress[static_cast<std::size_t>(contacts[c].j)] += half;
  }
  for (std::size_t i = 0; i < radius.size(); ++i) stress[i] /= sphere_volume(radius[i]);
  return stress;
}

double stiffness_scale(const NormalLaw& law, double mean_radius) {
  if (!(mean_radius > 0.0) || !std::isfinite(mean_radius))
    throw Error("stiffness scale: mean radius " + std::to_string(mean_radius) +
                " m; expected finite and > 0");
  return law.stiffness_scale(mean_radius);
}

}  // namespace anisogran
