// Writing a packing state as every tool does: the state with its per-particle fields for viewers
// (contact count, per-particle stress) and its XDMF sidecar beside it (interchange/xdmf.hpp).
#pragma once

#include <string>

#include "core/state.hpp"

namespace anisogran {

// Contact count and per-particle stress (measures/stress.hpp) of the state under its own scene
// (state.scene_yaml), from the contacts `measure` finds in the same file. Throws Error.
ParticleFields particle_fields(const PackingState& state);

// write_state with particle_fields, then the sidecar (sidecar_path(path)). Throws Error.
void write_state_and_sidecar(const std::string& path, const PackingState& state);

}  // namespace anisogran
