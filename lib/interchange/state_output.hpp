// Writing a packing state as every tool does: the state with its per-particle fields for viewers
// (contact count, per-particle stress) and its XDMF sidecar beside it (interchange/xdmf.hpp).
#pragma once

#include <string>

#include "core/output_plan.hpp"
#include "core/state.hpp"

namespace anisogran {

// Contact count and per-particle stress (measures/stress.hpp) of the state under its own scene
// (state.scene_yaml), from the contacts `measure` finds in the same file. Throws Error.
ParticleFields particle_fields(const PackingState& state);

// Plans a state output and its sidecar (sidecar_path) under the option that names the state.
void plan_state_output(OutputPlan& plan, const std::string& option, const std::string& path);

// write_state with particle_fields, then the sidecar (sidecar_path(path)). Throws Error.
void write_state_and_sidecar(const std::string& path, const PackingState& state);

}  // namespace anisogran
