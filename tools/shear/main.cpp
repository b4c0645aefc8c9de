// shear: undrained (volume-conserving) pure shear, monotonic or cyclic (sections 3 and 5).
//   shear --in nu0706.h5 --rate 28.39 --to 0.4 --out sheared.h5 --series shear.h5
//         --snapshot 0.0065=s1.h5 --snapshot 0.31=s2.h5
//   shear --in nu0711.h5 --turning-points 0.4,-0.4,0 --out cycle.h5 --series cyclic.h5
#include <sstream>

#include "app/checkpoint_command_line.hpp"
#include "app/command_line.hpp"
#include "app/tool.hpp"
#include "protocols/shear.hpp"

int main(int argc, char** argv) {
  using namespace anisogran;
  CLI::App app{
      "Shear a packing at constant volume, E_dot = rate diag(-1,+1,0) (compression\n"
      "positive: x expands, y compresses, z fixed), to --to or along --turning-points.",
      "shear"};
  CommonOptions common;
  ShearOptions shear;
  double to = 0;
  std::vector<double> turning_points;
  RunOutputs outputs;
  add_common_options(app, common, Needs::in | Needs::out | Needs::scene);
  app.add_option("--rate", shear.strain_rate, "strain rate eps_dot [1/s]")
      ->check(positive_number())
      ->capture_default_str();
  auto* to_option = app.add_option("--to", to, "final eps_dev of a monotonic path");
  app.add_option("--turning-points", turning_points,
                 "eps_dev at the end of each leg, e.g. 0.4,-0.4,0 (load, reverse, reload)")
      ->delimiter(',')
      ->excludes(to_option);
  outputs.add_options(app, "EPS=FILE: write the state when eps_dev first reaches EPS (repeatable)");
  app.add_option("--series-interval", shear.series_interval,
                 "steps between series rows (0: about 400 rows)")
      ->check(non_negative_number())
      ->capture_default_str();
  add_simulation_options(app, shear.simulation);
  PerturbationCommandLine perturbation;
  perturbation.add_options(app);
  CheckpointCommandLine checkpoint_line;
  checkpoint_line.add_options(app);
  return run_tool_main(app, argc, argv, [&] {
    if (turning_points.empty() && !*to_option) throw UsageError("give --to or --turning-points");
    shear.turning_points = turning_points.empty() ? std::vector<double>{to} : turning_points;
    outputs.state = common.out;
    OutputPlan plan;
    outputs.plan(plan);
    checkpoint_line.plan(plan, common.out);
    const StateInput input = read_state_input(app, argc, argv, common, plan, &perturbation);
    for (const auto& [strain, file] : outputs.snapshots()) shear.snapshot_strains.push_back(strain);
    shear.quiet = common.quiet;
    Checkpoints checkpoints = checkpoint_line.start(app, common.out, input.inputs);
    // A command-line problem found with the input (an unreachable --rate) stays exit 2.
    const ShearResult result = naming_input(common.in, [&] {
      return shear_undrained(
          input.state, input.scene, shear,
          [&](double strain, const PackingState& snapshot) {
            outputs.write_snapshot(strain, snapshot, input.provenance);
            checkpoints.wrote(outputs.snapshots().at(strain));
          },
          &checkpoints);
    });
    outputs.write(result.state, result.series, input.provenance);
    checkpoint_line.finish(common.out, plan);
    std::ostringstream summary;
    summary << "shear: wrote " << common.out << " (" << result.series.rows() << " series rows)";
    info(common, summary.str());
  });
}
