// ABT's model revision (issue 12): after AbtSolver::revise every (b, a) statistic equals the one
// recomputed from the stored episodes; a change that affects nothing changes nothing; after a
// reward change the revised tree's Q̂ converge to the exact values of the changed model.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "crossplan/core/rng.hpp"
#include "crossplan/pomdp/abt_solver.hpp"
#include "pomdp/support/tabular_pomdp.hpp"

namespace crossplan::pomdp {
namespace {

using testing::TabularModel;
using testing::TabularPomdp;
using Solver = AbtSolver<TabularModel>;

// The oracle: every (b, a) and belief-node statistic recomputed from the live stored episodes.
void expect_statistics_match_episodes(const Solver& solver, double discount) {
  const auto& tree = solver.tree();
  const auto& store = solver.episodes();
  std::vector<double> sums(tree.action_count(), 0.0);
  std::vector<unsigned> counts(tree.action_count(), 0);
  std::vector<unsigned> node_visits(tree.size(), 0);
  for (std::size_t e = 0; e < store.episode_count(); ++e) {
    const Episode& ep = store.episode(e);
    if (ep.end == EpisodeEnd::kDeleted) {
      continue;
    }
    double value = ep.leaf_value;
    for (std::uint32_t i = ep.size - 1; i-- > 0;) {
      const auto& entry = store.entry(ep, i);
      ASSERT_GE(entry.action, 0);
      value = entry.reward + discount * value;
      const auto id =
          tree.belief(entry.node).first_action + static_cast<std::uint32_t>(entry.action);
      sums[id] += value;
      ++counts[id];
      ++node_visits[entry.node];
    }
    ASSERT_EQ(store.entry(ep, ep.size - 1).action, -1);
  }
  for (std::uint32_t id = 0; id < tree.action_count(); ++id) {
    ASSERT_EQ(tree.action(id).visits, counts[id]) << "action node " << id;
    ASSERT_NEAR(tree.action(id).return_sum, sums[id], 1e-9 * (1.0 + std::abs(sums[id])))
        << "action node " << id;
  }
  for (std::uint32_t node = 0; node < tree.size(); ++node) {
    ASSERT_EQ(tree.belief(node).visits, node_visits[node]) << "belief node " << node;
  }
}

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

}  // namespace
}  // namespace crossplan::pomdp
