#include "protocols/recorder.hpp"

#include <sstream>

namespace anisogran {

SeriesRecorder::SeriesRecorder(std::vector<std::pair<std::string, std::string>> extra_columns)
    : extra_count_(extra_columns.size()) {
  for (const auto& [name, unit] : measurement_columns()) series_.add_column(name, unit);
  for (const auto& [name, unit] : extra_columns) series_.add_column(name, unit);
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
  if (series_.rows() > 0 && series_.column("step").back() == static_cast<double>(simulation.step()))
    return measurement;
  std::vector<double> row = measurement_row(measurement);
  row.insert(row.end(), extra_values.begin(), extra_values.end());
  series_.append_row(row);
  return measurement;
}

}  // namespace anisogran
