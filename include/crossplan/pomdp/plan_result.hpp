#pragma once
// What AbtSolver reports: per-step planning results and the status of a belief after a real step.

#include <cstddef>
#include <vector>

#include "crossplan/pomdp/model.hpp"

namespace crossplan::pomdp {

// Statistics of one action child of a belief node.
struct ActionStatistics {
  Action action = 0;
  double q_value = 0.0;  // Q̂(b, a): mean discounted return of the episodes through (b, a)
  int visits = 0;        // |H(b, a)|; 0 = untried (q_value is then 0)
};

struct PlanResult {
  Action action = 0;   // argmax Q̂ over the root's tried actions that are legal in every root
                       // particle (ties: more visits, then lower id)
  double value = 0.0;  // Q̂ of that action
  std::vector<ActionStatistics> actions;  // every action 0 .. num_actions-1, in id order
  int episodes = 0;                       // episodes run by this plan() call
  std::size_t belief_nodes = 0;           // belief nodes in the tree after planning
  double elapsed_ms = 0.0;                // wall-clock time of this plan() call
};

// The root belief after advance().
enum class BeliefStatus {
  kOk,           // the reused child already held >= n_par particles
  kReplenished,  // it held fewer; new particles were generated (the root may still hold fewer
                 // than n_par if the attempts ran out: see root_particles().size())
  kEmpty,        // no particle is consistent with the observation: plan() cannot run until the
                 // caller supplies particles (set_root_particles or reset)
};

// How the last advance() found the new root among the children of (root, a).
struct ObservationMatch {
  bool found = false;     // a child was kept (else the tree restarted empty)
  bool exact = false;     // it has the observation's key
  double distance = 0.0;  // its key's distance from the observation's (0 if exact)
};

inline const char* to_string(BeliefStatus status) {
  switch (status) {
    case BeliefStatus::kOk:
      return "ok";
    case BeliefStatus::kReplenished:
      return "replenished";
    case BeliefStatus::kEmpty:
      return "empty";
  }
  return "unknown";
}

}  // namespace crossplan::pomdp
