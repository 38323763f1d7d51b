// AbtSolver::best_action_sequence (the plan drawn in sumo-gui, issue 11): on a combination lock
// whose only optimal plan is known, the tree's sequence is that plan.
#include <gtest/gtest.h>

#include <vector>

#include "crossplan/pomdp/abt_solver.hpp"

namespace crossplan::pomdp {
namespace {

// State = how many digits are behind us; action = the next digit; 1 for the right one, else 0.
// Deterministic, fully observed: the unique optimal plan is the code itself.
struct CombinationLock {
  using State = int;
  using Observation = int;
  using ObservationKey = int;
  std::vector<int> code;
  int num_actions() const { return 3; }
  State sample_initial_state(core::Rng& /*rng*/) const { return 0; }
  StepResult<State, Observation> step(const State& s, Action a, core::Rng& /*rng*/) const {
    const bool right = s < static_cast<int>(code.size()) && a == code[static_cast<size_t>(s)];
    return {s + 1, s + 1, right ? 1.0 : 0.0, false};
  }
  ObservationKey observation_key(Observation o) const { return o; }
};

SolverConfig config(int horizon) {
  SolverConfig c;
  c.episodes_per_step = 3000;
  c.horizon = horizon;
  c.ucb_c = 0.5;
  c.particles = 10;
  c.seed = 3;
  return c;
}

TEST(BestActionSequence, IsTheOptimalPlanOfACombinationLock) {
  const CombinationLock lock{{2, 0, 1, 1}};
  AbtSolver<CombinationLock> solver(lock, config(4));
  EXPECT_TRUE(solver.best_action_sequence(4).empty());  // no plan yet
  const PlanResult plan = solver.plan();
  const std::vector<Action> sequence = solver.best_action_sequence(4);
  EXPECT_EQ(sequence, (std::vector<Action>{2, 0, 1, 1}));
  EXPECT_EQ(sequence.front(), plan.action);
  EXPECT_EQ(solver.best_action_sequence(2), (std::vector<Action>{2, 0}));
  // Beyond the horizon the tree has no tried actions: the sequence stops there.
  EXPECT_EQ(solver.best_action_sequence(10).size(), 4u);
}

}  // namespace
}  // namespace crossplan::pomdp
