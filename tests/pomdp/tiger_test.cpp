// AbtSolver on Tiger: the classic decisions (listen first, open the other door after two
// agreeing growls), checked against the exact finite-horizon solution of the same problem.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "crossplan/pomdp/abt_solver.hpp"
#include "crossplan/pomdp/problems/tiger.hpp"
#include "pomdp/support/tabular_pomdp.hpp"

namespace crossplan::pomdp {
namespace {

using problems::Tiger;

// Exact (see the first test), horizon 4: listen 1.80 vs open -42.81 at the uniform belief;
// listen 3.96 vs open -4.31 after one growl; open the other door 8.87 vs listen 5.42 after two.
constexpr int kHorizon = 4;
constexpr double kDiscount = 0.95;

int argmax(const std::vector<double>& v) {
  return static_cast<int>(std::max_element(v.begin(), v.end()) - v.begin());
}

TEST(Tiger, ExactSolutionListensThenOpensAfterTwoAgreeingGrowls) {
  const auto tables = testing::TabularPomdp::tiger();
  const std::vector<double> uniform = tables.initial;
  EXPECT_EQ(argmax(tables.exact_q(uniform, kHorizon, kDiscount)), Tiger::kListen);
  const auto once = tables.update(uniform, Tiger::kListen, Tiger::kHearLeft);
  EXPECT_EQ(argmax(tables.exact_q(once, kHorizon, kDiscount)), Tiger::kListen);
  const auto twice = tables.update(once, Tiger::kListen, Tiger::kHearLeft);
  EXPECT_NEAR(twice[0], 0.85 * 0.85 / (0.85 * 0.85 + 0.15 * 0.15), 1e-12);
  EXPECT_EQ(argmax(tables.exact_q(twice, kHorizon, kDiscount)), Tiger::kOpenRight);
}

SolverConfig tiger_config(std::uint64_t seed) {
  SolverConfig config;
  config.episodes_per_step = 20000;
  config.horizon = kHorizon;
  config.ucb_c = 100.0;
  config.discount = kDiscount;
  config.particles = 1000;
  config.seed = seed;
  return config;
}

TEST(Tiger, SolverListensFirstThenOpensTheOtherDoorAfterTwoAgreeingGrowls) {
  const Tiger tiger;
  for (std::uint64_t seed : {7u, 8u, 9u}) {
    AbtSolver<Tiger> solver(tiger, tiger_config(seed));
    EXPECT_EQ(solver.plan().action, Tiger::kListen) << "seed " << seed;
    EXPECT_NE(solver.advance(Tiger::kListen, Tiger::kHearLeft), BeliefStatus::kEmpty);
    EXPECT_EQ(solver.plan().action, Tiger::kListen) << "seed " << seed;
    EXPECT_NE(solver.advance(Tiger::kListen, Tiger::kHearLeft), BeliefStatus::kEmpty);
    EXPECT_EQ(solver.plan().action, Tiger::kOpenRight) << "seed " << seed;
  }
}

TEST(Tiger, MirroredGrowlsOpenTheLeftDoor) {
  const Tiger tiger;
  AbtSolver<Tiger> solver(tiger, tiger_config(3));
  solver.plan();
  solver.advance(Tiger::kListen, Tiger::kHearRight);
  solver.plan();
  solver.advance(Tiger::kListen, Tiger::kHearRight);
  EXPECT_EQ(solver.plan().action, Tiger::kOpenLeft);
}

TEST(Tiger, DisagreeingGrowlsKeepListening) {
  const Tiger tiger;
  AbtSolver<Tiger> solver(tiger, tiger_config(4));
  solver.plan();
  solver.advance(Tiger::kListen, Tiger::kHearRight);
  solver.plan();
  solver.advance(Tiger::kListen, Tiger::kHearLeft);
  EXPECT_EQ(solver.plan().action, Tiger::kListen);
}

}  // namespace
}  // namespace crossplan::pomdp
