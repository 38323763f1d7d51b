#pragma once
// One simulated run of AbtSolver on a benchmark problem (tests and `crossplan bench-pomdp`): a
// true state evolves by the model itself; each step the solver plans, the action is applied to
// the truth, and the solver advances with the real observation (tree reuse + replenishment).
//
// A problem provides, beyond the Model concept, `discount()` (the γ it is scored with) and
// `initial_belief(truth, n, rng)` (what the agent knows at the start, e.g. Tag's robot cell).

#include <cmath>
#include <cstdint>
#include <ctime>
#include <vector>

#include "crossplan/core/rng.hpp"
#include "crossplan/pomdp/abt_solver.hpp"

namespace crossplan::pomdp::problems {

struct RunResult {
  double discounted_return = 0.0;  // Σ_t γ^t r_t of the true rewards
  double undiscounted_return = 0.0;
  int steps = 0;
  bool terminal = false;            // the truth reached a terminal state
  bool belief_empty = false;        // the run stopped because advance() returned kEmpty
  std::vector<double> plan_ms;      // elapsed_ms (wall clock) of every plan() call
  std::vector<double> plan_cpu_ms;  // process CPU time of every plan() call (load-robust)
  long long episodes = 0;           // episodes run over the whole run
};

// `config.seed` seeds the solver; `world_rng` drives the truth (initial state and steps).
template <class M>
RunResult simulate_run(const M& model, const SolverConfig& config, int max_steps,
                       core::Rng& world_rng) {
  RunResult out;
  auto truth = model.sample_initial_state(world_rng);
  AbtSolver<M> solver(model, config);
  solver.reset(model.initial_belief(truth, config.particles, world_rng));
  double weight = 1.0;
  for (int t = 0; t < max_steps; ++t) {
    const std::clock_t cpu_start = std::clock();
    const PlanResult plan = solver.plan();
    out.plan_cpu_ms.push_back(1000.0 * static_cast<double>(std::clock() - cpu_start) /
                              CLOCKS_PER_SEC);
    out.plan_ms.push_back(plan.elapsed_ms);
    out.episodes += plan.episodes;
    auto step = model.step(truth, plan.action, world_rng);
    out.discounted_return += weight * step.reward;
    out.undiscounted_return += step.reward;
    weight *= model.discount();
    ++out.steps;
    truth = std::move(step.next_state);
    if (step.terminal) {
      out.terminal = true;
      break;
    }
    if (t + 1 < max_steps &&
        solver.advance(plan.action, step.observation) == BeliefStatus::kEmpty) {
      out.belief_empty = true;
      break;
    }
  }
  return out;
}

}  // namespace crossplan::pomdp::problems
