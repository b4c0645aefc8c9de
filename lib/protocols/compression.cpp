#include "protocols/compression.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "measures/packing.hpp"
#include "protocols/command_line.hpp"
#include "protocols/progress.hpp"
#include "protocols/recorder.hpp"

namespace anisogran {

CompressionResult compress_isotropically(const PackingState& initial, const Scene& scene,
                                         const CompressionOptions& options,
                                         const SnapshotCallback& on_snapshot) {
  const double start = volume_fraction(initial.particles, initial.box);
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

  Simulation simulation(initial, scene, options.simulation);
  // nu V = solid volume is fixed, so each axis must change by (1/3) ln(nu_end / nu_now)
  // (compression positive); the engine meets that strain exactly at the end of the segment.
  const double axis_rate = (loading ? 1.0 : -1.0) * options.volumetric_strain_rate / 3.0;
  const double total_axis_strain = std::log(target / start) / 3.0;
  const auto total_steps = static_cast<std::int64_t>(
      std::ceil(std::abs(total_axis_strain / axis_rate) / simulation.time_step()));
  const std::int64_t interval = options.series_interval > 0
                                    ? options.series_interval
                                    : std::max<std::int64_t>(1, total_steps / 200);

  CompressionResult result;
  SeriesRecorder recorder({std::pair<std::string, std::string>{
      "relaxed", "1"}});  // 1 on rows taken right after a relaxation
  recorder.series().attributes["branch"] = loading ? "loading" : "unloading";
  recorder.series().attributes["volumetric_strain_rate"] =
      std::to_string(options.volumetric_strain_rate);
  recorder.record(simulation, {0.0});
  Progress progress(loading ? "compress" : "decompress", total_steps, options.quiet);
  const std::int64_t first_step = simulation.step();
  bool relaxing = false;  // the series follows the compression, not the relaxations
  // Progress counts the steps of the volume change only (the snapshots' relaxations are not in
  // total_steps); their time is in the rate, so the ETA includes the relaxations to come.
  std::int64_t relaxation_steps = 0;
  simulation.set_observer(interval, [&](const Simulation& running) {
    if (relaxing) return;
    const Measurement m = recorder.record(running, {0.0});
    std::ostringstream detail;
    detail << "nu = " << m.volume_fraction << ", P* = " << m.scaled_pressure;
    progress.update(running.step() - first_step - relaxation_steps, detail.str());
  });

  for (std::size_t k = 0; k < stops.size(); ++k) {
    const double now = volume_fraction(simulation.state().particles, simulation.box());
    const double axis_strain = std::log(stops[k] / now) / 3.0;
    // A start already at the target (to round-off) needs no deformation, only the relaxation.
    if (std::abs(axis_strain) > 1e-14) {
      simulation.set_strain_path(
          StrainPath().then_until(Vec3::Constant(axis_rate), 0, axis_strain));
      simulation.advance_path();
    }
    const bool is_snapshot = k + 1 < stops.size();
    if (is_snapshot || options.relax_at_end) {
      relaxing = true;
      result.relaxations.push_back(relax(simulation, options.relax_method, options.relax_criteria));
      relaxation_steps += result.relaxations.back().steps;
      relaxing = false;
      if (!options.quiet)
        std::cerr << "compress: relaxed at nu = " << stops[k] << ": "
                  << describe(result.relaxations.back()) << "\n";
      recorder.record(simulation, {1.0});
    }
    if (is_snapshot && on_snapshot) on_snapshot(stops[k], simulation.state());
  }
  if (!options.relax_at_end) recorder.record(simulation, {0.0});
  simulation.set_observer(0, {});
  result.state = simulation.state();
  result.series = recorder.series();
  return result;
}

}  // namespace anisogran
