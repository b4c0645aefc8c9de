#include "protocols/compression.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>

#include "measures/packing.hpp"
#include "protocols/path_steps.hpp"
#include "protocols/progress.hpp"
#include "protocols/recorder.hpp"

namespace anisogran {

namespace {

// The volume fractions to stop at, in travel order, the target last. Throws Error for a target
// outside (0, 1), a non-positive rate or a snapshot outside the travelled range.
std::vector<double> ordered_stops(double start, const CompressionOptions& options) {
  const double target = options.target_volume_fraction;
  if (!(target > 0 && target < 1)) {
    std::ostringstream message;
    message << "compress: --nu " << target << " is not a volume fraction in (0, 1)";
    throw Error(message.str());
  }
  if (!(options.volumetric_strain_rate > 0) || !std::isfinite(options.volumetric_strain_rate)) {
    std::ostringstream message;
    message << "compress: --rate " << options.volumetric_strain_rate
            << " must be a positive volumetric strain rate [1/s]";
    throw Error(message.str());
  }
  const bool loading = target > start;
  std::vector<double> stops = options.snapshot_volume_fractions;
  for (double nu : stops)
    if (!(loading ? (nu > start && nu < target) : (nu < start && nu > target))) {
      std::ostringstream message;
      message << "compress: --snapshot at nu = " << nu
              << " is not strictly between the start, nu = " << start
              << ", and the target, nu = " << target;
      throw Error(message.str());
    }
  std::sort(stops.begin(), stops.end());
  if (!loading) std::reverse(stops.begin(), stops.end());
  stops.push_back(target);
  return stops;
}

// Where the loop over the stops is, as the cursor (engine/checkpoint.hpp) keeps it: the stop, in
// its deformation (phase 0) or its relaxation (phase 1), with the relaxations done so far.
struct LoopPosition {
  std::size_t stop = 0;
  int phase = 0;
};

std::string relaxation_key(std::size_t r) {
  return "compress.relaxation_" + std::to_string(r) + ".";
}

void write_cursor(Cursor& cursor, LoopPosition at, const std::vector<RelaxResult>& relaxations) {
  cursor["compress.stop"] = static_cast<double>(at.stop);
  cursor["compress.phase"] = at.phase;
  cursor["compress.relaxations"] = static_cast<double>(relaxations.size());
  for (std::size_t r = 0; r < relaxations.size(); ++r) {
    const std::string key = relaxation_key(r);
    const RelaxResult& relaxed = relaxations[r];
    cursor[key + "equilibrium"] = relaxed.stopped_by == RelaxStop::equilibrium ? 1.0 : 0.0;
    cursor[key + "steps"] = static_cast<double>(relaxed.steps);
    cursor[key + "kinetic_ratio"] = relaxed.ratios.kinetic_ratio;
    cursor[key + "force_ratio"] = relaxed.ratios.force_ratio;
  }
}

// The mirror of write_cursor(): the position, and the relaxations appended to `relaxations`.
// Throws Error for a position past the path's `stop_count` stops.
LoopPosition read_cursor(const Cursor& cursor, std::size_t stop_count,
                         std::vector<RelaxResult>& relaxations) {
  const LoopPosition at{static_cast<std::size_t>(cursor.at("compress.stop")),
                        static_cast<int>(cursor.at("compress.phase"))};
  const auto done = static_cast<std::size_t>(cursor.at("compress.relaxations"));
  for (std::size_t r = 0; r < done; ++r) {
    const std::string key = relaxation_key(r);
    RelaxResult relaxed;
    relaxed.stopped_by =
        cursor.at(key + "equilibrium") != 0 ? RelaxStop::equilibrium : RelaxStop::step_limit;
    relaxed.steps = static_cast<std::int64_t>(cursor.at(key + "steps"));
    relaxed.ratios = {cursor.at(key + "kinetic_ratio"), cursor.at(key + "force_ratio")};
    relaxations.push_back(relaxed);
  }
  if (at.stop >= stop_count || at.phase < 0 || at.phase > 1)
    throw Error("compress: the checkpoint's stop is past the path");
  return at;
}

// The box's path from the current volume fraction to `stop`, each axis at `axis_rate`: nu V =
// solid volume is fixed, so each axis changes by (1/3) ln(nu_stop / nu_now) (compression
// positive). A run already at the stop (to round-off) needs no deformation, only the relaxation.
void set_path_to(Simulation& simulation, double stop, double axis_rate) {
  const double now = volume_fraction(simulation.state().particles, simulation.box());
  const double axis_strain = std::log(stop / now) / 3.0;
  if (std::abs(axis_strain) > 1e-14)
    simulation.set_strain_path(StrainPath().then_until(Vec3::Constant(axis_rate), 0, axis_strain));
}

}  // namespace

CompressionResult compress_isotropically(const PackingState& initial, const Scene& scene,
                                         const CompressionOptions& options,
                                         const SnapshotCallback& on_snapshot,
                                         Checkpoints* checkpoints) {
  const double start = volume_fraction(initial.particles, initial.box);
  const double target = options.target_volume_fraction;
  const std::vector<double> stops = ordered_stops(start, options);
  const bool loading = target > start;

  Simulation simulation(initial, scene, options.simulation);
  // Each axis changes by (1/3) ln(nu_end / nu_now) (set_path_to); the engine meets that strain
  // exactly at the end of the segment.
  const double axis_rate = (loading ? 1.0 : -1.0) * options.volumetric_strain_rate / 3.0;
  const double total_axis_strain = std::log(target / start) / 3.0;
  std::ostringstream goal;
  goal << "nu = " << target << " from nu = " << start;
  const std::int64_t total_steps =
      bounded_path_steps(std::abs(total_axis_strain / axis_rate), simulation.time_step(), "--rate",
                         options.volumetric_strain_rate, goal.str());
  const std::int64_t interval = options.series_interval > 0
                                    ? options.series_interval
                                    : std::max<std::int64_t>(1, total_steps / 200);

  CompressionResult result;
  SeriesRecorder recorder({column::relaxed});  // 1 on rows taken right after a relaxation
  recorder.series().attributes["branch"] = loading ? "loading" : "unloading";
  recorder.series().attributes["volumetric_strain_rate"] =
      std::to_string(options.volumetric_strain_rate);
  // A resumed run continues where its cursor says, with the relaxations done so far.
  LoopPosition resumed_at;
  bool resumed = false;
  if (checkpoints) {
    checkpoints->series = &recorder.series();
    resumed = checkpoints->resume_into(simulation, &recorder.series());
    if (resumed) resumed_at = read_cursor(checkpoints->cursor, stops.size(), result.relaxations);
  }
  if (!resumed) recorder.record(simulation, {0.0});
  Progress progress(loading ? "compress" : "decompress", total_steps, options.quiet);
  const std::int64_t first_step = simulation.step();
  bool relaxing = false;  // the series follows the compression, not the relaxations
  // Progress counts the steps of the volume change only (the snapshots' relaxations are not in
  // total_steps); their time is in the rate, so the ETA includes the relaxations to come.
  std::int64_t relaxation_steps = 0;
  for (const RelaxResult& done : result.relaxations) relaxation_steps += done.steps;
  simulation.set_observer(interval, [&](const Simulation& running) {
    if (relaxing) return;
    const Measurement m = recorder.record(running, {0.0});
    std::ostringstream detail;
    detail << "nu = " << m.volume_fraction << ", P* = " << m.scaled_pressure;
    progress.update(running.step() - first_step - relaxation_steps, detail.str());
  });
  const auto set_cursor = [&](std::size_t k, int now_phase) {
    if (checkpoints) write_cursor(checkpoints->cursor, {k, now_phase}, result.relaxations);
  };

  for (std::size_t k = resumed_at.stop; k < stops.size(); ++k) {
    if (!resumed) set_path_to(simulation, stops[k], axis_rate);
    const bool relaxation_pending = resumed && resumed_at.phase == 1;
    resumed = false;
    if (!relaxation_pending) {
      set_cursor(k, 0);
      advance_path(simulation, checkpoints);
    }
    const bool is_snapshot = k + 1 < stops.size();
    if (is_snapshot || options.relax_at_end) {
      relaxing = true;
      set_cursor(k, 1);
      result.relaxations.push_back(
          relax(simulation, options.relax_method, options.relax_criteria, checkpoints));
      relaxation_steps += result.relaxations.back().steps;
      relaxing = false;
      if (!options.quiet)
        std::cerr << "compress: relaxed at nu = " << stops[k] << ": "
                  << describe(result.relaxations.back()) << "\n";
      recorder.record(simulation, {1.0});
    }
    if (is_snapshot && on_snapshot) on_snapshot(stops[k], simulation.state());
  }
  if (checkpoints) checkpoints->series = nullptr;
  if (!options.relax_at_end) recorder.record(simulation, {0.0});
  simulation.set_observer(0, {});
  result.state = simulation.state();
  result.series = recorder.series();
  return result;
}

}  // namespace anisogran
