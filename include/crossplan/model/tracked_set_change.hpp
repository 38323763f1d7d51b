#pragma once
// How the tree's stored states and observation keys map across a change of the tracked set
// (issue 12: ABT's revision instead of a new tree). Belief's slot order after an update: the
// vehicles still tracked keep their relative order, then the new ones (belief.hpp).
//   - A removed vehicle's slot is dropped from every state and key; children that differed only
//     in its observation merge. A stored state in which it is active is affected (it may have
//     been a lead, a crash partner or a follower; from there the episode is re-simulated); one
//     in which it is inactive (past its path's end) is not: the model ignores inactive vehicles.
//   - A new vehicle's slot is filled in a stored state from a posterior particle (its marginal
//     belief, the filter keeping one weight set per vehicle); every state is affected from the
//     first kept entry on, since its future and its observations are in none of the stored
//     steps: the kept episodes are re-simulated from the new root, the root's statistics rebuilt.
//   - Paths of no posterior particle (ImpossiblePaths): a stored state with a vehicle on one is
//     impossible (a path never changes along an episode, so such episodes are deleted).

#include <string>
#include <vector>

#include "crossplan/model/state.hpp"
#include "crossplan/pomdp/revision.hpp"

namespace crossplan::model {

class TrackedSetChange {
 public:
  // Tracked ids before and after (slot order). core::Error if either has more than kMaxOthers
  // or repeats an id, or if `after` does not keep the kept ids' relative order first.
  TrackedSetChange(const std::vector<std::string>& before, const std::vector<std::string>& after);

  bool unchanged() const { return !added_ && removed_.empty(); }
  bool any_added() const { return added_; }
  // Per new slot: its old slot, or -1 for a new vehicle.
  const std::vector<int>& old_slots() const { return old_slot_; }

  // Whether an old edge key agrees with the new observation's key `now` on the kept vehicles.
  bool matches(const ObservationKey& old_key, const ObservationKey& now) const;
  // An old key in the new layout (a new vehicle's cell 0: its steps are re-simulated anyway).
  ObservationKey map_key(const ObservationKey& old_key) const;
  // An old state in the new layout; new vehicles' slots are copied from `donor` (new layout).
  State map_state(const State& old_state, const State& donor) const;
  // What the change did to an old state (see the top).
  pomdp::StateChange change(const State& old_state) const;

 private:
  std::vector<int> old_slot_;
  std::vector<int> removed_;  // old slots no longer tracked
  bool added_ = false;
};

// The (slot, path) pairs the posterior has particles on; a state with a vehicle on another path
// of its slot is impossible.
class ImpossiblePaths {
 public:
  explicit ImpossiblePaths(const std::vector<State>& posterior);
  pomdp::StateChange change(const State& s) const;

 private:
  std::vector<std::vector<char>> possible_;  // [slot][path]
};

}  // namespace crossplan::model
