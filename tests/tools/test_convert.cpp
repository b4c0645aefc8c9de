// The convert tool: round trips through LAMMPS data and dump files (exact), dumps of other
// programs, sidecars written anywhere, and the errors (docs/errors.md C10, O9, I8).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "core/state_io.hpp"
#include "tools/tool_fixtures.hpp"

namespace anisogran::testing {
namespace {

namespace fs = std::filesystem;

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
}

void expect_same_particles(const PackingState& a, const PackingState& b) {
  ASSERT_EQ(a.particles.size(), b.particles.size());
  EXPECT_EQ(a.particles.id, b.particles.id);
  EXPECT_EQ(a.particles.radius, b.particles.radius);  // bit for bit
  EXPECT_EQ(a.particles.mass, b.particles.mass);
  EXPECT_EQ(a.particles.position, b.particles.position);
  EXPECT_EQ(a.particles.velocity, b.particles.velocity);
  EXPECT_EQ(a.box.lengths, b.box.lengths);
  EXPECT_EQ(a.step, b.step);
  EXPECT_EQ(a.time, b.time);
}

class ConvertTool : public DensePackingTest {
 protected:
  const std::string scene = source_path("config/scenes/paper.yaml");
};

TEST_F(ConvertTool, StateToDataToStateIsExact) {
  const PackingState original = read_state(dense());
  const std::string data = dir.file("dense.data"), back = dir.file("back.h5");
  run_ok("convert", {"--in", dense(), "--out", data, "--quiet"});
  run_ok("convert", {"--in", data, "--scene", scene, "--out", back, "--quiet"});
  const PackingState state = read_state(back);
  expect_same_particles(original, state);
  EXPECT_EQ(state.box.strain, original.box.strain);  // recorded in the data file's title
  EXPECT_EQ(state.scene_yaml, file_bytes(scene));
  EXPECT_EQ(state.provenance.tool, "convert");
  EXPECT_EQ(state.provenance.parent_sha256.size(), 2u);  // the data file and the scene
  // ... and data -> state -> data gives the same file, byte for byte.
  run_ok("convert", {"--in", back, "--out", dir.file("again.data"), "--quiet"});
  EXPECT_EQ(file_bytes(dir.file("again.data")), file_bytes(data));
  // The data file is LAMMPS' atom_style sphere, with the scene as commands in comments.
  const std::string text = file_bytes(data);
  EXPECT_TRUE(contains(text, "\nAtoms # sphere\n")) << text.substr(0, 600);
  EXPECT_TRUE(contains(text, "#   pair_coeff * * hooke 1e+08 1 tangential linear_nohistory"));
  EXPECT_TRUE(contains(text, "#   fix background all viscous 0.1"));
}

TEST_F(ConvertTool, StateToDumpToStateIsExact) {
  const PackingState original = read_state(dense());
  const std::string dump = dir.file("dense.dump"), back = dir.file("back.h5");
  run_ok("convert", {"--in", dense(), "--out", dump, "--quiet"});
  run_ok("convert", {"--in", dump, "--scene", scene, "--out", back, "--quiet"});
  expect_same_particles(original, read_state(back));
  EXPECT_TRUE(contains(file_bytes(dump), "ITEM: ATOMS id type x y z vx vy vz radius mass\n"));
}

// A frictional state (format version 2) through LAMMPS: its angular velocities go both ways bit
// for bit (data: the Velocities section's wx wy wz; dump: omegax omegay omegaz); its contact
// history has no place in a LAMMPS file, which convert says, and comes back empty. A frictionless
// scene given on the way back drops the rotation.
TEST_F(ConvertTool, FrictionalStatesKeepTheirRotationThroughLammps) {
  const std::string frictional_scene = source_path("config/scenes/frictional.yaml");
  const std::string sheared = dir.file("frictional.h5");
  run_ok("shear", {"--in", dense(), "--scene", frictional_scene, "--to", "0.002", "--out", sheared,
                   "--quiet"});
  const PackingState original = read_state(sheared);
  ASSERT_EQ(original.particles.angular_velocity.size(), original.particles.size());
  ASSERT_FALSE(original.contact_history.ids.empty());
  for (const std::string extension : {".data", ".dump"}) {
    SCOPED_TRACE(extension);
    const std::string lammps = dir.file("frictional" + extension);
    const std::string back = dir.file("back" + extension + ".h5");
    const ToolResult written = run_ok("convert", {"--in", sheared, "--out", lammps});
    EXPECT_TRUE(contains(written.err, "convert: warning: " + sheared + ": its contact history (" +
                                          std::to_string(original.contact_history.size()) +
                                          " tangential springs) has no place in a LAMMPS file"))
        << written.err;
    run_ok("convert", {"--in", lammps, "--scene", frictional_scene, "--out", back, "--quiet"});
    const PackingState state = read_state(back);
    expect_same_particles(original, state);
    EXPECT_EQ(state.particles.angular_velocity, original.particles.angular_velocity);
    EXPECT_TRUE(state.contact_history.ids.empty());
    run_ok("convert", {"--in", lammps, "--scene", scene, "--out", back, "--quiet"});
    EXPECT_TRUE(read_state(back).particles.angular_velocity.empty());  // frictionless scene
  }
  EXPECT_TRUE(contains(file_bytes(dir.file("frictional.dump")),
                       "ITEM: ATOMS id type x y z vx vy vz radius mass omegax omegay omegaz\n"));
}

TEST_F(ConvertTool, DumpsWrittenByOtherProgramsAreRead) {
  // The last frame, scaled positions, no velocities, lo != 0, extra columns.
  write_text(dir.file("other.dump"),
             "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n1\nITEM: BOX BOUNDS pp pp pp\n"
             "0 1\n0 1\n0 1\nITEM: ATOMS id x y z radius mass\n1 0.5 0.5 0.5 0.1 1\n"
             "ITEM: TIMESTEP\n200\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS pp pp pp\n"
             "-0.01 0.01\n-0.01 0.01\n0 0.02\nITEM: ATOMS id type xs ys zs radius mass c_x\n"
             "7 1 0.25 0.5 0.75 0.001 8e-6 3\n3 1 0.75 0.5 0.25 0.0015 2.7e-5 4\n");
  const std::string out = dir.file("other.h5");
  run_ok("convert", {"--in", dir.file("other.dump"), "--scene", scene, "--out", out, "--quiet"});
  const PackingState state = read_state(out);
  ASSERT_EQ(state.particles.size(), 2u);
  EXPECT_EQ(state.step, 200);
  EXPECT_EQ(state.particles.id, (std::vector<std::int64_t>{6, 2}));
  EXPECT_EQ(state.box.lengths, Vec3(0.02, 0.02, 0.02));
  EXPECT_NEAR(state.particles.position[0].x(), 0.005, 1e-17);
  EXPECT_NEAR(state.particles.position[0].z(), 0.015, 1e-17);
  EXPECT_EQ(state.particles.velocity[1], Vec3::Zero());
  EXPECT_EQ(state.particles.mass[1], 2.7e-5);
  EXPECT_EQ(check_xdmf(dir.file("other.xdmf")), 0);
}

TEST_F(ConvertTool, WritesASidecarAnywhere) {
  // Pointing back at the state, relative to the sidecar's own folder.
  const std::string gas = dir.file("gas.h5"), elsewhere = dir.file("view/gas.xdmf");
  make_gas(gas, 50);
  fs::create_directory(dir.path() / "view");
  run_ok("convert", {"--in", gas, "--out", elsewhere, "--quiet"});
  EXPECT_TRUE(contains(file_bytes(elsewhere), ">../gas.h5:/particles/radius<"))
      << file_bytes(elsewhere);
  EXPECT_EQ(check_xdmf(elsewhere), 0);
  run_ok("convert", {"--in", dense(), "--out", dir.file("dense.xdmf"), "--quiet"});
  EXPECT_EQ(check_xdmf(dir.file("dense.xdmf")), 0);  // another folder
}

// A state written without the per-particle fields (an older anisogran): its sidecar lists what it
// holds; convert to a new state adds the fields.
TEST_F(ConvertTool, OlderStatesGetASidecarAndTheirFields) {
  const std::string old = dir.file("old.h5"), sidecar = dir.file("old.xdmf");
  write_state(old, read_state(dense()));
  ASSERT_FALSE(fs::exists(sidecar));
  run_ok("convert", {"--in", old, "--out", sidecar, "--quiet"});
  EXPECT_EQ(check_xdmf(sidecar, false), 0);
  EXPECT_FALSE(contains(file_bytes(sidecar), "stress"));
  run_ok("convert", {"--in", old, "--out", dir.file("new.h5"), "--quiet"});
  EXPECT_EQ(check_xdmf(dir.file("new.xdmf")), 0);
}

TEST_F(ConvertTool, CommandLineErrorsAreRefusedBeforeAnyWork) {
  const auto refused = [&](const std::vector<std::string>& args, const std::string& fragment) {
    const ToolResult r = run_tool("convert", args);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(lines_of(r.err).size(), 1u) << r.err;
    EXPECT_EQ(r.err.rfind("convert: error: ", 0), 0u) << r.err;
    EXPECT_TRUE(contains(r.err, fragment)) << "'" << fragment << "' not in " << r.err;
  };
  const std::string data = dir.file("d.data");
  run_ok("convert", {"--in", dense(), "--out", data, "--quiet"});
  refused({"--in", dense(), "--out", dir.file("x.txt")}, "unknown extension '.txt'");
  refused({"--in", dir.file("x.xdmf"), "--out", dir.file("x.h5")}, "a sidecar holds no data");
  refused({"--in", data, "--out", dir.file("x.h5")}, "--scene: required");
  refused({"--in", data, "--out", dir.file("x.xdmf")}, "must be a state (.h5)");
  refused({"--in", dense(), "--scene", scene, "--out", dir.file("x.data")},
          "only used when --out is a state");
  refused({"--in", dir.file("missing.data"), "--scene", scene, "--out", dir.file("x.h5")},
          "no such file");
  refused({"--in", dense(), "--out", dense()}, "is the input");
  refused({"--in", data, "--scene", scene, "--out", dir.file("nodir/x.h5")}, "does not exist");
  refused({"--in", dense()}, "--out");
  // A sidecar is an output too: compress --series on the sidecar of --out.
  const ToolResult r = run_tool("compress", {"--in", dense(), "--nu", "0.71", "--out",
                                             dir.file("a.h5"), "--series", dir.file("a.xdmf")});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "(its sidecar)")) << r.err;
  for (const char* name : {"x.h5", "x.xdmf", "x.data", "a.h5", "a.xdmf"})
    EXPECT_FALSE(fs::exists(dir.file(name))) << name << ": written by a refused run";
}

TEST_F(ConvertTool, BrokenLammpsFilesNameTheFileAndLine) {
  const auto broken = [&](const std::string& name, const std::string& text,
                          const std::string& fragment) {
    const std::string in = dir.file(name), out = dir.file("out.h5");
    write_text(in, text);
    const ToolResult r = run_tool("convert", {"--in", in, "--scene", scene, "--out", out});
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_EQ(lines_of(r.err).size(), 1u) << r.err;
    EXPECT_TRUE(contains(r.err, in)) << r.err;
    EXPECT_TRUE(contains(r.err, fragment)) << "'" << fragment << "' not in " << r.err;
    EXPECT_FALSE(fs::exists(out));
    EXPECT_FALSE(fs::exists(dir.file("out.xdmf")));
  };
  const std::string header = "title\n\n1 atoms\n1 atom types\n\n0 1 xlo xhi\n0 1 ylo yhi\n";
  broken("tri.data",
         header + "0 1 zlo zhi\n0.1 0 0 xy xz yz\n\nAtoms # sphere\n\n1 1 0.1 1 0 0 0\n",
         "line 9: a triclinic box");
  broken("style.data", header + "0 1 zlo zhi\n\nAtoms # atomic\n\n1 1 0 0 0\n",
         "expected atom_style sphere");
  broken("nan.data", header + "0 1 zlo zhi\n\nAtoms # sphere\n\n1 1 nan 1 0 0 0\n",
         "line 12: diameter = 'nan': expected a finite number");
  broken("count.data", header + "0 1 zlo zhi\n\nAtoms # sphere\n\n1 1 0.1 1 0 0\n",
         "line 12: 6 columns");
  broken("nobox.data", header + "\nAtoms # sphere\n\n1 1 0.1 1 0 0 0\n", "no zlo zhi bounds");
  broken("big.data", header + "0 1 zlo zhi\n\nAtoms # sphere\n\n1 1 0.6 1 0.5 0.5 0.5\n",
         "not larger than twice the largest diameter");
  broken("radius.dump",
         "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n1\nITEM: BOX BOUNDS pp pp pp\n0 1\n0 1\n0 1\n"
         "ITEM: ATOMS id x y z mass\n1 0.5 0.5 0.5 1\n",
         "line 9: no 'radius' column");
  broken("walls.dump",
         "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n1\nITEM: BOX BOUNDS pp pp ff\n0 1\n0 1\n0 1\n"
         "ITEM: ATOMS id x y z radius mass\n1 0.5 0.5 0.5 0.1 1\n",
         "periodic in x, y, z");
  broken("short.dump",
         "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n3\nITEM: BOX BOUNDS pp pp pp\n0 1\n0 1\n0 1\n"
         "ITEM: ATOMS id x y z radius mass\n1 0.5 0.5 0.5 0.1 1\n",
         "ends before its 3 atoms");
}

}  // namespace
}  // namespace anisogran::testing
