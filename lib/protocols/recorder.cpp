#include "protocols/recorder.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace anisogran {

SeriesRecorder::SeriesRecorder(std::vector<Column> extra_columns)
    : extra_count_(extra_columns.size()) {
  for (const Column& column : measurement_columns()) series_.add_column(column);
  for (const Column& column : extra_columns) series_.add_column(column);
}

Measurement measure_simulation(const Simulation& simulation) {
  return measure(simulation.state(), simulation.contacts(), simulation.scene());
}

Measurement SeriesRecorder::record(const Simulation& simulation,
                                   const std::vector<double>& extra_values) {
  if (extra_values.size() != extra_count_) {
    std::ostringstream message;
    message << "series recorder: " << extra_values.size() << " extra values for " << extra_count_
            << " extra columns";
    throw Error(message.str());
  }
  const Measurement measurement = measure_simulation(simulation);
  // A state is recorded once: an observer row and a row at the end of a path segment can fall
  // on the same step, and downstream fits need a strictly increasing strain.
  if (series_.rows() > 0 &&
      series_.column(column::step).back() == static_cast<double>(simulation.step()))
    return measurement;
  std::vector<double> row = measurement_row(measurement);
  row.insert(row.end(), extra_values.begin(), extra_values.end());
  series_.append_row(row);
  return measurement;
}

std::map<std::string, double> path_run_record(const Series& series) {
  std::map<std::string, double> record;
  if (series.rows() == 0) return record;
  const std::vector<double>& overlap = series.column(column::max_relative_overlap);
  const std::vector<double>& volume = series.column(column::box_volume);
  double drift = 0;
  for (double v : volume) drift = std::max(drift, std::abs(v / volume.front() - 1.0));
  record[column::max_relative_overlap] = *std::max_element(overlap.begin(), overlap.end());
  record["volume_drift"] = drift;
  return record;
}

}  // namespace anisogran
