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

// One row of a section's bounds table: the key (without its section), the config field it sets
// and its inclusive range. A row cannot be written without bounds (no shorter constructor).
template <typename Config, typename T>
struct BoundedKey {
  constexpr BoundedKey(const char* key, T Config::*member, T lo, T hi)
      : name(key), field(member), min(lo), max(hi) {}
  const char* name;
  T Config::*field;
  T min;
  T max;
};

}  // namespace crossplan::core
