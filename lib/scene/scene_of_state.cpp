#include "scene/scene_of_state.hpp"

namespace anisogran {

Scene scene_of_state(const std::string& scene_option, const PackingState& state,
                     const std::string& state_path) {
  if (!scene_option.empty()) return load_scene(scene_option);
  if (state.scene_yaml.empty())
    throw Error(state_path + ": the state stores no scene (it was generated without --scene); " +
                "pass --scene FILE, e.g. --scene config/scenes/paper.yaml");
  return parse_scene(state.scene_yaml, state_path + ":/scene");
}

}  // namespace anisogran
