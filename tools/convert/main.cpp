// convert: packing states to and from LAMMPS (data and dump files), and XDMF sidecars.
//   convert --in state.h5 --out state.data        convert --in lammps.dump --scene S --out s.h5
#include <filesystem>

#include "app/cli.hpp"
#include "app/output_plan.hpp"
#include "core/provenance.hpp"
#include "core/state_io.hpp"
#include "interchange/lammps.hpp"
#include "interchange/state_output.hpp"
#include "interchange/xdmf.hpp"
#include "scene/scene.hpp"

namespace {

enum class Format { state, data, dump, sidecar };
using anisogran::UsageError;

Format format_of(const std::string& option, const std::string& path) {
  const std::string extension = std::filesystem::path(path).extension().string();
  if (extension == ".h5") return Format::state;
  if (extension == ".data") return Format::data;
  if (extension == ".dump") return Format::dump;
  if (extension == ".xdmf") return Format::sidecar;
  throw UsageError(option + " '" + path + "': unknown extension '" + extension +
                   "': expected .h5 (packing state), .data (LAMMPS data file), .dump "
                   "(LAMMPS dump file) or .xdmf (sidecar)");
}

}  // namespace

int main(int argc, char** argv) {
  using namespace anisogran;
  CLI::App app{
      "Convert between packing states (.h5), LAMMPS data files (.data, atom_style sphere,\n"
      "units si) and LAMMPS dump files (.dump, with radius and mass), each known by its\n"
      "extension, or write the XDMF sidecar (.xdmf) of a state for ParaView. A state read\n"
      "from LAMMPS stores the scene --scene names; states are written with their sidecar.",
      "convert"};
  CommonOptions common;
  add_common_options(app, common, Needs::in | Needs::out);
  app.add_option("--scene", common.scene,
                 "scene YAML to store in a state read from LAMMPS (or to replace a state's)");
  return run_tool_main(app, argc, argv, [&] {
    const Format from = format_of("--in", common.in), to = format_of("--out", common.out);
    if (from == Format::sidecar)
      throw UsageError("--in '" + common.in +
                       "': a sidecar holds no data; expected a state or a LAMMPS file");
    if (to == Format::sidecar && from != Format::state)
      throw UsageError("--out '" + common.out + "': a sidecar points into a state, so --in '" +
                       common.in + "' must be a state (.h5)");
    if (to == Format::state && from != Format::state && common.scene.empty())
      throw UsageError("--scene: required to store a state from the LAMMPS file --in '" +
                       common.in + "' (a LAMMPS file carries no scene)");
    if (to != Format::state && !common.scene.empty())
      throw UsageError("--scene '" + common.scene + "': only used when --out is a state (.h5)");
    OutputPlan plan;
    plan.input("--in", common.in).input("--scene", common.scene);
    if (to == Format::state)
      plan_state_output(plan, "--out", common.out);
    else
      plan.output("--out", common.out);
    plan.check();  // before anything is read

    if (to == Format::sidecar) {
      write_sidecar(common.out, common.in);
      info(common, "convert: wrote " + common.out + ", the sidecar of " + common.in);
      return;
    }
    PackingState state = from == Format::state  ? read_state(common.in)
                         : from == Format::data ? read_lammps_data(common.in)
                                                : read_lammps_dump(common.in);
    std::vector<std::string> inputs{common.in};
    if (!common.scene.empty()) {
      const Scene scene = load_scene(common.scene);  // validated before it is stored
      state.scene_yaml = scene.yaml;
      // A frictionless scene's state has no rotation and no contact history (docs/format.md),
      // whatever the input held.
      if (!scene.tangential) {
        state.particles.angular_velocity.clear();
        state.contact_history = {};
      }
      inputs.push_back(common.scene);
    }
    if (to != Format::state && !state.contact_history.ids.empty())
      info(common, "convert: warning: " + common.in + ": its contact history (" +
                       std::to_string(state.contact_history.ids.size()) +
                       " tangential springs) has no place in a LAMMPS file and is left out; read "
                       "back, the state keeps its rotation with every spring at zero");
    if (to == Format::state) {
      state.provenance = make_provenance("convert", argc, argv, inputs);
      write_state_and_sidecar(common.out, state);
    } else if (to == Format::data) {
      write_lammps_data(common.out, state);
    } else {
      write_lammps_dump(common.out, state);
    }
    info(common, "convert: wrote " + common.out + ": " + std::to_string(state.particles.size()) +
                     " particles from " + common.in);
  });
}
