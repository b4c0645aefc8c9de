// A perturbation of a state's velocities, to measure how well a protocol defines its outcome.
// A relaxation through contact openings and rearrangements is chaotic: two runs from states that
// differ at round-off level end in different (equally valid) equilibria. The spread of outcomes
// over a few perturbed starts is the protocol's own reproducibility, the noise floor against
// which a cheaper protocol is judged "the same" (docs/accuracy.md, "Reproducibility").
#pragma once

#include <cstdint>

#include "core/state.hpp"

namespace anisogran {

// Adds relative * v_rms * n to every velocity component, n standard normal (seeded, the same on
// every platform), v_rms the root-mean-square velocity component of the state; the perturbation's
// net momentum is removed, so that the total momentum is unchanged. Angular velocities are left as
// they are. relative = 0 leaves the velocities unchanged bit for bit. Throws Error when relative
// is negative or not finite, or when relative > 0 and every velocity is zero (no scale).
void perturb_velocities(Particles& particles, double relative, std::uint64_t seed);

}  // namespace anisogran
