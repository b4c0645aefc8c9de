#include "core/series.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>

#include "core/atomic_file.hpp"
#include "core/hdf5_file.hpp"

namespace anisogran {

namespace {

constexpr const char* kFormat = "series";
constexpr const char* kGroup = "/series";
constexpr const char* kColumnsAttribute = "columns";

// Empty string when the name is acceptable, otherwise why not.
std::string column_name_problem(const std::string& name) {
  if (name.empty()) return "is empty";
  for (char c : name) {
    if (c == '/' || c == ',') return "contains '" + std::string(1, c) + "'";
    if (static_cast<unsigned char>(c) < 0x20) return "contains a control character";
  }
  if (name == "." || name == "..") return "is a path component";
  return "";
}

std::string unit_problem(const std::string& unit) {
  if (unit.empty()) return "is empty (use \"1\" for non-dimensional)";
  for (char c : unit)
    if (c == ',' || static_cast<unsigned char>(c) < 0x20)
      return "contains ',' or a control character";
  return "";
}

// The rules both writers enforce, so that every file they produce reads back.
void check_series(const Series& series, const std::string& path) {
  const auto fail = [&](const std::string& problem) {
    throw Error(path + ": refusing to write the series: " + problem);
  };
  if (series.names.empty()) fail("it has no columns");
  if (series.units.size() != series.names.size() || series.columns.size() != series.names.size())
    fail(std::to_string(series.names.size()) + " names, " + std::to_string(series.units.size()) +
         " units and " + std::to_string(series.columns.size()) + " columns (expected equal)");
  std::set<std::string> seen;
  for (std::size_t c = 0; c < series.names.size(); ++c) {
    const std::string& name = series.names[c];
    if (const std::string problem = column_name_problem(name); !problem.empty())
      fail("column name \"" + name + "\" " + problem);
    if (!seen.insert(name).second) fail("column \"" + name + "\" appears twice");
    if (const std::string problem = unit_problem(series.units[c]); !problem.empty())
      fail("unit \"" + series.units[c] + "\" of column \"" + name + "\" " + problem);
    if (series.columns[c].size() != series.rows())
      fail("column \"" + name + "\" has " + std::to_string(series.columns[c].size()) +
           " values, column \"" + series.names.front() + "\" " + std::to_string(series.rows()));
    for (std::size_t r = 0; r < series.columns[c].size(); ++r)
      if (!std::isfinite(series.columns[c][r]))
        fail("column \"" + name + "\" row " + std::to_string(r) + " is " +
             std::to_string(series.columns[c][r]) + " (expected finite)");
  }
  if (series.attributes.count(kColumnsAttribute))
    fail("attribute name \"columns\" is reserved for the column order");
  for (const auto& [key, value] : series.attributes)
    if (key.empty()) fail("an attribute has an empty name");
}

}  // namespace

void Series::add_column(const std::string& name, const std::string& unit) {
  if (const std::string problem = column_name_problem(name); !problem.empty())
    throw Error("series column name \"" + name + "\" " + problem);
  if (has_column(name)) throw Error("series already has a column \"" + name + "\"");
  if (const std::string problem = unit_problem(unit); !problem.empty())
    throw Error("unit \"" + unit + "\" of series column \"" + name + "\" " + problem);
  if (rows() > 0)
    throw Error("cannot add column \"" + name + "\" to a series that already has " +
                std::to_string(rows()) + " rows");
  names.push_back(name);
  units.push_back(unit);
  columns.emplace_back();
}

void Series::append_row(const std::vector<double>& row) {
  if (row.size() != names.size())
    throw Error("series row has " + std::to_string(row.size()) + " values, expected " +
                std::to_string(names.size()) + " (one per column)");
  for (std::size_t c = 0; c < row.size(); ++c)
    if (!std::isfinite(row[c]))
      throw Error("series column \"" + names[c] + "\" row " + std::to_string(rows()) + ": value " +
                  std::to_string(row[c]) + " is not finite");
  for (std::size_t c = 0; c < row.size(); ++c) columns[c].push_back(row[c]);
}

bool Series::has_column(const std::string& name) const {
  return std::find(names.begin(), names.end(), name) != names.end();
}

const std::vector<double>& Series::column(const std::string& name) const {
  const auto found = std::find(names.begin(), names.end(), name);
  if (found == names.end()) {
    std::string available;
    for (const auto& each : names) {
      if (!available.empty()) available += ", ";
      available += each;
    }
    throw Error("series has no column \"" + name + "\" (columns: " + available + ")");
  }
  return columns[static_cast<std::size_t>(found - names.begin())];
}

void write_series_group(hdf5::FileWriter& writer, const std::string& group, const Series& series) {
  writer.group(group);
  writer.string_array_attribute(group, kColumnsAttribute, series.names);
  for (const auto& [key, value] : series.attributes) writer.string_attribute(group, key, value);
  for (std::size_t c = 0; c < series.names.size(); ++c) {
    const std::string dataset = group + "/" + series.names[c];
    writer.float64_dataset(dataset, series.columns[c], {series.columns[c].size()});
    writer.string_attribute(dataset, "unit", series.units[c]);
  }
}

void write_series_hdf5(const std::string& path, const Series& series,
                       const Provenance& provenance) {
  check_series(series, path);
  hdf5::write_file(path, kFormat, kSeriesFormatVersion, provenance,
                   [&](hdf5::FileWriter& writer) { write_series_group(writer, kGroup, series); });
}

Series read_series_hdf5(const std::string& path) {
  const hdf5::FileReader reader(path, kFormat, kSeriesFormatVersion);
  // The provenance header is required like the columns, although a Series does
  // not carry it: a file without it is incomplete.
  reader.provenance();
  return read_series_group(reader, kGroup);
}

Series read_series_group(const hdf5::FileReader& reader, const std::string& group) {
  Series series;
  const std::vector<std::string> names = reader.string_array_attribute(group, kColumnsAttribute);
  const std::string columns_label = "attribute 'columns' of " + group;
  if (names.empty()) reader.fail(columns_label, "lists no columns");
  for (const auto& name : names) {
    if (const std::string problem = column_name_problem(name); !problem.empty())
      reader.fail(columns_label, "column name \"" + name + "\" " + problem);
    if (series.has_column(name)) reader.fail(columns_label, "lists \"" + name + "\" twice");
    const std::string dataset = group + "/" + name;
    auto values = reader.float64_dataset(dataset);
    if (values.shape.size() != 1)
      reader.fail("dataset " + dataset,
                  "expected shape [rows], found " + hdf5::describe_shape(values.shape));
    if (!series.columns.empty() && values.values.size() != series.rows())
      reader.fail("dataset " + dataset, "has " + std::to_string(values.values.size()) +
                                            " rows, expected " + std::to_string(series.rows()) +
                                            " like " + group + "/" + names.front());
    for (std::size_t r = 0; r < values.values.size(); ++r)
      if (!std::isfinite(values.values[r]))
        reader.fail("dataset " + dataset, "row " + std::to_string(r) + " is " +
                                              std::to_string(values.values[r]) +
                                              " (expected finite)");
    series.names.push_back(name);
    series.units.push_back(reader.string_attribute(dataset, "unit"));
    series.columns.push_back(std::move(values.values));
  }
  for (const auto& key : reader.attribute_names(group))
    if (key != kColumnsAttribute) series.attributes[key] = reader.string_attribute(group, key);
  return series;
}

void write_series_csv(const std::string& path, const Series& series) {
  check_series(series, path);
  write_text_output(path, [&](const std::string& target) {
    errno = 0;
    std::ofstream out(target, std::ios::binary);
    if (!out) throw Error(path + ": cannot create the CSV file: " + last_system_error());
    for (std::size_t c = 0; c < series.names.size(); ++c)
      out << (c ? "," : "") << series.names[c] << " [" << series.units[c] << "]";
    out << "\n";
    char number[32];
    for (std::size_t r = 0; r < series.rows(); ++r) {
      for (std::size_t c = 0; c < series.columns.size(); ++c) {
        // %.17g: every double reads back exactly.
        std::snprintf(number, sizeof number, "%.17g", series.columns[c][r]);
        out << (c ? "," : "") << number;
      }
      out << "\n";
    }
    out.close();
    if (!out) throw Error(path + ": cannot write the CSV file: " + last_system_error());
  });
}

}  // namespace anisogran
