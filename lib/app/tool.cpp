#include "app/tool.hpp"

#include "app/command_line.hpp"
#include "core/state_io.hpp"
#include "scene/scene_of_state.hpp"

namespace anisogran {

StateInput read_state_input(const CLI::App& app, int argc, char** argv, const CommonOptions& common,
                            OutputPlan& plan, const PerturbationCommandLine* perturbation) {
  plan.input("--in", common.in).input("--scene", common.scene);
  plan.check();  // before anything is read or computed
  StateInput input;
  input.state = read_state(common.in);
  if (perturbation) perturbation->apply(input.state, common.in);
  input.scene = scene_of_state(common.scene, input.state, common.in);
  input.inputs = {common.in};
  if (!common.scene.empty()) input.inputs.push_back(common.scene);
  input.provenance = make_provenance(app.get_name(), argc, argv, input.inputs);
  return input;
}

}  // namespace anisogran
