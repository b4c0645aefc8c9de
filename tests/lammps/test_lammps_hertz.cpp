// LAMMPS with the commands convert writes for a hertz scene (pair granular hertz/material, tsuji
// damping: interchange/lammps.hpp) collides two spheres head-on with the law's restitution
// coefficient, to 0.5 %. Label `lammps`; skipped where `lmp` is not on PATH.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <numbers>
#include <string>

#include "interchange/lammps.hpp"
#include "lammps/lammps_helpers.hpp"
#include "scene/scene.hpp"
#include "tools/tool_fixtures.hpp"

namespace anisogran::testing {
namespace {

// Separation speed / approach speed of two spheres of radius 1 mm (rho = 2000 kg/m^3) meeting
// at 0.2 m/s in LAMMPS, the step t_c / 1000 of the scene's law at that speed.
double lammps_restitution(const Scene& scene, const ScratchDir& dir) {
  const double radius = 1e-3, speed = 0.2;
  const double mass = 2000.0 * 4.0 / 3.0 * std::numbers::pi * radius * radius * radius;
  const double t_c = scene.normal->contact_duration(ContactPair::equal(radius, mass));
  std::ofstream in(dir.file("in.collide"));
  in << "units si\natom_style sphere\natom_modify map array\nboundary p p p\n"
     << "region box block 0 0.012 0 0.012 0 0.012\ncreate_box 1 box\n"
     << "create_atoms 1 single 0.00498 0.006 0.006\ncreate_atoms 1 single 0.00702 0.006 0.006\n"
     << "set atom * diameter " << 2 * radius << "\nset atom * density 2000\n"
     << "velocity all set 0 0 0\nset atom 1 vx " << speed / 2 << "\nset atom 2 vx " << -speed / 2
     << "\ncomm_modify vel yes\n"
     << lammps_scene_commands(scene) << "fix integrate all nve/sphere\n"
     << "timestep " << t_c / 1000
     << "\nvariable dv equal vx[2]-vx[1]\n"
     // 0.04 mm of approach before contact, the contact, and some flight after it
     << "run " << static_cast<long>((0.04e-3 / speed + 3 * t_c) / (t_c / 1000)) << "\n"
     << "print \"separation_speed ${dv}\"\n";
  in.close();
  const std::string log = run_lmp(dir, "in.collide");
  for (const std::string& line : lines_of(log))
    if (line.rfind("separation_speed ", 0) == 0) return std::stod(line.substr(17)) / speed;
  ADD_FAILURE() << "no separation speed in the LAMMPS log:\n" << log;
  return 0.0;
}

TEST(LammpsHertz, BinaryCollisionHasTheLawsRestitution) {
  if (!have_lmp()) GTEST_SKIP() << "lmp not on PATH (Debian package lammps): LAMMPS check skipped";
  for (const double e : {0.9, 0.5}) {
    const ScratchDir dir;
    const Scene scene = parse_scene(
        "name: h\ncontact:\n  normal:\n    law: hertz\n    youngs_modulus: 1.36e12\n"
        "    poisson_ratio: 0.2\n    restitution_coefficient: " +
            std::to_string(e) +
            "\n    impact_speed: 0.2\ntime_step:\n  fraction_of_contact_duration: 0.02\n",
        "hertz-test.yaml");
    const double measured = lammps_restitution(scene, dir);
    EXPECT_NEAR(measured / e, 1.0, 5e-3) << "e = " << e;
    RecordProperty("lammps_restitution_" + std::to_string(e), std::to_string(measured));
  }
}

}  // namespace
}  // namespace anisogran::testing
