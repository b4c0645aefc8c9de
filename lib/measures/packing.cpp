#include "measures/packing.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace anisogran {

double volume_fraction(const Particles& particles, const PeriodicBox& box) {
  if (particles.size() == 0) throw Error("volume fraction: no particles; expected N >= 1");
  const double volume = box.volume();
  if (!(volume > 0.0) || !std::isfinite(volume))
    throw Error("volume fraction: box volume " + std::to_string(volume) +
                " m^3; expected finite and > 0");
  double solid = 0;
  for (const double r : particles.radius) solid += sphere_volume(r);
  return solid / volume;
}

double mean_radius(const Particles& particles) {
  if (particles.size() == 0) throw Error("mean radius: no particles; expected N >= 1");
  double sum = 0;
  for (const double r : particles.radius) sum += r;
  return sum / static_cast<double>(particles.size());
}

OverlapStatistics overlap_statistics(const Particles& particles, const ContactList& contacts) {
  OverlapStatistics result;
  double sum = 0;
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    const Contact& contact = contacts[c];
    check_contact_particles(contact, c, particles.size());
    if (!std::isfinite(contact.overlap))
      throw Error("contact " + std::to_string(c) + " has overlap " +
                  std::to_string(contact.overlap) + " m; expected a finite value");
    sum += contact.overlap;
    result.max_overlap = std::max(result.max_overlap, contact.overlap);
    result.max_relative_overlap = std::max(
        result.max_relative_overlap,
        relative_overlap(contact.overlap, particles.radius[static_cast<std::size_t>(contact.i)],
                         particles.radius[static_cast<std::size_t>(contact.j)]));
  }
  if (!contacts.empty()) result.mean_overlap = sum / static_cast<double>(contacts.size());
  return result;
}

}  // namespace anisogran
