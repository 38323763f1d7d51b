#pragma once
// The bounds of one numeric setting ("model.tau_s", "planner.episodes", "run.stuck_s", ...), as
// each config section's bounds table lists them (model::setting_bounds(),
// sim::planner_setting_bounds(), sim::run_setting_bounds()): a value is accepted iff it parses
// (integer settings: a whole number) and min <= value <= max. Lists (model.actions_mps2) bound
// each element.

#include <string>

namespace crossplan::core {

struct SettingBounds {
  std::string key;  // with its section, e.g. "model.tau_s"
  double min = 0.0;
  double max = 0.0;
  bool integer = false;
};

}  // namespace crossplan::core
