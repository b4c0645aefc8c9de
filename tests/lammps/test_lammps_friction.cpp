// LAMMPS with the commands convert writes for a frictional scene (pair granular hooke,
// tangential linear_history: interchange/lammps.hpp) collides two spheres obliquely as this
// engine does: the same velocities and spins after the collision, sliding and sticking. Label
// `lammps`; skipped where `lmp` is not on PATH. Measured at t_c / 1000: within 2e-5 (velocities
// relative to the speeds, spins relative to the spin); tested to 1e-4.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <string>

#include "engine/simulation.hpp"
#include "interchange/lammps.hpp"
#include "lammps/lammps_helpers.hpp"
#include "scene/scene.hpp"
#include "tools/tool_fixtures.hpp"

namespace anisogran::testing {
namespace {

constexpr double kRadius = 1e-3, kDensity = 2000.0;
constexpr double kNormalSpeed = 0.2, kTangentialSpeed = 0.4;  // relative, m/s
const double kMass = kDensity * 4.0 / 3.0 * std::numbers::pi * kRadius * kRadius * kRadius;

struct After {
  double vx = 0, vy = 0, wz = 0;  // of the sphere at lower x
};

Scene scene_with(double friction_coefficient, double tangential_damping, double normal_damping) {
  return parse_scene(
      "name: f\ncontact:\n  normal:\n    law: linear_spring_dashpot\n    stiffness: 1.0e8\n"
      "    damping: " +
          std::to_string(normal_damping) +
          "\n  tangential:\n    law: linear_spring_dashpot_coulomb\n"
          "    stiffness: 2.857142857142857e7\n    damping: " +
          std::to_string(tangential_damping) +
          "\n    friction_coefficient: " + std::to_string(friction_coefficient) +
          "\ntime_step:\n  fraction_of_contact_duration: 0.02\n",
      "frictional-test.yaml");
}

double time_step_of(const Scene& scene) {
  return scene.normal->contact_duration(ContactPair::equal(kRadius, kMass)) / 1000;
}
// Steps to the touch (centres 2.04 mm apart along x, closing at kNormalSpeed while sliding apart
// at kTangentialSpeed along y: |p + u t| = 2 r), the contact and some flight after it.
long steps_of(const Scene& scene) {
  const double t_c = scene.normal->contact_duration(ContactPair::equal(kRadius, kMass));
  const double gap = 2.04e-3, reach = 2 * kRadius;
  const double a = kNormalSpeed * kNormalSpeed + kTangentialSpeed * kTangentialSpeed;
  const double b = -2 * gap * kNormalSpeed, c = gap * gap - reach * reach;
  const double touch = (-b - std::sqrt(b * b - 4 * a * c)) / (2 * a);
  return static_cast<long>((touch + 3 * t_c) / time_step_of(scene));
}

After lammps_collision(const Scene& scene, const ScratchDir& dir) {
  std::ofstream in(dir.file("in.collide"));
  in << "units si\natom_style sphere\natom_modify map array\nboundary p p p\n"
     << "region box block 0 0.012 0 0.012 0 0.012\ncreate_box 1 box\n"
     << "create_atoms 1 single 0.00498 0.006 0.006\ncreate_atoms 1 single 0.00702 0.006 0.006\n"
     << "set atom * diameter " << 2 * kRadius << "\nset atom * density " << kDensity << "\n"
     << "velocity all set 0 0 0\nset atom 1 vx " << kNormalSpeed / 2 << " vy "
     << kTangentialSpeed / 2 << "\nset atom 2 vx " << -kNormalSpeed / 2 << " vy "
     << -kTangentialSpeed / 2 << "\ncomm_modify vel yes\n"
     << lammps_scene_commands(scene) << "fix integrate all nve/sphere\n"
     << "compute spin all property/atom omegaz\n"
     << "variable vx equal vx[1]\nvariable vy equal vy[1]\nvariable wz equal c_spin[1]\n"
     // thermo on the last step evaluates the compute, so the print after the run may use it
     << "thermo_style custom step v_vx v_vy v_wz\nthermo " << steps_of(scene) << "\n"
     << "timestep " << time_step_of(scene) << "\nrun " << steps_of(scene) << "\n"
     << "print \"after ${vx} ${vy} ${wz}\"\n";
  in.close();
  const std::string log = run_lmp(dir, "in.collide");
  for (const std::string& line : lines_of(log))
    if (line.rfind("after ", 0) == 0) {
      std::istringstream values(line.substr(6));
      After out;
      values >> out.vx >> out.vy >> out.wz;
      return out;
    }
  ADD_FAILURE() << "no velocities in the LAMMPS log:\n" << log;
  return {};
}

After engine_collision(const Scene& scene) {
  PackingState state;
  state.box.lengths = Vec3::Constant(0.012);
  for (int k = 0; k < 2; ++k) {
    const double sign = k == 0 ? 1.0 : -1.0;
    state.particles.id.push_back(k);
    state.particles.radius.push_back(kRadius);
    state.particles.mass.push_back(kMass);
    state.particles.position.push_back(Vec3(k == 0 ? 0.00498 : 0.00702, 0.006, 0.006));
    state.particles.velocity.push_back(sign * Vec3(kNormalSpeed / 2, kTangentialSpeed / 2, 0.0));
  }
  SimulationOptions options;
  options.time_step = time_step_of(scene);
  Simulation simulation(state, scene, options);
  simulation.advance(steps_of(scene));
  const PackingState after = simulation.state();
  return {after.particles.velocity[0].x(), after.particles.velocity[0].y(),
          after.particles.angular_velocity[0].z()};
}

TEST(LammpsFriction, ObliqueCollisionMatchesLinearHistory) {
  if (!have_lmp()) GTEST_SKIP() << "lmp not on PATH (Debian package lammps): LAMMPS check skipped";
  struct Case {
    const char* what;
    double mu, gamma_t, gamma_n;
  };
  for (const Case& c : {Case{"sliding", 0.1, 0.0, 0.0}, Case{"sticking", 10.0, 0.0, 0.0},
                        Case{"damped, sliding then sticking", 0.3, 0.2857142857142857, 1.0}}) {
    const ScratchDir dir;
    const Scene scene = scene_with(c.mu, c.gamma_t, c.gamma_n);
    const After lammps = lammps_collision(scene, dir), engine = engine_collision(scene);
    EXPECT_NEAR(engine.vx, lammps.vx, 1e-4 * kNormalSpeed) << c.what;
    EXPECT_NEAR(engine.vy, lammps.vy, 1e-4 * kTangentialSpeed) << c.what;
    EXPECT_NEAR(engine.wz, lammps.wz, 1e-4 * std::fabs(lammps.wz)) << c.what;
    EXPECT_GT(std::fabs(lammps.wz), 1.0) << c.what;  // the collision spun the spheres
    RecordProperty(std::string("lammps_") + c.what, std::to_string(lammps.wz));
  }
}

}  // namespace
}  // namespace anisogran::testing
