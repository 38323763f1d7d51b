// The solver's root Q̂ converges to the exact finite-horizon Q-values of small random POMDPs
// (computed by recursion over beliefs in the test support) as the number of episodes grows.
// UCT-style search concentrates its episodes on the best action: Q̂ of that action converges to
// Q* = V*, and the other actions' Q̂ (whose continuations still explore) stay below their Q*
// up to sampling noise.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "crossplan/pomdp/abt_solver.hpp"
#include "pomdp/support/tabular_pomdp.hpp"

namespace crossplan::pomdp {
namespace {

using testing::TabularModel;
using testing::TabularPomdp;

double best_action_error(const PlanResult& result, const std::vector<double>& exact) {
  return std::abs(result.value - exact[static_cast<std::size_t>(result.action)]);
}

TEST(ExactConvergence, RootQValuesApproachValueIteration) {
  constexpr int kHorizon = 3;
  constexpr double kDiscount = 0.9;
  const TabularPomdp pomdp = TabularPomdp::random(3, 3, 2, 2024);
  const std::vector<double> exact = pomdp.exact_q(pomdp.initial, kHorizon, kDiscount);
  const TabularModel model(pomdp);

  SolverConfig config;
  config.horizon = kHorizon;
  config.discount = kDiscount;
  config.ucb_c = 1.0;
  config.particles = 5000;
  config.seed = 11;
  config.episodes_per_step = 500;
  AbtSolver<TabularModel> small(model, config);
  const double error_small = best_action_error(small.plan(), exact);

  config.episodes_per_step = 200000;
  AbtSolver<TabularModel> large(model, config);
  const PlanResult result = large.plan();
  const double error_large = best_action_error(result, exact);

  const auto best = std::max_element(exact.begin(), exact.end()) - exact.begin();
  EXPECT_EQ(result.action, best);
  EXPECT_LT(error_large, 0.015) << "Q* = " << exact[0] << " " << exact[1] << " " << exact[2];
  EXPECT_LT(error_large, error_small);
  // Returns lie in [0, 1 + 0.9 + 0.81): a 4-sigma bound on the noise of a mean of n of them.
  for (const ActionStatistics& st : result.actions) {
    ASSERT_GT(st.visits, 0);
    EXPECT_LT(st.q_value,
              exact[static_cast<std::size_t>(st.action)] + 4 * 2.71 / std::sqrt(st.visits))
        << "action " << st.action;
  }
}

// Several random POMDPs: the argmax of the converged Q̂ is the exact optimal first action
// whenever the exact values are not nearly tied.
TEST(ExactConvergence, PicksTheExactOptimalActionOnRandomPomdps) {
  int compared = 0;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    const TabularPomdp pomdp = TabularPomdp::random(2, 2, 2, seed);
    const std::vector<double> exact = pomdp.exact_q(pomdp.initial, 2, 0.95);
    if (std::abs(exact[0] - exact[1]) < 0.05) {
      continue;
    }
    ++compared;
    const TabularModel model(pomdp);
    SolverConfig config;
    config.horizon = 2;
    config.discount = 0.95;
    config.ucb_c = 1.0;
    config.particles = 2000;
    config.episodes_per_step = 20000;
    config.seed = seed;
    AbtSolver<TabularModel> solver(model, config);
    const PlanResult result = solver.plan();
    EXPECT_EQ(result.action, exact[1] > exact[0] ? 1 : 0) << "seed " << seed;
    EXPECT_LT(best_action_error(result, exact), 0.03) << "seed " << seed;
  }
  EXPECT_GE(compared, 4);
}

}  // namespace
}  // namespace crossplan::pomdp
