// A table of named double columns (a time series, a probe sweep, a fit table).
// Written to HDF5 as one dataset per column under a group, with a "unit"
// attribute each, plus the provenance attributes; or to CSV for a person.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "anisogran/columns.hpp"
#include "core/state.hpp"

namespace anisogran {

inline constexpr int kSeriesFormatVersion = 1;

struct Series {
  std::vector<std::string> names;  // column order
  std::vector<std::string> units;  // "1" for non-dimensional, SI otherwise
  std::vector<std::vector<double>> columns;
  std::map<std::string, std::string> attributes;  // free text metadata (e.g. "mode": "isotropic")

  // Throws Error if the name is empty, taken, contains '/', ',' or a control
  // character (it names an HDF5 dataset and a CSV header field), or if rows exist.
  void add_column(const std::string& name, const std::string& unit);
  // A column of the registry (lib/core/columns.yaml), in its unit.
  void add_column(const Column& column) { add_column(column.name, column.unit); }
  // Appends one row; values in column order. Throws Error on size mismatch or non-finite values.
  void append_row(const std::vector<double>& row);
  std::size_t rows() const { return columns.empty() ? 0 : columns.front().size(); }
  // Column by name; throws Error naming the missing column.
  const std::vector<double>& column(const std::string& name) const;
  bool has_column(const std::string& name) const;
};

// HDF5: file root carries provenance attributes and format = "series";
// group /series/<name> holds each column. Atomic like write_state.
void write_series_hdf5(const std::string& path, const Series& series, const Provenance& provenance);
Series read_series_hdf5(const std::string& path);
void write_series_csv(const std::string& path, const Series& series);

namespace hdf5 {
class FileWriter;
class FileReader;
}  // namespace hdf5
// The columns, units and attributes of a series as one group of an HDF5 file (the series file's
// /series; a checkpoint's). The reader checks what read_series_hdf5 checks.
void write_series_group(hdf5::FileWriter& writer, const std::string& group, const Series& series);
Series read_series_group(const hdf5::FileReader& reader, const std::string& group);

}  // namespace anisogran
