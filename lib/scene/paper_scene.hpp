// The paper's scene (config/scenes/paper.yaml, compiled in at build time): what `generate`
// stores when no --scene is given, so a fresh gas is self-describing.
#pragma once

namespace anisogran {

const char* paper_scene_yaml();

}  // namespace anisogran
