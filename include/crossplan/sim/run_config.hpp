#pragma once
// Everything a closed-loop run is configured with, from scenario.ini and `--set key=value`:
// planner.* keys (sim::PlannerConfig) and model.* keys (model::ModelConfig). The model's Δt is
// always the planner's (planner.dt_s), so model.dt_s cannot be set on its own.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "crossplan/model/model_config.hpp"
#include "crossplan/sim/planner_config.hpp"
#include "crossplan/sim/scenario.hpp"

namespace crossplan::sim {

// SUMO's step length in every run (s); planner.dt_s must be a multiple of it.
inline constexpr double kSumoStepS = 0.1;

struct RunConfig {
  PlannerConfig planner;
  model::ModelConfig model;
};

// Sets one "planner.<key>" or "model.<key>". Throws core::Error naming the key (unknown section
// or key, malformed or impossible value); config is then unchanged.
void apply_setting(RunConfig& config, const std::string& key, const std::string& value);

// Checks both parts; throws core::Error naming the key at fault.
void validate(const RunConfig& config);

// The defaults, then the scenario's [planner]/[model] keys, then the overrides in order (later
// wins); validated. Errors name the source: the scenario.ini file, or "--set <key>=<value>".
RunConfig make_run_config(const ScenarioSpec& spec,
                          const std::vector<std::pair<std::string, std::string>>& overrides);

// The effective configuration as ("section.key", text): [scenario], [run] (seed, SUMO step),
// [planner] (with the solver seed actually used), [model] (with model.dt_s = planner.dt_s).
std::vector<std::pair<std::string, std::string>> effective_settings(const ScenarioSpec& spec,
                                                                    const RunConfig& config,
                                                                    std::uint64_t seed);

// The solver's seed: planner.seed if set, else derived from the run's seed.
std::uint64_t solver_seed(const PlannerConfig& planner, std::uint64_t run_seed);

}  // namespace crossplan::sim
