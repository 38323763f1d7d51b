// The max value backup (SolverConfig::backup = ValueBackup::kMax, TAPIR's max()): after any
// sequence of plan, revise and advance, every Q̂(b, a) equals the one recomputed from the stored
// episodes by the definition (mean immediate reward + γ × mean of V(child) for episodes that go
// on, of the leaf value for those that end); on tabular POMDPs every root action's Q̂ converges
// to its exact Q (not only the best one's, as with the mean backup).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <vector>

#include "crossplan/core/rng.hpp"
#include "crossplan/pomdp/abt_solver.hpp"
#include "pomdp/support/tabular_pomdp.hpp"

namespace crossplan::pomdp {
namespace {

using testing::TabularModel;
using testing::TabularPomdp;
using Solver = AbtSolver<TabularModel>;

// The oracle: Q_max of every action node and V of every belief node from the live episodes.
class RecomputedMax {
 public:
  RecomputedMax(const Solver& solver, double discount) : solver_(solver), discount_(discount) {
    const auto& tree = solver.tree();
    const auto& store = solver.episodes();
    for (std::size_t e = 0; e < store.episode_count(); ++e) {
      const Episode& ep = store.episode(e);
      if (ep.end == EpisodeEnd::kDeleted) {
        continue;
      }
      for (std::uint32_t i = 0; i + 1 < ep.size; ++i) {
        const auto& entry = store.entry(ep, i);
        const std::uint32_t id =
            tree.belief(entry.node).first_action + static_cast<std::uint32_t>(entry.action);
        const bool goes_on = i + 2 < ep.size;
        steps_[id].push_back({entry.reward, store.entry(ep, i + 1).node, goes_on, ep.leaf_value});
      }
    }
  }

  std::size_t visits(std::uint32_t id) const {
    const auto it = steps_.find(id);
    return it == steps_.end() ? 0 : it->second.size();
  }

  double q(std::uint32_t id) {
    double sum = 0.0;
    for (const Step& s : steps_.at(id)) {
      sum += s.reward + discount_ * (s.goes_on ? v(s.child) : s.leaf);
    }
    return sum / static_cast<double>(steps_.at(id).size());
  }

  double v(std::uint32_t node) {
    if (const auto it = v_.find(node); it != v_.end()) {
      return it->second;
    }
    const auto& tree = solver_.tree();
    double best = 0.0;
    bool any = false;
    for (int a = 0; tree.belief(node).first_action != tree.kNone && a < tree.num_actions(); ++a) {
      const std::uint32_t id = tree.belief(node).first_action + static_cast<std::uint32_t>(a);
      if (visits(id) > 0) {
        const double value = q(id);
        best = any ? std::max(best, value) : value;
        any = true;
      }
    }
    return v_[node] = best;
  }

 private:
  struct Step {
    double reward;
    std::uint32_t child;
    bool goes_on;  // the episode takes an action at `child`
    double leaf;   // else its leaf value
  };
  const Solver& solver_;
  double discount_;
  std::map<std::uint32_t, std::vector<Step>> steps_;
  std::map<std::uint32_t, double> v_;
};

void expect_max_statistics_match_episodes(const Solver& solver, double discount) {
  RecomputedMax oracle(solver, discount);
  const auto& tree = solver.tree();
  std::size_t compared = 0;
  for (std::uint32_t id = 0; id < tree.action_count(); ++id) {
    ASSERT_EQ(tree.action(id).visits, oracle.visits(id)) << "action node " << id;
    if (tree.action(id).visits == 0) {
      continue;
    }
    const double expected = oracle.q(id);
    ASSERT_NEAR(solver.q_value(id), expected, 1e-9 * (1.0 + std::abs(expected)))
        << "action node " << id;
    ++compared;
  }
  for (std::uint32_t node = 0; node < tree.size(); ++node) {
    const double expected = oracle.v(node);
    ASSERT_NEAR(tree.value(node), expected, 1e-9 * (1.0 + std::abs(expected)))
        << "belief node " << node;
  }
  EXPECT_GT(compared, 0u);
}

SolverConfig max_config(int episodes, int horizon, std::uint64_t seed) {
  SolverConfig config;
  config.episodes_per_step = episodes;
  config.horizon = horizon;
  config.discount = 0.9;
  config.ucb_c = 1.0;
  config.particles = 200;
  config.backup = ValueBackup::kMax;
  config.seed = seed;
  return config;
}

TEST(MaxBackup, StatisticsEqualThoseRecomputedAfterPlanReviseAndAdvance) {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    TabularPomdp pomdp = TabularPomdp::random(4, 3, 3, 300 + seed);
    const TabularModel model(pomdp);  // refers to `pomdp`, changed below
    for (EpisodeMode mode : {EpisodeMode::kFullDepth, EpisodeMode::kNodeExpansion}) {
      SCOPED_TRACE(to_string(mode));
      SolverConfig config = max_config(1000, 4, seed);
      config.mode = mode;
      Solver solver(model, config);
      core::Rng rng(seed * 13);
      std::size_t revised = 0;
      std::size_t deleted = 0;
      for (int round = 0; round < 12; ++round) {
        const PlanResult plan = solver.plan();
        expect_max_statistics_match_episodes(solver, config.discount);
        const int s = static_cast<int>(rng.below(4));
        const int a = static_cast<int>(rng.below(3));
        pomdp.reward[s][a] = rng.uniform();
        // Every fourth round state s also becomes impossible (episodes through it are cut,
        // those starting in it deleted) though the model can still produce it.
        const bool impossible = round % 4 == 1;
        const RevisionResult r = solver.revise([&](int state) {
          if (state != s) {
            return StateChange::kUnchanged;
          }
          return impossible ? StateChange::kImpossible : StateChange::kTransition;
        });
        revised += r.episodes_revised;
        deleted += r.episodes_deleted;
        expect_max_statistics_match_episodes(solver, config.discount);
        if (solver.root_particles().empty()) {
          solver.reset();
        }
        if (round % 3 == 2) {
          solver.advance(plan.action, static_cast<int>(rng.below(3)));
          expect_max_statistics_match_episodes(solver, config.discount);
          if (solver.root_particles().empty()) {
            solver.reset();
          }
        }
      }
      EXPECT_GT(revised, 1000u);
      EXPECT_GT(deleted, 0u);
    }
  }
}

// Every episode undone and re-simulated from its first entry, deep episodes (horizon 5): the
// incrementally kept parts of Q_max still equal the definition.
TEST(MaxBackup, RevisingEveryEpisodeKeepsTheDefinition) {
  const TabularPomdp pomdp = TabularPomdp::random(3, 2, 2, 41);
  const TabularModel model(pomdp);
  const SolverConfig config = max_config(5000, 5, 3);
  Solver solver(model, config);
  solver.plan();
  // Every state affected: every episode is re-simulated from its first entry.
  const RevisionResult r = solver.revise([](int) { return StateChange::kTransition; });
  EXPECT_EQ(r.episodes_revised, 5000u);
  expect_max_statistics_match_episodes(solver, config.discount);
}

double worst_root_error(const PlanResult& result, const std::vector<double>& exact) {
  double worst = 0.0;
  for (const ActionStatistics& st : result.actions) {
    worst = std::max(worst, std::abs(st.q_value - exact[static_cast<std::size_t>(st.action)]));
  }
  return worst;
}

TEST(MaxBackup, EveryRootQValueApproachesTheExactOne) {
  constexpr int kHorizon = 3;
  constexpr double kDiscount = 0.9;
  for (std::uint64_t seed : {2024u, 7u}) {
    SCOPED_TRACE(seed);
    const TabularPomdp pomdp = TabularPomdp::random(3, 3, 2, seed);
    const std::vector<double> exact = pomdp.exact_q(pomdp.initial, kHorizon, kDiscount);
    const TabularModel model(pomdp);
    SolverConfig config = max_config(200000, kHorizon, 11);
    config.particles = 5000;
    config.ucb_c = 10.0;  // every root action gets thousands of episodes
    Solver max_solver(model, config);
    const PlanResult with_max = max_solver.plan();
    config.backup = ValueBackup::kMean;
    Solver mean_solver(model, config);
    const PlanResult with_mean = mean_solver.plan();
    const auto best = std::max_element(exact.begin(), exact.end()) - exact.begin();
    EXPECT_EQ(with_max.action, best);
    EXPECT_LT(worst_root_error(with_max, exact), 0.025)
        << "Q* = " << exact[0] << " " << exact[1] << " " << exact[2];
    // The mean backup averages over the exploring continuations: far below Q (0.11-0.16 here).
    EXPECT_GT(worst_root_error(with_mean, exact), 0.08);
  }
}

}  // namespace
}  // namespace crossplan::pomdp
