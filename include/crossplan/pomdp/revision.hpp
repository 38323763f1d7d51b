#pragma once
// The change interface of AbtSolver (ABT's model revision, Kurniawati & Yadav 2016, § 5): after
// the caller has changed the model, it tells the solver, per stored state, what the change did to
// that state; AbtSolver::revise then repairs the stored episodes and every statistic they touch.

#include <cstddef>

namespace crossplan::pomdp {

// What a model change did to one state (the caller's answer for each stored state).
enum class StateChange {
  kUnchanged,   // step() from this state, and its leaf value, are as before
  kTransition,  // step() from this state may now give other next states, observations or rewards
                // (or its leaf heuristic changed)
  kImpossible,  // the state can no longer occur (the step into it must be re-simulated)
};

// What AbtSolver::revise did.
struct RevisionResult {
  std::size_t episodes_checked = 0;        // stored episodes looked at
  std::size_t episodes_revised = 0;        // re-simulated from their first affected entry
  std::size_t episodes_deleted = 0;        // removed: their first (root) state became impossible
  std::size_t root_particles_removed = 0;  // impossible root particles dropped
};

}  // namespace crossplan::pomdp
