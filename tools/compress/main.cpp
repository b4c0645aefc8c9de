// compress: isotropic strain-controlled compression or decompression to a target volume
// fraction (section 3 of the paper), optionally relaxing at the end and writing relaxed states
// at intermediate volume fractions.
//   compress --in gas.h5 --nu 0.64 --relax --out nu0.h5 --series compression.h5
//   compress --in nu082.h5 --nu 0.64 --snapshot 0.81=s081.h5 --snapshot 0.70=s070.h5 --out end.h5
#include <sstream>

#include "core/atomic_file.hpp"
#include "core/cli.hpp"
#include "core/provenance.hpp"
#include "core/series.hpp"
#include "core/state_io.hpp"
#include "protocols/command_line.hpp"
#include "protocols/compression.hpp"
#include "scene/scene_of_state.hpp"

int main(int argc, char** argv) {
  using namespace anisogran;
  CLI::App app{"Compress (or decompress) a packing isotropically to a target volume fraction.",
               "compress"};
  CommonOptions common;
  CompressionOptions compression;
  RelaxCommandLine relax_line;
  std::vector<std::string> snapshot_words;
  std::string series_path, csv_path;
  add_common_options(app, common, Needs::in | Needs::out | Needs::scene);
  app.add_option("--nu", compression.target_volume_fraction, "target volume fraction")->required();
  app.add_option("--rate", compression.volumetric_strain_rate,
                 "volumetric true strain rate |d eps_v/dt| [1/s] (each axis: a third)")
      ->capture_default_str();
  app.add_flag("--relax", compression.relax_at_end, "relax the state at the target");
  app.add_option("--snapshot", snapshot_words,
                 "NU=FILE: write the relaxed state at volume fraction NU on the way (repeatable)");
  app.add_option("--series", series_path, "series of measurements along the run (HDF5)");
  app.add_option("--csv", csv_path, "the same series as CSV");
  app.add_option("--series-interval", compression.series_interval,
                 "steps between series rows (0: about 200 rows)")
      ->capture_default_str();
  add_relax_options(app, relax_line);
  return run_tool_main(app, argc, argv, [&] {
    const PackingState initial = read_state(common.in);
    const Scene scene = scene_of_state(common.scene, initial, common.in);
    std::vector<std::string> inputs{common.in};
    if (!common.scene.empty()) inputs.push_back(common.scene);
    const Provenance provenance = make_provenance("compress", argc, argv, inputs);

    std::map<double, std::string> snapshot_files;
    for (const auto& word : snapshot_words) {
      const auto [nu, file] = parse_value_equals_file(word, "--snapshot");
      snapshot_files[nu] = file;
      compression.snapshot_volume_fractions.push_back(nu);
    }
    // Before the run (the writers would refuse only at its end; the CSV writer not at all).
    for (const auto& [nu, file] : snapshot_files) refuse_to_overwrite_inputs(file, inputs);
    for (const std::string* output : {&common.out, &series_path, &csv_path})
      if (!output->empty()) refuse_to_overwrite_inputs(*output, inputs);
    compression.relax_method = relax_line.method();
    compression.relax_criteria = relax_line.criteria;
    compression.quiet = common.quiet;
    const CompressionResult result =
        compress_isotropically(initial, scene, compression, [&](double nu, const PackingState& s) {
          PackingState snapshot = s;
          snapshot.provenance = provenance;
          write_state(snapshot_files.at(nu), snapshot);
        });
    PackingState final_state = result.state;
    final_state.provenance = provenance;
    write_state(common.out, final_state);
    if (!series_path.empty()) write_series_hdf5(series_path, result.series, provenance);
    if (!csv_path.empty()) write_series_csv(csv_path, result.series);
    std::ostringstream summary;
    summary << "compress: wrote " << common.out << " at nu = " << compression.target_volume_fraction
            << " (" << result.series.rows() << " series rows)";
    info(common, summary.str());
  });
}
