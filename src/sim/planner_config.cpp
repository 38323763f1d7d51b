#include "crossplan/sim/planner_config.hpp"

#include <cmath>

#include "crossplan/core/error.hpp"
#include "crossplan/core/text.hpp"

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

std::string to_string(PlannerKind kind) {
  return kind == PlannerKind::kAbt ? "abt" : "constant";
}

void apply_planner_setting(PlannerConfig& target, const std::string& key,
                           const std::string& value) {
  const std::string what = name_of(key);
  PlannerConfig config = target;  // the target changes only when the new value is valid
  if (key == "dt_s") {
    config.dt_s = parse_double(value, what);
  } else if (key == "horizon") {
    config.horizon = parse_int(value, what, 1, kMaxHorizon);
  } else if (key == "episodes") {
    config.episodes = parse_int(value, what, 1, kMaxEpisodes);
  } else if (key == "particles") {
    config.particles = parse_int(value, what, 1, kMaxParticles);
  } else if (key == "ucb_c") {
    config.ucb_c = parse_double(value, what);
  } else if (key == "discount") {
    config.discount = parse_double(value, what);
  } else if (key == "seed") {
    config.seed = parse_uint64(value, what);
  } else if (key == "deadline_ms") {
    config.deadline_ms = parse_double(value, what);
  } else if (key == "kind") {
    const std::string kind = trim(value);
    if (kind == "abt") {
      config.kind = PlannerKind::kAbt;
    } else if (kind == "constant") {
      config.kind = PlannerKind::kConstant;
    } else {
      throw core::Error(what + ": '" + value + "' is not a planner kind (abt | constant)");
    }
  } else {
    throw core::Error("unknown setting '" + what +
                      "' (planner keys: dt_s, horizon, episodes, particles, ucb_c, discount, "
                      "seed, kind, deadline_ms)");
  }
  validate(config, 0.0);
  target = config;
}

void validate(const PlannerConfig& config, double sumo_step_s) {
  // The bounds: what is physically meaningful (Δt) or fits in memory and time (counts).
  core::check_range(config.dt_s, "planner.dt_s", kMinDtS, kMaxDtS);
  if (sumo_step_s > 0.0) {
    const double ratio = config.dt_s / sumo_step_s;
    require(std::abs(ratio - std::round(ratio)) < 1e-6 && std::round(ratio) >= 1.0, "dt_s",
            format_double(config.dt_s) + " s is not a multiple of the SUMO step " +
                format_double(sumo_step_s) + " s (run.sumo_step_s)");
  }
  core::check_range(config.horizon, "planner.horizon", 1, kMaxHorizon);
  core::check_range(config.episodes, "planner.episodes", 1, kMaxEpisodes);
  core::check_range(config.particles, "planner.particles", 1, kMaxParticles);
  core::check_range(config.ucb_c, "planner.ucb_c", 0.0, kMaxUcbC);
  require(config.discount > 0.0 && config.discount <= 1.0, "discount",
          "must be in (0, 1], got " + format_double(config.discount));
  core::check_range(config.deadline_ms, "planner.deadline_ms", 0.0, kMaxDeadlineMs);
}

std::vector<std::pair<std::string, std::string>> settings_of(const PlannerConfig& config) {
  std::vector<std::pair<std::string, std::string>> out = {
      {"planner.kind", to_string(config.kind)},
      {"planner.dt_s", format_double(config.dt_s)},
      {"planner.horizon", std::to_string(config.horizon)},
      {"planner.episodes", std::to_string(config.episodes)},
      {"planner.particles", std::to_string(config.particles)},
      {"planner.ucb_c", format_double(config.ucb_c)},
      {"planner.discount", format_double(config.discount)},
      {"planner.deadline_ms", format_double(config.deadline_ms)},
  };
  if (config.seed) {
    out.emplace_back("planner.seed", std::to_string(*config.seed));
  }
  return out;
}

}  // namespace crossplan::sim
