// compress: isotropic strain-controlled compression or decompression to a target volume
// fraction (section 3 of the paper), optionally relaxing at the end and writing relaxed states
// at intermediate volume fractions.
//   compress --in gas.h5 --nu 0.64 --relax --out nu0.h5 --series compression.h5
//   compress --in nu082.h5 --nu 0.64 --snapshot 0.81=s081.h5 --snapshot 0.70=s070.h5 --out end.h5
#include <sstream>

#include "app/checkpoint_command_line.hpp"
#include "app/command_line.hpp"
#include "app/tool.hpp"
#include "protocols/compression.hpp"

namespace {

const CLI::Validator kVolumeFraction(
    [](std::string& word) -> std::string {
      double value = 0;
      if (!CLI::detail::lexical_cast(word, value) || !(value > 0 && value < 1))
        return "expected a volume fraction in (0, 1), got '" + word + "'";
      return {};
    },
    "(0, 1)", "VOLUME_FRACTION");

}  // namespace

int main(int argc, char** argv) {
  using namespace anisogran;
  CLI::App app{"Compress (or decompress) a packing isotropically to a target volume fraction.",
               "compress"};
  CommonOptions common;
  CompressionOptions compression;
  RelaxCommandLine relax_line;
  RunOutputs outputs;
  add_common_options(app, common, Needs::in | Needs::out | Needs::scene);
  app.add_option("--nu", compression.target_volume_fraction, "target volume fraction")
      ->required()
      ->check(kVolumeFraction);
  app.add_option("--rate", compression.volumetric_strain_rate,
                 "volumetric true strain rate |d eps_v/dt| [1/s] (each axis: a third)")
      ->check(positive_number())
      ->capture_default_str();
  app.add_flag("--relax", compression.relax_at_end, "relax the state at the target");
  outputs.add_options(
      app, "NU=FILE: write the relaxed state at volume fraction NU on the way (repeatable)");
  app.add_option("--series-interval", compression.series_interval,
                 "steps between series rows (0: about 200 rows)")
      ->check(non_negative_number())
      ->capture_default_str();
  add_relax_options(app, relax_line);
  add_simulation_options(app, compression.simulation);
  CheckpointCommandLine checkpoint_line;
  checkpoint_line.add_options(app);
  return run_tool_main(app, argc, argv, [&] {
    outputs.state = common.out;
    OutputPlan plan;
    outputs.plan(plan);
    checkpoint_line.plan(plan, common.out);
    const StateInput input = read_state_input(app, argc, argv, common, plan);
    for (const auto& [nu, file] : outputs.snapshots())
      compression.snapshot_volume_fractions.push_back(nu);
    compression.relax_method = relax_line.method();
    compression.relax_criteria = relax_line.criteria;
    compression.quiet = common.quiet;
    Checkpoints checkpoints = checkpoint_line.start(app, common.out, input.inputs);
    const CompressionResult result = compress_isotropically(
        input.state, input.scene, compression,
        [&](double nu, const PackingState& snapshot) {
          outputs.write_snapshot(nu, snapshot, input.provenance);
          checkpoints.wrote(outputs.snapshots().at(nu));
        },
        &checkpoints);
    outputs.write(result.state, result.series, input.provenance);
    checkpoint_line.finish(common.out, plan);
    std::ostringstream summary;
    summary << "compress: wrote " << common.out << " at nu = " << compression.target_volume_fraction
            << " (" << result.series.rows() << " series rows)";
    info(common, summary.str());
  });
}
