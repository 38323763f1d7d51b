#pragma once
// One simulated run of AbtSolver on a benchmark problem (tests and `crossplan bench-pomdp`): a
// true state evolves by the model itself; each step the solver plans, the action is applied to
// the truth, and the solver advances with the real observation (tree reuse + replenishment).
//
// A problem provides, beyond the Model concept, `discount()` (the γ it is scored with) and
// `initial_belief(truth, n, rng)` (what the agent knows at the start, e.g. Tag's robot cell).
//
// simulate_run_with_changes adds a schedule of map changes (grid_changes.hpp; the problem needs
// `apply(GridChange)` and `affected(GridChange, State) -> StateChange`): before planning step t
// the world's model takes the changes of step t, and the solver's model takes them too unless
// the handling is kIgnore; kRevise then calls AbtSolver::revise, kRebuild starts a new tree
// from the current root belief.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <ctime>
#include <vector>

#include <chrono>

#include "crossplan/core/rng.hpp"
#include "crossplan/pomdp/abt_solver.hpp"
#include "crossplan/pomdp/problems/grid_changes.hpp"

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
  long long episodes_revised = 0;   // by AbtSolver::revise (kRevise)
  long long episodes_deleted = 0;
};

enum class ChangeHandling {
  kRevise,   // the solver's model changes too; the solver revises the affected episodes
  kRebuild,  // the solver's model changes too; a new tree from the current root belief
  kIgnore,   // the solver plans with the unchanged model while the world has changed
};

inline const char* to_string(ChangeHandling handling) {
  switch (handling) {
    case ChangeHandling::kRevise:
      return "revise";
    case ChangeHandling::kRebuild:
      return "rebuild";
    case ChangeHandling::kIgnore:
      return "ignore";
  }
  return "unknown";
}

namespace detail {

// The common loop: `before_plan(t, solver)` runs before each planning step (its time counts as
// planning time); `world` steps the truth.
template <class M, class BeforePlan>
RunResult run_loop(const M& world, const M& planner, const SolverConfig& config, int max_steps,
                   core::Rng& world_rng, BeforePlan&& before_plan) {
  RunResult out;
  auto truth = world.sample_initial_state(world_rng);
  AbtSolver<M> solver(planner, config);
  solver.reset(world.initial_belief(truth, config.particles, world_rng));
  double weight = 1.0;
  for (int t = 0; t < max_steps; ++t) {
    const std::clock_t cpu_start = std::clock();
    const auto wall_start = std::chrono::steady_clock::now();
    before_plan(t, solver, out);
    const PlanResult plan = solver.plan();
    out.plan_cpu_ms.push_back(1000.0 * static_cast<double>(std::clock() - cpu_start) /
                              CLOCKS_PER_SEC);
    out.plan_ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - wall_start)
            .count());
    out.episodes += plan.episodes;
    auto step = world.step(truth, plan.action, world_rng);
    out.discounted_return += weight * step.reward;
    out.undiscounted_return += step.reward;
    weight *= world.discount();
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

}  // namespace detail

// `config.seed` seeds the solver; `world_rng` drives the truth (initial state and steps).
template <class M>
RunResult simulate_run(const M& model, const SolverConfig& config, int max_steps,
                       core::Rng& world_rng) {
  return detail::run_loop(model, model, config, max_steps, world_rng,
                          [](int, AbtSolver<M>&, RunResult&) {});
}

template <class M>
RunResult simulate_run_with_changes(const M& model, const ChangeSchedule& changes,
                                    ChangeHandling handling, const SolverConfig& config,
                                    int max_steps, core::Rng& world_rng) {
  M world = model;
  M planner = model;  // the solver references it; changed in place unless kIgnore
  return detail::run_loop(world, planner, config, max_steps, world_rng,
                          [&](int t, AbtSolver<M>& solver, RunResult& out) {
                            const auto it = changes.find(t);
                            if (it == changes.end()) {
                              return;
                            }
                            for (const GridChange& change : it->second) {
                              world.apply(change);
                              if (handling != ChangeHandling::kIgnore) {
                                planner.apply(change);
                              }
                            }
                            if (handling == ChangeHandling::kRevise) {
                              const RevisionResult r =
                                  solver.revise([&](const typename M::State& s) {
                                    StateChange worst = StateChange::kUnchanged;
                                    for (const GridChange& change : it->second) {
                                      worst = std::max(worst, planner.affected(change, s));
                                    }
                                    return worst;
                                  });
                              out.episodes_revised += static_cast<long long>(r.episodes_revised);
                              out.episodes_deleted += static_cast<long long>(r.episodes_deleted);
                            } else if (handling == ChangeHandling::kRebuild) {
                              solver.reset(std::vector<typename M::State>(solver.root_particles()));
                            }
                          });
}

}  // namespace crossplan::pomdp::problems
