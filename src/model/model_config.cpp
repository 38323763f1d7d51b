// ModelConfig text I/O and validation.
#include "crossplan/model/model_config.hpp"

#include <cmath>
#include <cstdio>
#include <functional>
#include <string>

#include "crossplan/core/error.hpp"
#include "crossplan/core/setting_bounds.hpp"
#include "crossplan/core/text.hpp"

namespace crossplan::model {
namespace {

std::string key_name(std::string_view key) {
  std::string name = "model.";
  name.append(key);
  return name;
}

using core::format_double;

// The bounds table: one row per numeric key, its field and the physically meaningful range
// (inclusive); core::BoundedKey cannot be written without its bounds.
using DoubleKey = core::BoundedKey<ModelConfig, double>;
using IntKey = core::BoundedKey<ModelConfig, int>;

constexpr double kMaxAccelMps2 = 12.0;  // beyond what tyres transmit (about 1.2 g)
constexpr double kMaxSpeedMps = 70.0;   // 252 km/h
constexpr double kMaxVarianceM2 = 100.0;
constexpr double kMaxWeight = 1e6;           // reward weights: keeps every return finite
constexpr double kMaxVehicleLengthM = 20.0;  // SUMO's longest road vClass is a 16.5 m trailer
constexpr double kMaxVehicleWidthM = 4.0;

constexpr DoubleKey kDoubleKeys[] = {
    {"dt_s", &ModelConfig::dt_s, 0.001, 10.0},  // set from planner.dt_s (same bounds)
    {"q_position_m2", &ModelConfig::q_position_m2, 0.0, kMaxVarianceM2},
    {"q_speed_m2ps2", &ModelConfig::q_speed_m2ps2, 0.0, kMaxVarianceM2},
    {"r_position_m2", &ModelConfig::r_position_m2, 0.0, kMaxVarianceM2},
    {"r_velocity_m2ps2", &ModelConfig::r_velocity_m2ps2, 0.0, kMaxVarianceM2},
    {"r_heading", &ModelConfig::r_heading, 0.0, 4.0},  // a unit vector's component varies by <= 2
    {"sigma_omega_mps2", &ModelConfig::sigma_omega_mps2, 0.0, kMaxAccelMps2},
    {"tau_s", &ModelConfig::tau_s, 0.05, 10.0},
    {"delta", &ModelConfig::delta, 0.5, 20.0},
    {"d_min_m", &ModelConfig::d_min_m, 0.0, 50.0},
    {"others_a_max_mps2", &ModelConfig::others_a_max_mps2, 0.1, kMaxAccelMps2},
    {"others_a_min_mps2", &ModelConfig::others_a_min_mps2, -kMaxAccelMps2, -0.1},
    {"others_emergency_decel_mps2", &ModelConfig::others_emergency_decel_mps2, 0.1, 15.0},
    {"priority_margin_m", &ModelConfig::priority_margin_m, 0.0, 100.0},
    {"leader_min_gap_m", &ModelConfig::leader_min_gap_m, 0.0, 50.0},
    {"commit_min_speed_mps", &ModelConfig::commit_min_speed_mps, 0.0, kMaxSpeedMps},
    {"commit_stop_margin_m", &ModelConfig::commit_stop_margin_m, 0.0, 20.0},
    {"commit_gap_s", &ModelConfig::commit_gap_s, 0.0, 60.0},
    {"others_yield_gap_s", &ModelConfig::others_yield_gap_s, 0.0, 60.0},
    {"others_desired_speed_mps", &ModelConfig::others_desired_speed_mps, 0.0, kMaxSpeedMps},
    {"others_speed_factor_sd", &ModelConfig::others_speed_factor_sd, 0.0, 0.4},
    {"others_speed_factor_jitter_sd", &ModelConfig::others_speed_factor_jitter_sd, 0.0, 0.4},
    {"r_acc", &ModelConfig::r_acc, 0.0, kMaxWeight},
    {"r_vel", &ModelConfig::r_vel, 0.0, kMaxWeight},
    {"r_crash", &ModelConfig::r_crash, 0.0, 1e9},
    {"r_courtesy", &ModelConfig::r_courtesy, 0.0, kMaxWeight},
    {"courtesy_margin_mps2", &ModelConfig::courtesy_margin_mps2, 0.0, kMaxAccelMps2},
    {"a_lat_max_mps2", &ModelConfig::a_lat_max_mps2, 0.01, kMaxAccelMps2},
    {"curvature_window_m", &ModelConfig::curvature_window_m, 0.0, 100.0},
    {"v_des_accel_mps2", &ModelConfig::v_des_accel_mps2, 0.0, kMaxAccelMps2},
    {"speed_limit_mps", &ModelConfig::speed_limit_mps, 0.0, kMaxSpeedMps},
    {"ego_length_m", &ModelConfig::ego_length_m, 0.5, kMaxVehicleLengthM},
    {"ego_width_m", &ModelConfig::ego_width_m, 0.3, kMaxVehicleWidthM},
    {"default_length_m", &ModelConfig::default_length_m, 0.5, kMaxVehicleLengthM},
    {"default_width_m", &ModelConfig::default_width_m, 0.3, kMaxVehicleWidthM},
    {"others_min_gap_m", &ModelConfig::others_min_gap_m, 0.0, 20.0},
    {"lookahead_accel_mps2", &ModelConfig::lookahead_accel_mps2, -kMaxAccelMps2, kMaxAccelMps2},
    {"key_position_bin_m", &ModelConfig::key_position_bin_m, 0.01, 100.0},
    {"key_speed_bin_mps", &ModelConfig::key_speed_bin_mps, 0.01, kMaxSpeedMps},
    {"max_path_distance_m", &ModelConfig::max_path_distance_m, 0.1, 50.0},
    {"association_max_heading_deg", &ModelConfig::association_max_heading_deg, 0.1, 180.0},
    {"tracking_hysteresis_s", &ModelConfig::tracking_hysteresis_s, 0.0, 60.0},
    {"ess_threshold", &ModelConfig::ess_threshold, 0.0, 1.0},
    {"collapse_mahalanobis2", &ModelConfig::collapse_mahalanobis2, 0.01, 1e6},
    {"filter_ego_unaware_p", &ModelConfig::filter_ego_unaware_p, 0.0, 1.0},
    {"others_unaware_of_ego_p", &ModelConfig::others_unaware_of_ego_p, 0.0, 1.0},
    {"path_floor", &ModelConfig::path_floor, 0.0, 0.1},
    {"init_position_std_m", &ModelConfig::init_position_std_m, 0.0, 10.0},
    {"init_speed_std_mps", &ModelConfig::init_speed_std_mps, 0.0, 10.0},
};

constexpr IntKey kIntKeys[] = {
    {"crash_checks_per_step", &ModelConfig::crash_checks_per_step, 1, 16},
    {"lookahead_steps", &ModelConfig::lookahead_steps, 0, 100},
    {"goal_at_area_exit", &ModelConfig::goal_at_area_exit, 0, 1},
    {"others_v_des_per_lane", &ModelConfig::others_v_des_per_lane, 0, 1},
    {"others_speed_cap", &ModelConfig::others_speed_cap, 0, 1},
    {"others_cap_as_sumo", &ModelConfig::others_cap_as_sumo, 0, 1},
    {"sumo_bodies", &ModelConfig::sumo_bodies, 0, 1},
    {"others_minor_link_approach", &ModelConfig::others_minor_link_approach, 0, 1},
    {"others_follow_krauss", &ModelConfig::others_follow_krauss, 0, 1},
    {"association_by_lane", &ModelConfig::association_by_lane, 0, 1},
    {"track_by_relevance", &ModelConfig::track_by_relevance, 0, 1},
    {"priority_ignores_ego", &ModelConfig::priority_ignores_ego, 0, 1},
    {"priority_occupies_junction", &ModelConfig::priority_occupies_junction, 0, 1},
    {"others_follow_ego_on_junction", &ModelConfig::others_follow_ego_on_junction, 0, 1},
    {"others_wait_beside_merge_lead", &ModelConfig::others_wait_beside_merge_lead, 0, 1},
    {"others_yield_to_approaching", &ModelConfig::others_yield_to_approaching, 0, 1},
    {"others_wait_at_stop_line", &ModelConfig::others_wait_at_stop_line, 0, 1},
    {"leader_safety", &ModelConfig::leader_safety, 0, 1},
    {"commit_to_crossings", &ModelConfig::commit_to_crossings, 0, 1},
    {"commit_to_merges", &ModelConfig::commit_to_merges, 0, 1},
    {"mix_shared_intentions", &ModelConfig::mix_shared_intentions, 0, 1},
    {"tie_path_odds", &ModelConfig::tie_path_odds, 0, 1},
    {"rebuild_keeps_entry", &ModelConfig::rebuild_keeps_entry, 0, 1},
    {"others_tau_from_sumo", &ModelConfig::others_tau_from_sumo, 0, 1},
    {"others_decel_from_sumo", &ModelConfig::others_decel_from_sumo, 0, 1},
};

// model.actions_mps2: 1..kMaxActions accelerations, each within +-kMaxAccelMps2.
constexpr std::size_t kMaxActions = 32;

std::vector<double> parse_list(std::string_view key, std::string_view text) {
  std::vector<double> values;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = text.find(',', start);
    const std::size_t end = comma == std::string_view::npos ? text.size() : comma;
    values.push_back(core::parse_double(text.substr(start, end - start), key_name(key),
                                        -kMaxAccelMps2, kMaxAccelMps2));
    if (comma == std::string_view::npos) {
      break;
    }
    start = comma + 1;
  }
  return values;
}

}  // namespace

void validate(const ModelConfig& c) {
  for (const auto& k : kDoubleKeys) {
    core::check_range(c.*k.field, key_name(k.name), k.min, k.max);
  }
  for (const auto& k : kIntKeys) {
    core::check_range(c.*k.field, key_name(k.name), k.min, k.max);
  }
  if (c.actions_mps2.empty() || c.actions_mps2.size() > kMaxActions) {
    throw core::Error("model.actions_mps2 has " + std::to_string(c.actions_mps2.size()) +
                      " actions: needs 1 to " + std::to_string(kMaxActions) + " accelerations");
  }
  for (double a : c.actions_mps2) {
    core::check_range(a, "model.actions_mps2", -kMaxAccelMps2, kMaxAccelMps2);
  }
}

void apply_setting(ModelConfig& config, std::string_view key, std::string_view value) {
  if (key == "actions_mps2") {
    config.actions_mps2 = parse_list(key, value);
    return;
  }
  for (const auto& k : kDoubleKeys) {
    if (key == k.name) {
      config.*k.field = core::parse_double(value, key_name(key), k.min, k.max);
      return;
    }
  }
  for (const auto& k : kIntKeys) {
    if (key == k.name) {
      config.*k.field = core::parse_int(value, key_name(key), k.min, k.max);
      return;
    }
  }
  throw core::Error("unknown key " + key_name(key));
}

std::vector<core::SettingBounds> setting_bounds() {
  std::vector<core::SettingBounds> out;
  out.push_back({"model.actions_mps2", -kMaxAccelMps2, kMaxAccelMps2, false});
  for (const auto& k : kDoubleKeys) {
    out.push_back({key_name(k.name), k.min, k.max, false});
  }
  for (const auto& k : kIntKeys) {
    out.push_back({key_name(k.name), static_cast<double>(k.min), static_cast<double>(k.max), true});
  }
  return out;
}

std::vector<std::pair<std::string, std::string>> settings_of(const ModelConfig& config) {
  std::vector<std::pair<std::string, std::string>> out;
  std::string actions;
  for (std::size_t i = 0; i < config.actions_mps2.size(); ++i) {
    if (i > 0) {
      actions.push_back(',');
    }
    actions.append(format_double(config.actions_mps2[i]));
  }
  out.emplace_back("model.actions_mps2", actions);
  for (const auto& k : kDoubleKeys) {
    out.emplace_back(key_name(k.name), format_double(config.*k.field));
  }
  for (const auto& k : kIntKeys) {
    out.emplace_back(key_name(k.name), std::to_string(config.*k.field));
  }
  return out;
}

}  // namespace crossplan::model
