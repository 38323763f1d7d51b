#pragma once
// The episodes of AbtSolver, stored as ABT stores them (Kurniawati & Yadav 2016, § 4): one
// sequence of entries per episode, each entry a state, the belief node it belongs to, the action
// taken from it and the reward received. The (b, a) statistics an entry contributed to are those
// of (entry.node, entry.action), so an episode's backup can be undone and redone exactly.
//
// Entries of one episode are contiguous in one pooled vector. Revising an episode moves its kept
// prefix to the end of the pool (the old range becomes garbage until the next compaction, which
// AbtSolver::advance does while copying the kept subtree), so an episode can always grow at the
// back. No allocation once the vectors have reached their working size.

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "crossplan/core/error.hpp"
#include "crossplan/pomdp/model.hpp"

namespace crossplan::pomdp {

template <class State>
struct EpisodeEntry {
  State state;             // the state at this step of the episode
  std::uint32_t node = 0;  // the belief node this state belongs to (0 = the root)
  Action action = -1;      // the action taken from it; -1 on the episode's last entry
  double reward = 0.0;     // the reward of (state, action); 0 on the last entry
};

// Why an episode ended.
enum class EpisodeEnd : std::uint8_t {
  kTerminal,   // its last state is terminal (leaf value 0)
  kHorizon,    // it reached depth N below the root (leaf value: the heuristic)
  kExpansion,  // kNodeExpansion mode: it created its last node (leaf value: the heuristic)
  kDeleted,    // revised away: its first state became impossible (contributes nothing)
};

struct Episode {
  std::uint32_t first = 0;  // index of its first entry in the pool
  std::uint32_t size = 0;   // entries (actions taken + 1)
  double leaf_value = 0.0;  // value after its last entry
  EpisodeEnd end = EpisodeEnd::kTerminal;
};

template <class State>
class EpisodeStore {
 public:
  using Entry = EpisodeEntry<State>;

  void clear() {
    entries_.clear();
    episodes_.clear();
  }

  std::size_t episode_count() const { return episodes_.size(); }
  std::size_t entry_count() const { return entries_.size(); }
  const Episode& episode(std::size_t e) const { return episodes_[e]; }
  Episode& episode(std::size_t e) { return episodes_[e]; }
  const Entry& entry(const Episode& ep, std::uint32_t i) const { return entries_[ep.first + i]; }
  Entry& entry(const Episode& ep, std::uint32_t i) { return entries_[ep.first + i]; }

  // A new episode of one entry (state, node); returns its index.
  std::size_t begin_episode(const State& state, std::uint32_t node) {
    check_capacity(1);
    Episode ep;
    ep.first = static_cast<std::uint32_t>(entries_.size());
    ep.size = 1;
    entries_.push_back(Entry{state, node, -1, 0.0});
    episodes_.push_back(ep);
    return episodes_.size() - 1;
  }

  // Appends (state, node) as the new last entry of episode e, which must be the one at the back.
  void append(std::size_t e, State state, std::uint32_t node) {
    check_capacity(1);
    entries_.push_back(Entry{std::move(state), node, -1, 0.0});
    ++episodes_[e].size;
  }

  bool at_back(std::size_t e) const {
    return episodes_[e].first + episodes_[e].size == entries_.size();
  }

  // Keeps entries 0 .. keep-1 of episode e and moves them to the back of the pool (unless they
  // are there already), so that the episode can grow again; the last kept entry loses its action.
  void truncate(std::size_t e, std::uint32_t keep) {
    Episode& ep = episodes_[e];
    if (at_back(e)) {
      entries_.erase(entries_.begin() + static_cast<std::ptrdiff_t>(ep.first + keep),
                     entries_.end());
    } else {
      check_capacity(keep);
      const std::uint32_t old_first = ep.first;
      ep.first = static_cast<std::uint32_t>(entries_.size());
      for (std::uint32_t i = 0; i < keep; ++i) {
        entries_.push_back(entries_[old_first + i]);
      }
    }
    ep.size = keep;
    Entry& last = entries_[ep.first + keep - 1];
    last.action = -1;
    last.reward = 0.0;
  }

  // Appends a copy of `ep`'s entries from `from` on (of `source`), with nodes renamed by
  // `node_map`; returns the new episode's index.
  std::size_t copy_suffix(const EpisodeStore& source, const Episode& ep, std::uint32_t from,
                          const std::vector<std::uint32_t>& node_map) {
    check_capacity(ep.size - from);
    Episode out = ep;
    out.first = static_cast<std::uint32_t>(entries_.size());
    out.size = ep.size - from;
    for (std::uint32_t i = from; i < ep.size; ++i) {
      Entry entry = source.entry(ep, i);
      entry.node = node_map[entry.node];
      entries_.push_back(std::move(entry));
    }
    episodes_.push_back(out);
    return episodes_.size() - 1;
  }

  void swap(EpisodeStore& other) {
    entries_.swap(other.entries_);
    episodes_.swap(other.episodes_);
  }

 private:
  void check_capacity(std::size_t more) const {
    if (entries_.size() + more >= 0xFFFFFFFFu) {
      throw core::Error("EpisodeStore: more than 2^32 - 1 stored episode entries");
    }
  }

  std::vector<Entry> entries_;
  std::vector<Episode> episodes_;
};

}  // namespace crossplan::pomdp
