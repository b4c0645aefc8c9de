// Reading and writing packing-state files (HDF5, format "packing-state", docs/format.md).
#pragma once

#include <string>

#include "core/state.hpp"

namespace anisogran {

// Version 2 adds a frictional state's /particles/angular_velocity and /contact_history
// (docs/format.md); a frictionless state is written as version 1, as before, and both read.
inline constexpr int kStateFormatVersion = 2;
inline constexpr int kOldestStateFormatVersion = 1;

// Reads and validates a packing-state file: every required dataset, its shape,
// type and value range. Throws Error naming the file and the problem.
PackingState read_state(const std::string& path);

// The value rules of docs/format.md that read_state and write_state apply (finite, positive
// radii and masses, positions in the box, a box larger than twice the largest diameter, unique
// ids): throws Error "<context>: <object>: <problem>" for the first rule broken.
void check_state_values(const PackingState& state, const std::string& context);

// Writes atomically (temporary file in the same folder, then rename). Refuses
// to write over any path listed in provenance.parent_sha256 (a tool never
// overwrites its own input). Throws Error on failure and leaves no file.
void write_state(const std::string& path, const PackingState& state);
// The same with the per-particle fields for viewers: each either empty (not written) or of one
// entry per particle, finite (refused otherwise, like the state itself).
void write_state(const std::string& path, const PackingState& state, const ParticleFields& fields);

}  // namespace anisogran
