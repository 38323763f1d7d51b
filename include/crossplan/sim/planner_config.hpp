#pragma once
// The planner's settings (`planner.*` keys of scenario.ini and `--set`), paper Table 1 defaults.
// Plain data; parsing from text and validation live beside it so that every front end (command
// line, scenario file, tests) reports bad values the same way.

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "crossplan/core/setting_bounds.hpp"
#include "crossplan/pomdp/solver_config.hpp"

namespace crossplan::sim {

// What happens to the ABT tree when the tracked set changes (sim/tree_reuse.hpp).
enum class TreeReuse {
  kRevise,   // ABT's revision across the change (the default)
  kRebuild,  // a new tree
};

// Bounds of the planner.* settings (validate()); the bench commands use the same ones.
inline constexpr double kMinDtS = 0.001;             // SUMO's time resolution
inline constexpr double kMaxDtS = 10.0;              // one decision per 10 s is no control
inline constexpr int kMaxHorizon = 50;               // N
inline constexpr int kMaxEpisodes = 200000;          // 67x Table 1; the tree must fit in memory
inline constexpr int kMaxParticles = 100000;         // 333x Table 1
inline constexpr double kMaxUcbC = 1e9;              // 50000x Table 1
inline constexpr double kMinDiscount = 0.01;         // γ; (0, 1] in the theory
inline constexpr double kMaxDeadlineMs = 3600000.0;  // one hour per decision
inline constexpr double kMaxCriticalGapS = 60.0;     // a gap of a minute is no gap acceptance
inline constexpr double kMaxMatchCells = 4095.0;     // the observation key's grid (12 bits)
inline constexpr double kMaxShieldMarginS = 60.0;    // a margin of a minute is no margin

struct PlannerConfig {
  double dt_s = 0.5;                  // planning period Δt (s); a multiple of the SUMO step
  int horizon = 5;                    // N
  int episodes = 3000;                // n_ep per planning step
  int particles = 300;                // n_par
  double ucb_c = 20000.0;             // c
  double discount = 1.0;              // γ
  std::optional<std::uint64_t> seed;  // solver seed; unset = the run's seed
  // The decision maker (policy.hpp): abt (default), constant, sumo or gap.
  std::string kind = "abt";
  double deadline_ms = 0.0;  // wall-time budget per planning step; 0 = episodes only
  pomdp::ValueBackup backup = pomdp::ValueBackup::kMean;  // Q̂: mean (the paper's) or max
  TreeReuse reuse = TreeReuse::kRevise;
  // Approximate observation matching at the tree step (pomdp::SolverConfig::match_distance): if
  // no child of the applied action has the observation's key, the nearest child at most this many
  // key cells (grid cells, speed bins; IntersectionModel::key_distance) away is kept; 0 = exact.
  // 2 by measurement (README § The ABT solver, docs/results.md § 6).
  double match_cells = 2.0;
  // gap: a priority vehicle closer than this (s at its speed) to the ego's yield zones blocks it
  double critical_gap_s = 4.0;
  // The safety shield (model/shield.hpp, README § The safety shield) between the abt planner and
  // SUMO: 1 on, 0 (default) the paper's pure POMDP action. Opt-in until it no longer costs time
  // to goal (README § The safety shield, the measurements). Baselines are never shielded.
  int shield = 0;
  double shield_margin_s = 1.0;  // the shield's yield rule: time margin around a foe's interval
};

// Sets one key given without its "planner." prefix (e.g. "episodes", "1000"). Throws core::Error
// naming "planner.<key>" for an unknown key or a value that does not parse or is impossible;
// config is then unchanged.
void apply_planner_setting(PlannerConfig& config, const std::string& key, const std::string& value);

// Checks the whole configuration; sumo_step_s is the SUMO step Δt must be a multiple of.
// Throws core::Error naming the key at fault.
void validate(const PlannerConfig& config, double sumo_step_s);

// The effective settings as ("planner.<key>", text) pairs in a fixed order; the seed is written
// only when set. Re-applying them reproduces the configuration.
std::vector<std::pair<std::string, std::string>> settings_of(const PlannerConfig& config);

std::string to_string(TreeReuse reuse);

// The bounds table of the numeric planner.* keys (the one definition apply_planner_setting and
// validate use); planner.seed is any unsigned 64-bit integer.
std::vector<core::SettingBounds> planner_setting_bounds();

}  // namespace crossplan::sim
