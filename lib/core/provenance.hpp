// One routine that fills the provenance attributes of every output file.
#pragma once

#include <string>
#include <vector>

#include "core/state.hpp"

namespace anisogran {

inline constexpr const char* kVersion = "0.1.0";

// SHA-256 of a file's bytes, lower-case hex. Throws Error if unreadable.
std::string sha256_file(const std::string& path);
// SHA-256 of a byte string (used by the tests against FIPS 180-4 vectors).
std::string sha256_bytes(const std::string& bytes);

// tool name, argv joined, current UTC time, SHA-256 of each input file.
Provenance make_provenance(const std::string& tool, int argc, const char* const* argv,
                           const std::vector<std::string>& input_files);

// Wall-clock seconds since the program started (the run record's wall_time_s).
double seconds_since_start();

// Current time, UTC, ISO 8601 (2026-12-12T06:54:35Z).
std::string utc_now_iso8601();

}  // namespace anisogran
