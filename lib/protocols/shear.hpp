// Undrained (volume-conserving) pure shear of section 3 of the paper,
//   E_dot = eps_dot diag(-1, +1, 0)   (compression positive: x expands, y compresses),
// from any state, along a path of turning points in eps_dev (monotonic: one point; cyclic:
// load, reverse, reload), writing states at requested eps_dev and a series of measurements.
// On this path eps_dev = sqrt(2) eps_yy (Eq. (devQ) with Fsgn = sgn(eps_yy - eps_xx)).
#pragma once

#include <functional>
#include <vector>

#include "core/series.hpp"
#include "core/state.hpp"
#include "engine/checkpoint.hpp"
#include "engine/simulation.hpp"
#include "scene/scene.hpp"

namespace anisogran {

struct ShearOptions {
  // eps_dot, 1/s (the paper's "28.39", read as 1/s: docs/paper_notes.md)
  double strain_rate = 28.39;
  // eps_dev at the end of each leg, measured from the start state's box strain; a sign change
  // of the direction between legs is a strain reversal. E.g. {0.4} or {0.4, -0.4, 0.0}.
  std::vector<double> turning_points{0.4};
  // eps_dev values at which the callback receives the (unrelaxed) state: each the first time
  // the path reaches it.
  std::vector<double> snapshot_strains;
  std::int64_t series_interval = 0;  // steps between rows; 0: about 400 rows in all
  bool quiet = false;
  SimulationOptions simulation;
};

struct ShearResult {
  PackingState state;  // at the end of the path
  Series series;       // measure's columns plus "leg" (0, 1, 2, ... along the turning points)
};

using ShearSnapshotCallback = std::function<void(double deviatoric_strain, const PackingState&)>;

// Throws Error for a non-positive rate, an empty path, a leg of zero length, a snapshot the
// path never reaches, or a turning point beyond the box's limit (a box length would fall to
// twice the neighbour range 2 r_max + skin): checked before the first step.
// With checkpoints: safe points along every leg (cursor "shear.*"), and a pending saved run is
// continued from (its snapshots already written are not written again).
ShearResult shear_undrained(const PackingState& initial, const Scene& scene,
                            const ShearOptions& options,
                            const ShearSnapshotCallback& on_snapshot = {},
                            Checkpoints* checkpoints = nullptr);

}  // namespace anisogran
