// The step count of a deformation path, bounded: a rate too small to be a run is refused as a
// command-line error instead of becoming a run that never ends or, past 2^63 steps, no run at all.
#pragma once

#include <cstdint>
#include <string>

#include "core/types.hpp"

namespace anisogran {

// The most time steps one compress or shear run may take for its deformation (docs/tools.md,
// "Rates"): about a day at 1e5 steps per second, far beyond any run of the paper; a rate so small
// that its path would need more is a mistake, not a run (1e-13 would need ~1e16 steps, and the
// step count overflowed into a run of no steps).
inline constexpr double kMaximumPathSteps = 1e10;

// The time steps of a deformation lasting `duration` seconds at time step `time_step`; throws
// UsageError (exit 2) naming `option` = `value` (e.g. "--rate", 1e-13), what the path reaches
// (`goal`, e.g. "nu = 0.71") and the count, when that is more than kMaximumPathSteps.
std::int64_t bounded_path_steps(double duration, double time_step, const std::string& option,
                                double value, const std::string& goal);

}  // namespace anisogran
