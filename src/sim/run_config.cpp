#include "crossplan/sim/run_config.hpp"

#include "crossplan/core/error.hpp"
#include "crossplan/core/text.hpp"

namespace crossplan::sim {

using core::format_double;
using core::parse_double;
using core::trim;

namespace {

void validate_model(const model::ModelConfig& model, const PlannerConfig& planner) {
  model::ModelConfig copy = model;
  copy.dt_s = planner.dt_s;
  model::validate(copy);
}

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (size_t i = 0; i < items.size(); ++i) {
    out += (i ? "," : "") + items[i];
  }
  return out;
}

}  // namespace

void apply_setting(RunConfig& target, const std::string& raw_key, const std::string& value) {
  const std::string key = trim(raw_key);
  RunConfig config = target;
  if (key.rfind("planner.", 0) == 0) {
    apply_planner_setting(config.planner, key.substr(8), value);
    config.model.dt_s = config.planner.dt_s;
  } else if (key.rfind("model.", 0) == 0) {
    if (key == "model.dt_s") {
      throw core::Error("model.dt_s cannot be set: the model's period is planner.dt_s");
    }
    model::apply_setting(config.model, key.substr(6), trim(value));
    validate_model(config.model, config.planner);
  } else if (key == "run.sumo_step_s") {
    config.sumo_step_s = parse_double(value, key);
    if (!(config.sumo_step_s > 0.0 && config.sumo_step_s <= 1.0)) {
      throw core::Error(key + ": must be in (0, 1] s, got " + trim(value));
    }
  } else if (key == "run.handover_m" && trim(value) == "auto") {
    config.handover_m.reset();
  } else if (key == "run.handover_m" || key == "run.stuck_s") {
    const double v = parse_double(value, key);
    if (!(v > 0.0)) {
      throw core::Error(key + ": must be > 0, got " + trim(value));
    }
    (key == "run.stuck_s" ? config.stuck_s : config.handover_m.emplace()) = v;
  } else {
    throw core::Error("unknown setting '" + key +
                      "' (settings are planner.<key>, model.<key> or run.<key> (sumo_step_s, "
                      "handover_m, stuck_s); see "
                      "config.ini of a run)");
  }
  target = config;
}

void validate(const RunConfig& config) {
  validate(config.planner, config.sumo_step_s);
  validate_model(config.model, config.planner);
}

RunConfig make_run_config(const ScenarioSpec& spec,
                          const std::vector<std::pair<std::string, std::string>>& overrides) {
  RunConfig config;
  config.model.dt_s = config.planner.dt_s;
  for (const auto& [key, value] : spec.settings) {
    try {
      apply_setting(config, key, value);
    } catch (const core::Error& e) {
      throw core::Error(spec.ini_file.string() + ": " + e.what());
    }
  }
  for (const auto& [key, value] : overrides) {
    try {
      apply_setting(config, key, value);
    } catch (const core::Error& e) {
      throw core::Error("--set " + key + "=" + value + ": " + e.what());
    }
  }
  validate(config);
  return config;
}

std::uint64_t solver_seed(const PlannerConfig& planner, std::uint64_t run_seed) {
  if (planner.seed) {
    return *planner.seed;
  }
  // A stream apart from SUMO's and the measurement noise's (which use run_seed directly).
  return run_seed * 0x9e3779b97f4a7c15ULL + 0x5eedULL;
}

std::vector<std::pair<std::string, std::string>> effective_settings(const ScenarioSpec& spec,
                                                                    const RunConfig& config,
                                                                    std::uint64_t seed) {
  std::vector<std::pair<std::string, std::string>> out = {
      {"scenario.name", spec.name},
      {"scenario.dir", spec.dir.string()},
      {"scenario.sumocfg", spec.sumocfg.string()},
      {"scenario.ego", spec.ego},
      {"scenario.junctions", join(spec.junctions)},
      {"scenario.ego_speed_mps", format_double(spec.ego_speed_mps)},
      {"scenario.end_s", format_double(spec.end_s)},
      {"scenario.traffic", to_string(spec.traffic)},
      {"run.seed", std::to_string(seed)},
      {"run.sumo_step_s", format_double(config.sumo_step_s)},
      {"run.handover_m", config.handover_m ? format_double(*config.handover_m) : "auto"},
      {"run.stuck_s", format_double(config.stuck_s)},
  };
  PlannerConfig planner = config.planner;
  planner.seed = solver_seed(config.planner, seed);
  for (auto& item : settings_of(planner)) {
    out.push_back(std::move(item));
  }
  model::ModelConfig model = config.model;
  model.dt_s = config.planner.dt_s;
  for (auto& item : model::settings_of(model)) {
    if (item.first != "model.dt_s") {
      out.push_back(std::move(item));
    }
  }
  return out;
}

}  // namespace crossplan::sim
