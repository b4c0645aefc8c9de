// The shear tool: an isochoric path (volume constant to round-off), snapshots exactly at the
// requested eps_dev, a cyclic path that closes, the deviatoric stress building up in a jammed
// packing, and the requests it refuses.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

#include "core/hdf5_file.hpp"
#include "core/series.hpp"
#include "core/state_io.hpp"
#include "measures/invariants.hpp"
#include "measures/measure.hpp"
#include "support/registry_columns.hpp"
#include "tools/tool_fixtures.hpp"

namespace anisogran::testing {
namespace {

namespace fs = std::filesystem;

double deviatoric_strain_of(const PackingState& state) {
  return deviatoric_magnitude(Mat3(state.box.strain.asDiagonal()));
}

// N = 300, w = 3, nu = 0.70 (jammed, FIRE-relaxed), sheared at 1000/s to eps_dev = 0.1.
TEST(ShearTool, MonotonicShearOfAJammedPacking) {
  ScratchDir dir;
  const std::string jammed = dir.file("nu070.h5"), out = dir.file("sheared.h5");
  const std::string series_path = dir.file("shear.h5"), csv = dir.file("shear.csv");
  const std::string s1 = dir.file("s0020.h5"), s2 = dir.file("s0065.h5");
  ASSERT_NO_FATAL_FAILURE(make_compressed(dir.file("c"), jammed, 300, 0.70, true, 2));
  const ToolResult r =
      run_ok("shear", {"--in", jammed, "--rate", "1000", "--to", "0.1", "--snapshot", "0.065=" + s2,
                       "--snapshot", "0.02=" + s1, "--series", series_path, "--csv", csv, "--out",
                       out, "--quiet"});
  ASSERT_EQ(r.exit_code, 0);

  const PackingState initial = read_state(jammed), final_state = read_state(out);
  EXPECT_NEAR(deviatoric_strain_of(final_state), 0.1, 1e-12);
  EXPECT_NEAR(final_state.box.volume(), initial.box.volume(), 1e-12 * initial.box.volume());
  EXPECT_EQ(final_state.box.strain[2], initial.box.strain[2]);  // z is not deformed
  EXPECT_EQ(final_state.box.lengths[2], initial.box.lengths[2]);
  EXPECT_GT(final_state.box.lengths[0], initial.box.lengths[0]);  // x expands
  EXPECT_LT(final_state.box.lengths[1], initial.box.lengths[1]);  // y compresses
  EXPECT_EQ(final_state.particles.id, initial.particles.id);
  EXPECT_EQ(final_state.provenance.tool, "shear");

  // The series: volume (and so nu) constant to round-off, one leg, eps_dev from 0 to 0.1.
  const Series series = read_series_hdf5(series_path);
  expect_registry_columns(series, series_path);
  EXPECT_EQ(series.names.back(), column::leg);
  EXPECT_EQ(series.names.size(), measurement_columns().size() + 1);
  ASSERT_GT(series.rows(), 100u);
  EXPECT_EQ(lines_of(file_bytes(csv)).size(), series.rows() + 1);
  EXPECT_LT(max_relative_spread(series.column(column::box_volume)), 1e-12);
  EXPECT_LT(max_relative_spread(series.column(column::volume_fraction)), 1e-12);
  for (double leg : series.column(column::leg)) EXPECT_EQ(leg, 0.0);
  const auto& eps = series.column(column::deviatoric_strain);
  EXPECT_NEAR(eps.front(), 0.0, 1e-15);
  EXPECT_NEAR(eps.back(), 0.1, 1e-12);
  for (std::size_t i = 1; i < eps.size(); ++i) EXPECT_GE(eps[i], eps[i - 1]) << "row " << i;
  // The run record of the final state and the series: the run's own accuracy and cost.
  const auto series_record =
      hdf5::FileReader(series_path, "series", kSeriesFormatVersion).provenance().run_record;
  for (const auto& record : {final_state.provenance.run_record, series_record}) {
    ASSERT_EQ(record.count("volume_drift"), 1u);
    EXPECT_LT(record.at("volume_drift"), 1e-12);  // isochoric: round-off only
    EXPECT_DOUBLE_EQ(record.at(column::max_relative_overlap),
                     *std::max_element(series.column(column::max_relative_overlap).begin(),
                                       series.column(column::max_relative_overlap).end()));
    EXPECT_GT(record.at("wall_time_s"), 0.0);
  }
  // On this path eps_dev = sqrt(2) eps_yy (measured from the start).
  const auto& eps_yy = series.column(column::box_strain_y);
  for (std::size_t i = 0; i < eps.size(); i += 50)
    EXPECT_NEAR(eps[i], std::sqrt(2.0) * (eps_yy[i] - eps_yy[0]), 1e-12) << "row " << i;

  // sigma*_dev builds up from ~0 (a small residual anisotropy of the compressed packing) to a
  // clearly positive value with s_dev = sigma*_dev/P* ~ 0.1-0.2 (the paper's s_dev^max ~ 0.17).
  const auto& p = series.column(column::scaled_pressure);
  const auto& tau = series.column(column::scaled_deviatoric_stress);
  ASSERT_GT(p.front(), 0.01);
  EXPECT_LT(std::abs(tau.front()), 0.15 * p.front());
  double late_tau = 0, late_p = 0;
  int late_rows = 0;
  for (std::size_t i = 0; i < eps.size(); ++i)
    if (eps[i] >= 0.03) {
      late_tau += tau[i];
      late_p += p[i];
      ++late_rows;
    }
  ASSERT_GT(late_rows, 0);
  late_tau /= late_rows;
  late_p /= late_rows;
  EXPECT_GT(late_tau, tau.front() + 0.05 * p.front());
  EXPECT_GT(late_tau / late_p, 0.05);
  EXPECT_LT(late_tau / late_p, 0.4);
  EXPECT_GT(late_p, 0.5 * p.front());  // still jammed

  // Snapshots: exactly at the requested eps_dev, in travel order, on the same volume.
  const PackingState a = read_state(s1), b = read_state(s2);
  EXPECT_LT(a.step, b.step);
  EXPECT_LT(b.step, final_state.step);
  for (const auto& [path, target] : {std::pair{s1, 0.02}, std::pair{s2, 0.065}}) {
    const auto m = measure_file(path);
    ASSERT_FALSE(m.empty());
    EXPECT_NEAR(m.at(column::deviatoric_strain), target, 1e-12) << path;
    EXPECT_NEAR(m.at(column::box_volume), initial.box.volume(), 1e-12 * initial.box.volume())
        << path;
  }
}

// A closed cycle 0 -> 0.1 -> -0.1 -> 0 on a small jammed packing: the box comes back to its
// initial lengths to round-off and the legs are numbered 0, 1, 2.
TEST(ShearTool, CyclicPathClosesAndNumbersItsLegs) {
  ScratchDir dir;
  const std::string jammed = dir.file("nu070.h5"), out = dir.file("cycle.h5");
  const std::string series_path = dir.file("cycle-series.h5");
  const std::string at_turn = dir.file("turn.h5"), on_reverse = dir.file("reverse.h5");
  ASSERT_NO_FATAL_FAILURE(make_compressed(dir.file("c"), jammed, 150, 0.70, false));
  run_ok("shear", {"--in", jammed, "--rate", "2000", "--turning-points", "0.1,-0.1,0", "--snapshot",
                   "0.1=" + at_turn, "--snapshot", "-0.05=" + on_reverse, "--series", series_path,
                   "--out", out, "--quiet"});

  const PackingState initial = read_state(jammed), final_state = read_state(out);
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(final_state.box.lengths[a], initial.box.lengths[a], 1e-14 * initial.box.lengths[a])
        << "axis " << a;
    EXPECT_NEAR(final_state.box.strain[a], initial.box.strain[a], 1e-14) << "axis " << a;
  }
  EXPECT_NEAR(deviatoric_strain_of(final_state), 0.0, 1e-14);

  const Series series = read_series_hdf5(series_path);
  const auto& leg = series.column(column::leg);
  const auto& eps = series.column(column::deviatoric_strain);
  const std::set<double> legs(leg.begin(), leg.end());
  EXPECT_EQ(legs, (std::set<double>{0.0, 1.0, 2.0}));
  for (std::size_t i = 1; i < leg.size(); ++i) EXPECT_GE(leg[i], leg[i - 1]) << "row " << i;
  EXPECT_LT(max_relative_spread(series.column(column::box_volume)), 1e-12);
  // The extremes are the turning points, never passed; rows come about every 0.3/400 of
  // strain, so the nearest row lies within 1e-3 of each.
  const double highest = *std::max_element(eps.begin(), eps.end());
  const double lowest = *std::min_element(eps.begin(), eps.end());
  EXPECT_LE(highest, 0.1 + 1e-12);
  EXPECT_GE(highest, 0.1 - 1e-3);
  EXPECT_GE(lowest, -0.1 - 1e-12);
  EXPECT_LE(lowest, -0.1 + 1e-3);
  // Each leg moves one way: up, down, up.
  for (std::size_t i = 1; i < eps.size(); ++i) {
    if (leg[i] != leg[i - 1]) continue;
    if (leg[i] == 1.0)
      EXPECT_LE(eps[i], eps[i - 1]) << "row " << i;
    else
      EXPECT_GE(eps[i], eps[i - 1]) << "row " << i;
  }
  EXPECT_NEAR(deviatoric_strain_of(read_state(at_turn)), 0.1, 1e-12);
  const PackingState reverse = read_state(on_reverse);
  EXPECT_NEAR(deviatoric_strain_of(reverse), -0.05, 1e-12);
  EXPECT_GT(reverse.step, read_state(at_turn).step);
}

// The Verlet skin is a speed knob: the rebuild criterion keeps every contact, so any skin gives
// the same path up to the round-off of a different summation order.
// --skin and --pair-layout (engine/simulation.hpp) are speed knobs: they change the order of the
// sums, so the result only at round-off over this short run.
TEST(ShearTool, SkinAndPairLayoutChangeTheSpeedNotTheResult) {
  ScratchDir dir;
  const std::string jammed = dir.file("nu070.h5");
  ASSERT_NO_FATAL_FAILURE(make_compressed(dir.file("c"), jammed, 300, 0.70, true, 2));
  std::vector<PackingState> finals;
  std::vector<std::map<std::string, double>> measured;
  const std::vector<std::vector<std::string>> knobs{
      {"--skin", "0.05"}, {"--skin", "0.3"}, {"--skin", "1.5"}, {"--pair-layout", "cluster"}};
  for (std::size_t k = 0; k < knobs.size(); ++k) {
    const std::string out = dir.file("sheared_" + std::to_string(k) + ".h5");
    std::vector<std::string> arguments{"--in", jammed,  "--rate", "1000",   "--to",
                                       "0.01", "--out", out,      "--quiet"};
    arguments.insert(arguments.end(), knobs[k].begin(), knobs[k].end());
    run_ok("shear", arguments);
    finals.push_back(read_state(out));
    measured.push_back(measure_file(out));
  }
  const PackingState& reference = finals[1];                       // the default skin
  const double mean_radius = measured[1].at(column::mean_radius);  // <r>, m
  for (std::size_t k : {0u, 2u, 3u}) {
    const PackingState& other = finals[k];
    ASSERT_EQ(other.particles.size(), reference.particles.size());
    double max_shift = 0;
    for (std::size_t i = 0; i < reference.particles.size(); ++i)
      max_shift = std::max(
          max_shift,
          reference.box.minimum_image(other.particles.position[i] - reference.particles.position[i])
              .norm());
    EXPECT_LT(max_shift, 1e-9 * mean_radius);
    const auto &a = measured[1], &b = measured[k];
    EXPECT_EQ(b.at(column::contact_pairs), a.at(column::contact_pairs));
    EXPECT_GT(a.at(column::contact_pairs), 0.0);
    for (const Column& name :
         {column::scaled_pressure, column::scaled_deviatoric_stress, column::deviatoric_fabric})
      EXPECT_NEAR(b.at(name), a.at(name), 1e-9 * std::abs(a.at(name))) << name;
  }
}

// --perturb-velocities: the same seed gives the same sheared state, another seed (or none) another
// one; the shear is chaotic, so a kick of 1e-12 of the rms velocity grows to a visible change.
TEST(ShearTool, PerturbedStartsAreReproducibleBySeed) {
  ScratchDir dir;
  const std::string jammed = dir.file("nu070.h5");
  ASSERT_NO_FATAL_FAILURE(make_compressed(dir.file("c"), jammed, 150, 0.70, false));
  const auto sheared = [&](const std::string& name, const std::vector<std::string>& more) {
    std::vector<std::string> args{"--in",   jammed, "--rate", "1000",
                                  "--to",   "0.05", "--out",  dir.file(name + ".h5"),
                                  "--quiet"};
    args.insert(args.end(), more.begin(), more.end());
    run_ok("shear", args);
    return read_state(dir.file(name + ".h5")).particles.position;
  };
  const auto a = sheared("a", {"--perturb-velocities", "1e-12", "--perturb-seed", "1"});
  const auto b = sheared("b", {"--perturb-velocities", "1e-12", "--perturb-seed", "1"});
  const auto c = sheared("c", {"--perturb-velocities", "1e-12", "--perturb-seed", "2"});
  const auto none = sheared("none", {});
  EXPECT_TRUE(a == b);
  EXPECT_FALSE(a == c);
  EXPECT_FALSE(a == none);
}

TEST(ShearTool, RefusesPathsItCannotFollowAndWritesNothing) {
  ScratchDir dir;
  const std::string gas = dir.file("gas.h5"), out = dir.file("out.h5");
  const std::string series = dir.file("s.h5"), snap = dir.file("snap.h5");
  ASSERT_NO_FATAL_FAILURE(make_gas(gas, 50));
  struct Case {
    std::vector<std::string> args;
    int exit_code;
    std::vector<std::string> fragments;
  };
  const std::vector<Case> cases{
      {{"--to", "0.1", "--turning-points", "0.1,-0.1"}, 2, {"--to", "--turning-points"}},
      {{}, 2, {"--to", "--turning-points"}},
      {{"--to", "0.1", "--snapshot", "0.2=" + snap}, 1, {"--snapshot at eps_dev = 0.2", "never"}},
      {{"--turning-points", "0.1,-0.1", "--snapshot", "-0.2=" + snap}, 1, {"eps_dev = -0.2"}},
      // Legs of zero length: two equal turning points (the command line, exit 2), or a first
      // one at the input's own eps_dev (known only from the input, exit 1).
      {{"--turning-points", "0.1,0.1"}, 2, {"--turning-points", "turning point 2", "repeats"}},
      {{"--to", "0"}, 1, {"turning point 1", "is the input's eps_dev"}},
      {{"--to", "0.1", "--rate", "0"}, 2, {"--rate: expected a number > 0, got '0'"}},
      {{"--to", "0.1", "--snapshot", "0.05"}, 2, {"expected VALUE=FILE"}},
      {{"--to", "nan"}, 2, {"--to", "expected a finite number, got 'nan'"}},
      {{"--to", "0.1", "--skin", "0"}, 2, {"--skin"}},
      {{"--to", "0.1", "--perturb-velocities", "-1"}, 2, {"--perturb-velocities"}},
  };
  for (const Case& c : cases) {
    std::vector<std::string> args{"--in", gas, "--out", out, "--series", series};
    args.insert(args.end(), c.args.begin(), c.args.end());
    std::string label;
    for (const auto& word : c.args) label += word + " ";
    const ToolResult r = run_tool("shear", args);
    EXPECT_EQ(r.exit_code, c.exit_code) << label << r.err;
    EXPECT_TRUE(contains(r.err, "shear: error: ")) << label << r.err;
    for (const auto& fragment : c.fragments)
      EXPECT_TRUE(contains(r.err, fragment)) << label << "'" << fragment << "' not in " << r.err;
    EXPECT_FALSE(fs::exists(out)) << label;
    EXPECT_FALSE(fs::exists(series)) << label;
    EXPECT_FALSE(fs::exists(snap)) << label;
  }
  // Never over the input, whichever output names it; refused before the run (exit 2).
  const std::string before = file_bytes(gas);
  for (const std::vector<std::string>& output : {std::vector<std::string>{"--out", gas},
                                                 {"--out", out, "--series", gas},
                                                 {"--out", out, "--csv", gas},
                                                 {"--out", out, "--snapshot", "0.05=" + gas}}) {
    std::vector<std::string> args{"--in", gas, "--to", "0.1"};
    args.insert(args.end(), output.begin(), output.end());
    const ToolResult r = run_tool("shear", args);
    EXPECT_EQ(r.exit_code, 2) << output[output.size() - 2];
    EXPECT_TRUE(contains(r.err, gas)) << r.err;
    EXPECT_TRUE(file_bytes(gas) == before) << output[output.size() - 2];
    EXPECT_FALSE(fs::exists(out));
  }
}

}  // namespace
}  // namespace anisogran::testing
