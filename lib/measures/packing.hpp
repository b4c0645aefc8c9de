// Scalar summaries of a packing: particle volumes, volume fraction, mean radius, overlaps
// (section 2.1 of the paper).
#pragma once

#include <algorithm>
#include <numbers>

#include "core/state.hpp"
#include "measures/contact.hpp"

namespace anisogran {

// V_P = (4/3) pi r^3, m^3.
inline double sphere_volume(double radius) {
  return 4.0 / 3.0 * std::numbers::pi * radius * radius * radius;
}

// nu = (1/V) sum_P V_P. Throws Error if there are no particles or the box volume is not positive.
double volume_fraction(const Particles& particles, const PeriodicBox& box);

// <r>, m. Throws Error if there are no particles.
double mean_radius(const Particles& particles);

// delta / min(r_i, r_j): a contact's overlap relative to the smaller sphere, 1.
inline double relative_overlap(double overlap, double radius_i, double radius_j) {
  return overlap / std::min(radius_i, radius_j);
}

struct OverlapStatistics {
  double mean_overlap = 0;          // m, over contacts (pairs); 0 without contacts
  double max_overlap = 0;           // m
  double max_relative_overlap = 0;  // max of delta / min(r_i, r_j), 1
};

// Throws Error if a contact names a particle outside the list or has a non-finite overlap.
OverlapStatistics overlap_statistics(const Particles& particles, const ContactList& contacts);

}  // namespace anisogran
