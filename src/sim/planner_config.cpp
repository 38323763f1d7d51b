#include "crossplan/sim/planner_config.hpp"

#include <cmath>

#include "crossplan/core/error.hpp"
#include "crossplan/core/setting_bounds.hpp"
#include "crossplan/core/text.hpp"
#include "crossplan/sim/policy.hpp"

namespace crossplan::sim {

using core::format_double;
using core::parse_double;
using core::parse_int;
using core::parse_uint64;
using core::trim;

namespace {

std::string name_of(const std::string& key) {
  return "planner." + key;
}

void require(bool ok, const std::string& key, const std::string& what) {
  if (!ok) {
    throw core::Error(name_of(key) + ": " + what);
  }
}

}  // namespace

std::string to_string(TreeReuse reuse) {
  return reuse == TreeReuse::kRevise ? "revise" : "rebuild";
}

namespace {

// The bounds table of the numeric planner.* keys (what is physically meaningful, or fits in
// memory and time); a row cannot be written without its bounds.
using DoubleKey = core::BoundedKey<PlannerConfig, double>;
using IntKey = core::BoundedKey<PlannerConfig, int>;

constexpr DoubleKey kDoubleKeys[] = {
    {"dt_s", &PlannerConfig::dt_s, kMinDtS, kMaxDtS},
    {"ucb_c", &PlannerConfig::ucb_c, 0.0, kMaxUcbC},
    {"discount", &PlannerConfig::discount, kMinDiscount, 1.0},
    {"deadline_ms", &PlannerConfig::deadline_ms, 0.0, kMaxDeadlineMs},
    {"critical_gap_s", &PlannerConfig::critical_gap_s, 0.0, kMaxCriticalGapS},
    {"shield_margin_s", &PlannerConfig::shield_margin_s, 0.0, kMaxShieldMarginS},
    {"match_cells", &PlannerConfig::match_cells, 0.0, kMaxMatchCells},
};
constexpr IntKey kIntKeys[] = {
    {"horizon", &PlannerConfig::horizon, 1, kMaxHorizon},
    {"episodes", &PlannerConfig::episodes, 1, kMaxEpisodes},
    {"particles", &PlannerConfig::particles, 1, kMaxParticles},
    {"shield", &PlannerConfig::shield, 0, 1},
};

// Sets `key` if it is in the bounds table (true); false for any other key.
bool apply_numeric(PlannerConfig& config, const std::string& key, const std::string& value) {
  for (const auto& k : kDoubleKeys) {
    if (key == k.name) {
      config.*k.field = parse_double(value, name_of(key), k.min, k.max);
      return true;
    }
  }
  for (const auto& k : kIntKeys) {
    if (key == k.name) {
      config.*k.field = parse_int(value, name_of(key), k.min, k.max);
      return true;
    }
  }
  return false;
}

}  // namespace

void apply_planner_setting(PlannerConfig& target, const std::string& key,
                           const std::string& value) {
  const std::string what = name_of(key);
  PlannerConfig config = target;  // the target changes only when the new value is valid
  if (apply_numeric(config, key, value)) {
    // a key of the bounds table
  } else if (key == "seed") {
    config.seed = parse_uint64(value, what);
  } else if (key == "kind") {
    config.kind = trim(value);
  } else if (key == "backup") {
    const std::optional<pomdp::ValueBackup> backup = pomdp::parse_value_backup(trim(value));
    if (!backup) {
      throw core::Error(what + ": '" + value + "' is not a value backup (mean | max)");
    }
    config.backup = *backup;
  } else if (key == "reuse") {
    const std::string reuse = trim(value);
    if (reuse == "revise") {
      config.reuse = TreeReuse::kRevise;
    } else if (reuse == "rebuild") {
      config.reuse = TreeReuse::kRebuild;
    } else {
      throw core::Error(what + ": '" + value + "' is not a tree reuse (revise | rebuild)");
    }
  } else {
    throw core::Error(
        "unknown setting '" + what +
        "' (planner keys: dt_s, horizon, episodes, particles, ucb_c, discount, "
        "seed, kind, deadline_ms, backup, reuse, match_cells, critical_gap_s, shield, "
        "shield_margin_s)");
  }
  validate(config, 0.0);
  target = config;
}

void validate(const PlannerConfig& config, double sumo_step_s) {
  check_policy_kind(config.kind);
  for (const auto& k : kDoubleKeys) {
    core::check_range(config.*k.field, name_of(k.name), k.min, k.max);
  }
  for (const auto& k : kIntKeys) {
    core::check_range(config.*k.field, name_of(k.name), k.min, k.max);
  }
  if (sumo_step_s > 0.0) {
    const double ratio = config.dt_s / sumo_step_s;
    require(std::abs(ratio - std::round(ratio)) < 1e-6 && std::round(ratio) >= 1.0, "dt_s",
            format_double(config.dt_s) + " s is not a multiple of the SUMO step " +
                format_double(sumo_step_s) + " s (run.sumo_step_s)");
  }
}

std::vector<core::SettingBounds> planner_setting_bounds() {
  std::vector<core::SettingBounds> out;
  for (const auto& k : kDoubleKeys) {
    out.push_back({name_of(k.name), k.min, k.max, false});
  }
  for (const auto& k : kIntKeys) {
    out.push_back({name_of(k.name), static_cast<double>(k.min), static_cast<double>(k.max), true});
  }
  out.push_back({"planner.seed", 0.0, 18446744073709551615.0, true});
  return out;
}

std::vector<std::pair<std::string, std::string>> settings_of(const PlannerConfig& config) {
  std::vector<std::pair<std::string, std::string>> out = {
      {"planner.kind", config.kind},
      {"planner.dt_s", format_double(config.dt_s)},
      {"planner.horizon", std::to_string(config.horizon)},
      {"planner.episodes", std::to_string(config.episodes)},
      {"planner.particles", std::to_string(config.particles)},
      {"planner.ucb_c", format_double(config.ucb_c)},
      {"planner.discount", format_double(config.discount)},
      {"planner.deadline_ms", format_double(config.deadline_ms)},
      {"planner.critical_gap_s", format_double(config.critical_gap_s)},
      {"planner.backup", pomdp::to_string(config.backup)},
      {"planner.reuse", to_string(config.reuse)},
      {"planner.match_cells", format_double(config.match_cells)},
      {"planner.shield", std::to_string(config.shield)},
      {"planner.shield_margin_s", format_double(config.shield_margin_s)},
  };
  if (config.seed) {
    out.emplace_back("planner.seed", std::to_string(*config.seed));
  }
  return out;
}

}  // namespace crossplan::sim
