// Reading and writing the HDF5 files of anisogran (packing states, series):
// typed attributes and datasets with validation, the shared root header
// (format, format_version, provenance; docs/format.md) and atomic creation.
// Every failure throws Error "<file>: <object>: <problem>"; HDF5's own error
// stack printing is switched off and its innermost message is appended instead.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/hdf5_handles.hpp"
#include "core/state.hpp"

namespace anisogran::hdf5 {

// A dataset's values and its shape (row-major).
template <typename T>
struct Array {
  std::vector<T> values;
  std::vector<hsize_t> shape;
};

// "[5,3]" ("a scalar" for rank 0), for messages.
std::string describe_shape(const std::vector<hsize_t>& shape);

class FileReader {
 public:
  // Opens path read-only and checks the root attributes format == expected_format
  // and oldest_version <= format_version <= expected_version (oldest_version 0: exactly
  // expected_version); a missing, non-HDF5 or truncated file is reported as such.
  FileReader(const std::string& path, const std::string& expected_format, int expected_version,
             int oldest_version = 0);

  const std::string& path() const { return path_; }
  std::uintmax_t file_size() const { return file_size_; }  // bytes
  std::int64_t version() const { return version_; }        // the file's format_version
  // Whether a group or dataset exists at an absolute path such as "/particles/radius".
  bool exists(const std::string& object) const;
  std::vector<std::string> attribute_names(const std::string& object) const;

  std::string string_attribute(const std::string& object, const std::string& name) const;
  std::vector<std::string> string_array_attribute(const std::string& object,
                                                  const std::string& name) const;
  std::int64_t integer_attribute(const std::string& object, const std::string& name) const;
  double float_attribute(const std::string& object, const std::string& name) const;

  std::string string_dataset(const std::string& dataset) const;
  Array<double> float64_dataset(const std::string& dataset) const;
  Array<std::int64_t> int64_dataset(const std::string& dataset) const;

  // tool, tool_version, command_line, created (root) and /provenance/parent_sha256.
  Provenance provenance() const;

  [[noreturn]] void fail(const std::string& object, const std::string& problem) const;

 private:
  Handle open_dataset(const std::string& dataset) const;
  Handle open_attribute(const std::string& object, const std::string& name) const;

  std::string path_;
  Handle file_;
  std::int64_t version_ = 0;
  std::uintmax_t file_size_ = 0;
};

class FileWriter {
 public:
  // Builds a new file in memory (HDF5's core driver, no backing store) that close() writes to
  // file_path with plain POSIX writes: a full disk or any other I/O failure is reported by
  // close() as an Error, and HDF5 itself never holds a half-written file on disk (an HDF5
  // file whose flush fails stays open in the library and crashed the process at exit).
  // Messages name reported_path (the final name of a file written under a temporary name).
  FileWriter(const std::string& file_path, const std::string& reported_path);

  void group(const std::string& name);
  void string_attribute(const std::string& object, const std::string& name,
                        const std::string& value);
  void string_array_attribute(const std::string& object, const std::string& name,
                              const std::vector<std::string>& values);
  void integer_attribute(const std::string& object, const std::string& name, std::int64_t value);
  void float_attribute(const std::string& object, const std::string& name, double value);

  void string_dataset(const std::string& dataset, const std::string& value);
  // Stored as IEEE little-endian float64 / int64, contiguous, unfiltered: bit-exact.
  void float64_dataset(const std::string& dataset, const std::vector<double>& values,
                       const std::vector<hsize_t>& shape);
  void int64_dataset(const std::string& dataset, const std::vector<std::int64_t>& values);

  // Completes the file image, closes it in HDF5 and writes it to file_path; throws Error naming
  // reported_path and the system's reason (e.g. "No space left on device") on failure.
  void close();

  [[noreturn]] void fail(const std::string& object, const std::string& problem) const;

 private:
  Handle open_object(const std::string& object) const;

  std::string file_path_;
  std::string reported_path_;
  Handle file_;
};

// Writes a file of the given format: refuses to overwrite any input listed in
// provenance.parent_sha256, writes the header (format, format_version,
// provenance), lets fill add the content, and commits atomically
// (core/atomic_file.hpp). On failure nothing is left at path.
void write_file(const std::string& path, const std::string& format, int format_version,
                const Provenance& provenance, const std::function<void(FileWriter&)>& fill);

}  // namespace anisogran::hdf5
