// Reading and writing packing-state files (HDF5, format "packing-state", docs/format.md).
#pragma once

#include <string>

#include "core/state.hpp"

namespace anisogran {

inline constexpr int kStateFormatVersion = 1;

// Reads and validates a packing-state file: every required dataset, its shape,
// type and value range. Throws Error naming the file and the problem.
PackingState read_state(const std::string& path);

// Writes atomically (temporary file in the same folder, then rename). Refuses
// to write over any path listed in provenance.parent_sha256 (a tool never
// overwrites its own input). Throws Error on failure and leaves no file.
void write_state(const std::string& path, const PackingState& state);

}  // namespace anisogran
