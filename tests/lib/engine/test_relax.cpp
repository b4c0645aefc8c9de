// Relaxation of a compressed packing to the equilibrium criterion, by damped dynamics, FIRE and
// the hybrid of the two.
#include <gtest/gtest.h>

#include "engine/relax.hpp"
#include "engine_fixtures.hpp"

namespace anisogran::testing {
namespace {

const PackingState& compressed() {
  static const PackingState state = dense_packing(100, 3.0, 0.70, 31);
  return state;
}

class Relaxation : public ::testing::TestWithParam<RelaxMethod> {};

TEST_P(Relaxation, ReachesTheEquilibriumCriterion) {
  Simulation simulation(compressed(), paper_scene());
  const EquilibriumRatios before = equilibrium_ratios(simulation);
  RelaxCriteria criteria;  // defaults: E_kin / E_el < 1e-8, max |f| / <f^n> < 1e-4
  criteria.max_steps = 1'000'000;
  const RelaxResult result = relax(simulation, GetParam(), criteria);
  EXPECT_EQ(result.stopped_by, RelaxStop::equilibrium);
  EXPECT_LT(result.ratios.kinetic_ratio, criteria.kinetic_ratio);
  EXPECT_LT(result.ratios.force_ratio, criteria.force_ratio);
  EXPECT_GT(before.force_ratio, 1e3 * result.ratios.force_ratio);  // it had work to do
  const EquilibriumRatios after = equilibrium_ratios(simulation);
  EXPECT_EQ(after.kinetic_ratio, result.ratios.kinetic_ratio);
  EXPECT_GT(simulation.contacts().size(), 150u);  // still jammed
  EXPECT_TRUE(simulation.box().lengths == compressed().box.lengths);
  EXPECT_EQ(simulation.step(), compressed().step + result.steps);
  // A true equilibrium: the scene's own dynamics keep it there.
  simulation.advance(2000);
  const EquilibriumRatios later = equilibrium_ratios(simulation);
  EXPECT_LT(later.kinetic_ratio, 10 * criteria.kinetic_ratio);
  EXPECT_LT(later.force_ratio, 10 * criteria.force_ratio);
}

INSTANTIATE_TEST_SUITE_P(Methods, Relaxation,
                         ::testing::Values(RelaxMethod::damped_dynamics, RelaxMethod::fire,
                                           RelaxMethod::hybrid),
                         [](const auto& test) { return to_string(test.param); });

TEST(Relaxation, StepLimitIsReported) {
  Simulation simulation(compressed(), paper_scene());
  RelaxCriteria criteria;
  criteria.max_steps = 100;
  criteria.check_interval = 50;
  const RelaxResult result = relax(simulation, RelaxMethod::damped_dynamics, criteria);
  EXPECT_EQ(result.stopped_by, RelaxStop::step_limit);
  EXPECT_EQ(result.steps, 100);
  EXPECT_GT(result.ratios.force_ratio, criteria.force_ratio);
}

TEST(Relaxation, UnjammedGasReachesTheFlooredCriterion) {
  // Below jamming E_el -> 0: without the reference-overlap floor E_kin/E_el never falls.
  PackingState gas = random_packing(100, 3.0, 0.3, 17, /*separated=*/true);
  randomise_velocities(gas, 0.1, 5);
  Simulation simulation(gas, paper_scene());
  RelaxCriteria criteria;
  criteria.max_steps = 2'000'000;
  const RelaxResult result = relax(simulation, RelaxMethod::damped_dynamics, criteria);
  EXPECT_EQ(result.stopped_by, RelaxStop::equilibrium);
  // The floor: E_kin < 1e-8 * N k (1e-3 <r>)^2 / 2, i.e. the gas is nearly at rest.
  double mean_radius = 0;
  for (double r : gas.particles.radius) mean_radius += r / 100.0;
  const double delta_ref = 1e-3 * mean_radius;
  const double floor_energy = 0.5 * 100 * 1e8 * delta_ref * delta_ref;
  EXPECT_LT(simulation.kinetic_energy(), criteria.kinetic_ratio * floor_energy * (1 + 1e-9));
  EXPECT_GT(result.steps, 0);
}

// The hybrid is the damped dynamics up to the first check below the switch ratio and FIRE after
// it: with the switch below the kinetic criterion it never switches and is the damped run bit
// for bit; with a switch above any ratio it switches at once and is the FIRE run bit for bit;
// in between it takes the damped run's first steps, then fewer steps than the damped run.
struct RelaxedRun {
  RelaxResult result;
  PackingState state;
};

RelaxedRun relaxed(RelaxMethod method, double switch_kinetic_ratio) {
  Simulation simulation(compressed(), paper_scene());
  RelaxCriteria criteria;
  criteria.max_steps = 1'000'000;
  criteria.switch_kinetic_ratio = switch_kinetic_ratio;
  const RelaxResult result = relax(simulation, method, criteria);
  return {result, simulation.state()};
}

TEST(Relaxation, HybridIsDampedThenFire) {
  const RelaxedRun damped = relaxed(RelaxMethod::damped_dynamics, 1e-4);
  const RelaxedRun fire = relaxed(RelaxMethod::fire, 1e-4);
  const RelaxedRun never = relaxed(RelaxMethod::hybrid, 1e-12);  // below the criterion 1e-8
  const RelaxedRun at_once = relaxed(RelaxMethod::hybrid, 1e30);
  EXPECT_EQ(never.result.steps, damped.result.steps);
  EXPECT_TRUE(never.state.particles.position == damped.state.particles.position);
  EXPECT_EQ(at_once.result.steps, fire.result.steps);
  EXPECT_TRUE(at_once.state.particles.position == fire.state.particles.position);

  const RelaxedRun hybrid = relaxed(RelaxMethod::hybrid, 1e-4);
  EXPECT_EQ(hybrid.result.stopped_by, RelaxStop::equilibrium);
  EXPECT_LT(hybrid.result.steps, damped.result.steps);
  // The damped phase ended at the first check below the switch: the damped run, stopped at that
  // step, is below it there and above it one check earlier.
  Simulation damped_run(compressed(), paper_scene());
  RelaxCriteria criteria;
  std::int64_t switched = 0;
  while (equilibrium_ratios(damped_run).kinetic_ratio >= 1e-4) {
    damped_run.advance(criteria.check_interval);
    switched += criteria.check_interval;
  }
  EXPECT_GT(switched, 0);
  EXPECT_GT(hybrid.result.steps, switched);  // and FIRE took some steps after it
}

// The damped phase at a coarser step: the same dynamics integrated with 5x the paper scene's
// step, to the same criteria in fewer steps, and the simulation's own step back at the end, at
// which the state stays in equilibrium. Fractions above the stability bound are refused.
TEST(Relaxation, DampedPhaseAtACoarserTimeStep) {
  const RelaxedRun fine = relaxed(RelaxMethod::damped_dynamics, 1e-4);
  Simulation simulation(compressed(), paper_scene());
  const double scene_step = simulation.time_step();
  RelaxCriteria criteria;
  criteria.max_steps = 1'000'000;
  criteria.time_step_fraction = 0.1;
  ASSERT_GT(criteria.time_step_fraction * simulation.smallest_contact_duration(), 4 * scene_step);
  for (RelaxMethod method : {RelaxMethod::damped_dynamics, RelaxMethod::hybrid}) {
    Simulation run(compressed(), paper_scene());
    const RelaxResult coarse = relax(run, method, criteria);
    EXPECT_EQ(coarse.stopped_by, RelaxStop::equilibrium) << to_string(method);
    EXPECT_LT(3 * coarse.steps, fine.result.steps) << to_string(method);
    EXPECT_EQ(run.time_step(), scene_step);
    run.advance(2000);
    const EquilibriumRatios later = equilibrium_ratios(run);
    EXPECT_LT(later.kinetic_ratio, 10 * criteria.kinetic_ratio) << to_string(method);
    EXPECT_LT(later.force_ratio, 10 * criteria.force_ratio) << to_string(method);
  }
  for (double bad : {-0.01, kMaximumRelaxTimeStepFraction * 1.01, static_cast<double>(NAN)}) {
    criteria.time_step_fraction = bad;
    EXPECT_THROW(relax(simulation, RelaxMethod::damped_dynamics, criteria), Error) << bad;
  }
}

TEST(Relaxation, MethodNames) {
  EXPECT_EQ(parse_relax_method("fire"), RelaxMethod::fire);
  EXPECT_EQ(parse_relax_method("damped"), RelaxMethod::damped_dynamics);
  EXPECT_EQ(parse_relax_method("hybrid"), RelaxMethod::hybrid);
  for (RelaxMethod m : {RelaxMethod::damped_dynamics, RelaxMethod::fire, RelaxMethod::hybrid})
    EXPECT_EQ(parse_relax_method(to_string(m)), m);
  EXPECT_THROW(parse_relax_method("steepest"), Error);
}

}  // namespace
}  // namespace anisogran::testing
