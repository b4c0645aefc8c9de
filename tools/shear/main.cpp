// shear: undrained (volume-conserving) pure shear, monotonic or cyclic (sections 3 and 5).
//   shear --in nu0706.h5 --rate 28.39 --to 0.4 --out sheared.h5 --series shear.h5
//         --snapshot 0.0065=s1.h5 --snapshot 0.31=s2.h5
//   shear --in nu0711.h5 --turning-points 0.4,-0.4,0 --out cycle.h5 --series cyclic.h5
#include <map>
#include <sstream>

#include "core/atomic_file.hpp"
#include "core/cli.hpp"
#include "core/provenance.hpp"
#include "core/series.hpp"
#include "core/state_io.hpp"
#include "protocols/command_line.hpp"
#include "protocols/shear.hpp"
#include "scene/scene_of_state.hpp"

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
  std::vector<std::string> snapshot_words;
  std::string series_path, csv_path;
  add_common_options(app, common, Needs::in | Needs::out | Needs::scene);
  app.add_option("--rate", shear.strain_rate, "strain rate eps_dot [1/s]")->capture_default_str();
  auto* to_option = app.add_option("--to", to, "final eps_dev of a monotonic path");
  app.add_option("--turning-points", turning_points,
                 "eps_dev at the end of each leg, e.g. 0.4,-0.4,0 (load, reverse, reload)")
      ->delimiter(',')
      ->excludes(to_option);
  app.add_option("--snapshot", snapshot_words,
                 "EPS=FILE: write the state when eps_dev first reaches EPS (repeatable)");
  app.add_option("--series", series_path, "series of measurements along the path (HDF5)");
  app.add_option("--csv", csv_path, "the same series as CSV");
  app.add_option("--series-interval", shear.series_interval,
                 "steps between series rows (0: about 400 rows)")
      ->capture_default_str();
  return run_tool_main(app, argc, argv, [&] {
    if (turning_points.empty() && !*to_option) throw Error("shear: give --to or --turning-points");
    shear.turning_points = turning_points.empty() ? std::vector<double>{to} : turning_points;
    std::map<double, std::string> snapshot_files;
    for (const auto& word : snapshot_words) {
      const auto [strain, file] = parse_value_equals_file(word, "--snapshot");
      snapshot_files[strain] = file;
      shear.snapshot_strains.push_back(strain);
    }
    shear.quiet = common.quiet;
    const PackingState initial = read_state(common.in);
    const Scene scene = scene_of_state(common.scene, initial, common.in);
    std::vector<std::string> inputs{common.in};
    if (!common.scene.empty()) inputs.push_back(common.scene);
    const Provenance provenance = make_provenance("shear", argc, argv, inputs);
    // Before the run (the writers would refuse only at its end; the CSV writer not at all).
    for (const auto& [strain, file] : snapshot_files) refuse_to_overwrite_inputs(file, inputs);
    for (const std::string* output : {&common.out, &series_path, &csv_path})
      if (!output->empty()) refuse_to_overwrite_inputs(*output, inputs);
    const ShearResult result =
        shear_undrained(initial, scene, shear, [&](double strain, const PackingState& s) {
          PackingState snapshot = s;
          snapshot.provenance = provenance;
          write_state(snapshot_files.at(strain), snapshot);
        });
    PackingState final_state = result.state;
    final_state.provenance = provenance;
    write_state(common.out, final_state);
    if (!series_path.empty()) write_series_hdf5(series_path, result.series, provenance);
    if (!csv_path.empty()) write_series_csv(csv_path, result.series);
    std::ostringstream summary;
    summary << "shear: wrote " << common.out << " (" << result.series.rows() << " series rows)";
    info(common, summary.str());
  });
}
