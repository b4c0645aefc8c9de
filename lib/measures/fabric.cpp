#include "measures/fabric.hpp"

#include <cmath>
#include <string>

#include "measures/packing.hpp"

namespace anisogran {

namespace {

// Symmetric n (x) n of contact c, times weight, added to the upper triangle a[0..5] =
// (xx, yy, zz, xy, yz, zx).
void add_normal_dyad(const Contact& contact, std::size_t c, double weight, double (&a)[6]) {
  const double length = branch_length(contact, c);
  const Vec3 scaled = (weight / (length * length)) * contact.branch;
  const Vec3& l = contact.branch;
  a[0] += scaled.x() * l.x();
  a[1] += scaled.y() * l.y();
  a[2] += scaled.z() * l.z();
  a[3] += scaled.x() * l.y();
  a[4] += scaled.y() * l.z();
  a[5] += scaled.z() * l.x();
}

Mat3 symmetric_from(const double (&a)[6]) {
  Mat3 m;
  m << a[0], a[3], a[5], a[3], a[1], a[4], a[5], a[4], a[2];
  return m;
}

}  // namespace

Mat3 fabric_tensor(const Particles& particles, const ContactList& contacts, double volume) {
  if (!(volume > 0.0) || !std::isfinite(volume))
    throw Error("fabric: volume " + std::to_string(volume) + " m^3; expected finite and > 0");
  double a[6] = {0, 0, 0, 0, 0, 0};
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    const Contact& contact = contacts[c];
    check_contact_particles(contact, c, particles.size());
    const double weight = sphere_volume(particles.radius[static_cast<std::size_t>(contact.i)]) +
                          sphere_volume(particles.radius[static_cast<std::size_t>(contact.j)]);
    add_normal_dyad(contact, c, weight, a);
  }
  return symmetric_from(a) / volume;
}

Mat3 orientation_fabric(const ContactList& contacts) {
  if (contacts.empty()) return Mat3::Zero();
  double a[6] = {0, 0, 0, 0, 0, 0};
  for (std::size_t c = 0; c < contacts.size(); ++c) add_normal_dyad(contacts[c], c, 1.0, a);
  return symmetric_from(a) / static_cast<double>(contacts.size());
}

Mat3 normalized_fabric(const Mat3& fabric) {
  const double trace = fabric.trace();
  return trace > 0.0 ? Mat3(fabric / trace) : Mat3::Zero();
}

double g3_factor(double isotropic_fabric, double volume_fraction, double coordination_number) {
  const double denominator = volume_fraction * coordination_number;
  return denominator > 0.0 ? isotropic_fabric / denominator : 0.0;
}

}  // namespace anisogran
