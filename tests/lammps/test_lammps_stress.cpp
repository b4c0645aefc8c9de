// LAMMPS reads the states convert exports and, with the scene's contact law (pair granular, hooke,
// velocity damping: interchange/lammps.hpp) and `run 0`, finds the stress measure reports, to
// 1e-10 of the pressure, and the per-particle stress of the state's /particles/stress. Label
// `lammps`; skipped where `lmp` (Debian package lammps) is not on PATH.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/hdf5_file.hpp"
#include "core/state_io.hpp"
#include "interchange/lammps.hpp"
#include "lammps/lammps_helpers.hpp"
#include "measures/packing.hpp"
#include "scene/scene.hpp"
#include "tools/tool_fixtures.hpp"

namespace anisogran::testing {
namespace {

struct LammpsRun {
  std::vector<double> pressure;         // pxx pyy pzz pxy pxz pyz of the pair virial, Pa
  std::map<std::int64_t, Mat3> stress;  // state id -> stress/atom (stress * volume, N m)
};

// convert state -> data, then lmp: read_data, the scene, run 0.
LammpsRun run_lammps(const std::string& state_path, const ScratchDir& dir) {
  LammpsRun run;
  const std::string data = dir.file("state.data");
  run_ok("convert", {"--in", state_path, "--out", data, "--quiet"});
  const PackingState state = read_state(state_path);
  std::ofstream in(dir.file("in.stress"));
  in << "units si\natom_style sphere\nboundary p p p\nnewton off\ncomm_modify vel yes\n"
     << "read_data " << data << "\n"
     << lammps_scene_commands(parse_scene(state.scene_yaml, state_path))
     << "compute p all pressure NULL pair\ncompute s all stress/atom NULL pair\n"
     << "thermo_style custom step c_p[1] c_p[2] c_p[3] c_p[4] c_p[5] c_p[6]\n"
     << "thermo_modify format float %.17g\n"
     << "dump d all custom 1 " << dir.file("stress.dump")
     << " id c_s[1] c_s[2] c_s[3] c_s[4] c_s[5] c_s[6]\ndump_modify d format float %.17g\n"
     << "run 0\n";
  in.close();
  const std::string log = run_lmp(dir, "in.stress");
  run.pressure = numbers_after(log, "   Step ");
  if (run.pressure.empty()) run.pressure = numbers_after(log, "Step ");
  if (!run.pressure.empty()) run.pressure.erase(run.pressure.begin());  // the step
  const auto lines = lines_of(file_bytes(dir.file("stress.dump")));
  bool atoms = false;
  for (const auto& line : lines) {
    if (line.rfind("ITEM: ATOMS", 0) == 0) {
      atoms = true;
      continue;
    }
    if (!atoms) continue;
    std::istringstream words(line);
    std::int64_t id = 0;
    double s[6];
    words >> id >> s[0] >> s[1] >> s[2] >> s[3] >> s[4] >> s[5];
    Mat3 m;
    m << s[0], s[3], s[4], s[3], s[1], s[5], s[4], s[5], s[2];
    run.stress[id - 1] = m;
  }
  return run;
}

TEST(LammpsStress, RunZeroFindsTheStressMeasureReports) {
  if (!have_lmp()) GTEST_SKIP() << "lmp not on PATH (Debian package lammps): LAMMPS check skipped";
  ScratchDir dir;
  // Compressed but not relaxed: the particles move, so the dashpot's share is tested as well.
  const std::string state_path = dir.file("dense.h5");
  make_compressed(dir.file("p"), state_path, 400, 0.70, false);
  const auto m = measure_file(state_path);
  const LammpsRun run = run_lammps(state_path, dir);
  ASSERT_EQ(run.pressure.size(), 6u);
  const double p = m.at(column::pressure);
  ASSERT_GT(p, 0.0);
  // LAMMPS' pressure tensor of the pair virial is measure's sigma (both compression positive).
  const double lammps[6] = {run.pressure[0], run.pressure[1], run.pressure[2],
                            run.pressure[3], run.pressure[4], run.pressure[5]};
  const double ours[6] = {m.at(column::stress_xx), m.at(column::stress_yy),
                          m.at(column::stress_zz), m.at(column::stress_xy),
                          m.at(column::stress_zx), m.at(column::stress_yz)};
  double largest = 0;
  for (int k = 0; k < 6; ++k) largest = std::max(largest, std::abs(lammps[k] - ours[k]) / p);
  std::cout << "LAMMPS vs measure: P = " << p
            << " Pa, largest |sigma_LAMMPS - sigma| / P = " << largest << "\n";
  EXPECT_LT(largest, 1e-10);

  // stress/atom is -(V_i sigma_i) for LAMMPS' sign: the state's /particles/stress.
  const PackingState state = read_state(state_path);
  const hdf5::FileReader reader(state_path, "packing-state", kStateFormatVersion,
                                kOldestStateFormatVersion);
  const auto stress = reader.float64_dataset("/particles/stress");
  ASSERT_EQ(run.stress.size(), state.particles.size());
  double largest_particle = 0;
  for (std::size_t i = 0; i < state.particles.size(); ++i) {
    const Mat3& theirs = run.stress.at(state.particles.id[i]);
    const double volume = sphere_volume(state.particles.radius[i]);
    for (int k = 0; k < 9; ++k)
      largest_particle =
          std::max(largest_particle,
                   std::abs(-theirs(k / 3, k % 3) / volume - stress.values[9 * i + k]) / p);
  }
  std::cout << "LAMMPS vs /particles/stress: largest |difference| / P = " << largest_particle
            << "\n";
  EXPECT_LT(largest_particle, 1e-10);
}

// A data file LAMMPS writes itself (write_data) comes back as the same particles.
TEST(LammpsStress, DataFilesWrittenByLammpsAreRead) {
  if (!have_lmp()) GTEST_SKIP() << "lmp not on PATH (Debian package lammps): LAMMPS check skipped";
  ScratchDir dir;
  const std::string gas = dir.file("gas.h5");
  make_gas(gas, 60);
  run_ok("convert", {"--in", gas, "--out", dir.file("gas.data"), "--quiet"});
  std::ofstream(dir.file("in.copy"))
      << "units si\natom_style sphere\nboundary p p p\nread_data gas.data\n"
      << "write_data copy.data\nwrite_dump all custom copy.dump id type x y z vx vy vz radius mass"
      << " modify format float %.17g\n";
  ASSERT_EQ(
      std::system(
          ("cd '" + dir.path().string() + "' && lmp -in in.copy -log none -screen none").c_str()),
      0);
  const std::string scene = source_path("config/scenes/paper.yaml");
  const PackingState original = read_state(gas);
  for (const char* copy : {"copy.data", "copy.dump"}) {
    SCOPED_TRACE(copy);
    const std::string back = dir.file(std::string(copy) + ".h5");
    run_ok("convert", {"--in", dir.file(copy), "--scene", scene, "--out", back, "--quiet"});
    const PackingState state = read_state(back);
    ASSERT_EQ(state.particles.size(), original.particles.size());
    std::map<std::int64_t, std::size_t> index;
    for (std::size_t i = 0; i < state.particles.size(); ++i) index[state.particles.id[i]] = i;
    for (std::size_t i = 0; i < original.particles.size(); ++i) {
      const std::size_t j = index.at(original.particles.id[i]);
      EXPECT_EQ(state.particles.radius[j], original.particles.radius[i]);
      EXPECT_EQ(state.particles.position[j], original.particles.position[i]);
      EXPECT_EQ(state.particles.velocity[j], original.particles.velocity[i]);
      EXPECT_NEAR(state.particles.mass[j], original.particles.mass[i],
                  1e-15 * original.particles.mass[i]);  // LAMMPS: from the density
    }
  }
}

}  // namespace
}  // namespace anisogran::testing
