#include "crossplan/model/tracked_set_change.hpp"

#include <algorithm>
#include <cstddef>

#include "crossplan/core/error.hpp"

namespace crossplan::model {

namespace {

void check_ids(const std::vector<std::string>& ids, const char* which) {
  if (ids.size() > static_cast<std::size_t>(kMaxOthers)) {
    throw core::Error(std::string("TrackedSetChange: ") + which + " has " +
                      std::to_string(ids.size()) + " vehicles (at most " +
                      std::to_string(kMaxOthers) + ")");
  }
  for (std::size_t i = 0; i < ids.size(); ++i) {
    if (std::find(ids.begin() + static_cast<std::ptrdiff_t>(i) + 1, ids.end(), ids[i]) !=
        ids.end()) {
      throw core::Error(std::string("TrackedSetChange: ") + which + " repeats '" + ids[i] + "'");
    }
  }
}

}  // namespace

TrackedSetChange::TrackedSetChange(const std::vector<std::string>& before,
                                   const std::vector<std::string>& after) {
  check_ids(before, "the old set");
  check_ids(after, "the new set");
  int previous = -1;
  for (const std::string& id : after) {
    const auto it = std::find(before.begin(), before.end(), id);
    const int old = it == before.end() ? -1 : static_cast<int>(it - before.begin());
    if (old >= 0 && (added_ || old < previous)) {
      throw core::Error("TrackedSetChange: '" + id +
                        "' is out of the belief's slot order (kept vehicles first, in order)");
    }
    added_ = added_ || old < 0;
    previous = std::max(previous, old);
    old_slot_.push_back(old);
  }
  for (int k = 0; k < static_cast<int>(before.size()); ++k) {
    if (std::find(old_slot_.begin(), old_slot_.end(), k) == old_slot_.end()) {
      removed_.push_back(k);
    }
  }
}

bool TrackedSetChange::matches(const ObservationKey& old_key, const ObservationKey& now) const {
  for (std::size_t k = 0; k < old_slot_.size(); ++k) {
    if (old_slot_[k] >= 0 &&
        old_key.cells[static_cast<std::size_t>(old_slot_[k])] != now.cells[k]) {
      return false;
    }
  }
  return true;
}

ObservationKey TrackedSetChange::map_key(const ObservationKey& old_key) const {
  ObservationKey key;
  key.num_others = static_cast<std::int32_t>(old_slot_.size());
  for (std::size_t k = 0; k < old_slot_.size(); ++k) {
    key.cells[k] = old_slot_[k] >= 0 ? old_key.cells[static_cast<std::size_t>(old_slot_[k])] : 0u;
  }
  return key;
}

State TrackedSetChange::map_state(const State& old_state, const State& donor) const {
  State s = old_state;
  s.num_others = static_cast<std::int32_t>(old_slot_.size());  // <= kMaxOthers (constructor)
  s.others = {};
  for (std::size_t k = 0; k < old_slot_.size() && k < s.others.size(); ++k) {
    s.others[k] = old_slot_[k] >= 0 ? old_state.others[static_cast<std::size_t>(old_slot_[k])]
                                    : donor.others[k];
  }
  return s;
}

pomdp::StateChange TrackedSetChange::change(const State& old_state) const {
  if (added_) {
    return pomdp::StateChange::kTransition;
  }
  for (const int k : removed_) {
    if (old_state.others[static_cast<std::size_t>(k)].active) {
      return pomdp::StateChange::kTransition;
    }
  }
  return pomdp::StateChange::kUnchanged;
}

ImpossiblePaths::ImpossiblePaths(const std::vector<State>& posterior) {
  for (const State& s : posterior) {
    possible_.resize(std::max(possible_.size(), static_cast<std::size_t>(s.num_others)));
    for (int k = 0; k < s.num_others; ++k) {
      auto& paths = possible_[static_cast<std::size_t>(k)];
      const auto path = static_cast<std::size_t>(s.others[static_cast<std::size_t>(k)].path);
      paths.resize(std::max(paths.size(), path + 1), 0);
      paths[path] = 1;
    }
  }
}

pomdp::StateChange ImpossiblePaths::change(const State& s) const {
  for (int k = 0; k < s.num_others && k < static_cast<int>(possible_.size()); ++k) {
    const auto path = static_cast<std::size_t>(s.others[static_cast<std::size_t>(k)].path);
    const auto& paths = possible_[static_cast<std::size_t>(k)];
    if (path >= paths.size() || !paths[path]) {
      return pomdp::StateChange::kImpossible;
    }
  }
  return pomdp::StateChange::kUnchanged;
}

}  // namespace crossplan::model
