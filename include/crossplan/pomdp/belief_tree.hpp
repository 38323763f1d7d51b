#pragma once
// The belief tree of AbtSolver: vector-indexed arenas, no per-node allocations.
//
// Belief node 0 is the root. A belief node, once expanded, owns a contiguous block of
// num_actions action nodes; an action node's children are belief nodes keyed by the model's
// ObservationKey, found through one open-addressing table over (action node, key) and listed
// through a sibling chain (for copying). The states that reached a node are not kept here but in
// the solver's stored episodes (episode_store.hpp), which link each state to its belief node.
//
// With the max value backup (solver_config.hpp, ValueBackup::kMax) the tree also keeps, beside
// each action node, the parts of its max-backup value (MaxParts) and, per belief node, its value
// V(b) = max over tried actions; both are left empty with the mean backup.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <utility>
#include <vector>

#include "crossplan/core/error.hpp"

namespace crossplan::pomdp {

template <class Key>
class BeliefTree {
 public:
  using Id = std::uint32_t;
  static constexpr Id kNone = std::numeric_limits<Id>::max();

  struct BeliefNode {
    Id first_action = kNone;   // first of num_actions action nodes; kNone = not expanded
    Id next_sibling = kNone;   // next child of the same action node
    std::uint32_t visits = 0;  // Σ_a |H(b, a)|
  };

  struct ActionNode {
    double return_sum = 0.0;  // Σ of the discounted returns from here
    std::uint32_t visits = 0;
    Id first_child = kNone;
  };

  // Q_max(b, a) = (reward_sum + γ (leaf_sum + child_sum)) / visits (ValueBackup::kMax).
  struct MaxParts {
    double reward_sum = 0.0;  // Σ of the immediate rewards of the episodes through (b, a)
    double leaf_sum = 0.0;    // Σ of the leaf values of those that end at a child
    double child_sum = 0.0;   // Σ over the children b' of visits(b') V(b')
  };

  // An empty tree: just the root (not expanded, no particles); `with_max` keeps MaxParts and V.
  void clear(int num_actions, bool with_max = false) {
    num_actions_ = num_actions;
    with_max_ = with_max;
    beliefs_.clear();
    actions_.clear();
    keys_.clear();
    max_parts_.clear();
    values_.clear();
    slots_.assign(slots_.empty() ? kInitialSlots : slots_.size(), Slot{});
    used_slots_ = 0;
    beliefs_.push_back(BeliefNode{});
    if (with_max_) {
      values_.push_back(0.0);
    }
  }

  bool with_max() const { return with_max_; }
  // Only with_max(): the max-backup parts of action node `id`, and V of belief node `id`.
  const MaxParts& max_parts(Id id) const { return max_parts_[id]; }
  MaxParts& max_parts(Id id) { return max_parts_[id]; }
  double value(Id id) const { return values_[id]; }
  double& value(Id id) { return values_[id]; }

  std::size_t size() const { return beliefs_.size(); }
  std::size_t action_count() const { return actions_.size(); }
  int num_actions() const { return num_actions_; }
  const BeliefNode& belief(Id id) const { return beliefs_[id]; }
  BeliefNode& belief(Id id) { return beliefs_[id]; }
  const ActionNode& action(Id id) const { return actions_[id]; }
  ActionNode& action(Id id) { return actions_[id]; }
  // The observation key on the edge into belief node `id` (id >= 1).
  const Key& key(Id id) const { return keys_[id - 1]; }

  // The first action node of `node`, creating the block on first use.
  Id expand(Id node) {
    if (beliefs_[node].first_action == kNone) {
      beliefs_[node].first_action = static_cast<Id>(actions_.size());
      actions_.resize(actions_.size() + static_cast<std::size_t>(num_actions_));
      if (with_max_) {
        max_parts_.resize(actions_.size());
      }
    }
    return beliefs_[node].first_action;
  }

  // The child of action node `action_id` under `key`; kNone if there is none.
  Id find_child(Id action_id, const Key& key) const {
    const std::uint64_t h = hash(action_id, key);
    for (std::size_t i = h & (slots_.size() - 1);; i = (i + 1) & (slots_.size() - 1)) {
      const Slot& slot = slots_[i];
      if (slot.action == kNone) {
        return kNone;
      }
      if (slot.hash == h && slot.action == action_id && keys_[slot.child - 1] == key) {
        return slot.child;
      }
    }
  }

  // The child of `action_id` under `key`, created if missing; second = created.
  std::pair<Id, bool> find_or_add_child(Id action_id, const Key& key) {
    const std::uint64_t h = hash(action_id, key);
    std::size_t i = h & (slots_.size() - 1);
    for (;; i = (i + 1) & (slots_.size() - 1)) {
      const Slot& slot = slots_[i];
      if (slot.action == kNone) {
        break;
      }
      if (slot.hash == h && slot.action == action_id && keys_[slot.child - 1] == key) {
        return {slot.child, false};
      }
    }
    const Id child = add_belief(action_id, key);
    slots_[i] = Slot{h, action_id, child};
    if (++used_slots_ * 2 > slots_.size()) {
      grow_table();
    }
    return {child, true};
  }

  // Makes `out` a copy of the subtree below `new_root` (statistics, keys), with `new_root` as
  // out's root; map[old id] = the copy's id (kNone outside the subtree). `queue` is scratch
  // space (both are kept by the caller to avoid reallocations).
  void copy_subtree(Id new_root, BeliefTree& out, std::vector<std::pair<Id, Id>>& queue,
                    std::vector<Id>& map) const {
    out.clear(num_actions_, with_max_);
    map.assign(beliefs_.size(), kNone);
    queue.clear();
    queue.emplace_back(new_root, 0);
    for (std::size_t head = 0; head < queue.size(); ++head) {
      const auto [from, to] = queue[head];
      const BeliefNode& node = beliefs_[from];
      out.beliefs_[to].visits = node.visits;
      if (with_max_) {
        out.values_[to] = values_[from];
      }
      map[from] = to;
      if (node.first_action == kNone) {
        continue;
      }
      const Id out_first = out.expand(to);
      for (int a = 0; a < num_actions_; ++a) {
        const ActionNode& act = actions_[node.first_action + static_cast<Id>(a)];
        ActionNode& out_act = out.actions_[out_first + static_cast<Id>(a)];
        out_act.return_sum = act.return_sum;
        out_act.visits = act.visits;
        if (with_max_) {
          out.max_parts_[out_first + static_cast<Id>(a)] =
              max_parts_[node.first_action + static_cast<Id>(a)];
        }
        for (Id c = act.first_child; c != kNone; c = beliefs_[c].next_sibling) {
          queue.emplace_back(c,
                             out.find_or_add_child(out_first + static_cast<Id>(a), key(c)).first);
        }
      }
    }
  }

 private:
  struct Slot {
    std::uint64_t hash = 0;
    Id action = kNone;  // kNone = empty slot
    Id child = kNone;
  };
  static constexpr std::size_t kInitialSlots = 64;

  static std::uint64_t hash(Id action_id, const Key& key) {
    std::uint64_t z = static_cast<std::uint64_t>(std::hash<Key>{}(key)) +
                      0x9e3779b97f4a7c15ULL * (static_cast<std::uint64_t>(action_id) + 1);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }

  Id add_belief(Id action_id, const Key& key) {
    if (beliefs_.size() >= kNone - 1) {
      throw core::Error("BeliefTree: more than 2^32 - 2 belief nodes");
    }
    const Id id = static_cast<Id>(beliefs_.size());
    BeliefNode node;
    node.next_sibling = actions_[action_id].first_child;
    actions_[action_id].first_child = id;
    beliefs_.push_back(node);
    keys_.push_back(key);
    if (with_max_) {
      values_.push_back(0.0);
    }
    return id;
  }

  void grow_table() {
    std::vector<Slot> old(slots_.size() * 2);
    old.swap(slots_);
    for (const Slot& slot : old) {
      if (slot.action == kNone) {
        continue;
      }
      std::size_t i = slot.hash & (slots_.size() - 1);
      while (slots_[i].action != kNone) {
        i = (i + 1) & (slots_.size() - 1);
      }
      slots_[i] = slot;
    }
  }

  int num_actions_ = 0;
  bool with_max_ = false;
  std::vector<BeliefNode> beliefs_;
  std::vector<ActionNode> actions_;
  std::vector<Key> keys_;            // keys_[id - 1]: the key into belief node id
  std::vector<MaxParts> max_parts_;  // per action node, with_max_ only
  std::vector<double> values_;       // V per belief node, with_max_ only
  std::vector<Slot> slots_;
  std::size_t used_slots_ = 0;
};

}  // namespace crossplan::pomdp
