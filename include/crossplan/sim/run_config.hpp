#pragma once
// Everything a closed-loop run is configured with, from scenario.ini and `--set key=value`:
// planner.* keys (sim::PlannerConfig), model.* keys (model::ModelConfig) and run.sumo_step_s
// (SUMO's step), run.handover_m, run.stuck_s. The model's Δt is always the planner's
// (planner.dt_s), so model.dt_s cannot be set on its own.

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "crossplan/model/model_config.hpp"
#include "crossplan/sim/planner_config.hpp"
#include "crossplan/sim/scenario.hpp"

namespace crossplan::sim {

// SUMO's default step length (s).
inline constexpr double kSumoStepS = 0.1;

struct RunConfig {
  PlannerConfig planner;
  model::ModelConfig model;
  double sumo_step_s = kSumoStepS;  // run.sumo_step_s, in (0, 1]; planner.dt_s is a multiple
  // run.handover_m (> 0): SUMO's driver drives the ego until it is this close (along its route)
  // to the area's entry; unset ("auto"): the area's tracking range (sim::tracking_range_m).
  std::optional<double> handover_m;
  double stuck_s = 60.0;  // run.stuck_s (> 0): outcome ego_stuck after standing this long
  // Whether model.ego_length_m / model.ego_width_m were set (scenario.ini or --set). A run plans
  // for the ego's size in SUMO; a size set here must agree with it (sim::run_episode).
  bool ego_length_given = false;
  bool ego_width_given = false;
};

// Sets one "planner.<key>", "model.<key>" or "run.sumo_step_s". Throws core::Error naming the
// key (unknown section or key, malformed or impossible value); config is then unchanged. Whether
// planner.dt_s is a multiple of the SUMO step is checked by validate() (either may come first).
void apply_setting(RunConfig& config, const std::string& key, const std::string& value);

// The bounds table of the run.* keys; with model::setting_bounds() and planner_setting_bounds()
// it covers every numeric key apply_setting takes.
std::vector<core::SettingBounds> run_setting_bounds();

// Checks both parts; throws core::Error naming the key at fault.
void validate(const RunConfig& config);

// The defaults, then the scenario's [planner]/[model] keys, then the overrides in order (later
// wins); validated. Errors name the source: the scenario.ini file, or "--set <key>=<value>".
RunConfig make_run_config(const ScenarioSpec& spec,
                          const std::vector<std::pair<std::string, std::string>>& overrides);

// The effective configuration as ("section.key", text): [scenario], [run] (seed, sumo_step_s),
// [planner] (with the solver seed actually used), [model] (with model.dt_s = planner.dt_s).
std::vector<std::pair<std::string, std::string>> effective_settings(const ScenarioSpec& spec,
                                                                    const RunConfig& config,
                                                                    std::uint64_t seed);

// The solver's seed: planner.seed if set, else derived from the run's seed.
std::uint64_t solver_seed(const PlannerConfig& planner, std::uint64_t run_seed);

}  // namespace crossplan::sim
