// Checkpoint files of compress, shear and relax (engine/checkpoint.hpp, docs/format.md
// "Checkpoints"): "<out>.checkpoint.h5" beside the run's --out, holding the engine state, the
// protocol's cursor, the series recorded so far and the identity of the run it belongs to.
// The command-line side (--checkpoint-interval, --resume): app/checkpoint_command_line.hpp.
#pragma once

#include <string>
#include <vector>

#include "engine/checkpoint.hpp"

namespace anisogran {

inline constexpr int kCheckpointFormatVersion = 1;

// "<out>.checkpoint.h5".
std::string checkpoint_path(const std::string& out);

// Written atomically (core/atomic_file.hpp): an interrupted save leaves the previous checkpoint.
void write_checkpoint(const std::string& path, const std::string& identity, const SavedRun& saved);
// Throws Error naming the file if it is not a checkpoint or belongs to another identity.
SavedRun read_checkpoint(const std::string& path, const std::string& identity);

}  // namespace anisogran
