// The measure tool: its three outputs (text, series HDF5, CSV), its errors, and a closed-form
// case (two touching spheres through a periodic image) checked against hand values.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <regex>

#include "core/hdf5_file.hpp"
#include "core/provenance.hpp"
#include "core/series.hpp"
#include "core/state_io.hpp"
#include "measures/measure.hpp"
#include "scene/paper_scene.hpp"
#include "support/registry_columns.hpp"
#include "tools/tool_fixtures.hpp"

namespace anisogran::testing {
namespace {

namespace fs = std::filesystem;

TEST(MeasureTool, TextSeriesAndCsvOfAGas) {
  ScratchDir dir;
  const std::string gas = dir.file("gas.h5");
  ASSERT_NO_FATAL_FAILURE(make_gas(gas, 100));

  // Text (the default when no file output is asked for).
  const ToolResult text = run_ok("measure", {"--in", gas});
  const auto line = [](const Column& c, const std::string& value) {
    return std::regex(std::string(R"((^|\n))") + c.name + " += " + value + R"( \[1\]\n)");
  };
  EXPECT_TRUE(std::regex_search(text.out, line(column::volume_fraction, R"(0\.3)"))) << text.out;
  EXPECT_TRUE(std::regex_search(text.out, line(column::particles, "100")));
  EXPECT_TRUE(std::regex_search(text.out, line(column::contacts, "0")));
  EXPECT_TRUE(std::regex_search(text.out, line(column::scaled_pressure, "0")));
  EXPECT_EQ(lines_of(text.out).size(), measurement_columns().size());

  // Series and CSV.
  const std::string out = dir.file("m.h5"), csv = dir.file("m.csv");
  const ToolResult files = run_ok("measure", {"--in", gas, "--out", out, "--csv", csv});
  EXPECT_TRUE(files.out.empty()) << "no text unless --text: " << files.out;
  const Series series = read_series_hdf5(out);
  expect_registry_columns(series, out);
  const auto expected = measurement_columns();
  ASSERT_EQ(series.names.size(), expected.size());
  for (std::size_t c = 0; c < expected.size(); ++c) {
    EXPECT_EQ(series.names[c], expected[c]);
    EXPECT_EQ(series.units[c], expected[c].unit) << expected[c];
  }
  ASSERT_EQ(series.rows(), 1u);
  EXPECT_NEAR(series.column(column::volume_fraction)[0], 0.3, 1e-14);
  EXPECT_EQ(series.column(column::particles)[0], 100.0);
  EXPECT_EQ(series.attributes.at("source"), gas);

  const std::vector<std::string> csv_lines = lines_of(file_bytes(csv));
  ASSERT_EQ(csv_lines.size(), 2u);
  std::string header;
  for (const Column& c : expected)
    header += (header.empty() ? "" : ",") + std::string(c.name) + " [" + c.unit + "]";
  EXPECT_EQ(csv_lines[0], header);
  EXPECT_EQ(std::count(csv_lines[1].begin(), csv_lines[1].end(), ','),
            static_cast<long>(expected.size() - 1));

  // --text with --out prints as well.
  const ToolResult both = run_ok("measure", {"--in", gas, "--out", dir.file("m2.h5"), "--text"});
  EXPECT_EQ(both.out, text.out);
}

TEST(MeasureTool, SeriesRecordsItsProvenance) {
  ScratchDir dir;
  const std::string gas = dir.file("gas.h5"), out = dir.file("m.h5");
  ASSERT_NO_FATAL_FAILURE(make_gas(gas, 50));
  run_ok("measure", {"--in", gas, "--out", out});
  const hdf5::FileReader reader(out, "series", kSeriesFormatVersion);
  const Provenance provenance = reader.provenance();
  EXPECT_EQ(provenance.tool, "measure");
  EXPECT_EQ(provenance.tool_version, kVersion);
  EXPECT_TRUE(contains(provenance.command_line, "--in")) << provenance.command_line;
  ASSERT_EQ(provenance.parent_sha256.size(), 1u);
  EXPECT_EQ(provenance.parent_sha256.at(gas), sha256_file(gas));
}

TEST(MeasureTool, FilesThatAreNotStatesAreErrorsNamingTheFile) {
  ScratchDir dir;
  const std::string text_file = dir.file("notes.h5");
  {
    std::ofstream f(text_file);
    f << "not an HDF5 file\n";
  }
  ToolResult r = run_tool("measure", {"--in", text_file});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(contains(r.err, "measure: error: ")) << r.err;
  EXPECT_TRUE(contains(r.err, text_file)) << r.err;
  EXPECT_TRUE(contains(r.err, "HDF5")) << r.err;
  EXPECT_TRUE(r.out.empty());

  const std::string missing = dir.file("missing.h5");
  r = run_tool("measure", {"--in", missing, "--out", dir.file("m.h5")});
  EXPECT_EQ(r.exit_code, 2);  // a missing input is a command-line error (docs/errors.md, C3)
  EXPECT_TRUE(contains(r.err, missing)) << r.err;
  EXPECT_TRUE(contains(r.err, "no such file")) << r.err;
  EXPECT_FALSE(fs::exists(dir.file("m.h5")));

  // A series file is HDF5 but not a packing state.
  const std::string gas = dir.file("gas.h5"), series = dir.file("series.h5");
  ASSERT_NO_FATAL_FAILURE(make_gas(gas, 50));
  run_ok("measure", {"--in", gas, "--out", series});
  r = run_tool("measure", {"--in", series});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(contains(r.err, series)) << r.err;
  EXPECT_TRUE(contains(r.err, "packing-state")) << r.err;

  r = run_tool("measure", {});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "--in")) << r.err;
}

TEST(MeasureTool, NeverWritesOverItsInput) {
  ScratchDir dir;
  const std::string gas = dir.file("gas.h5");
  ASSERT_NO_FATAL_FAILURE(make_gas(gas, 50));
  const std::string before = file_bytes(gas);
  ToolResult r = run_tool("measure", {"--in", gas, "--out", gas});
  EXPECT_EQ(r.exit_code, 2);  // refused before the run (docs/errors.md, O5)
  EXPECT_TRUE(contains(r.err, gas)) << r.err;
  EXPECT_TRUE(file_bytes(gas) == before);
  r = run_tool("measure", {"--in", gas, "--csv", gas});
  EXPECT_EQ(r.exit_code, 2) << "the CSV would overwrite the input";
  EXPECT_TRUE(contains(r.err, gas)) << r.err;
  EXPECT_TRUE(file_bytes(gas) == before);
  EXPECT_NO_THROW(read_state(gas));
}

// Two spheres of radius r touching through the periodic image along y with overlap delta, at
// rest. One contact: f = k delta along the branch vector l (|l| = 2r - delta), so
//   sigma = (1/V) l (x) f = diag(0, |l| k delta / V, 0),
//   P* = tr(sigma) / 3 / k*, k* = k / (2 <r>)       -> P* = 2 r |l| delta / (3 V),
//   sigma_dev = Fsgn sqrt(2 J2) = +sqrt(2/3) sigma_yy (Fsgn = sgn(sigma_yy - sigma_xx) > 0)
//                                                   -> sigma*_dev = sqrt(6) P*,
//   E_el = k delta^2 / 2; M = 2 contacts on N = 2 particles: C = 1, both rattlers.
TEST(MeasureTool, TwoTouchingSpheresMatchHandValues) {
  ScratchDir dir;
  const double r = 1e-3, delta = 1e-5, L = 1e-2, k = 1e8;
  const double l = 2 * r - delta;
  PackingState state;
  state.box.lengths = Vec3(L, L, L);
  state.particles.resize(2);
  const double mass = 2000.0 * 4.0 / 3.0 * std::numbers::pi * r * r * r;
  for (int i = 0; i < 2; ++i) {
    state.particles.id[i] = 10 + i;
    state.particles.radius[i] = r;
    state.particles.mass[i] = mass;
    state.particles.velocity[i] = Vec3::Zero();
  }
  state.particles.position[0] = Vec3(5e-3, 0.4e-3, 5e-3);
  state.particles.position[1] = Vec3(5e-3, 0.4e-3 - l + L, 5e-3);  // through the y boundary
  state.scene_yaml = paper_scene_yaml();
  const char* argv[] = {"test_measure"};
  state.provenance = make_provenance("test_measure", 1, argv, {});
  const std::string path = dir.file("pair.h5");
  write_state(path, state);

  const auto m = measure_file(path);
  ASSERT_FALSE(m.empty());
  const double V = L * L * L;
  const double p_star = 2 * r * l * delta / (3 * V);
  EXPECT_EQ(m.at(column::contact_pairs), 1.0);
  EXPECT_EQ(m.at(column::contacts), 2.0);
  EXPECT_EQ(m.at(column::particles), 2.0);
  EXPECT_DOUBLE_EQ(m.at(column::coordination_number), 1.0);
  EXPECT_EQ(m.at(column::particles_n4), 0.0);
  EXPECT_DOUBLE_EQ(m.at(column::rattler_fraction), 1.0);
  EXPECT_EQ(m.at(column::corrected_coordination_number), 0.0);
  EXPECT_NEAR(m.at(column::stiffness_scale), k / (2 * r), 1e-12 * k / (2 * r));
  EXPECT_NEAR(m.at(column::scaled_pressure), p_star, 1e-10 * p_star);
  EXPECT_NEAR(m.at(column::pressure), p_star * k / (2 * r), 1e-10 * p_star * k / (2 * r));
  EXPECT_NEAR(m.at(column::stress_yy), l * k * delta / V, 1e-10 * l * k * delta / V);
  EXPECT_NEAR(m.at(column::stress_xx), 0.0, 1e-12 * l * k * delta / V);
  EXPECT_NEAR(m.at(column::stress_xy), 0.0, 1e-12 * l * k * delta / V);
  EXPECT_NEAR(m.at(column::scaled_deviatoric_stress), std::sqrt(6.0) * p_star, 1e-9 * p_star);
  EXPECT_NEAR(m.at(column::stress_ratio), std::sqrt(6.0), 1e-9);
  EXPECT_NEAR(m.at(column::elastic_energy), 0.5 * k * delta * delta,
              1e-9 * 0.5 * k * delta * delta);
  EXPECT_NEAR(m.at(column::max_overlap), delta, 1e-9 * delta);
  EXPECT_NEAR(m.at(column::mean_overlap), delta, 1e-9 * delta);
  EXPECT_NEAR(m.at(column::max_relative_overlap), delta / r, 1e-9 * delta / r);
  EXPECT_EQ(m.at(column::kinetic_energy), 0.0);
  // Orientation fabric: the one normal is along y.
  EXPECT_NEAR(m.at(column::orientation_fabric_yy), 1.0, 1e-12);
  EXPECT_NEAR(m.at(column::orientation_fabric_xx), 0.0, 1e-12);
  const double nu = 2 * 4.0 / 3.0 * std::numbers::pi * r * r * r / V;
  EXPECT_NEAR(m.at(column::volume_fraction), nu, 1e-14);
}

}  // namespace
}  // namespace anisogran::testing
