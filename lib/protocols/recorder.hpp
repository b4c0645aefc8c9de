// A series of measurements taken along a run: each row is lib/measures' measurement of the
// simulation's current state (the same code as the `measure` tool), plus the run's own columns.
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "core/series.hpp"
#include "engine/simulation.hpp"
#include "measures/measure.hpp"

namespace anisogran {

class SeriesRecorder {
 public:
  // extra_columns: registry columns (lib/core/columns.yaml) the caller appends to each row, after
  // the measurement's columns.
  explicit SeriesRecorder(std::vector<Column> extra_columns = {});

  // Measures the simulation now and appends a row (none if the last row is of the same step);
  // returns the measurement.
  Measurement record(const Simulation& simulation, const std::vector<double>& extra_values = {});

  Series& series() { return series_; }
  const Series& series() const { return series_; }

 private:
  std::size_t extra_count_;
  Series series_;
};

// The accuracy of a driven run read off its series (the file's run record, docs/format.md):
//   max_relative_overlap  largest overlap / <r> in any row;
//   volume_drift          largest |V / V_first - 1| over the rows: 0 to round-off on an
//                         isochoric path, the applied volume change on a compression.
std::map<std::string, double> path_run_record(const Series& series);

// The measurement of the simulation's current state, without recording it.
Measurement measure_simulation(const Simulation& simulation);

}  // namespace anisogran
