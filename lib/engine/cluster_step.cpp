// The first half step of the cluster layout in AVX-512 registers (engine/cluster_pairs.hpp,
// first_half_step_staged): four particles' twelve coordinates, as stored (x0 y0 z0 x1 | y1 z1 x2
// y2 | z2 x3 y3 z3), in three 256-bit registers, through engine/verlet.hpp's expression.
#include <immintrin.h>

#include <algorithm>

#include "engine/cluster_pairs.hpp"
#include "engine/verlet.hpp"

namespace anisogran {
namespace {

constexpr std::size_t kWidth = ClusterPairs::kWidth;

// The step's constants in registers, made once a step: the time steps, and the per-axis factors
// in the pattern of the stored coordinates (x y z x | y z x y | z x y z).
struct StepRegisters {
  __m256d half_dt, dt, two;
  __m256d scale[3], stretch[3];
};

ANISOGRAN_CLUSTER_TARGET StepRegisters registers_of(const FirstHalfStep& step) {
  StepRegisters out;
  out.half_dt = _mm256_set1_pd(step.half_dt);
  out.dt = _mm256_set1_pd(step.dt);
  out.two = _mm256_set1_pd(2.0);
  const double* factor[2] = {step.scale, step.stretch};
  __m256d* to[2] = {out.scale, out.stretch};
  for (std::size_t q = 0; q < 2; ++q) {  // a loop, not a lambda: a lambda has no target
    const double* s = factor[q];
    to[q][0] = _mm256_setr_pd(s[0], s[1], s[2], s[0]);
    to[q][1] = _mm256_setr_pd(s[1], s[2], s[0], s[1]);
    to[q][2] = _mm256_setr_pd(s[2], s[0], s[1], s[2]);
  }
  return out;
}

// Cluster c (particles 4c .. 4c + 3); returns the largest |u_i|^2 of its particles.
ANISOGRAN_CLUSTER_TARGET double first_half_of_a_cluster(const FirstHalfStep& step,
                                                        const StepRegisters& constants,
                                                        std::size_t c, double* operands) {
  const std::size_t at = 3 * kWidth * c;  // its first coordinate
  // 1/m of the four particles, spread over their coordinates: m0 m0 m0 m1 | m1 m1 m2 m2 | ...
  const __m256d inverse_mass = _mm256_loadu_pd(step.inverse_mass + kWidth * c);
  const __m256d spread[3] = {_mm256_permute4x64_pd(inverse_mass, 0x40),   // 0 0 0 1
                             _mm256_permute4x64_pd(inverse_mass, 0xA5),   // 1 1 2 2
                             _mm256_permute4x64_pd(inverse_mass, 0xFE)};  // 2 3 3 3
  alignas(32) double u2[3 * kWidth];
  for (std::size_t r = 0; r < 3; ++r) {
    const std::size_t k = at + 4 * r;
    __m256d v = _mm256_loadu_pd(step.v + k), x = _mm256_loadu_pd(step.x + k), v_predicted;
    const __m256d u = first_half_of_a_coordinate(
        _mm256_loadu_pd(step.f + k), spread[r], v, x, v_predicted, constants.half_dt, constants.two,
        constants.dt, constants.scale[r], constants.stretch[r], _mm256_loadu_pd(step.x_build + k));
    _mm256_storeu_pd(step.v + k, v);
    _mm256_storeu_pd(step.x + k, x);
    _mm256_storeu_pd(step.v_predicted + k, v_predicted);
    _mm256_store_pd(u2 + 4 * r, u * u);
  }
  double largest = 0.0;
  for (std::size_t p = 0; p < kWidth; ++p) {
    // first_half_step's sum, 0 + u_x^2 + u_y^2 + u_z^2 in that order; std::max's comparison.
    const double sum = ((0.0 + u2[3 * p]) + u2[3 * p + 1]) + u2[3 * p + 2];
    largest = std::max(largest, sum);
    ClusterScratch::stage(operands, kWidth * c + p, step.x, step.v_predicted);
  }
  return largest;
}

}  // namespace

ANISOGRAN_CLUSTER_TARGET double first_half_of_clusters(const FirstHalfStep& step, std::size_t begin,
                                                       std::size_t end, double* operands) {
  const StepRegisters constants = registers_of(step);
  const std::size_t whole = step.particles / kWidth;  // clusters of four particles
  double largest = 0.0;
  for (std::size_t c = begin; c < std::min(end, whole); ++c)
    largest = std::max(largest, first_half_of_a_cluster(step, constants, c, operands));
  if (end > whole)  // the last, partial cluster: particle by particle
    for (std::size_t i = kWidth * whole; i < step.particles; ++i) {
      largest = std::max(largest, first_half_step(step, i));
      ClusterScratch::stage(operands, i, step.x, step.v_predicted);
    }
  return largest;
}

double first_half_step_staged(const FirstHalfStep& step, double* operands) {
  return max_over_cluster_chunks(step.particles, [&](std::size_t begin, std::size_t end) {
    return first_half_of_clusters(step, begin, end, operands);
  });
}

}  // namespace anisogran
