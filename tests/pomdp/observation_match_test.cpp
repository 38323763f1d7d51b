// Approximate observation matching at advance() (SolverConfig::match_distance, TAPIR's nearest
// observation within a threshold): an equal key wins; else the nearest child within the
// threshold (ties: more visits) becomes the root with its episodes; beyond it, or with
// match_distance = 0, the tree restarts empty as with exact matching.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <vector>

#include "core/support/thrown_message.hpp"
#include "crossplan/core/error.hpp"
#include "crossplan/pomdp/abt_solver.hpp"
#include "pomdp/support/statistics_oracle.hpp"

namespace crossplan::pomdp {
namespace {

using testing::expect_statistics_match_episodes;

// One action; each step observes 10 (p 0.5), 14 (p 0.3) or 30 (p 0.2) and the state becomes
// that observation, so a node's states tell which child they came from. Keys of different sign
// cannot stand for each other (infinite distance).
struct Line {
  using State = int;
  using Observation = int;
  using ObservationKey = int;
  int num_actions() const { return 1; }
  State sample_initial_state(core::Rng& /*rng*/) const { return 0; }
  StepResult<State, Observation> step(const State& /*s*/, Action /*a*/, core::Rng& rng) const {
    const double u = rng.uniform();
    const int o = u < 0.5 ? 10 : (u < 0.8 ? 14 : 30);
    return {o, o, 1.0, false};
  }
  ObservationKey observation_key(Observation o) const { return o; }
  double key_distance(ObservationKey a, ObservationKey b) const {
    if ((a < 0) != (b < 0)) {
      return std::numeric_limits<double>::infinity();
    }
    return std::abs(a - b);
  }
};

// The same without key_distance.
struct ExactLine : Line {
  double key_distance(ObservationKey, ObservationKey) const = delete;
};
static_assert(HasKeyDistance<Line>);

SolverConfig line_config(double match_distance) {
  SolverConfig config;
  config.episodes_per_step = 2000;
  config.horizon = 3;
  config.ucb_c = 1.0;
  config.particles = 50;
  config.replenish_attempts = 100;
  config.match_distance = match_distance;
  config.seed = 5;
  return config;
}

// The stored episodes through the root (each takes one action there).
template <class Solver>
std::uint32_t root_visits(const Solver& solver) {
  return solver.tree().belief(0).visits;
}

// Every root particle is `key` (the states of the kept child's episodes).
template <class Solver>
void expect_root_particles_from(const Solver& solver, int key) {
  ASSERT_FALSE(solver.root_particles().empty());
  for (const int s : solver.root_particles()) {
    ASSERT_EQ(s, key);
  }
}

TEST(ObservationMatch, AnEqualKeyWinsOverNearbyBusierChildren) {
  const Line model;
  AbtSolver<Line> solver(model, line_config(5.0));
  solver.plan();
  EXPECT_EQ(solver.advance(0, 14), BeliefStatus::kOk);
  EXPECT_TRUE(solver.last_match().found);
  EXPECT_TRUE(solver.last_match().exact);
  EXPECT_EQ(solver.last_match().distance, 0.0);
  expect_root_particles_from(solver, 14);  // not 10, which has more visits and is within 5
}

TEST(ObservationMatch, TheNearestChildWithinTheThresholdBecomesTheRoot) {
  const Line model;
  AbtSolver<Line> solver(model, line_config(5.0));
  solver.plan();
  // 13: no such child; 14 is 1 away, 10 is 3 away (and busier), 30 beyond the threshold.
  solver.advance(0, 13);
  EXPECT_TRUE(solver.last_match().found);
  EXPECT_FALSE(solver.last_match().exact);
  EXPECT_EQ(solver.last_match().distance, 1.0);
  expect_root_particles_from(solver, 14);
  EXPECT_GT(root_visits(solver), 0u);  // the kept episodes' statistics came along
  expect_statistics_match_episodes(solver, solver.config().discount);
  solver.plan();
  expect_statistics_match_episodes(solver, solver.config().discount);
}

TEST(ObservationMatch, AtEqualDistanceTheChildWithMoreVisitsWins) {
  const Line model;
  AbtSolver<Line> solver(model, line_config(5.0));
  solver.plan();
  solver.advance(0, 12);  // 10 and 14 are both 2 away; 10 is observed 5/3 as often
  EXPECT_EQ(solver.last_match().distance, 2.0);
  expect_root_particles_from(solver, 10);
}

TEST(ObservationMatch, NoChildWithinTheThresholdRestartsTheTreeAsExactMatchingDoes) {
  const Line model;
  for (const int o : {20, -14}) {  // 20: 6 from 14 (threshold 5); -14: incomparable keys
    AbtSolver<Line> solver(model, line_config(o < 0 ? 1e9 : 5.0));
    solver.plan();
    // Replenishment by rejection wants the exact key, which no step emits: an empty belief.
    EXPECT_EQ(solver.advance(0, o), BeliefStatus::kEmpty) << o;
    EXPECT_FALSE(solver.last_match().found) << o;
    EXPECT_EQ(solver.tree().size(), 1u) << o;
    EXPECT_EQ(solver.episodes().episode_count(), 0u) << o;
  }
}

TEST(ObservationMatch, ZeroThresholdIsExactMatching) {
  const Line model;
  AbtSolver<Line> solver(model, line_config(0.0));
  solver.plan();
  EXPECT_EQ(solver.advance(0, 13), BeliefStatus::kEmpty);
  EXPECT_FALSE(solver.last_match().found);
  EXPECT_EQ(root_visits(solver), 0u);
}

TEST(ObservationMatch, ResetForgetsTheLastMatch) {
  const Line model;
  AbtSolver<Line> solver(model, line_config(5.0));
  solver.plan();
  solver.advance(0, 13);
  ASSERT_TRUE(solver.last_match().found);
  solver.reset();
  EXPECT_FALSE(solver.last_match().found);
}

TEST(ObservationMatch, AThresholdNeedsAModelWithKeyDistance) {
  const ExactLine exact;
  static_assert(!HasKeyDistance<ExactLine>);
  const auto make_exact = [&](double match_distance) {
    const AbtSolver<ExactLine> solver(exact, line_config(match_distance));
    (void)solver;
  };
  EXPECT_NO_THROW(make_exact(0.0));
  const std::string message = test_support::thrown_message([&] { make_exact(2.0); });
  EXPECT_NE(message.find("SolverConfig.match_distance = 2"), std::string::npos) << message;
  EXPECT_NE(message.find("key_distance"), std::string::npos) << message;
  const Line model;
  for (const double bad : {-1.0, std::nan(""), std::numeric_limits<double>::infinity()}) {
    EXPECT_THROW(
        {
          const AbtSolver<Line> solver(model, line_config(bad));
          (void)solver;
        },
        core::Error)
        << bad;
  }
}

}  // namespace
}  // namespace crossplan::pomdp
