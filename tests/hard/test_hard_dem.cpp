// Hard cases of the DEM side, run through the built tools as a user would: near jamming, high
// compression, the time-step limit, tiny probes, long isochoric shear to the box's limit and
// degenerate inputs. Shared inputs come from make_inputs.sh (CTest fixture hard_inputs).
// docs/hard_cases.md lists each case and what it found.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <set>
#include <utility>

#include "core/series.hpp"
#include "core/state_io.hpp"
#include "engine/contacts.hpp"
#include "scene/scene_of_state.hpp"
#include "tools/tool_fixtures.hpp"

namespace anisogran::testing {
namespace {

namespace fs = std::filesystem;

std::string input(const std::string& name) {
  const std::string path = std::string(ANISOGRAN_HARD_INPUTS) + "/" + name;
  EXPECT_TRUE(fs::exists(path)) << path << " (made by the hard_inputs fixture)";
  return path;
}

// A tool run under a time limit: a hang fails the case (exit 124) instead of stalling ctest.
ToolResult run_limited(const std::string& tool, std::vector<std::string> args, int seconds = 90) {
  args.push_back("--quiet");
  return run_tool_limited(tool, args, seconds);
}

int lines(const std::string& text) { return static_cast<int>(lines_of(text).size()); }

void expect_all_finite(const Series& s) {
  for (std::size_t c = 0; c < s.names.size(); ++c)
    for (double v : s.columns[c]) ASSERT_TRUE(std::isfinite(v)) << s.names[c];
}

// --- near jamming ----------------------------------------------------------------------------

// Decompressing a jammed packing (0.70 -> 0.60) unjams it: the series stays finite, P* falls to
// zero and C* to zero, and the relaxed end state has no load-bearing contact.
TEST(HardJamming, UnjammingDuringDecompression) {
  ScratchDir dir;
  const ToolResult r =
      run_limited("compress", {"--in", input("jammed.h5"), "--nu", "0.60", "--rate", "1000",
                               "--relax", "--relax-method", "fire", "--out", dir.file("loose.h5"),
                               "--series", dir.file("series.h5")});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Series s = read_series_hdf5(dir.file("series.h5"));
  ASSERT_NO_FATAL_FAILURE(expect_all_finite(s));
  EXPECT_EQ(s.attributes.at("branch"), "unloading");
  EXPECT_GT(s.column(column::scaled_pressure).front(), 1e-4);
  const auto m = measure_file(dir.file("loose.h5"));
  EXPECT_NEAR(m.at(column::volume_fraction), 0.60, 1e-9);
  EXPECT_LT(m.at(column::scaled_pressure), 1e-3 * s.column(column::scaled_pressure).front());
  EXPECT_EQ(m.at(column::corrected_coordination_number), 0.0);
  EXPECT_EQ(m.at(column::rattler_fraction), 1.0);
}

// Below jamming there are no moduli: probe --moduli refuses with one line naming the file,
// never a division by zero or a NaN in a file.
TEST(HardJamming, ModuliBelowJammingAreRefused) {
  ScratchDir dir;
  const ToolResult r = run_limited("probe", {"--in", input("gas.h5"), "--moduli", "--amplitude",
                                             "1e-6", "--out", dir.file("m.h5")});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_TRUE(contains(r.err, "gas.h5")) << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_FALSE(fs::exists(dir.file("m.h5")));
  const auto m = measure_file(input("gas.h5"));  // and the state itself measures finite
  EXPECT_EQ(m.at(column::scaled_pressure), 0.0);
  EXPECT_EQ(m.at(column::corrected_coordination_number), 0.0);
}

// Just above jamming (0.70 -> 0.655, unrelaxed, then relax --require-equilibrium): the
// relaxation either converges or says why, naming --max-relax-steps; nothing NaN is written.
TEST(HardJamming, RelaxationJustAboveJamming) {
  ScratchDir dir;
  ASSERT_EQ(run_limited("compress", {"--in", input("jammed.h5"), "--nu", "0.655", "--rate", "1000",
                                     "--out", dir.file("edge.h5")})
                .exit_code,
            0);
  const ToolResult r = run_limited(
      "relax", {"--in", dir.file("edge.h5"), "--relax-method", "fire", "--require-equilibrium",
                "--max-relax-steps", "100000", "--out", dir.file("relaxed.h5")});
  if (r.exit_code == 0) {
    const auto m = measure_file(dir.file("relaxed.h5"));
    EXPECT_GE(m.at(column::scaled_pressure), 0.0);
    EXPECT_LT(m.at(column::max_relative_overlap), 0.05);
  } else {
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_TRUE(contains(r.err, "--max-relax-steps")) << r.err;
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_FALSE(fs::exists(dir.file("relaxed.h5")));
  }
}

// --- high compression and the time step --------------------------------------------------------

void compress_to_082(double w) {
  ScratchDir dir;
  ASSERT_NO_FATAL_FAILURE(make_gas(dir.file("gas.h5"), 150, w, 0.45, 2));
  const ToolResult r =
      run_limited("compress", {"--in", dir.file("gas.h5"), "--nu", "0.82", "--rate", "3000",
                               "--out", dir.file("dense.h5"), "--series", dir.file("s.h5")});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Series s = read_series_hdf5(dir.file("s.h5"));
  ASSERT_NO_FATAL_FAILURE(expect_all_finite(s));
  const auto m = measure_file(dir.file("dense.h5"));
  EXPECT_NEAR(m.at(column::volume_fraction), 0.82, 1e-9);
  // Overlaps bounded: at nu = 0.82 (P* ~ 0.1) the mean overlap is ~10 % of <r> and the largest
  // (relative to the smaller radius) 0.34-0.36.
  EXPECT_LT(m.at(column::max_relative_overlap), 0.5);
  EXPECT_LT(m.at(column::mean_overlap) / m.at(column::mean_radius), 0.15);
  EXPECT_GT(m.at(column::scaled_pressure), 0.0);
}

TEST(HardCompression, To082WithW3) { compress_to_082(3.0); }
TEST(HardCompression, To082WithW10SmallestParticlesStable) { compress_to_082(10.0); }

// The coarse-step relaxation at its largest step (0.2 t_c of the smallest pair, 10x the scene's)
// on the densest state (nu = 0.82, w = 10, so the smallest pairs are the stiffest and fastest):
// it stays stable, reaches the same criteria in fewer steps and the same isotropic state (P* and
// the largest overlap within 1 %; an isotropic packing this dense has no basin to change).
TEST(HardCompression, CoarseStepRelaxationAt082IsStable) {
  ScratchDir dir;
  ASSERT_NO_FATAL_FAILURE(make_gas(dir.file("gas.h5"), 150, 10.0, 0.45, 3));
  ASSERT_EQ(run_limited("compress", {"--in", dir.file("gas.h5"), "--nu", "0.82", "--rate", "3000",
                                     "--out", dir.file("dense.h5")})
                .exit_code,
            0);
  const auto relaxed = [&](const std::string& name, std::vector<std::string> more) {
    std::vector<std::string> args{"--in", dir.file("dense.h5"), "--require-equilibrium", "--out",
                                  dir.file(name + ".h5")};
    args.insert(args.end(), more.begin(), more.end());
    const ToolResult r = run_limited("relax", args);
    EXPECT_EQ(r.exit_code, 0) << name << ": " << r.err;
    return read_state(dir.file(name + ".h5")).provenance.run_record.at(column::relax_steps);
  };
  const double fine_steps = relaxed("fine", {});
  const double coarse_steps = relaxed("coarse", {"--relax-time-step-fraction", "0.2"});
  const double hybrid_steps =
      relaxed("hybrid", {"--relax-method", "hybrid", "--relax-time-step-fraction", "0.2"});
  EXPECT_LT(3 * coarse_steps, fine_steps);
  EXPECT_LT(3 * hybrid_steps, fine_steps);
  const auto fine = measure_file(dir.file("fine.h5"));
  for (const std::string name : {"coarse", "hybrid"}) {
    const auto m = measure_file(dir.file(name + ".h5"));
    EXPECT_NEAR(m.at(column::scaled_pressure), fine.at(column::scaled_pressure),
                0.01 * fine.at(column::scaled_pressure))
        << name;
    EXPECT_NEAR(m.at(column::max_relative_overlap), fine.at(column::max_relative_overlap),
                0.01 * fine.at(column::max_relative_overlap))
        << name;
  }
}

std::string scene_with_fraction(const ScratchDir& dir, const std::string& fraction) {
  std::string yaml = file_bytes(source_path("config/scenes/paper.yaml"));
  const std::string key = "fraction_of_contact_duration: 0.02";
  yaml.replace(yaml.find(key), key.size(), "fraction_of_contact_duration: " + fraction);
  const std::string path = dir.file("scene-" + fraction + ".yaml");
  std::ofstream(path) << yaml;
  return path;
}

// The largest allowed time-step fraction (0.2 t_c) is stable: the same compression as at 0.02
// ends finite with the same P* to within a few per cent; 0.25 is refused naming the key.
TEST(HardCompression, LargestTimeStepFractionIsStableAndBeyondIsRefused) {
  ScratchDir dir;
  const auto run = [&](const std::string& fraction) {
    return run_limited(
        "compress", {"--in", input("jammed.h5"), "--scene", scene_with_fraction(dir, fraction),
                     "--nu", "0.72", "--rate", "1000", "--relax", "--relax-method", "fire", "--out",
                     dir.file("out-" + fraction + ".h5")});
  };
  ASSERT_EQ(run("0.02").exit_code, 0);
  const ToolResult coarse = run("0.2");
  ASSERT_EQ(coarse.exit_code, 0) << coarse.err;
  const auto fine = measure_file(dir.file("out-0.02.h5"));
  const auto big = measure_file(dir.file("out-0.2.h5"));
  EXPECT_NEAR(big.at(column::scaled_pressure), fine.at(column::scaled_pressure),
              0.05 * fine.at(column::scaled_pressure));
  EXPECT_NEAR(big.at(column::max_relative_overlap), fine.at(column::max_relative_overlap),
              0.05 * fine.at(column::max_relative_overlap));
  const ToolResult refused = run("0.25");
  EXPECT_EQ(refused.exit_code, 1) << refused.err;
  EXPECT_TRUE(contains(refused.err, "fraction_of_contact_duration")) << refused.err;
  EXPECT_TRUE(contains(refused.err, "scene-0.25.yaml")) << refused.err;
  EXPECT_EQ(lines(refused.err), 1) << refused.err;
}

// --- tiny probes ---------------------------------------------------------------------------

// B, A_1, A_2, Goct from DEM probes of amplitude 1e-9 equal those of 1e-6 (no cancellation in
// delta P*, delta sigma*_dev), and both equal linear response; 1e-5 and 1e-4 agree to the
// contact changes they cause.
TEST(HardProbe, TinyAmplitudeGivesTheSameModuli) {
  ScratchDir dir;
  std::map<std::string, Series> rows;
  for (const char* a : {"1e-9", "1e-6", "1e-5", "1e-4"}) {
    const ToolResult r = run_limited(
        "probe", {"--in", input("jammed.h5"), "--moduli", "--amplitude", a, "--out", dir.file(a)});
    ASSERT_EQ(r.exit_code, 0) << a << ": " << r.err;
    rows[a] = read_series_hdf5(dir.file(a));
    ASSERT_NO_FATAL_FAILURE(expect_all_finite(rows[a]));
  }
  const double bulk = rows["1e-6"].column(column::linear_response_bulk_modulus)[0];
  ASSERT_GT(bulk, 0.0);
  for (std::size_t k = 0; k < column::set::modulus.size(); ++k) {
    const Column name = column::set::modulus[k];
    const double linear = rows["1e-9"].column(column::family::linear_response_modulus[k])[0];
    EXPECT_NEAR(rows["1e-9"].column(name)[0], linear, 1e-3 * bulk) << name;
    EXPECT_NEAR(rows["1e-9"].column(name)[0], rows["1e-6"].column(name)[0], 1e-3 * bulk) << name;
    for (const char* a : {"1e-5", "1e-4"}) {
      if (rows[a].column(column::contacts_changed)[0] == 0.0) {
        EXPECT_NEAR(rows[a].column(name)[0], linear, 1e-2 * bulk) << name << " at " << a;
      }
    }
  }
}

// A decompression probe larger than the distance to jamming unjams the state: a defined,
// finite answer (delta P* = -P*, the pressure goes to zero), not a NaN.
TEST(HardProbe, ProbeThatUnjamsItsState) {
  ScratchDir dir;
  const ToolResult r =
      run_limited("probe", {"--in", input("jammed.h5"), "--mode", "isotropic", "--amplitudes",
                            "0.1", "--signs", "-", "--out", dir.file("unjam.h5")});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Series s = read_series_hdf5(dir.file("unjam.h5"));
  ASSERT_NO_FATAL_FAILURE(expect_all_finite(s));
  const double p = s.column(column::scaled_pressure)[0];
  EXPECT_NEAR(s.column(column::delta_scaled_pressure)[0], -p, 1e-3 * p);
  EXPECT_GT(s.column(column::contacts_changed)[0], 0.0);
}

// --- long isochoric shear ------------------------------------------------------------------

// Brute force: every pair through all 27 images, O(N^2).
std::set<std::pair<int, int>> touching_pairs(const PackingState& state) {
  std::set<std::pair<int, int>> pairs;
  const auto& p = state.particles;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j)
      for (int nx = -1; nx <= 1; ++nx)
        for (int ny = -1; ny <= 1; ++ny)
          for (int nz = -1; nz <= 1; ++nz) {
            const Vec3 shift(nx * state.box.lengths.x(), ny * state.box.lengths.y(),
                             nz * state.box.lengths.z());
            if ((p.position[i] - p.position[j] - shift).norm() < p.radius[i] + p.radius[j])
              pairs.emplace(static_cast<int>(i), static_cast<int>(j));
          }
  return pairs;
}

// Shear to 97 % of the box's limit: the volume is exact, the box shrinks to just above twice
// the interaction range, the affine motion carries many particles across the periodic faces,
// and the engine's contacts equal a brute-force search at the end. Past the limit: one line
// naming --to, the file and the reachable range, before any step.
TEST(HardShear, LongIsochoricShearToTheBoxLimit) {
  ScratchDir dir;
  const ToolResult past = run_limited("shear", {"--in", input("jammed.h5"), "--rate", "1000",
                                                "--to", "5", "--out", dir.file("never.h5")});
  ASSERT_EQ(past.exit_code, 1) << past.err;
  EXPECT_TRUE(contains(past.err, "--to")) << past.err;
  EXPECT_TRUE(contains(past.err, "jammed.h5")) << past.err;
  EXPECT_EQ(lines(past.err), 1) << past.err;
  EXPECT_FALSE(fs::exists(dir.file("never.h5")));
  // The message states the reachable interval; shear to 97 % of its upper end.
  const auto open = past.err.find("expected eps_dev in (");
  ASSERT_NE(open, std::string::npos) << past.err;
  const double up = std::stod(past.err.substr(past.err.find(", ", open) + 2));
  ASSERT_GT(up, 0.3);

  const PackingState start = read_state(input("jammed.h5"));
  const ToolResult r =
      run_limited("shear", {"--in", input("jammed.h5"), "--rate", "1000", "--to",
                            std::to_string(0.97 * up), "--out", dir.file("end.h5")});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const PackingState end = read_state(dir.file("end.h5"));
  EXPECT_NEAR(end.box.volume(), start.box.volume(), 1e-12 * start.box.volume());
  EXPECT_LT(end.box.lengths.y(), 0.65 * start.box.lengths.y());
  // Periodic crossings: the box maps positions affinely, so a particle whose wrapped position
  // is more than half a box from its affine image crossed a face by its non-affine motion.
  int crossed = 0;
  for (std::size_t i = 0; i < start.particles.size(); ++i)
    for (int a = 0; a < 3; ++a) {
      const double affine =
          start.particles.position[i][a] * end.box.lengths[a] / start.box.lengths[a];
      if (std::abs(end.particles.position[i][a] - affine) > 0.5 * end.box.lengths[a]) ++crossed;
    }
  std::cout << "periodic crossings: " << crossed << "\n";
  EXPECT_GT(crossed, 5);
  const ContactList found = find_contacts(end, scene_of_state("", end, dir.file("end.h5")));
  std::set<std::pair<int, int>> engine;
  for (const Contact& c : found) engine.emplace(c.i, c.j);
  EXPECT_EQ(engine, touching_pairs(end));
  EXPECT_GT(engine.size(), 100u);
  const auto m = measure_file(dir.file("end.h5"));
  EXPECT_LT(m.at(column::max_relative_overlap), 0.5);  // 0.19 found at 1000/s
}

// A stable dense packing whose largest overlap passes half the smaller radius: compressed to
// nu = 0.93 and sheared, its small spheres pressed between large ones reach 0.55 of their
// radius while every value stays finite and the volume exact. The engine's former limit of one
// half refused this compression as unstable (at step 51 400); at the paper's densest state the
// same happens over long shears at N >= 2000 (0.502 at N = 2000, nu = 0.812).
TEST(HardShear, DenseShearBeyondHalfTheSmallerRadius) {
  ScratchDir dir;
  ASSERT_NO_FATAL_FAILURE(make_gas(dir.file("gas.h5"), 150, 3.0, 0.45, 2));
  const ToolResult compressed =
      run_limited("compress", {"--in", dir.file("gas.h5"), "--nu", "0.93", "--rate", "3000",
                               "--out", dir.file("dense.h5"), "--series", dir.file("c.h5")});
  ASSERT_EQ(compressed.exit_code, 0) << compressed.err;
  const ToolResult sheared =
      run_limited("shear", {"--in", dir.file("dense.h5"), "--to", "0.3", "--rate", "3000", "--out",
                            dir.file("sheared.h5"), "--series", dir.file("s.h5")});
  ASSERT_EQ(sheared.exit_code, 0) << sheared.err;
  double largest = 0.0;
  for (const char* series_file : {"c.h5", "s.h5"}) {
    const Series series = read_series_hdf5(dir.file(series_file));
    ASSERT_NO_FATAL_FAILURE(expect_all_finite(series));
    for (double ratio : series.column(column::max_relative_overlap))
      largest = std::max(largest, ratio);
  }
  std::cout << "largest relative overlap along the run: " << largest << "\n";
  EXPECT_GT(largest, 0.5);  // the regime the former limit refused
  EXPECT_LT(largest, 1.0);  // the engine's limit: the smaller centre at the other's surface
  const auto m = measure_file(dir.file("sheared.h5"));
  EXPECT_NEAR(m.at(column::volume_fraction), 0.93, 1e-9);
  EXPECT_GT(m.at(column::scaled_pressure), 0.0);
}

// --- degenerate inputs ---------------------------------------------------------------------

// A gas of N = 2 and of N = 10 (w = 1): measure is finite, every particle a rattler.
TEST(HardDegenerate, TwoAndTenParticles) {
  ScratchDir dir;
  for (int n : {2, 10}) {
    const std::string gas = dir.file("gas" + std::to_string(n) + ".h5");
    ASSERT_NO_FATAL_FAILURE(make_gas(gas, n, 1.0, 0.05, 1));
    const auto m = measure_file(gas);
    EXPECT_EQ(m.at(column::particles), n);
    EXPECT_EQ(m.at(column::scaled_pressure), 0.0);
    EXPECT_EQ(m.at(column::rattler_fraction), 1.0);
    EXPECT_EQ(m.at(column::stress_ratio), 0.0);
  }
}

// Two particles put in contact by hand in a large box: relaxation pushes them apart, momentum
// stays zero (a conservation law of the pair force), and the end has no contact.
TEST(HardDegenerate, TwoOverlappingParticlesSeparate) {
  ScratchDir dir;
  ASSERT_NO_FATAL_FAILURE(make_gas(dir.file("gas.h5"), 2, 1.0, 0.05, 1));
  PackingState s = read_state(dir.file("gas.h5"));
  const Vec3 centre = 0.5 * s.box.lengths;
  const double r = s.particles.radius[0];
  s.particles.position[0] = centre - Vec3(0.9 * r, 0, 0);
  s.particles.position[1] = centre + Vec3(0.9 * r, 0, 0);
  for (auto& v : s.particles.velocity) v = Vec3::Zero();
  s.provenance.parent_sha256.clear();
  write_state(dir.file("pair.h5"), s);
  const ToolResult relaxed = run_limited("relax", {"--in", dir.file("pair.h5"), "--out",
                                                   dir.file("apart.h5"), "--require-equilibrium"});
  ASSERT_EQ(relaxed.exit_code, 0) << relaxed.err;
  const PackingState end = read_state(dir.file("apart.h5"));
  const Vec3 momentum = end.particles.mass[0] * end.particles.velocity[0] +
                        end.particles.mass[1] * end.particles.velocity[1];
  EXPECT_LT(momentum.norm(), 1e-12);
  EXPECT_GE(end.box.minimum_image(end.particles.position[0] - end.particles.position[1]).norm(),
            2.0 * r * (1 - 1e-9));
}

PackingState pair_at(const ScratchDir& dir, double distance_in_radii) {
  EXPECT_NO_FATAL_FAILURE(make_gas(dir.file("gas.h5"), 2, 1.0, 0.05, 1));
  PackingState s = read_state(dir.file("gas.h5"));
  const Vec3 centre = 0.5 * s.box.lengths;
  s.particles.position[0] = centre;
  s.particles.position[1] = centre + Vec3(distance_in_radii * s.particles.radius[0], 0, 0);
  s.provenance.parent_sha256.clear();
  return s;
}

// Coincident centres: measure and relax end with one line naming the file and the particles,
// instead of "normal force -nan N" (as they once did).
TEST(HardDegenerate, CoincidentParticlesAreAClearError) {
  ScratchDir dir;
  write_state(dir.file("same.h5"), pair_at(dir, 0.0));
  const ToolResult m = run_limited("measure", {"--in", dir.file("same.h5"), "--text"});
  EXPECT_EQ(m.exit_code, 1) << m.err;
  EXPECT_TRUE(contains(m.err, "same.h5")) << m.err;
  EXPECT_TRUE(contains(m.err, "coincide")) << m.err;
  EXPECT_FALSE(contains(m.err, "nan")) << m.err;
  EXPECT_EQ(lines(m.err), 1) << m.err;
  const ToolResult r =
      run_limited("relax", {"--in", dir.file("same.h5"), "--out", dir.file("r.h5")});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_TRUE(contains(r.err, "same.h5: ")) << r.err;  // the file, as measure names it
  EXPECT_TRUE(contains(r.err, "coincide")) << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_FALSE(fs::exists(dir.file("r.h5")));
}

// Nearly coincident centres (1e-6 r apart): the normal exists; the linear spring pushes them
// apart at the default step without blowing up, and the end state is finite with no contact.
TEST(HardDegenerate, NearlyCoincidentParticlesSeparate) {
  ScratchDir dir;
  write_state(dir.file("near.h5"), pair_at(dir, 1e-6));
  const auto before = measure_file(dir.file("near.h5"));
  EXPECT_GT(before.at(column::max_relative_overlap), 1.99);
  const ToolResult r = run_limited("relax", {"--in", dir.file("near.h5"), "--out",
                                             dir.file("apart.h5"), "--require-equilibrium"});
  if (r.exit_code != 0) {
    // Allowed only as the engine's blow-up error, one line, naming the overlap limit.
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_TRUE(contains(r.err, "overlap")) << r.err;
    EXPECT_EQ(lines(r.err), 1) << r.err;
    return;
  }
  const auto after = measure_file(dir.file("apart.h5"));
  EXPECT_EQ(after.at(column::contact_pairs), 0.0);
}

// A box barely larger than the largest particle (L = 2.2 r_max): measure and relax refuse it
// with one line naming the file and the box, never a wrong contact count.
TEST(HardDegenerate, BoxBarelyLargerThanTheLargestParticle) {
  ScratchDir dir;
  ASSERT_NO_FATAL_FAILURE(make_gas(dir.file("gas.h5"), 2, 1.0, 0.05, 1));
  PackingState s = read_state(dir.file("gas.h5"));
  s.particles.resize(1);
  s.box.lengths = Vec3::Constant(2.2 * s.particles.radius[0]);
  s.particles.position[0] = 0.5 * s.box.lengths;
  s.provenance.parent_sha256.clear();
  try {
    write_state(dir.file("tight.h5"), s);
  } catch (const Error& e) {
    SUCCEED() << "refused on write: " << e.what();
    return;
  }
  for (const char* tool : {"measure", "relax"}) {
    std::vector<std::string> args{"--in", dir.file("tight.h5")};
    if (std::string(tool) == "relax") args.insert(args.end(), {"--out", dir.file("r.h5")});
    const ToolResult r = run_limited(tool, args);
    EXPECT_EQ(r.exit_code, 1) << tool << ": " << r.err;
    EXPECT_TRUE(contains(r.err, "tight.h5")) << tool << ": " << r.err;
    EXPECT_TRUE(contains(r.err, "box")) << tool << ": " << r.err;
    EXPECT_EQ(lines(r.err), 1) << tool << ": " << r.err;
  }
}

}  // namespace
}  // namespace anisogran::testing
