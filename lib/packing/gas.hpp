// The initial granular gas of section 3 of the paper: spheres placed at random,
// without overlap, at a low volume fraction in a periodic cubic box, with random
// velocities, so that they can exchange places before compression.
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/state.hpp"

namespace anisogran {

struct GasParameters {
  std::size_t particle_count = 9261;  // N (= 21^3 in the paper)
  double mean_radius = 1e-3;          // <r>, m
  double polydispersity = 3.0;        // w = r_max / r_min, radii uniform in [r_min, r_max]
  double density = 2000.0;            // rho, kg/m^3
  double volume_fraction = 0.3;       // nu of the gas
  double velocity_rms = 0.1;          // root-mean-square of each velocity component, m/s
  std::uint64_t seed = 1;
  // Random sequential addition gives up on a particle after this many rejected
  // positions; the request is then reported as too dense to place.
  std::size_t max_attempts_per_particle = 20000;
};

// Smallest and largest radius of the uniform distribution with mean <r> and width w:
// r_min = 2<r>/(1+w), r_max = w r_min.
double smallest_radius(double mean_radius, double polydispersity);
double largest_radius(double mean_radius, double polydispersity);

// Throws Error naming the option (--n, --w, ...) and the range when a parameter is out of range.
void check_gas_parameters(const GasParameters& parameters);

// Throws Error naming the parameter when a request is out of range or cannot be
// placed without overlap.
PackingState generate_gas(const GasParameters& parameters);

}  // namespace anisogran
