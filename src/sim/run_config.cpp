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

// The bounds table of the run.* keys (run.handover_m also takes "auto").
struct RunKey {
  const char* name;
  double min;
  double max;
};
constexpr RunKey kRunKeys[] = {
    {"run.sumo_step_s", 0.001, 1.0},   // SUMO counts milliseconds; > 1 s is no simulation
    {"run.handover_m", 1.0, 10000.0},  // along the ego's route
    {"run.stuck_s", 0.1, kMaxEndS},
};

const RunKey* find_run_key(const std::string& key) {
  for (const RunKey& k : kRunKeys) {
    if (key == k.name) {
      return &k;
    }
  }
  return nullptr;
}

}  // namespace

std::vector<core::SettingBounds> run_setting_bounds() {
  std::vector<core::SettingBounds> out;
  for (const RunKey& k : kRunKeys) {
    out.push_back({k.name, k.min, k.max, false});
  }
  return out;
}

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
    config.ego_length_given |= key == "model.ego_length_m";
    config.ego_width_given |= key == "model.ego_width_m";
  } else if (key == "run.handover_m" && trim(value) == "auto") {
    config.handover_m.reset();
  } else if (const RunKey* run_key = find_run_key(key)) {
    const double v = parse_double(value, key, run_key->min, run_key->max);
    if (key == "run.sumo_step_s") {
      config.sumo_step_s = v;
    } else if (key == "run.stuck_s") {
      config.stuck_s = v;
    } else {
      config.handover_m = v;
    }
  } else {
    throw core::Error("unknown setting '" + key +
                      "' (settings are planner.<key>, model.<key> or run.<key> (sumo_step_s, "
                      "handover_m, stuck_s); see "
                      "config.ini of a run)");
  }
  target = config;
}

void validate(const RunConfig& config) {
  const auto check = [](const char* key, double value) {
    const RunKey* k = find_run_key(key);
    core::check_range(value, key, k->min, k->max);
  };
  check("run.sumo_step_s", config.sumo_step_s);
  check("run.stuck_s", config.stuck_s);
  if (config.handover_m) {
    check("run.handover_m", *config.handover_m);
  }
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
