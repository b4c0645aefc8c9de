// The first half step of the cluster layout in AVX-512 registers (engine/cluster_pairs.hpp,
// first_half_step_staged): four particles' twelve coordinates, as stored (x0 y0 z0 x1 | y1 z1 x2
// y2 | z2 x3 y3 z3), in three 256-bit registers, through engine/verlet.hpp's expression.
#include <immintrin.h>

#include <algorithm>

#include "engine/cluster_pairs.hpp"
#include "engine/parallel.hpp"
#include "engine/verlet.hpp"

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"

namespace anisogran {
namespace {

#define ANISOGRAN_STEP_TARGET __attribute__((target("avx512f,avx512dq,avx512vl")))

constexpr std::size_t kWidth = ClusterPairs::kWidth;

// Particle i's new position and predicted velocity into its lane of the operands.
void stage(const FirstHalfStep& step, std::size_t i, double* operands) {
  double* lane = operands + ClusterScratch::operand(i, 0);
  for (std::size_t a = 0; a < 3; ++a) {
    lane[a * kWidth] = step.x[3 * i + a];
    lane[(ClusterScratch::kVelocity + a) * kWidth] = step.v_predicted[3 * i + a];
  }
}

// Cluster c (particles 4c .. 4c + 3); returns the largest |u_i|^2 of its particles.
ANISOGRAN_STEP_TARGET double first_half_of_a_cluster(const FirstHalfStep& step, std::size_t c,
                                                     const __m256d pattern[2][3],
                                                     double* operands) {
  const std::size_t at = 3 * kWidth * c;  // its first coordinate
  const __m256d half_dt = _mm256_set1_pd(step.half_dt), dt = _mm256_set1_pd(step.dt),
                two = _mm256_set1_pd(2.0);
  // 1/m of the four particles, spread over their coordinates: m0 m0 m0 m1 | m1 m1 m2 m2 | ...
  const __m256d inverse_mass = _mm256_loadu_pd(step.inverse_mass + kWidth * c);
  const __m256d spread[3] = {_mm256_permute4x64_pd(inverse_mass, 0x40),   // 0 0 0 1
                             _mm256_permute4x64_pd(inverse_mass, 0xA5),   // 1 1 2 2
                             _mm256_permute4x64_pd(inverse_mass, 0xFE)};  // 2 3 3 3
  alignas(32) double u2[3 * kWidth];
  for (std::size_t r = 0; r < 3; ++r) {
    const std::size_t k = at + 4 * r;
    __m256d v = _mm256_loadu_pd(step.v + k), x = _mm256_loadu_pd(step.x + k), v_predicted;
    const __m256d u = first_half_of_a_coordinate(_mm256_loadu_pd(step.f + k), spread[r], v, x,
                                                 v_predicted, half_dt, two, dt, pattern[0][r],
                                                 pattern[1][r], _mm256_loadu_pd(step.x_build + k));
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
    stage(step, kWidth * c + p, operands);
  }
  return largest;
}

}  // namespace

ANISOGRAN_STEP_TARGET double first_half_step_staged(const FirstHalfStep& step, double* operands) {
  // The per-axis factors in the pattern of the stored coordinates: x y z x | y z x y | z x y z.
  __m256d pattern[2][3];
  const double* factor[2] = {step.scale, step.stretch};
  for (std::size_t q = 0; q < 2; ++q) {
    const double* s = factor[q];
    pattern[q][0] = _mm256_setr_pd(s[0], s[1], s[2], s[0]);
    pattern[q][1] = _mm256_setr_pd(s[1], s[2], s[0], s[1]);
    pattern[q][2] = _mm256_setr_pd(s[2], s[0], s[1], s[2]);
  }
  const std::int64_t clusters = static_cast<std::int64_t>(step.particles / kWidth);
  double largest = 0.0;
#pragma omp parallel for schedule(static) \
    reduction(max                         \
              : largest) if (static_cast <std::int64_t>(step.particles) > kParallelMinimum)
  for (std::int64_t c = 0; c < clusters; ++c)
    largest = std::max(
        largest, first_half_of_a_cluster(step, static_cast<std::size_t>(c), pattern, operands));
  for (std::size_t i = kWidth * static_cast<std::size_t>(clusters); i < step.particles; ++i) {
    largest = std::max(largest, first_half_step(step, i));
    stage(step, i, operands);
  }
  return largest;
}

}  // namespace anisogran

#pragma GCC diagnostic pop
