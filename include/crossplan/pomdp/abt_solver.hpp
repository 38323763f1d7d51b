#pragma once
// AbtSolver<M>: the Adaptive Belief Tree online POMDP solver (Kurniawati & Yadav 2016; DESIGN.md
// § ABT; paper § Adaptive Belief Tree), generic over a Model (model.hpp).
//
// plan() runs one step's budget of episodes from the root belief. An episode starts from a
// uniformly drawn root particle; at each belief node it takes an untried legal action (uniformly
// among them) if any, else the legal action maximising Q̂ + c sqrt(log Σ|H| / |H|); it steps the
// model and follows (or creates) the child for the observation key. It ends at a terminal state
// (value 0), at depth N (leaf value from the model's heuristic, else 0) or, in kNodeExpansion
// mode, at the first node it created (heuristic there). Every episode is stored (episode_store.hpp:
// its states, each linked to its belief node and (b, a)); its discounted return is backed up into
// every (b, a) on the way, and that backup can be undone and redone. Q̂(b, a) is the mean of
// those returns (ValueBackup::kMean, the paper's) or, with ValueBackup::kMax (TAPIR's max()), the
// mean immediate reward plus γ times the mean over the episodes of the value after the step,
// where one that goes on at the child b' counts V(b') = max over b''s tried actions of Q̂(b', ·)
// and one that ends there its leaf value; the max parts are kept exact under undo and redo.
//
// advance() makes the child of (action, observation key) the root and discards the rest of the
// tree (tree reuse); with SolverConfig::match_distance > 0 and no child of that key, the child
// whose key is nearest (model's key_distance) within that distance (TAPIR's approximate match). The
// kept episodes (those through that child) lose their first step; those that had stopped at the
// horizon are continued one step deeper (re-deciding there with the current statistics), so that
// kept and new episodes cover the same horizon N from the new root and the reused Q̂ are not biased
// (README § POMDP solver, "Tree reuse"). The new root's belief is the kept episodes' states there
// (at most max_node_particles of them, the first ones); if fewer than n_par, it is replenished with
// at most replenish_attempts attempts: through the model's generate_particle if it has one, else by
// rejection (draw from the previous root's particles, step with the action, keep the states whose
// observation key matches).
//
// revise() is ABT's answer to a model change (revision.hpp): every stored episode with an affected
// state is undone, cut at its first affected entry, re-simulated from there with the changed
// model (re-deciding its actions with the current statistics) and redone; episodes whose first
// state became impossible are deleted. Afterwards every statistic equals the one recomputed from
// the stored episodes.
//
// Deterministic: the same model, config (seed) and call sequence give the same results (the
// deadline budget aside, which depends on the clock). Not thread-safe; one solver per thread.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "crossplan/core/error.hpp"
#include "crossplan/core/rng.hpp"
#include "crossplan/pomdp/belief_tree.hpp"
#include "crossplan/pomdp/episode_store.hpp"
#include "crossplan/pomdp/model.hpp"
#include "crossplan/pomdp/plan_result.hpp"
#include "crossplan/pomdp/revision.hpp"
#include "crossplan/pomdp/solver_config.hpp"

namespace crossplan::pomdp {

template <Model M>
class AbtSolver {
  using NodeId = std::uint32_t;

 public:
  using State = typename M::State;
  using Observation = typename M::Observation;
  using ObservationKey = typename M::ObservationKey;
  using Tree = BeliefTree<ObservationKey>;
  using Episodes = EpisodeStore<State>;

  // `model` is referenced, not copied: it must outlive the solver. Throws core::Error on a bad
  // config or a model without actions. Starts with reset().
  AbtSolver(const M& model, SolverConfig config)
      : model_(model), config_(checked(config)), rng_(config.seed) {
    num_actions_ = model_.num_actions();
    if (num_actions_ < 1) {
      throw core::Error("AbtSolver: the model has num_actions() = " + std::to_string(num_actions_) +
                        ", needs >= 1");
    }
    if (!HasKeyDistance<M> && config_.match_distance > 0.0) {
      throw core::Error("SolverConfig.match_distance = " + std::to_string(config_.match_distance) +
                        ": approximate observation matching needs a model with key_distance");
    }
    untried_.resize(static_cast<std::size_t>(num_actions_));
    reset();
  }

  // A new tree; the root belief is n_par draws of sample_initial_state.
  void reset() {
    std::vector<State> particles;
    particles.reserve(static_cast<std::size_t>(config_.particles));
    for (int i = 0; i < config_.particles; ++i) {
      particles.push_back(model_.sample_initial_state(rng_));
    }
    reset(std::move(particles));
  }

  // A new tree with these root particles.
  void reset(std::vector<State> particles) {
    tree_.clear(num_actions_, max_backup());
    episodes_.clear();
    root_particles_ = std::move(particles);
    last_match_ = ObservationMatch{};
  }

  // Runs one step's budget of episodes (episodes_per_step and/or deadline_ms; at least one
  // episode) and reports the root's statistics. Throws core::Error if the root has no particles.
  PlanResult plan() {
    if (root_particles_.empty()) {
      throw core::Error(
          "AbtSolver::plan: the root belief has no particles (after advance() "
          "returned kEmpty, supply some with set_root_particles or reset)");
    }
    const auto start = std::chrono::steady_clock::now();
    const bool has_deadline = config_.deadline_ms > 0.0;
    const auto deadline =
        start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                    std::chrono::duration<double, std::milli>(config_.deadline_ms));
    int episodes = 0;
    while (config_.episodes_per_step == 0 || episodes < config_.episodes_per_step) {
      if (has_deadline && episodes > 0 && episodes % kClockCheckPeriod == 0 &&
          std::chrono::steady_clock::now() >= deadline) {
        break;
      }
      run_episode();
      ++episodes;
    }
    PlanResult result;
    result.actions = root_statistics();
    result.action = best_action(result.actions);
    result.value = result.actions[static_cast<std::size_t>(result.action)].q_value;
    result.episodes = episodes;
    result.belief_nodes = tree_.size();
    result.elapsed_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return result;
  }

  // The real step: the child of (a, observation_key(o)) becomes the root, the rest of the tree
  // is discarded, kept episodes are brought to the full horizon from the new root, and the root
  // belief is replenished up to n_par particles if needed.
  BeliefStatus advance(Action a, const Observation& o) {
    check_action(a, "advance");
    const ObservationKey key = model_.observation_key(o);
    previous_root_.swap(root_particles_);
    root_particles_.clear();
    descend(a, key, true);
    if (root_particles_.size() >= static_cast<std::size_t>(config_.particles)) {
      return BeliefStatus::kOk;
    }
    replenish(a, o, key);
    return root_particles_.empty() ? BeliefStatus::kEmpty : BeliefStatus::kReplenished;
  }

  // The real step with the caller's own posterior (e.g. a particle filter's): tree reuse as
  // above, then `particles` become the root belief; no replenishment (the same as advance(a, o)
  // followed by set_root_particles, without the wasted replenishment work). kEmpty if
  // `particles` is empty, else kOk.
  BeliefStatus advance(Action a, const Observation& o, std::vector<State> particles) {
    check_action(a, "advance");
    descend(a, model_.observation_key(o), false);
    root_particles_ = std::move(particles);
    return root_particles_.empty() ? BeliefStatus::kEmpty : BeliefStatus::kOk;
  }

  // The real step when the model's state space changed with it (e.g. the set of tracked
  // vehicles): ABT's revision across the change, instead of a new tree. Kept are the episodes
  // through (root, a, c) for every child c whose old key satisfies match(key) (children merge);
  // their states become map_state(old state) and the keys on their paths map_key(old key)
  // (children whose keys now coincide merge). change(old state) -> StateChange says what the
  // change did to each old state, as in revise(): an episode is cut at its first affected entry
  // and re-simulated from there with the current statistics, deleted if its first kept state is
  // impossible; unaffected ones that had stopped at the horizon are continued one step as in
  // advance(). `particles` become the root belief. The tree is rebuilt from the kept episodes,
  // so every statistic equals the one recomputed from them. checked = episodes kept or deleted.
  template <class Match, class MapState, class MapKey, class Change>
  RevisionResult advance_remapped(Action a, Match&& match, MapState&& map_state, MapKey&& map_key,
                                  Change&& change, std::vector<State> particles) {
    check_action(a, "advance_remapped");
    last_match_ = ObservationMatch{};
    RevisionResult result;
    spare_.clear(num_actions_, max_backup());
    spare_episodes_.clear();
    affected_.clear();
    const NodeId first = tree_.belief(0).first_action;
    for (std::size_t e = 0; first != Tree::kNone && e < episodes_.episode_count(); ++e) {
      const Episode& ep = episodes_.episode(e);
      if (ep.end == EpisodeEnd::kDeleted || ep.size < 2 || episodes_.entry(ep, 0).action != a ||
          !match(tree_.key(episodes_.entry(ep, 1).node))) {
        continue;
      }
      ++result.episodes_checked;
      const std::optional<std::uint32_t> k = first_affected(ep, change, 1);
      if (k && *k == kDeleteEpisode) {
        ++result.episodes_deleted;
        continue;
      }
      copy_remapped(ep, k ? *k : ep.size - 1, map_state, map_key);
      affected_.push_back(k.has_value() ? 1 : 0);
    }
    std::swap(tree_, spare_);
    episodes_.swap(spare_episodes_);
    root_particles_ = std::move(particles);
    result.episodes_revised = finish_remapped();
    return result;
  }

  // Replaces the root belief (e.g. by a particle filter's posterior); the tree is kept.
  void set_root_particles(std::vector<State> particles) { root_particles_ = std::move(particles); }

  const std::vector<State>& root_particles() const { return root_particles_; }
  // How the last advance() found the new root (found = false after reset and advance_remapped).
  const ObservationMatch& last_match() const { return last_match_; }
  const SolverConfig& config() const { return config_; }
  const M& model() const { return model_; }
  std::size_t tree_size() const { return tree_.size(); }
  // The tree and the stored episodes (read-only; for tests and diagnostics). Episodes with
  // end == kDeleted contribute nothing.
  const Tree& tree() const { return tree_; }
  const Episodes& episodes() const { return episodes_; }

  // ABT's model revision, after the caller changed the model this solver references.
  // `change(state)` -> StateChange says what the change did to a state; it is asked about the
  // root particles and the states of every stored episode (in order, up to the first affected
  // one). Impossible root particles are dropped (replenish with set_root_particles if that
  // empties the root). An episode whose first affected entry is k (the entry before an impossible
  // state, or a state whose transition changed) is undone, cut after entry k, re-simulated from
  // entry k on and redone; one whose first state is impossible is deleted.
  template <class Change>
  RevisionResult revise(Change&& change) {
    RevisionResult result;
    const std::size_t before = root_particles_.size();
    std::erase_if(root_particles_,
                  [&](const State& s) { return change(s) == StateChange::kImpossible; });
    result.root_particles_removed = before - root_particles_.size();
    const std::size_t count = episodes_.episode_count();
    for (std::size_t e = 0; e < count; ++e) {
      const Episode ep = episodes_.episode(e);
      if (ep.end == EpisodeEnd::kDeleted) {
        continue;
      }
      ++result.episodes_checked;
      const std::optional<std::uint32_t> k = first_affected(ep, change);
      if (!k) {
        continue;
      }
      backup(episodes_, ep, -1);
      if (*k == kDeleteEpisode) {
        episodes_.episode(e).end = EpisodeEnd::kDeleted;
        ++result.episodes_deleted;
        continue;
      }
      episodes_.truncate(e, *k + 1);
      continue_episode(episodes_, e, static_cast<int>(*k));
      backup(episodes_, episodes_.episode(e), +1);
      ++result.episodes_revised;
    }
    return result;
  }

  // Q̂ of action node `id` (of tree()) under the configured value backup; it must have visits.
  double q_value(NodeId id) const {
    const auto& act = tree_.action(id);
    const double n = static_cast<double>(act.visits);
    if (!max_backup()) {
      return act.return_sum / n;
    }
    const auto& parts = tree_.max_parts(id);
    return (parts.reward_sum + config_.discount * (parts.leaf_sum + parts.child_sum)) / n;
  }

  // Q̂ and visits of every root action, in id order.
  std::vector<ActionStatistics> root_statistics() const { return statistics(0); }

  // The plan the tree holds now, for display (at most max_depth actions): at the root the action
  // plan() chose (best_action), then below it the most visited observation child of that action
  // and its tried action of highest Q̂ (ties: more visits, lower id), until a node without tried
  // actions. Empty before the first plan() of a tree.
  std::vector<Action> best_action_sequence(int max_depth) const {
    std::vector<Action> sequence;
    NodeId node = 0;
    while (static_cast<int>(sequence.size()) < max_depth) {
      const std::vector<ActionStatistics> actions = statistics(node);
      const bool tried = std::any_of(actions.begin(), actions.end(),
                                     [](const ActionStatistics& st) { return st.visits > 0; });
      if (!tried) {
        break;
      }
      const Action a = node == 0 ? best_action(actions) : highest_q(actions);
      sequence.push_back(a);
      const auto& act = tree_.action(tree_.belief(node).first_action + static_cast<NodeId>(a));
      NodeId next = Tree::kNone;
      for (NodeId c = act.first_child; c != Tree::kNone; c = tree_.belief(c).next_sibling) {
        if (next == Tree::kNone || tree_.belief(c).visits > tree_.belief(next).visits) {
          next = c;
        }
      }
      if (next == Tree::kNone) {
        break;
      }
      node = next;
    }
    return sequence;
  }

  // The same for the child belief of (a, o) below the root; nullopt if that child does not exist.
  std::optional<std::vector<ActionStatistics>> child_statistics(Action a,
                                                                const Observation& o) const {
    check_action(a, "child_statistics");
    const NodeId first = tree_.belief(0).first_action;
    if (first == Tree::kNone) {
      return std::nullopt;
    }
    const NodeId child =
        tree_.find_child(first + static_cast<NodeId>(a), model_.observation_key(o));
    if (child == Tree::kNone) {
      return std::nullopt;
    }
    return statistics(child);
  }

 private:
  static constexpr int kClockCheckPeriod = 16;

  bool max_backup() const { return config_.backup == ValueBackup::kMax; }

  static SolverConfig checked(const SolverConfig& config) {
    validate(config);
    return config;
  }

  void check_action(Action a, const char* where) const {
    if (a < 0 || a >= num_actions_) {
      throw core::Error(std::string("AbtSolver::") + where + ": action " + std::to_string(a) +
                        " is not in 0.." + std::to_string(num_actions_ - 1));
    }
  }

  // Makes the child of (root, a, key) the root (a fresh tree if there is none) and keeps the
  // episodes through it, without their first step, brought to the full horizon (see the top);
  // with `take_particles`, their states at the new root are appended to root_particles_.
  void descend(Action a, const ObservationKey& key, bool take_particles) {
    const NodeId child = matching_child(a, key);
    if (child == Tree::kNone) {
      tree_.clear(num_actions_, max_backup());
      episodes_.clear();
      return;
    }
    tree_.copy_subtree(child, spare_, copy_queue_, node_map_);
    std::swap(tree_, spare_);
    spare_episodes_.clear();
    const std::size_t cap = config_.max_node_particles == 0
                                ? std::numeric_limits<std::size_t>::max()
                                : static_cast<std::size_t>(config_.max_node_particles);
    std::size_t taken = 0;
    for (std::size_t e = 0; e < episodes_.episode_count(); ++e) {
      const Episode& ep = episodes_.episode(e);
      if (ep.end == EpisodeEnd::kDeleted || ep.size < 2 || episodes_.entry(ep, 0).action != a ||
          episodes_.entry(ep, 1).node != child) {
        continue;
      }
      const std::size_t kept = spare_episodes_.copy_suffix(episodes_, ep, 1, node_map_);
      if (take_particles && taken < cap) {
        root_particles_.push_back(episodes_.entry(ep, 1).state);
        ++taken;
      }
      if (ep.end == EpisodeEnd::kHorizon) {
        // At the back of spare_episodes_, its statistics already in the new tree_: undo it,
        // continue it from its last entry (now at depth N - 1) to depth N, redo it.
        const Episode short_one = spare_episodes_.episode(kept);
        backup(spare_episodes_, short_one, -1);
        continue_episode(spare_episodes_, kept, static_cast<int>(short_one.size) - 1);
        backup(spare_episodes_, spare_episodes_.episode(kept), +1);
      }
    }
    episodes_.swap(spare_episodes_);
  }

  // The child of (root, a) that advance() keeps for `key`, recorded in last_match_: the one with
  // that key; else, with match_distance > 0, the nearest by the model's key_distance if at most
  // match_distance away (ties: more visits, then the lower id); kNone if there is none.
  NodeId matching_child(Action a, const ObservationKey& key) {
    last_match_ = ObservationMatch{};
    const NodeId first = tree_.belief(0).first_action;
    if (first == Tree::kNone) {
      return Tree::kNone;
    }
    const NodeId action_id = first + static_cast<NodeId>(a);
    NodeId child = tree_.find_child(action_id, key);
    if (child != Tree::kNone) {
      last_match_ = ObservationMatch{true, true, 0.0};
      return child;
    }
    if constexpr (HasKeyDistance<M>) {
      double best = 0.0;
      for (NodeId c = tree_.action(action_id).first_child;
           config_.match_distance > 0.0 && c != Tree::kNone; c = tree_.belief(c).next_sibling) {
        const double d = static_cast<double>(model_.key_distance(key, tree_.key(c)));
        if (!(d <= config_.match_distance)) {
          continue;  // too far, or not comparable (infinite or NaN)
        }
        if (child == Tree::kNone || d < best || (d == best && nearer_tie(c, child))) {
          child = c;
          best = d;
        }
      }
      if (child != Tree::kNone) {
        last_match_ = ObservationMatch{true, false, best};
      }
    }
    return child;
  }

  // Of two children at the same key distance, whether `c` is preferred to `other`.
  bool nearer_tie(NodeId c, NodeId other) const {
    const std::uint32_t vc = tree_.belief(c).visits;
    const std::uint32_t vo = tree_.belief(other).visits;
    return vc > vo || (vc == vo && c < other);
  }

  bool legal(const State& s, Action a) const {
    if constexpr (HasLegality<M>) {
      return model_.is_legal(s, a);
    } else {
      (void)s;
      (void)a;
      return true;
    }
  }

  double leaf_value(const State& s) {
    if constexpr (HasHeuristic<M>) {
      return static_cast<double>(model_.heuristic_value(s, rng_));
    } else {
      (void)s;
      return 0.0;
    }
  }

  // Untried legal actions first (uniformly), then UCB1 over the legal actions.
  Action select_action(NodeId node, NodeId first, const State& s) {
    int untried = 0;
    bool any_legal = false;
    for (Action a = 0; a < num_actions_; ++a) {
      if (!legal(s, a)) {
        continue;
      }
      any_legal = true;
      if (tree_.action(first + static_cast<NodeId>(a)).visits == 0) {
        untried_[static_cast<std::size_t>(untried++)] = a;
      }
    }
    if (!any_legal) {
      throw core::Error("AbtSolver: the model has no legal action in a sampled state");
    }
    if (untried > 0) {
      return untried_[rng_.below(static_cast<std::uint32_t>(untried))];
    }
    const double log_total = std::log(static_cast<double>(tree_.belief(node).visits));
    Action best = -1;
    double best_score = 0.0;
    for (Action a = 0; a < num_actions_; ++a) {
      if (!legal(s, a)) {
        continue;
      }
      const auto& act = tree_.action(first + static_cast<NodeId>(a));
      const double n = static_cast<double>(act.visits);
      const double score =
          q_value(first + static_cast<NodeId>(a)) + config_.ucb_c * std::sqrt(log_total / n);
      if (best < 0 || score > best_score) {
        best = a;
        best_score = score;
      }
    }
    return best;
  }

  void run_episode() {
    const State& start =
        root_particles_[rng_.below(static_cast<std::uint32_t>(root_particles_.size()))];
    const std::size_t e = episodes_.begin_episode(start, 0);
    continue_episode(episodes_, e, 0);
    backup(episodes_, episodes_.episode(e), +1);
  }

  // Runs episode e of `store` (the one at the back of its pool) on from its last entry, which is
  // at `depth` below the root and has no action yet, until it ends; sets its end and leaf value.
  // Statistics are not touched (backup does that).
  void continue_episode(Episodes& store, std::size_t e, int depth) {
    for (;; ++depth) {
      const Episode& ep = store.episode(e);
      auto& last = store.entry(ep, ep.size - 1);
      if (depth >= config_.horizon) {
        finish(store.episode(e), EpisodeEnd::kHorizon, leaf_value(last.state));
        return;
      }
      const NodeId node = last.node;
      const NodeId first = tree_.expand(node);
      const Action a = select_action(node, first, last.state);
      auto step = model_.step(last.state, a, rng_);
      last.action = a;
      last.reward = step.reward;
      const auto [child, created] = tree_.find_or_add_child(
          first + static_cast<NodeId>(a), model_.observation_key(step.observation));
      store.append(e, std::move(step.next_state), child);  // invalidates `last` and `ep`
      Episode& grown = store.episode(e);
      if (step.terminal) {
        finish(grown, EpisodeEnd::kTerminal, 0.0);
        return;
      }
      if (created && config_.mode == EpisodeMode::kNodeExpansion) {
        finish(grown, EpisodeEnd::kExpansion, leaf_value(store.entry(grown, grown.size - 1).state));
        return;
      }
    }
  }

  static void finish(Episode& ep, EpisodeEnd end, double leaf) {
    ep.end = end;
    ep.leaf_value = leaf;
  }

  // Adds (sign +1) or removes (sign -1) episode ep's discounted returns and visits in every
  // (b, a) it passed through; with the max backup also its parts of Q_max and the V on its path.
  void backup(const Episodes& store, const Episode& ep, int sign) {
    double value = ep.leaf_value;
    WeightedValue child;  // the next entry's node: visits × V before and after this backup
    for (std::uint32_t i = ep.size - 1; i-- > 0;) {
      const auto& entry = store.entry(ep, i);
      value = entry.reward + config_.discount * value;
      auto& belief = tree_.belief(entry.node);
      const NodeId action_id = belief.first_action + static_cast<NodeId>(entry.action);
      auto& act = tree_.action(action_id);
      if (sign > 0) {
        act.return_sum += value;
        ++act.visits;
        ++belief.visits;
      } else {
        act.return_sum -= value;
        --act.visits;
        --belief.visits;
      }
      if (max_backup()) {
        child = backup_max(entry.node, action_id, entry.reward, i + 2 == ep.size, ep.leaf_value,
                           child, sign);
      }
    }
  }

  struct WeightedValue {
    double before = 0.0;
    double after = 0.0;
  };

  // The max-backup part of backup() at one entry (its node, action node and reward; `last`: the
  // episode ends at the child, with `leaf`); visits were updated already. Returns the node's
  // visits × V before and after, which its parent's child_sum needs.
  WeightedValue backup_max(NodeId node, NodeId action_id, double reward, bool last, double leaf,
                           WeightedValue child, int sign) {
    auto& parts = tree_.max_parts(action_id);
    parts.reward_sum += sign * reward;
    if (last) {
      parts.leaf_sum += sign * leaf;
    } else {
      parts.child_sum += child.after - child.before;
    }
    const double visits = static_cast<double>(tree_.belief(node).visits);
    WeightedValue out;
    out.before = (visits - sign) * tree_.value(node);
    tree_.value(node) = max_tried_q(node);
    out.after = visits * tree_.value(node);
    return out;
  }

  // max over the tried actions of `node` of Q_max (0 if none was tried).
  double max_tried_q(NodeId node) const {
    const NodeId first = tree_.belief(node).first_action;
    double best = 0.0;
    bool any = false;
    for (Action a = 0; a < num_actions_; ++a) {
      const NodeId id = first + static_cast<NodeId>(a);
      if (tree_.action(id).visits == 0) {
        continue;
      }
      const double q = q_value(id);
      if (!any || q > best) {
        best = q;
        any = true;
      }
    }
    return best;
  }

  static constexpr std::uint32_t kDeleteEpisode = std::numeric_limits<std::uint32_t>::max();

  // The entry episode ep must be re-simulated from (kDeleteEpisode: delete it), nullopt if the
  // change does not affect it; entries before `from` are not looked at (entry `from` is then the
  // episode's first).
  template <class Change>
  std::optional<std::uint32_t> first_affected(const Episode& ep, Change& change,
                                              std::uint32_t from = 0) const {
    for (std::uint32_t i = from; i < ep.size; ++i) {
      const StateChange c = change(episodes_.entry(ep, i).state);
      if (c == StateChange::kImpossible) {
        return i == from ? kDeleteEpisode : i - 1;
      }
      if (c == StateChange::kTransition) {
        // A terminal last state has no transition and value 0: nothing to redo there.
        if (i + 1 == ep.size && ep.end == EpisodeEnd::kTerminal) {
          return std::nullopt;
        }
        return i;
      }
    }
    return std::nullopt;
  }

  // advance_remapped after copying: redoes the unaffected episodes' backups and continues those
  // that had stopped at the horizon, then re-simulates the affected ones (from their last
  // entry, after the unaffected statistics are in) and redoes theirs. Returns how many.
  std::size_t finish_remapped() {
    const std::size_t count = episodes_.episode_count();
    for (std::size_t e = 0; e < count; ++e) {
      if (!affected_[e]) {
        backup(episodes_, episodes_.episode(e), +1);
      }
    }
    std::size_t revised = 0;
    for (std::size_t e = 0; e < count; ++e) {
      const Episode ep = episodes_.episode(e);
      const bool short_one = !affected_[e] && ep.end == EpisodeEnd::kHorizon;
      if (!affected_[e] && !short_one) {
        continue;
      }
      if (short_one) {
        backup(episodes_, ep, -1);
      } else {
        ++revised;
      }
      episodes_.truncate(e, ep.size);  // to the back of the pool; its last entry acts anew
      continue_episode(episodes_, e, static_cast<int>(ep.size) - 1);
      backup(episodes_, episodes_.episode(e), +1);
    }
    return revised;
  }

  // advance_remapped, per kept old episode: appends its entries 1 .. keep_to to spare_episodes_
  // with mapped states, on a path of spare_ built from the mapped keys (entry 1 at the root).
  template <class MapState, class MapKey>
  void copy_remapped(const Episode& ep, std::uint32_t keep_to, MapState& map_state,
                     MapKey& map_key) {
    NodeId node = 0;
    const std::size_t e = spare_episodes_.begin_episode(map_state(episodes_.entry(ep, 1).state), 0);
    for (std::uint32_t i = 2; i <= keep_to; ++i) {
      const auto& before = episodes_.entry(ep, i - 1);
      auto& last = spare_episodes_.entry(spare_episodes_.episode(e), i - 2);
      last.action = before.action;
      last.reward = before.reward;
      const NodeId first = spare_.expand(node);
      node = spare_
                 .find_or_add_child(first + static_cast<NodeId>(before.action),
                                    map_key(tree_.key(episodes_.entry(ep, i).node)))
                 .first;
      spare_episodes_.append(e, map_state(episodes_.entry(ep, i).state), node);
    }
    Episode& copy = spare_episodes_.episode(e);
    copy.end = ep.end;
    copy.leaf_value = ep.leaf_value;
  }

  void replenish(Action a, const Observation& o, const ObservationKey& key) {
    const std::size_t target = static_cast<std::size_t>(config_.particles);
    if constexpr (HasParticleGenerator<M>) {
      (void)key;
      for (int attempt = 0; attempt < config_.replenish_attempts && root_particles_.size() < target;
           ++attempt) {
        std::optional<State> s = model_.generate_particle(a, o, rng_);
        if (s) {
          root_particles_.push_back(std::move(*s));
        }
      }
    } else {
      (void)o;
      if (previous_root_.empty()) {
        return;
      }
      const auto n = static_cast<std::uint32_t>(previous_root_.size());
      for (int attempt = 0; attempt < config_.replenish_attempts && root_particles_.size() < target;
           ++attempt) {
        const State& s = previous_root_[rng_.below(n)];
        if (!legal(s, a)) {
          continue;
        }
        auto step = model_.step(s, a, rng_);
        if (model_.observation_key(step.observation) == key) {
          root_particles_.push_back(std::move(step.next_state));
        }
      }
    }
  }

  std::vector<ActionStatistics> statistics(NodeId node) const {
    std::vector<ActionStatistics> out(static_cast<std::size_t>(num_actions_));
    const NodeId first = tree_.belief(node).first_action;
    for (Action a = 0; a < num_actions_; ++a) {
      ActionStatistics& st = out[static_cast<std::size_t>(a)];
      st.action = a;
      if (first == Tree::kNone) {
        continue;
      }
      const auto& act = tree_.action(first + static_cast<NodeId>(a));
      st.visits = static_cast<int>(act.visits);
      st.q_value = act.visits > 0 ? q_value(first + static_cast<NodeId>(a)) : 0.0;
    }
    return out;
  }

  bool legal_in_every_root_particle(Action a) const {
    for (const State& s : root_particles_) {
      if (!legal(s, a)) {
        return false;
      }
    }
    return true;
  }

  // argmax Q̂ over tried actions legal in every root particle (over all tried actions if there
  // is none); ties -> more visits, then lower id. Action 0 if nothing was tried.
  // argmax Q̂ over tried actions (ties: more visits, then the lower id); -1 if none was tried.
  static Action highest_q(const std::vector<ActionStatistics>& actions) {
    Action best = -1;
    for (const ActionStatistics& st : actions) {
      if (st.visits == 0) {
        continue;
      }
      const ActionStatistics* b = best < 0 ? nullptr : &actions[static_cast<std::size_t>(best)];
      if (b == nullptr || st.q_value > b->q_value ||
          (st.q_value == b->q_value && st.visits > b->visits)) {
        best = st.action;
      }
    }
    return best;
  }

  Action best_action(const std::vector<ActionStatistics>& actions) const {
    std::vector<const ActionStatistics*> order;
    for (const ActionStatistics& st : actions) {
      if (st.visits > 0) {
        order.push_back(&st);
      }
    }
    std::sort(order.begin(), order.end(), [](const ActionStatistics* a, const ActionStatistics* b) {
      if (a->q_value != b->q_value) {
        return a->q_value > b->q_value;
      }
      if (a->visits != b->visits) {
        return a->visits > b->visits;
      }
      return a->action < b->action;
    });
    for (const ActionStatistics* st : order) {
      if (legal_in_every_root_particle(st->action)) {
        return st->action;
      }
    }
    return order.empty() ? 0 : order.front()->action;
  }

  const M& model_;
  SolverConfig config_;
  core::Rng rng_;
  int num_actions_ = 0;
  Tree tree_;
  Tree spare_;  // the other buffer for copy_subtree (keeps its capacity between steps)
  Episodes episodes_;
  Episodes spare_episodes_;  // the other buffer for advance's compaction
  std::vector<State> root_particles_;
  std::vector<State> previous_root_;
  std::vector<Action> untried_;
  std::vector<std::pair<NodeId, NodeId>> copy_queue_;
  std::vector<NodeId> node_map_;
  std::vector<char> affected_;  // advance_remapped: per kept episode, re-simulate it
  ObservationMatch last_match_;
};

}  // namespace crossplan::pomdp
