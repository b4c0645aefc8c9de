// Isotropic, strain-controlled compression or decompression of a packing (section 3 of the
// paper): the box shrinks (or grows) equally along every axis at a constant true volumetric
// strain rate until the target volume fraction, optionally writing a relaxed state at each
// requested volume fraction on the way, and a series of measurements. The paper's protocol,
// gas -> 0.640 (relax) -> 0.82 -> 0.640, is three calls.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "core/series.hpp"
#include "core/state.hpp"
#include "engine/checkpoint.hpp"
#include "engine/relax.hpp"
#include "engine/simulation.hpp"
#include "scene/scene.hpp"

namespace anisogran {

struct CompressionOptions {
  double target_volume_fraction = 0.64;
  // |d eps_v / dt| = |sum of the three axes' true strain rates|, 1/s (each axis gets a third).
  double volumetric_strain_rate = 10.0;
  // Volume fractions strictly between the start and the target at which the run stops, relaxes
  // and hands the relaxed state to the snapshot callback before it goes on.
  std::vector<double> snapshot_volume_fractions;
  bool relax_at_end = false;
  RelaxMethod relax_method = RelaxMethod::damped_dynamics;
  RelaxCriteria relax_criteria;
  std::int64_t series_interval = 0;  // steps between series rows; 0: about 200 rows in all
  bool quiet = false;                // progress on stderr unless quiet
  SimulationOptions simulation;
};

struct CompressionResult {
  PackingState state;  // at the target (relaxed if relax_at_end)
  Series series;       // measurements along the way; attribute "branch": loading|unloading
  std::vector<RelaxResult> relaxations;  // one per snapshot, then the final one if requested
};

using SnapshotCallback = std::function<void(double volume_fraction, const PackingState& state)>;

// Throws Error for a target outside (0, 1), a snapshot outside the travelled range, or a
// non-positive rate; and whatever the engine throws on a blow-up.
// With checkpoints: safe points along the path and in every relaxation (cursor "compress.*"
// and "relax.*"); a pending saved run is continued from.
CompressionResult compress_isotropically(const PackingState& initial, const Scene& scene,
                                         const CompressionOptions& options,
                                         const SnapshotCallback& on_snapshot = {},
                                         Checkpoints* checkpoints = nullptr);

}  // namespace anisogran
