// measure: every quantity of section 2 of the paper, from any packing-state file.
//   measure --in dense.h5 --out dense-measure.h5 [--csv dense.csv] [--text]
#include <iostream>

#include "app/tool.hpp"
#include "core/atomic_file.hpp"
#include "core/series.hpp"
#include "engine/contacts.hpp"
#include "measures/measure.hpp"

int main(int argc, char** argv) {
  using namespace anisogran;
  CLI::App app{
      "Measure a packing state: contacts through periodic images, stress, fabric (F and\n"
      "F^o), coordination (C, C*, C*_p, phi_r), invariants, energies and overlaps.\n"
      "Writes a one-row series (HDF5) with --out, CSV with --csv, text with --text\n"
      "(text is printed when neither --out nor --csv is given).",
      "measure"};
  CommonOptions common;
  std::string csv;
  bool text = false;
  add_common_options(app, common, Needs::in | Needs::scene);
  app.add_option("--out", common.out, "output series file (HDF5), written atomically");
  app.add_option("--csv", csv, "output CSV file (one header line, one row)");
  app.add_flag("--text", text, "print the measurement as aligned text on stdout");
  return run_tool_main(app, argc, argv, [&] {
    OutputPlan plan;
    plan.output("--out", common.out).text_output("--csv", csv);
    const StateInput input = read_state_input(app, argc, argv, common, plan);
    const Measurement measurement = naming_input(common.in, [&] {
      return measure(input.state, find_contacts(input.state, input.scene), input.scene);
    });
    Series series;
    for (const Column& c : measurement_columns()) series.add_column(c);
    series.append_row(measurement_row(measurement));
    series.attributes["source"] = common.in;
    if (!common.out.empty()) write_series_hdf5(common.out, series, input.provenance);
    if (!csv.empty()) write_series_csv(csv, series);
    if (text || (common.out.empty() && csv.empty())) std::cout << format_measurement(measurement);
  });
}
