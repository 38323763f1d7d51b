#pragma once
// Parameters of AbtSolver (DESIGN.md § ABT; paper Table 1 for the defaults) and their validation.

#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "crossplan/core/error.hpp"

namespace crossplan::pomdp {

// How far one episode descends.
enum class EpisodeMode {
  kFullDepth,      // to depth N (horizon) or a terminal state, as in the paper
  kNodeExpansion,  // stop at the first belief node the episode creates (long horizons)
};

// How an action node's value Q(b, a) is estimated from its episodes (TAPIR's `estimator`).
enum class ValueBackup {
  kMean,  // the mean of the episodes' discounted returns through (b, a): the paper's Q̂
  kMax,   // mean immediate reward + γ × (mean over the episodes of the value after the step),
          // where an episode that goes on at the child b' counts V(b') = max over b''s tried
          // actions of Q(b', ·), and one that ends there its leaf value (TAPIR's max())
};

struct SolverConfig {
  int episodes_per_step = 3000;    // n_ep per plan() call; 0 = no episode budget
  double deadline_ms = 0.0;        // wall-clock budget per plan() call; 0 = none
  int horizon = 5;                 // N: maximum episode depth, relative to the root
  double ucb_c = 20000.0;          // c in Q̂ + c sqrt(log Σ|H| / |H|)
  double discount = 1.0;           // γ in (0, 1]
  int particles = 300;             // n_par: root belief size kept by replenishment
  int replenish_attempts = 10000;  // bound on generation attempts per advance() (never a hang)
  // States kept per non-root belief node (the first ones to arrive: an unbiased sample of the
  // node's belief); 0 = keep all. Bounds memory and the copy on advance().
  int max_node_particles = 0;
  // Approximate observation matching at advance() (TAPIR's nearest observation within a
  // threshold): if no child of (root, a) has the observation's key, the child whose key is
  // nearest by the model's key_distance (model.hpp), if at most this far, becomes the root; 0 =
  // exact matching only. Needs a model with key_distance when > 0.
  double match_distance = 0.0;
  EpisodeMode mode = EpisodeMode::kFullDepth;
  ValueBackup backup = ValueBackup::kMean;
  std::uint64_t seed = 0;  // the solver's own Rng stream
};

inline const char* to_string(EpisodeMode mode) {
  return mode == EpisodeMode::kFullDepth ? "full-depth" : "node-expansion";
}

inline const char* to_string(ValueBackup backup) {
  return backup == ValueBackup::kMean ? "mean" : "max";
}

// "mean" | "max" (to_string's names); nullopt for anything else.
inline std::optional<ValueBackup> parse_value_backup(std::string_view text) {
  if (text == "mean") {
    return ValueBackup::kMean;
  }
  if (text == "max") {
    return ValueBackup::kMax;
  }
  return std::nullopt;
}

// Throws core::Error naming the first bad field ("SolverConfig.horizon = 0: ...").
inline void validate(const SolverConfig& config) {
  const auto bad = [](const std::string& field, const std::string& value, const char* why) {
    throw core::Error("SolverConfig." + field + " = " + value + ": " + why);
  };
  if (config.episodes_per_step < 0) {
    bad("episodes_per_step", std::to_string(config.episodes_per_step), "must be >= 0");
  }
  if (!std::isfinite(config.deadline_ms) || config.deadline_ms < 0.0) {
    bad("deadline_ms", std::to_string(config.deadline_ms), "must be finite and >= 0");
  }
  if (config.episodes_per_step == 0 && config.deadline_ms == 0.0) {
    bad("episodes_per_step", "0",
        "no budget: set episodes_per_step > 0 or deadline_ms > 0 (or both)");
  }
  if (config.horizon < 1) {
    bad("horizon", std::to_string(config.horizon), "must be >= 1");
  }
  if (!std::isfinite(config.ucb_c) || config.ucb_c < 0.0) {
    bad("ucb_c", std::to_string(config.ucb_c), "must be finite and >= 0");
  }
  if (!(config.discount > 0.0 && config.discount <= 1.0)) {
    bad("discount", std::to_string(config.discount), "must be in (0, 1]");
  }
  if (config.particles < 1) {
    bad("particles", std::to_string(config.particles), "must be >= 1");
  }
  if (config.replenish_attempts < 0) {
    bad("replenish_attempts", std::to_string(config.replenish_attempts), "must be >= 0");
  }
  if (config.max_node_particles < 0) {
    bad("max_node_particles", std::to_string(config.max_node_particles), "must be >= 0");
  }
  if (!std::isfinite(config.match_distance) || config.match_distance < 0.0) {
    bad("match_distance", std::to_string(config.match_distance), "must be finite and >= 0");
  }
  if (config.mode != EpisodeMode::kFullDepth && config.mode != EpisodeMode::kNodeExpansion) {
    bad("mode", std::to_string(static_cast<int>(config.mode)), "unknown episode mode");
  }
  if (config.backup != ValueBackup::kMean && config.backup != ValueBackup::kMax) {
    bad("backup", std::to_string(static_cast<int>(config.backup)), "unknown value backup");
  }
}

}  // namespace crossplan::pomdp
