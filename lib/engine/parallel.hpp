// Loops over particles on the OpenMP threads, with a static partition. Small systems run on
// the calling thread: starting even a serialised OpenMP region costs more than their work.
// The engine's results do not depend on which path, or how many threads, ran.
#pragma once

#include <algorithm>
#include <cstdint>

namespace anisogran {

inline constexpr std::int64_t kParallelMinimum = 512;  // particles

// body(i) for i in [0, n).
template <class Body>
void for_each_particle(std::int64_t n, const Body& body) {
  if (n > kParallelMinimum) {
#pragma omp parallel for schedule(static)
    for (std::int64_t i = 0; i < n; ++i) body(static_cast<std::size_t>(i));
  } else {
    for (std::int64_t i = 0; i < n; ++i) body(static_cast<std::size_t>(i));
  }
}

// max over i in [0, n) of body(i), and 0 for n = 0 (max is exact, so any order gives the same).
template <class Body>
double max_over_particles(std::int64_t n, const Body& body) {
  double result = 0.0;
  if (n > kParallelMinimum) {
#pragma omp parallel for schedule(static) reduction(max : result)
    for (std::int64_t i = 0; i < n; ++i)
      result = std::max(result, body(static_cast<std::size_t>(i)));
  } else {
    for (std::int64_t i = 0; i < n; ++i)
      result = std::max(result, body(static_cast<std::size_t>(i)));
  }
  return result;
}

}  // namespace anisogran
