// generate: a granular gas of polydisperse spheres in a periodic cubic box (section 3).
//   generate --n 9261 --w 3 --nu 0.3 --seed 1 --out gas.h5
#include <fstream>
#include <sstream>

#include "app/cli.hpp"
#include "app/output_plan.hpp"
#include "core/provenance.hpp"
#include "core/state_io.hpp"
#include "interchange/state_output.hpp"
#include "packing/gas.hpp"
#include "scene/paper_scene.hpp"
#include "scene/scene.hpp"

int main(int argc, char** argv) {
  using namespace anisogran;
  CLI::App app{
      "Generate a granular gas: N spheres, radii uniform in [r_min, r_max] with mean <r> and\n"
      "w = r_max/r_min, placed without overlap at volume fraction nu in a periodic cubic\n"
      "box, with Gaussian random velocities and no net momentum.",
      "generate"};
  CommonOptions common;
  GasParameters gas;
  add_common_options(app, common, Needs::out | Needs::seed);
  app.add_option("--scene", common.scene,
                 "scene YAML stored in the gas for later tools (default: the paper's scene)");
  app.add_option("--n", gas.particle_count, "number of spheres N")->capture_default_str();
  app.add_option("--radius", gas.mean_radius, "mean radius <r> [m]")->capture_default_str();
  app.add_option("--w", gas.polydispersity, "polydispersity w = r_max/r_min (1..10)")
      ->capture_default_str();
  app.add_option("--density", gas.density, "particle density rho [kg/m^3]")->capture_default_str();
  app.add_option("--nu", gas.volume_fraction, "volume fraction of the gas")->capture_default_str();
  app.add_option("--velocity", gas.velocity_rms, "root-mean-square velocity per component [m/s]")
      ->capture_default_str();
  return run_tool_main(app, argc, argv, [&] {
    gas.seed = common.seed;
    try {
      check_gas_parameters(gas);
    } catch (const Error& e) {
      throw UsageError(e.what());  // an option out of range: a command-line error
    }
    OutputPlan plan;
    plan.input("--scene", common.scene);
    plan_state_output(plan, "--out", common.out);
    plan.check();  // before anything is computed
    PackingState state = generate_gas(gas);
    std::vector<std::string> inputs;
    if (common.scene.empty()) {
      state.scene_yaml = paper_scene_yaml();
    } else {
      state.scene_yaml = load_scene(common.scene).yaml;  // validated before it is stored
      inputs.push_back(common.scene);
    }
    state.provenance = make_provenance("generate", argc, argv, inputs);
    write_state_and_sidecar(common.out, state);
    std::ostringstream summary;
    summary << "generate: wrote " << common.out << ": N = " << state.particles.size()
            << ", box edge " << state.box.lengths.x() << " m, nu = " << gas.volume_fraction;
    info(common, summary.str());
  });
}
