// The ABT tree across a change of the tracked set (issue 12, planner.reuse): with `revise` a
// vehicle that appears or disappears does not reset the tree; the kept episodes are mapped into
// the new slot layout and revised, and every statistic equals the one recomputed from them.
#include "crossplan/sim/tree_reuse.hpp"

#include <gtest/gtest.h>

#include "crossplan/sim/area.hpp"
#include "crossplan/sim/controller.hpp"
#include "pomdp/support/statistics_oracle.hpp"
#include "sim/support/roundabout_fixture.hpp"

namespace crossplan::sim {
namespace {

using pomdp::testing::expect_statistics_match_episodes;
using Solver = pomdp::AbtSolver<model::IntersectionModel>;

using Fixture = testing::RoundaboutFixture;

PlannerConfig small_planner(TreeReuse reuse, double match_cells = 0.0) {
  PlannerConfig planner;
  planner.match_cells = match_cells;
  planner.episodes = 400;
  planner.particles = 60;
  planner.reuse = reuse;
  return planner;
}

// Every stored state (and root particle) has the belief's slot layout.
void expect_layout(const Solver& solver, int vehicles) {
  for (const auto& s : solver.root_particles()) {
    ASSERT_EQ(s.num_others, vehicles);
  }
  const auto& store = solver.episodes();
  for (std::size_t e = 0; e < store.episode_count(); ++e) {
    const pomdp::Episode& ep = store.episode(e);
    for (std::uint32_t i = 0; ep.end != pomdp::EpisodeEnd::kDeleted && i < ep.size; ++i) {
      ASSERT_EQ(store.entry(ep, i).state.num_others, vehicles) << "episode " << e;
    }
  }
}

struct Loop {
  const Fixture& f;
  PlannerConfig planner;
  model::Belief belief;
  Solver solver;
  core::Rng rng{3};
  std::optional<pomdp::Action> last_action;
  std::vector<std::string> last_tracked;
  Loop(const Fixture& fixture, TreeReuse reuse, double match_cells = 0.0)
      : f(fixture),
        planner(small_planner(reuse, match_cells)),
        belief(fixture.model, planner.particles),
        solver(fixture.model, solver_config(planner, 7)) {}
  TreeStep period(double ego_p, const std::vector<model::VehicleMeasurement>& z) {
    belief.update(ego_p, 8.0, last_action ? f.model.action_accel_mps2(*last_action) : 0.0, z, rng);
    const TreeStep step = advance_tree(solver, planner.reuse, last_action, last_tracked, belief);
    expect_statistics_match_episodes(solver, planner.discount);
    last_action = solver.plan().action;
    expect_statistics_match_episodes(solver, planner.discount);
    last_tracked = belief.tracked_ids();
    return step;
  }
};

TEST(TreeReuse, AVehicleThatAppearsIsRevisedIntoTheTreeNotReset) {
  const Fixture f = Fixture::make();
  const std::size_t k = f.other_path();
  Loop loop(f, TreeReuse::kRevise);
  EXPECT_TRUE(loop.period(10.0, {f.on_path("a", k, 20.0, 6.0)}).reset);
  const TreeStep same = loop.period(14.0, {f.on_path("a", k, 23.0, 6.0)});
  EXPECT_FALSE(same.reset);
  EXPECT_FALSE(same.empty_start);
  EXPECT_FALSE(same.revised);
  const std::size_t kept = loop.solver.episodes().episode_count();
  ASSERT_GT(kept, 400u);  // the new step's episodes and the kept ones
  // a where the tree predicted it (the observation cell of its most visited child), b new.
  const TreeStep added =
      loop.period(18.0, {f.on_path("a", k, 27.5, 6.0), f.on_path("b", k, 5.0, 6.0)});
  ASSERT_EQ(loop.belief.tracked_ids().size(), 2u);
  EXPECT_FALSE(added.reset);
  EXPECT_FALSE(added.empty_start);
  EXPECT_TRUE(added.revised);
  // Every kept episode is re-simulated from the new root with b sampled into its first state.
  EXPECT_GT(added.episodes_kept, 50u);
  EXPECT_EQ(added.episodes_revised, added.episodes_kept - added.episodes_deleted);
  expect_layout(loop.solver, 2);
  EXPECT_GT(loop.solver.episodes().episode_count(), 400u + added.episodes_revised - 1);
}

TEST(TreeReuse, AVehicleThatDisappearsIsDroppedFromTheStoredStates) {
  // The others follow by the IDM (Table 1): the measurements below fall into a child of the
  // applied action that holds episodes under the IDM's prediction of a and b; under Krauss
  // following (the default) they fall into one that holds none, and nothing is kept to revise.
  model::ModelConfig idm;
  idm.others_follow_krauss = 0;
  const Fixture f = Fixture::make(idm);
  const std::size_t k = f.other_path();
  Loop loop(f, TreeReuse::kRevise);
  loop.period(10.0, {f.on_path("a", k, 20.0, 6.0), f.on_path("b", k, 5.0, 6.0)});
  loop.period(14.0, {f.on_path("a", k, 23.0, 6.0), f.on_path("b", k, 8.0, 6.0)});
  ASSERT_EQ(loop.belief.tracked_ids().size(), 2u);
  const TreeStep dropped = loop.period(18.0, {f.on_path("b", k, 11.0, 6.0)});
  ASSERT_EQ(loop.belief.tracked_ids(), std::vector<std::string>{"b"});
  EXPECT_FALSE(dropped.reset);
  EXPECT_TRUE(dropped.revised);
  expect_layout(loop.solver, 1);
  // a (active in the stored states: it was measured on the ring) took part in every kept
  // episode, so those are re-simulated from where it was; the tree keeps growing.
  EXPECT_GT(dropped.episodes_revised, 0u);
  const TreeStep next = loop.period(22.0, {f.on_path("b", k, 14.0, 6.0)});
  EXPECT_FALSE(next.reset);
  expect_layout(loop.solver, 1);
}

// The number of stored episodes through the root (each takes one action there).
std::uint32_t root_episodes(const Solver& solver) {
  std::uint32_t n = 0;
  const pomdp::EpisodeStore<model::State>& store = solver.episodes();
  for (std::size_t e = 0; e < store.episode_count(); ++e) {
    const pomdp::Episode& ep = store.episode(e);
    n += ep.end != pomdp::EpisodeEnd::kDeleted && ep.size >= 2 ? 1u : 0u;
  }
  return n;
}

TEST(TreeReuse, AnObservationNoChildPredictedIsAnEmptyStartNotASilentReuse) {
  const Fixture f = Fixture::make();
  const std::size_t k = f.other_path();
  // a measured 30 m beyond every prediction: the filter re-seeds it there (same tracked set),
  // and the observation's key is in no child of the applied action.
  Loop twin(f, TreeReuse::kRevise);
  twin.period(10.0, {f.on_path("a", k, 20.0, 6.0)});
  const std::optional<pomdp::Action> applied = twin.last_action;
  twin.belief.update(14.0, 8.0, f.model.action_accel_mps2(*applied), {f.on_path("a", k, 53.0, 6.0)},
                     twin.rng);
  ASSERT_EQ(twin.belief.tracked_ids(), std::vector<std::string>{"a"});
  ASSERT_FALSE(twin.solver.child_statistics(*applied, twin.belief.observation()).has_value());
  const TreeStep jumped =
      advance_tree(twin.solver, TreeReuse::kRevise, applied, {"a"}, twin.belief);
  EXPECT_FALSE(jumped.reset);
  EXPECT_EQ(root_episodes(twin.solver), 0u);
  EXPECT_TRUE(jumped.empty_start);
  EXPECT_FALSE(jumped.approximate_match);
}

// planner.match_cells: the same jump (30 m, 10 cells) is within 20 cells of the children the
// tree predicted, so the nearest one becomes the root with its episodes instead of nothing.
TEST(TreeReuse, WithMatchCellsAnUnpredictedObservationKeepsTheNearestChild) {
  const Fixture f = Fixture::make();
  const std::size_t k = f.other_path();
  for (const double cells : {20.0, 2.0}) {
    Loop twin(f, TreeReuse::kRevise, cells);
    twin.period(10.0, {f.on_path("a", k, 20.0, 6.0)});
    const std::optional<pomdp::Action> applied = twin.last_action;
    twin.belief.update(14.0, 8.0, f.model.action_accel_mps2(*applied),
                       {f.on_path("a", k, 53.0, 6.0)}, twin.rng);
    ASSERT_FALSE(twin.solver.child_statistics(*applied, twin.belief.observation()).has_value());
    const TreeStep step =
        advance_tree(twin.solver, TreeReuse::kRevise, applied, {"a"}, twin.belief);
    EXPECT_FALSE(step.reset);
    if (cells == 2.0) {  // beyond 2 cells of every child: an empty start as with exact matching
      EXPECT_TRUE(step.empty_start);
      EXPECT_FALSE(step.approximate_match);
      continue;
    }
    EXPECT_TRUE(step.approximate_match);
    EXPECT_FALSE(step.empty_start);
    EXPECT_GT(root_episodes(twin.solver), 0u);
    EXPECT_GT(twin.solver.last_match().distance, 2.0);
    EXPECT_LE(twin.solver.last_match().distance, 20.0);
    // The root belief is the filter's posterior; the kept episodes' statistics are consistent.
    EXPECT_EQ(twin.solver.root_particles().size(), twin.belief.particles().size());
    expect_statistics_match_episodes(twin.solver, twin.planner.discount);
    twin.solver.plan();
    expect_statistics_match_episodes(twin.solver, twin.planner.discount);
  }
}

TEST(TreeReuse, ARevisionThatKeepsNoEpisodeIsAnEmptyStart) {
  const Fixture f = Fixture::make();
  const std::size_t k = f.other_path();
  for (const TreeReuse reuse : {TreeReuse::kRevise, TreeReuse::kRebuild}) {
    Loop loop(f, reuse);
    loop.period(10.0, {f.on_path("a", k, 20.0, 6.0)});
    loop.period(14.0, {f.on_path("a", k, 23.0, 6.0)});
    // b appears while a jumps far off every prediction: no kept child agrees on a.
    const std::optional<pomdp::Action> applied = loop.last_action;
    const std::vector<std::string> before = loop.last_tracked;
    loop.belief.update(18.0, 8.0, f.model.action_accel_mps2(*applied),
                       {f.on_path("a", k, 56.0, 6.0), f.on_path("b", k, 5.0, 6.0)}, loop.rng);
    ASSERT_EQ(loop.belief.tracked_ids().size(), 2u);
    const TreeStep step = advance_tree(loop.solver, reuse, applied, before, loop.belief);
    EXPECT_EQ(root_episodes(loop.solver), 0u);
    if (reuse == TreeReuse::kRevise) {
      EXPECT_TRUE(step.revised);
      EXPECT_FALSE(step.reset);
      EXPECT_TRUE(step.empty_start);
    } else {
      EXPECT_TRUE(step.reset);  // an explicit new tree is a reset, not an empty start
      EXPECT_FALSE(step.empty_start);
    }
  }
}

TEST(TreeReuse, RebuildResetsOnEveryTrackedSetChange) {
  const Fixture f = Fixture::make();
  const std::size_t k = f.other_path();
  Loop loop(f, TreeReuse::kRebuild);
  EXPECT_TRUE(loop.period(10.0, {f.on_path("a", k, 20.0, 6.0)}).reset);
  EXPECT_FALSE(loop.period(14.0, {f.on_path("a", k, 23.0, 6.0)}).reset);
  const TreeStep added =
      loop.period(18.0, {f.on_path("a", k, 26.0, 6.0), f.on_path("b", k, 5.0, 6.0)});
  EXPECT_TRUE(added.reset);
  EXPECT_FALSE(added.revised);
}

}  // namespace
}  // namespace crossplan::sim
