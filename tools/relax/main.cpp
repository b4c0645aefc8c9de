// relax: hold the box and run until mechanical equilibrium (engine/relax.hpp) or a step limit.
//   relax --in sheared.h5 --out relaxed.h5 [--relax-method fire] [--require-equilibrium]
//         [--relax-time-step-fraction 0.1] [--perturb-velocities 1e-10 --perturb-seed 2]
#include <iostream>
#include <sstream>

#include "app/checkpoint_command_line.hpp"
#include "app/command_line.hpp"
#include "app/tool.hpp"
#include "engine/relax.hpp"
#include "interchange/state_output.hpp"
#include "protocols/progress.hpp"

int main(int argc, char** argv) {
  using namespace anisogran;
  CLI::App app{
      "Relax a packing in a fixed box until E_kin/E_el and max|f_i|/<f^n> are below\n"
      "their tolerances (checked every --check-interval steps) or --max-relax-steps.",
      "relax"};
  CommonOptions common;
  RelaxCommandLine relax_line;
  bool require_equilibrium = false;
  add_common_options(app, common, Needs::in | Needs::out | Needs::scene);
  add_relax_options(app, relax_line);
  SimulationOptions simulation_options;
  add_simulation_options(app, simulation_options);
  CheckpointCommandLine checkpoint_line;
  checkpoint_line.add_options(app);
  PerturbationCommandLine perturbation;
  perturbation.add_options(app);
  app.add_flag("--require-equilibrium", require_equilibrium,
               "fail (exit 1, no output) when the step limit stops the run");
  return run_tool_main(app, argc, argv, [&] {
    OutputPlan plan;
    plan_state_output(plan, "--out", common.out);
    checkpoint_line.plan(plan, common.out);
    const StateInput input = read_state_input(app, argc, argv, common, plan, &perturbation);
    // Every run-time failure of the run (coinciding particles, a blow-up) names the input.
    Simulation simulation = naming_input(
        common.in, [&] { return Simulation(input.state, input.scene, simulation_options); });
    Checkpoints checkpoints = checkpoint_line.start(app, common.out, input.inputs);
    checkpoints.resume_into(simulation);
    // The end is not known in advance: steps, their rate and the kinetic energy, every 30 s in
    // a log (unless --quiet).
    Progress progress("relax", 0, common.quiet);
    const std::int64_t first_step = simulation.step();
    simulation.set_observer(1000, [&](const Simulation& running) {
      std::ostringstream detail;
      detail << "E_kin = " << running.kinetic_energy() << " J";
      progress.update(running.step() - first_step, detail.str());
    });
    const RelaxResult result = naming_input(common.in, [&] {
      return relax(simulation, relax_line.method(), relax_line.criteria, &checkpoints);
    });
    if (result.stopped_by == RelaxStop::step_limit && require_equilibrium)
      throw Error(common.in + ": no equilibrium: " + describe(result));
    PackingState relaxed = simulation.state();
    relaxed.provenance = input.provenance;
    relaxed.provenance.run_record = relax_run_record(result);
    write_state_and_sidecar(common.out, relaxed);
    checkpoint_line.finish(common.out, plan);
    // The outcome on stdout (one machine-readable line), unless --quiet.
    if (!common.quiet)
      std::cout << "relax: " << to_string(relax_line.method()) << ": " << describe(result) << "\n";
  });
}
