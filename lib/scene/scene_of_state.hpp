// Which scene a tool simulates or measures with: --scene if given, else the scene
// stored in the input state (a state is self-describing).
#pragma once

#include <string>

#include "core/state.hpp"
#include "scene/scene.hpp"

namespace anisogran {

// Throws Error naming state_path when neither is available.
Scene scene_of_state(const std::string& scene_option, const PackingState& state,
                     const std::string& state_path);

}  // namespace anisogran
