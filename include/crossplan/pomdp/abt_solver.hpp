#pragma once
// AbtSolver<M>: the Adaptive Belief Tree online POMDP solver (Kurniawati & Yadav 2016; DESIGN.md
// § ABT; paper § Adaptive Belief Tree), generic over a Model (model.hpp).
//
// plan() runs one step's budget of episodes from the root belief. An episode starts from a
// uniformly drawn root particle; at each belief node it takes an untried legal action (uniformly
// among them) if any, else the legal action maximising Q̂ + c sqrt(log Σ|H| / |H|); it steps the
// model, follows (or creates) the child for the observation key and adds the new state to that
// child's particles. It ends at a terminal state (value 0), at depth N (leaf value from the
// model's heuristic, else 0) or, in kNodeExpansion mode, at the first node it created (heuristic
// there). The discounted return is backed up into every (b, a) on the way.
//
// advance() makes the child of (action, observation key) the root and discards the rest of the
// tree (tree reuse; statistics of the kept subtree are unchanged). If the new root holds fewer
// than n_par particles, it is replenished with at most replenish_attempts attempts: through the
// model's generate_particle if it has one, else by rejection (draw from the previous root's
// particles, step with the action, keep the states whose observation key matches).
//
// Deterministic: the same model, config (seed) and call sequence give the same results (the
// deadline budget aside, which depends on the clock). Not thread-safe; one solver per thread.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "crossplan/core/error.hpp"
#include "crossplan/core/rng.hpp"
#include "crossplan/pomdp/belief_tree.hpp"
#include "crossplan/pomdp/model.hpp"
#include "crossplan/pomdp/plan_result.hpp"
#include "crossplan/pomdp/solver_config.hpp"

namespace crossplan::pomdp {

template <Model M>
class AbtSolver {
  using Tree = BeliefTree<typename M::State, typename M::ObservationKey>;
  using NodeId = typename Tree::Id;

 public:
  using State = typename M::State;
  using Observation = typename M::Observation;
  using ObservationKey = typename M::ObservationKey;

  // `model` is referenced, not copied: it must outlive the solver. Throws core::Error on a bad
  // config or a model without actions. Starts with reset().
  AbtSolver(const M& model, SolverConfig config)
      : model_(model), config_(checked(config)), rng_(config.seed) {
    num_actions_ = model_.num_actions();
    if (num_actions_ < 1) {
      throw core::Error("AbtSolver: the model has num_actions() = " + std::to_string(num_actions_) +
                        ", needs >= 1");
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
    tree_.clear(num_actions_);
    root_particles_ = std::move(particles);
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
  // is discarded, and the root belief is replenished up to n_par particles if needed.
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

  // Replaces the root belief (e.g. by a particle filter's posterior); the tree is kept.
  void set_root_particles(std::vector<State> particles) { root_particles_ = std::move(particles); }

  const std::vector<State>& root_particles() const { return root_particles_; }
  const SolverConfig& config() const { return config_; }
  std::size_t tree_size() const { return tree_.size(); }

  // Q̂ and visits of every root action, in id order.
  std::vector<ActionStatistics> root_statistics() const { return statistics(0); }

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

  struct PathStep {
    NodeId node;
    NodeId action;
    double reward;
  };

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

  // Makes the child of (root, a, key) the root (a fresh tree if there is none); with
  // `take_particles`, its states are appended to root_particles_.
  void descend(Action a, const ObservationKey& key, bool take_particles) {
    const NodeId first = tree_.belief(0).first_action;
    const NodeId child =
        first == Tree::kNone ? Tree::kNone : tree_.find_child(first + static_cast<NodeId>(a), key);
    if (child == Tree::kNone) {
      tree_.clear(num_actions_);
      return;
    }
    tree_.copy_subtree(child, spare_, copy_queue_);
    std::swap(tree_, spare_);
    if (take_particles) {
      tree_.for_each_particle(0, [&](const State& s) { root_particles_.push_back(s); });
    }
    tree_.clear_particles(0);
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
      const double score = act.return_sum / n + config_.ucb_c * std::sqrt(log_total / n);
      if (best < 0 || score > best_score) {
        best = a;
        best_score = score;
      }
    }
    return best;
  }

  void run_episode() {
    State state = root_particles_[rng_.below(static_cast<std::uint32_t>(root_particles_.size()))];
    NodeId node = 0;
    path_.clear();
    bool terminal = false;
    for (int depth = 0; depth < config_.horizon; ++depth) {
      const NodeId first = tree_.expand(node);
      const Action a = select_action(node, first, state);
      auto step = model_.step(state, a, rng_);
      const NodeId action_id = first + static_cast<NodeId>(a);
      path_.push_back(PathStep{node, action_id, step.reward});
      const auto [child, created] =
          tree_.find_or_add_child(action_id, model_.observation_key(step.observation));
      if (config_.max_node_particles == 0 ||
          tree_.belief(child).particle_count <
              static_cast<std::uint32_t>(config_.max_node_particles)) {
        tree_.add_particle(child, step.next_state);
      }
      state = std::move(step.next_state);
      node = child;
      if (step.terminal) {
        terminal = true;
        break;
      }
      if (created && config_.mode == EpisodeMode::kNodeExpansion) {
        break;
      }
    }
    double value = terminal ? 0.0 : leaf_value(state);
    for (std::size_t i = path_.size(); i-- > 0;) {
      value = path_[i].reward + config_.discount * value;
      auto& act = tree_.action(path_[i].action);
      act.return_sum += value;
      ++act.visits;
      ++tree_.belief(path_[i].node).visits;
    }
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
      st.q_value = act.visits > 0 ? act.return_sum / static_cast<double>(act.visits) : 0.0;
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
  std::vector<State> root_particles_;
  std::vector<State> previous_root_;
  std::vector<PathStep> path_;
  std::vector<Action> untried_;
  std::vector<std::pair<NodeId, NodeId>> copy_queue_;
};

}  // namespace crossplan::pomdp
