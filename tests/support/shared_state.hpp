// A packing state built once per ctest run and shared by the test processes (shared_inputs),
// kept as a packing-state file (core/state_io.hpp).
#pragma once

#include <functional>
#include <optional>
#include <string>

#include "core/provenance.hpp"
#include "core/state_io.hpp"
#include "support/test_support.hpp"

namespace anisogran::testing {

// The state `build` returns, or nullopt where it returns nullopt (then nothing is shared and the
// next process builds again). Every process, the one that built it included, takes the state
// read back from the file, so that all of them start from the same bits. A state file needs a
// scene and a provenance: a state built with no scene text is stored with a placeholder and read
// back without, and the provenance read back is dropped (a state built in memory has none).
inline std::optional<PackingState> shared_state(
    const std::string& name, const std::function<std::optional<PackingState>()>& build) {
  static const std::string kNoScene = "# a test's state built with no scene text\n";
  const auto write = [&](const std::filesystem::path& folder) {
    std::optional<PackingState> state = build();
    if (!state) return;
    if (state->scene_yaml.empty()) state->scene_yaml = kNoScene;
    const char* argv[] = {"shared_state"};
    state->provenance = make_provenance("shared_state", 1, argv, {});
    write_state((folder / "state.h5").string(), *state);
  };
  const std::filesystem::path file = shared_inputs(name, write) / "state.h5";
  if (!std::filesystem::exists(file)) return std::nullopt;
  PackingState state = read_state(file.string());
  if (state.scene_yaml == kNoScene) state.scene_yaml.clear();
  state.provenance = {};
  return state;
}

}  // namespace anisogran::testing
