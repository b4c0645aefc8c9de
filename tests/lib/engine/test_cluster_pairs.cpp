// The cluster-pair layout (engine/cluster_pairs.hpp) holds exactly the list's pairs and colours
// its blocks without a shared partner; the cluster pass (engine/cluster_kernel.hpp) gives the
// list pass's forces to the round-off of the overlaps, conserves momentum, and sums identically
// on 1 and 2 threads; it is chosen only where it applies.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <set>
#include <tuple>

#include "engine/cluster_pairs.hpp"
#include "engine/force_loop.hpp"
#include "engine/simulation.hpp"
#include "engine_fixtures.hpp"
#include "measures/packing.hpp"
#include "scene/laws/linear_spring_dashpot_coulomb.hpp"
#include "support/shared_state.hpp"

namespace anisogran::testing {
namespace {

// A state's particles in cell order with their list, as at a step of a run.
struct Listed {
  ParticleArrays particles;
  NeighborList list;
  Vec3 lengths;

  explicit Listed(const PackingState& state)
      : particles(ParticleArrays::from(state.particles)),
        list(SimulationOptions{}.skin() * mean_radius(state.particles)),
        lengths(state.box.lengths) {
    list.build(particles, lengths, /*reorder=*/true);
  }

  // particles.force of the scene's force loop on `layout`, under a shear strain rate.
  std::vector<double> forces(const Scene& scene, PairLayout layout) {
    const ForceInput input{list, NeighborList::image_shifts(lengths), Vec3(-30.0, 30.0, 0.0)};
    PairArrays pairs;
    make_force_loop(scene, layout)->compute(input, particles.velocity, particles, pairs);
    return particles.force;
  }
};

// 800 particles (above the size where the loops go parallel), dense, moving.
const PackingState& dense(double w) {
  const std::string name = "cluster_dense_w" + std::to_string(static_cast<int>(w));
  static std::map<double, PackingState> states;
  if (!states.count(w)) {
    PackingState state = *shared_state(name, [w] { return dense_packing(800, w, 0.68, 31, 6000); });
    randomise_velocities(state, 0.05, 32);
    states[w] = state;
  }
  return states[w];
}

TEST(ClusterPairs, HoldEveryListedPairOnceAndColourBlocksApart) {
  Listed listed(dense(3.0));
  ClusterPairs layout;
  layout.build(listed.list, listed.particles.size());
  ASSERT_TRUE(layout.made_for(listed.list));
  // The list's pairs as (i, j, image), and the layout's, one per set lane.
  std::multiset<std::tuple<std::int32_t, std::int32_t, int>> from_list, from_layout;
  for (std::size_t i = 0; i < listed.particles.size(); ++i)
    for (std::int32_t k = listed.list.first()[i]; k < listed.list.first()[i + 1]; ++k)
      from_list.insert(
          {static_cast<std::int32_t>(i), listed.list.partner()[k], listed.list.image()[k]});
  for (std::size_t c = 0; c < layout.cluster_count(); ++c)
    for (std::int32_t e = layout.first()[c]; e < layout.first()[c + 1]; ++e)
      for (std::size_t lane = 0; lane < ClusterPairs::kWidth; ++lane)
        if (layout.lanes()[e] >> lane & 1u)
          from_layout.insert({static_cast<std::int32_t>(ClusterPairs::kWidth * c + lane),
                              layout.partner()[e], layout.image()[e]});
  EXPECT_EQ(from_layout, from_list);
  EXPECT_GT(from_list.size(), 2000u);
  // Within a colour, no partner is named from two blocks; and every block has one colour.
  ASSERT_GE(layout.colour_count(), 2u);
  std::set<std::int32_t> blocks;
  for (std::size_t k = 0; k < layout.colour_count(); ++k) {
    std::map<std::int32_t, std::int32_t> block_of_partner;
    for (std::int32_t m = layout.colour_first()[k]; m < layout.colour_first()[k + 1]; ++m) {
      const std::int32_t b = layout.colour_blocks()[m];
      EXPECT_TRUE(blocks.insert(b).second);
      const std::size_t begin = static_cast<std::size_t>(layout.block_first()[b]);
      const std::size_t end = static_cast<std::size_t>(layout.block_first()[b + 1]);
      for (std::int32_t e = layout.first()[begin]; e < layout.first()[end]; ++e) {
        const auto [at, fresh] = block_of_partner.insert({layout.partner()[e], b});
        EXPECT_TRUE(fresh || at->second == b) << "partner " << layout.partner()[e];
      }
    }
  }
  EXPECT_EQ(blocks.size(), layout.block_first().size() - 1);
  EXPECT_EQ(layout.block_first().size() - 1,
            std::min(ClusterPairs::kBlocks, layout.cluster_count()));
  EXPECT_EQ(static_cast<std::size_t>(layout.block_first().back()), layout.cluster_count());
}

// A cluster's entries in the box come first (the kernel adds no shift to them), and the blocks
// are cut where the entries pass equal shares: no block holds more than a share and a cluster.
TEST(ClusterPairs, PutEntriesInTheBoxFirstAndCutBlocksOfEqualWork) {
  Listed listed(dense(3.0));
  ClusterPairs layout;
  layout.build(listed.list, listed.particles.size());
  ASSERT_EQ(layout.shifted_first().size(), layout.cluster_count());
  std::int32_t shifted = 0, largest_cluster = 0;
  for (std::size_t c = 0; c < layout.cluster_count(); ++c) {
    const std::int32_t from = layout.first()[c], split = layout.shifted_first()[c],
                       to = layout.first()[c + 1];
    ASSERT_LE(from, split);
    ASSERT_LE(split, to);
    for (std::int32_t e = from; e < to; ++e)
      EXPECT_EQ(layout.image()[e] == NeighborList::kNoImage, e < split) << "cluster " << c;
    shifted += to - split;
    largest_cluster = std::max(largest_cluster, to - from);
  }
  EXPECT_GT(shifted, 100);  // a periodic packing: many pairs through a face
  const std::size_t blocks = layout.block_first().size() - 1;
  const double share = static_cast<double>(layout.first().back()) / static_cast<double>(blocks);
  for (std::size_t b = 0; b < blocks; ++b) {
    const std::int32_t entries =
        layout.first()[layout.block_first()[b + 1]] - layout.first()[layout.block_first()[b]];
    EXPECT_LE(entries, share + largest_cluster) << "block " << b;
    EXPECT_GE(entries, share - largest_cluster) << "block " << b;
  }
}

// The default skin is the pair layout's (measured, docs/engine.md "Skin"); a given one is kept.
TEST(ClusterPass, TakesTheSkinOfItsLayoutUnlessOneIsGiven) {
  SimulationOptions options;
  EXPECT_EQ(options.skin(), SimulationOptions::kListSkin);
  options.pair_layout = PairLayout::cluster;
  EXPECT_EQ(options.skin(), SimulationOptions::kClusterSkin);
  EXPECT_NE(SimulationOptions::kClusterSkin, SimulationOptions::kListSkin);
  options.skin_in_mean_radii = 0.05;
  EXPECT_EQ(options.skin(), 0.05);
}

// The first half step in registers, four particles at a time, gives first_half_step's numbers
// bit for bit (N = 1003: parallel, and three particles past the last whole cluster), and stages
// each particle's new position and predicted velocity into its operand lanes.
TEST(ClusterPass, FirstHalfStepInRegistersIsTheScalarOneAndStagesTheOperands) {
  if (!cluster_kernel_supported()) GTEST_SKIP() << "skipped: no AVX-512 here";
  const std::size_t n = 1003;
  std::vector<double> x(3 * n), v(3 * n), f(3 * n), x_build(3 * n), inverse_mass(n);
  for (std::size_t k = 0; k < 3 * n; ++k) {
    x[k] = 1e-3 * std::sin(0.37 * static_cast<double>(k) + 0.1);
    v[k] = 0.05 * std::cos(1.3 * static_cast<double>(k));
    f[k] = 20.0 * std::sin(2.9 * static_cast<double>(k) + 1.0);
    x_build[k] = x[k] + 1e-6 * std::cos(5.1 * static_cast<double>(k));
  }
  for (std::size_t i = 0; i < n; ++i)
    inverse_mass[i] = 1e5 * (1.0 + 0.5 * std::sin(static_cast<double>(i)));
  const auto run = [&](bool in_registers, std::vector<double>& operands) {
    std::vector<double> xs = x, vs = v, predicted(3 * n, 0.0);
    const FirstHalfStep step{n,
                             2.5e-7,
                             5e-7,
                             {1.0 - 1e-6, 1.0 + 1e-6, 1.0},
                             {0.999, 1.001, 1.0},
                             xs.data(),
                             vs.data(),
                             predicted.data(),
                             f.data(),
                             inverse_mass.data(),
                             x_build.data()};
    double largest = 0.0;
    if (in_registers)
      largest = first_half_step_staged(step, operands.data());
    else
      for (std::size_t i = 0; i < n; ++i) largest = std::max(largest, first_half_step(step, i));
    return std::tuple{xs, vs, predicted, largest};
  };
  std::vector<double> operands(ClusterScratch::operand(n + ClusterPairs::kWidth, 0), -1.0);
  std::vector<double> unused;
  const auto [x1, v1, p1, u1] = run(true, operands);
  const auto [x0, v0, p0, u0] = run(false, unused);
  EXPECT_EQ(x1, x0);
  EXPECT_EQ(v1, v0);
  EXPECT_EQ(p1, p0);
  EXPECT_EQ(u1, u0);
  EXPECT_GT(u0, 0.0);
  EXPECT_NE(x0, x);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t a = 0; a < 3; ++a) {
      EXPECT_EQ(operands[ClusterScratch::operand(i, a)], x0[3 * i + a]) << i;
      EXPECT_EQ(operands[ClusterScratch::operand(i, ClusterScratch::kVelocity + a)], p0[3 * i + a])
          << i;
    }
  EXPECT_EQ(operands[ClusterScratch::operand(0, ClusterScratch::kRadius)], -1.0);  // untouched
}

// With ForceInput::kick_time_step, the last pass kicks each particle's velocity by h f / m as a
// pass of its own after the forces would: the same bits, on both layouts. The forces' velocities
// must be another array than the kicked ones.
TEST(ForceLoop, KicksTheVelocitiesInItsLastPassAsAPassOfItsOwnWould) {
  for (const PairLayout layout : {PairLayout::list, PairLayout::cluster}) {
    Listed listed(dense(3.0));
    ParticleArrays& p = listed.particles;
    const double h = 1e-7;  // s
    ForceInput input{listed.list, NeighborList::image_shifts(listed.lengths),
                     Vec3(-30.0, 30.0, 0.0)};
    const std::unique_ptr<ForceLoop> loop = make_force_loop(paper_scene(), layout);
    const std::vector<double> before = p.velocity;
    std::vector<double> expected = before;
    PairArrays pairs;
    loop->compute(input, before, p, pairs);
    for (std::size_t k = 0; k < expected.size(); ++k)
      expected[k] += h * p.force[k] * p.inverse_mass[k / 3];
    input.kick_time_step = h;
    loop->compute(input, before, p, pairs);
    EXPECT_EQ(p.velocity, expected) << (loop->clustered() ? "cluster" : "list");
    EXPECT_NE(p.velocity, before);
    EXPECT_THROW(loop->compute(input, p.velocity, p, pairs), Error);
  }
}

// With ForceInput::next_first_half, the cluster layout's last pass also runs the next step's
// first half, chunk by chunk right after the kick: the same bits as the force evaluation and
// then first_half_step_staged, with the staged operands and the largest |u|^2 handed over.
TEST(ForceLoop, RunsTheNextFirstHalfInItsLastPassAsThePassOfItsOwnWould) {
  if (!cluster_kernel_supported()) GTEST_SKIP() << "skipped: no AVX-512 here";
  const auto evaluate = [](bool fused) {
    Listed listed(dense(3.0));
    ParticleArrays& p = listed.particles;
    ForceInput input{listed.list, NeighborList::image_shifts(listed.lengths),
                     Vec3(-30.0, 30.0, 0.0)};
    input.kick_time_step = 1e-7;  // s
    const std::unique_ptr<ForceLoop> loop = make_force_loop(paper_scene(), PairLayout::cluster);
    PairArrays pairs;
    const std::vector<double> velocity = p.velocity;
    std::vector<double> x_build = p.position;
    for (double& x : x_build) x -= 1e-6;
    const FirstHalfStep next{p.size(),
                             1e-7,
                             2e-7,
                             {1.0 - 1e-6, 1.0 + 1e-6, 1.0},
                             {1.0 - 2e-6, 1.0 + 2e-6, 1.0},
                             p.position.data(),
                             p.velocity.data(),
                             p.predicted_velocity.data(),
                             p.force.data(),
                             p.inverse_mass.data(),
                             x_build.data()};
    if (fused) input.next_first_half = &next;
    loop->compute(input, velocity, p, pairs);
    ClusterScratch& scratch = pairs.cluster;
    EXPECT_EQ(scratch.next_first_half_done, fused);
    const double largest = fused ? scratch.next_first_half_largest_displacement2
                                 : first_half_step_staged(next, scratch.operands.data());
    return std::tuple{p.position, p.velocity, p.predicted_velocity, scratch.operands, largest};
  };
  const auto [x1, v1, p1, operands1, u1] = evaluate(true);
  const auto [x0, v0, p0, operands0, u0] = evaluate(false);
  EXPECT_EQ(x1, x0);
  EXPECT_EQ(v1, v0);
  EXPECT_EQ(p1, p0);
  EXPECT_EQ(operands1, operands0);
  EXPECT_EQ(u1, u0);
  EXPECT_GT(u0, 0.0);
}

// In a run the pass of the next first half is taken between the steps of one advance() where
// nothing reads the state in between: step by step (no step followed within its call) the run
// is the same to the bit.
TEST(ClusterPass, RunsTheSameWithTheNextFirstHalfInTheForcePass) {
  if (!cluster_kernel_supported()) GTEST_SKIP() << "skipped: no AVX-512 here";
  SimulationOptions options;
  options.pair_layout = PairLayout::cluster;
  options.check_interval = 150;  // checked steps run their first half on its own
  const auto sheared = [&](std::int64_t steps_per_call) {
    Simulation simulation(dense(3.0), paper_scene(), options);
    simulation.set_strain_path(StrainPath::undrained_shear(100.0, 1000 * simulation.time_step()));
    for (std::int64_t done = 0; done < 600; done += steps_per_call)
      simulation.advance(steps_per_call);
    EXPECT_GT(simulation.neighbor_list_builds(), 1);
    return simulation.state();
  };
  const PackingState together = sheared(600), step_by_step = sheared(1);
  EXPECT_EQ(together.particles.position, step_by_step.particles.position);
  EXPECT_EQ(together.particles.velocity, step_by_step.particles.velocity);
}

// A layout belongs to one build or restore of its list: a restored earlier list (which may
// carry the build count of a later one) is made again.
TEST(ClusterPairs, AreMadeAgainForEveryBuildAndRestoreOfTheList) {
  Listed listed(dense(3.0));
  ClusterPairs layout;
  layout.build(listed.list, listed.particles.size());
  EXPECT_TRUE(layout.made_for(listed.list));
  const NeighborList::Saved saved = listed.list.saved();
  listed.list.build(listed.particles, listed.lengths, /*reorder=*/false);
  EXPECT_FALSE(layout.made_for(listed.list));
  listed.list.restore(saved, listed.particles.size());
  EXPECT_EQ(listed.list.builds(), saved.builds);
  EXPECT_FALSE(layout.made_for(listed.list));
  layout.build(listed.list, listed.particles.size());
  EXPECT_TRUE(layout.made_for(listed.list));
  EXPECT_FALSE(ClusterPairs().made_for(listed.list));
  EXPECT_FALSE(layout.made_for(NeighborList(1e-4)));  // never built
}

TEST(ClusterPass, ChosenOnlyWhereItApplies) {
  const bool supported = cluster_kernel_supported();
  EXPECT_EQ(make_force_loop(paper_scene(), PairLayout::cluster)->clustered(), supported);
  EXPECT_FALSE(make_force_loop(paper_scene())->clustered());  // the default: the list
  EXPECT_FALSE(make_force_loop(paper_scene(), PairLayout::list)->clustered());
  // No lane form of its law:
  EXPECT_FALSE(make_force_loop(hertz_scene(0.8), PairLayout::cluster)->clustered());
  Scene frictional = paper_scene();
  frictional.tangential = std::make_shared<LinearSpringDashpotCoulomb>(2e7, 0.0, 0.5);
  // The tangential pass needs the per-pair forces:
  EXPECT_FALSE(make_force_loop(frictional, PairLayout::cluster)->clustered());
}

// The largest difference of two force arrays over the largest force.
double relative_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double largest = 0.0, difference = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    largest = std::max(largest, std::abs(b[k]));
    difference = std::max(difference, std::abs(a[k] - b[k]));
  }
  return difference / largest;
}

class ClusterPassOn : public ::testing::TestWithParam<double> {
 protected:
  void SetUp() override {
    if (!cluster_kernel_supported())
      GTEST_SKIP() << "skipped: this processor lacks AVX-512 (F, DQ, VL), so the engine runs "
                      "pass 1 on the list here and the cluster kernel cannot run";
  }
};

// Polydispersity w = 1 (monodisperse), 3 (the paper's), 10 (extreme: partners per particle vary
// most).
TEST_P(ClusterPassOn, GivesTheListPassForcesToTheOverlapsRoundOff) {
  Listed listed(dense(GetParam()));
  const Scene scene = paper_scene();
  const std::vector<double> on_list = listed.forces(scene, PairLayout::list);
  const std::vector<double> clustered = listed.forces(scene, PairLayout::cluster);
  // The overlap delta = R - |l| of ~1e-3 of R loses ~1e-13 of R to the cancellation: ~1e-10
  // of the force, and a sum of forces never more than that of its largest.
  EXPECT_LT(relative_difference(clustered, on_list), 1e-9);
  EXPECT_NE(clustered, on_list);  // another summation order: not the same bits
}

TEST_P(ClusterPassOn, ConservesMomentum) {
  Listed listed(dense(GetParam()));
  const std::vector<double> f =
      listed.forces(paper_scene(true, /*background=*/false), PairLayout::cluster);
  double sum[3] = {0, 0, 0}, magnitude = 0;
  for (std::size_t i = 0; i < f.size() / 3; ++i)
    for (int a = 0; a < 3; ++a) {
      sum[a] += f[3 * i + a];
      magnitude += std::abs(f[3 * i + a]);
    }
  for (int a = 0; a < 3; ++a) EXPECT_LT(std::abs(sum[a]), 1e-13 * magnitude) << "axis " << a;
}

TEST_P(ClusterPassOn, SumsIdenticallyOnOneAndTwoThreads) {
  Listed listed(dense(GetParam()));
  omp_set_num_threads(1);
  const std::vector<double> one = listed.forces(paper_scene(), PairLayout::cluster);
  omp_set_num_threads(2);
  const std::vector<double> two = listed.forces(paper_scene(), PairLayout::cluster);
  omp_set_num_threads(omp_get_num_procs());
  EXPECT_EQ(one, two);
}

INSTANTIATE_TEST_SUITE_P(Polydispersity, ClusterPassOn, ::testing::Values(1.0, 3.0, 10.0));

// A box of fewer than three cells per axis (the list's full stencil): the same forces.
TEST(ClusterPass, SmallBoxGivesTheListPassForces) {
  if (!cluster_kernel_supported()) GTEST_SKIP() << "skipped: no AVX-512 here";
  PackingState state = random_packing(40, 3.0, 0.55, 41, /*separated=*/false);
  randomise_velocities(state, 0.05, 42);
  Listed listed(state);
  const std::vector<double> on_list = listed.forces(paper_scene(), PairLayout::list);
  EXPECT_LT(relative_difference(listed.forces(paper_scene(), PairLayout::cluster), on_list), 1e-9);
}

// Through a run: the layout follows the list's rebuilds and reorders (a shear that rebuilds
// many times), and the state stays that of the list pass within the chaos of a short run.
TEST(ClusterPass, FollowsTheListThroughARun) {
  if (!cluster_kernel_supported()) GTEST_SKIP() << "skipped: no AVX-512 here";
  const auto sheared = [](PairLayout layout) {
    SimulationOptions options;
    options.pair_layout = layout;
    Simulation simulation(dense(3.0), paper_scene(), options);
    simulation.set_strain_path(StrainPath::undrained_shear(100.0, 2000 * simulation.time_step()));
    simulation.advance_path();
    EXPECT_GT(simulation.neighbor_list_builds(), 5);
    return simulation.state();
  };
  const PackingState clustered = sheared(PairLayout::cluster), on_list = sheared(PairLayout::list);
  double largest = 0.0;
  for (std::size_t i = 0; i < clustered.particles.size(); ++i)
    largest =
        std::max(largest, (clustered.particles.position[i] - on_list.particles.position[i]).norm());
  EXPECT_LT(largest, 1e-9);  // m: round-off grown over 2000 steps, far below a radius (1e-3)
}

// A run on the cluster layout resumed from its engine state (a checkpoint) continues bit for bit:
// the layout is made again from the restored list, and is the same.
TEST(ClusterPass, ResumesBitForBitFromItsEngineState) {
  if (!cluster_kernel_supported()) GTEST_SKIP() << "skipped: no AVX-512 here";
  SimulationOptions options;
  options.pair_layout = PairLayout::cluster;
  Simulation whole(dense(3.0), paper_scene(), options);
  whole.set_strain_path(StrainPath::undrained_shear(100.0, 1000 * whole.time_step()));
  whole.advance(400);
  const EngineState saved = whole.engine_state();
  whole.advance(600);
  Simulation resumed(dense(3.0), paper_scene(), options);
  resumed.restore(saved);
  resumed.advance(600);
  const PackingState a = whole.state(), b = resumed.state();
  EXPECT_GT(whole.neighbor_list_builds(), saved.list.builds);  // rebuilt after the save
  EXPECT_EQ(a.particles.position, b.particles.position);
  EXPECT_EQ(a.particles.velocity, b.particles.velocity);
}

}  // namespace
}  // namespace anisogran::testing
