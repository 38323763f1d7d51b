// ABT's model revision (issue 12): after AbtSolver::revise every (b, a) statistic equals the one
// recomputed from the stored episodes; a change that affects nothing changes nothing; after a
// reward change the revised tree's Q̂ converge to the exact values of the changed model.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "crossplan/core/rng.hpp"
#include "crossplan/pomdp/abt_solver.hpp"
#include "pomdp/support/statistics_oracle.hpp"
#include "pomdp/support/tabular_pomdp.hpp"

namespace crossplan::pomdp {
namespace {

using testing::TabularModel;
using testing::TabularPomdp;
using Solver = AbtSolver<TabularModel>;
using testing::expect_statistics_match_episodes;

SolverConfig tabular_config(int episodes, int horizon, std::uint64_t seed) {
  SolverConfig config;
  config.episodes_per_step = episodes;
  config.horizon = horizon;
  config.discount = 0.9;
  config.ucb_c = 1.0;
  config.particles = 200;
  config.seed = seed;
  return config;
}

TEST(Revision, StatisticsEqualThoseRecomputedFromTheStoredEpisodes) {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    TabularPomdp pomdp = TabularPomdp::random(4, 3, 3, 100 + seed);
    const TabularModel model(pomdp);  // refers to `pomdp`, changed below
    for (EpisodeMode mode : {EpisodeMode::kFullDepth, EpisodeMode::kNodeExpansion}) {
      SolverConfig config = tabular_config(1500, 4, seed);
      config.mode = mode;
      Solver solver(model, config);
      core::Rng rng(seed * 7);
      std::size_t revised = 0;
      for (int round = 0; round < 12; ++round) {
        const PlanResult plan = solver.plan();
        // A random change of the reward or the transition of one (state, action).
        const int s = static_cast<int>(rng.below(4));
        const int a = static_cast<int>(rng.below(3));
        if (rng.bernoulli(0.5)) {
          pomdp.reward[s][a] = rng.uniform();
        } else {
          pomdp.transition[a][s] = TabularPomdp::random(4, 1, 1, rng.next()).transition[0][0];
        }
        const RevisionResult r = solver.revise([&](int state) {
          return state == s ? StateChange::kTransition : StateChange::kUnchanged;
        });
        revised += r.episodes_revised;
        EXPECT_EQ(r.episodes_deleted, 0u);
        expect_statistics_match_episodes(solver, config.discount);
        if (round % 3 == 2) {
          solver.advance(plan.action, static_cast<int>(rng.below(3)));
          expect_statistics_match_episodes(solver, config.discount);
          if (solver.root_particles().empty()) {
            solver.reset();
          }
        }
      }
      EXPECT_GT(revised, 1000u) << "seed " << seed;
    }
  }
}

TEST(Revision, EpisodesStartingInAnImpossibleStateAreDeleted) {
  TabularPomdp pomdp = TabularPomdp::random(3, 2, 2, 5);
  const TabularModel model(pomdp);
  const SolverConfig config = tabular_config(2000, 3, 9);
  Solver solver(model, config);
  solver.plan();
  // State 0 becomes impossible: no transition leads there any more.
  for (auto& per_action : pomdp.transition) {
    for (auto& row : per_action) {
      const double rest = 1.0 - row[0];
      row[0] = 0.0;
      for (double& p : row) {
        p /= rest;
      }
    }
  }
  const std::size_t root_zeros = static_cast<std::size_t>(
      std::count(solver.root_particles().begin(), solver.root_particles().end(), 0));
  ASSERT_GT(root_zeros, 0u);
  const RevisionResult r = solver.revise(
      [](int state) { return state == 0 ? StateChange::kImpossible : StateChange::kUnchanged; });
  EXPECT_EQ(r.root_particles_removed, root_zeros);
  EXPECT_GT(r.episodes_deleted, 0u);
  EXPECT_GT(r.episodes_revised, 0u);
  expect_statistics_match_episodes(solver, config.discount);
  const auto& store = solver.episodes();
  for (std::size_t e = 0; e < store.episode_count(); ++e) {
    const Episode& ep = store.episode(e);
    for (std::uint32_t i = 0; ep.end != EpisodeEnd::kDeleted && i < ep.size; ++i) {
      ASSERT_NE(store.entry(ep, i).state, 0) << "episode " << e << " entry " << i;
    }
  }
  EXPECT_EQ(std::count(solver.root_particles().begin(), solver.root_particles().end(), 0), 0);
  EXPECT_EQ(solver.plan().episodes, 2000);
}

TEST(Revision, NothingAffectedChangesNothing) {
  const TabularPomdp pomdp = TabularPomdp::random(3, 3, 2, 77);
  const TabularModel model(pomdp);
  const SolverConfig config = tabular_config(3000, 4, 21);
  Solver revised(model, config);
  Solver untouched(model, config);
  revised.plan();
  untouched.plan();
  const RevisionResult r = revised.revise([](int) { return StateChange::kUnchanged; });
  EXPECT_EQ(r.episodes_revised, 0u);
  EXPECT_EQ(r.episodes_deleted, 0u);
  EXPECT_EQ(r.episodes_checked, 3000u);
  const auto same = [](const std::vector<ActionStatistics>& x,
                       const std::vector<ActionStatistics>& y) {
    ASSERT_EQ(x.size(), y.size());
    for (std::size_t a = 0; a < x.size(); ++a) {
      EXPECT_EQ(x[a].visits, y[a].visits);
      EXPECT_EQ(x[a].q_value, y[a].q_value);  // bit for bit
    }
  };
  same(revised.root_statistics(), untouched.root_statistics());
  EXPECT_EQ(revised.tree_size(), untouched.tree_size());
  // The solver's random stream was not touched either: the next plans agree too.
  same(revised.plan().actions, untouched.plan().actions);
  revised.advance(0, 1);
  untouched.advance(0, 1);
  same(revised.plan().actions, untouched.plan().actions);
}

TEST(Revision, RevisedQValuesConvergeToTheChangedModel) {
  constexpr int kHorizon = 3;
  constexpr double kDiscount = 0.9;
  TabularPomdp pomdp = TabularPomdp::random(3, 3, 2, 2024);
  const TabularModel model(pomdp);
  SolverConfig config = tabular_config(20000, kHorizon, 11);
  config.particles = 5000;
  Solver solver(model, config);
  solver.plan();
  const TabularPomdp original = pomdp;
  const TabularModel original_model(original);
  Solver stale(original_model, config);  // never told: a control for the test's teeth
  stale.plan();
  // State 1's rewards change: every (b, a) whose episodes pass through state 1 changes.
  for (double& r : pomdp.reward[1]) {
    r = 1.0 - r;
  }
  const std::vector<double> exact = pomdp.exact_q(pomdp.initial, kHorizon, kDiscount);
  const RevisionResult r = solver.revise(
      [](int state) { return state == 1 ? StateChange::kTransition : StateChange::kUnchanged; });
  EXPECT_GT(r.episodes_revised, 2000u);
  EXPECT_LT(r.episodes_revised, r.episodes_checked);
  // Kept episodes keep the actions chosen before the change (at nodes where only some of them
  // were revised, the mixture is not the new optimal policy): new episodes outweigh that.
  for (int i = 0; i < 14; ++i) {
    solver.plan();
  }
  const PlanResult result = solver.plan();  // 300,000 episodes after the change
  const auto best = std::max_element(exact.begin(), exact.end()) - exact.begin();
  EXPECT_EQ(result.action, best);
  EXPECT_LT(std::abs(result.value - exact[static_cast<std::size_t>(best)]), 0.015)
      << "Q* = " << exact[0] << " " << exact[1] << " " << exact[2];
  for (const ActionStatistics& st : result.actions) {
    ASSERT_GT(st.visits, 0);
    EXPECT_LT(st.q_value,
              exact[static_cast<std::size_t>(st.action)] + 4 * 2.71 / std::sqrt(st.visits));
  }
  // Without revision the kept statistics describe the old rewards: far from the new values.
  const auto old_stats = stale.root_statistics();
  double worst = 0.0;
  for (const ActionStatistics& st : old_stats) {
    worst = std::max(worst, std::abs(st.q_value - exact[static_cast<std::size_t>(st.action)]));
  }
  EXPECT_GT(worst, 0.05);
}

// advance_remapped with identity maps and no change is advance(a, o, particles).
TEST(Revision, RemappedAdvanceWithIdentityMapsIsAdvance) {
  const TabularPomdp pomdp = TabularPomdp::random(3, 3, 3, 8);
  const TabularModel model(pomdp);
  const SolverConfig config = tabular_config(2000, 4, 17);
  Solver plain(model, config);
  Solver remapped(model, config);
  const PlanResult plan = plain.plan();
  remapped.plan();
  const std::vector<int> posterior = {0, 1, 2, 2};
  plain.advance(plan.action, 1, posterior);
  const RevisionResult r = remapped.advance_remapped(
      plan.action, [](int key) { return key == 1; }, [](int s) { return s; },
      [](int key) { return key; }, [](int) { return StateChange::kUnchanged; }, posterior);
  EXPECT_EQ(r.episodes_revised, 0u);
  EXPECT_EQ(r.episodes_deleted, 0u);
  EXPECT_GT(r.episodes_checked, 100u);
  expect_statistics_match_episodes(remapped, config.discount);
  const auto x = plain.root_statistics();
  const auto y = remapped.root_statistics();
  for (std::size_t a = 0; a < x.size(); ++a) {
    EXPECT_EQ(x[a].visits, y[a].visits);
    EXPECT_NEAR(x[a].q_value, y[a].q_value, 1e-9);
  }
  EXPECT_EQ(plain.tree_size(), remapped.tree_size());
  EXPECT_EQ(remapped.root_particles(), posterior);
}

// A state-space change across the real step: the children of every observation merge (the
// observation no longer tells them apart), states are relabelled, state 2 becomes impossible and
// state 0's transitions change: the kept tree's statistics equal those recomputed from the kept
// episodes (both backups), and it keeps growing from there.
TEST(Revision, RemappedAdvanceMergesChildrenAndRevisesAffectedEpisodes) {
  for (ValueBackup backup : {ValueBackup::kMean, ValueBackup::kMax}) {
    SCOPED_TRACE(to_string(backup));
    const TabularPomdp pomdp = TabularPomdp::random(3, 2, 3, 31);
    const TabularModel model(pomdp);
    SolverConfig config = tabular_config(3000, 4, 5);
    config.backup = backup;
    Solver solver(model, config);
    const PlanResult plan = solver.plan();
    const RevisionResult r = solver.advance_remapped(
        plan.action, [](int) { return true; }, [](int s) { return (s + 1) % 3; },
        [](int) { return 0; },
        [](int s) {
          return s == 2 ? StateChange::kImpossible
                        : (s == 0 ? StateChange::kTransition : StateChange::kUnchanged);
        },
        std::vector<int>{0, 1});
    EXPECT_GT(r.episodes_checked, 1000u);
    EXPECT_GT(r.episodes_deleted, 0u);
    EXPECT_GT(r.episodes_revised, 0u);
    expect_statistics_match_episodes(solver, config.discount);
    // The merged children: one with key 0 per action node (re-simulated steps add real keys).
    const auto& tree = solver.tree();
    for (std::uint32_t id = 0; id < tree.action_count(); ++id) {
      int zeros = 0;
      for (auto c = tree.action(id).first_child; c != tree.kNone; c = tree.belief(c).next_sibling) {
        zeros += tree.key(c) == 0 ? 1 : 0;
      }
      EXPECT_LE(zeros, 1) << "action node " << id;
    }
    const auto& store = solver.episodes();
    for (std::size_t e = 0; e < store.episode_count(); ++e) {
      ASSERT_NE(store.entry(store.episode(e), 0).state, 0);  // old 2 -> new 0 was impossible
    }
    solver.plan();
    expect_statistics_match_episodes(solver, config.discount);
  }
}

}  // namespace
}  // namespace crossplan::pomdp
