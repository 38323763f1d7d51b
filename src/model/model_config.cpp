// ModelConfig text I/O and validation.
#include "crossplan/model/model_config.hpp"

#include <cmath>
#include <cstdio>
#include <functional>
#include <string>

#include "crossplan/core/error.hpp"
#include "crossplan/core/text.hpp"

namespace crossplan::model {
namespace {

std::string key_name(std::string_view key) {
  std::string name = "model.";
  name.append(key);
  return name;
}

using core::format_double;

double parse_double(std::string_view key, std::string_view text) {
  const std::optional<double> value = core::to_double(text);
  if (!value) {
    throw core::Error(key_name(key) + " = '" + std::string(text) + "': not a finite number");
  }
  return *value;
}

int parse_int(std::string_view key, std::string_view text) {
  const double value = parse_double(key, text);
  if (value != std::floor(value) || std::abs(value) > 1e9) {
    throw core::Error(key_name(key) + " = '" + std::string(text) + "': not an integer");
  }
  return static_cast<int>(value);
}

std::vector<double> parse_list(std::string_view key, std::string_view text) {
  std::vector<double> values;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = text.find(',', start);
    const std::size_t end = comma == std::string_view::npos ? text.size() : comma;
    values.push_back(parse_double(key, text.substr(start, end - start)));
    if (comma == std::string_view::npos) {
      break;
    }
    start = comma + 1;
  }
  return values;
}

// One entry per scalar key: its name and a reference to the field.
struct DoubleField {
  const char* name;
  double ModelConfig::*field;
};
struct IntField {
  const char* name;
  int ModelConfig::*field;
};

constexpr DoubleField kDoubleFields[] = {
    {"dt_s", &ModelConfig::dt_s},
    {"q_position_m2", &ModelConfig::q_position_m2},
    {"q_speed_m2ps2", &ModelConfig::q_speed_m2ps2},
    {"r_position_m2", &ModelConfig::r_position_m2},
    {"r_velocity_m2ps2", &ModelConfig::r_velocity_m2ps2},
    {"r_heading", &ModelConfig::r_heading},
    {"sigma_omega_mps2", &ModelConfig::sigma_omega_mps2},
    {"tau_s", &ModelConfig::tau_s},
    {"delta", &ModelConfig::delta},
    {"d_min_m", &ModelConfig::d_min_m},
    {"others_a_max_mps2", &ModelConfig::others_a_max_mps2},
    {"others_a_min_mps2", &ModelConfig::others_a_min_mps2},
    {"others_emergency_decel_mps2", &ModelConfig::others_emergency_decel_mps2},
    {"priority_margin_m", &ModelConfig::priority_margin_m},
    {"leader_min_gap_m", &ModelConfig::leader_min_gap_m},
    {"others_desired_speed_mps", &ModelConfig::others_desired_speed_mps},
    {"r_acc", &ModelConfig::r_acc},
    {"r_vel", &ModelConfig::r_vel},
    {"r_crash", &ModelConfig::r_crash},
    {"r_courtesy", &ModelConfig::r_courtesy},
    {"a_lat_max_mps2", &ModelConfig::a_lat_max_mps2},
    {"curvature_window_m", &ModelConfig::curvature_window_m},
    {"v_des_accel_mps2", &ModelConfig::v_des_accel_mps2},
    {"speed_limit_mps", &ModelConfig::speed_limit_mps},
    {"ego_length_m", &ModelConfig::ego_length_m},
    {"ego_width_m", &ModelConfig::ego_width_m},
    {"default_length_m", &ModelConfig::default_length_m},
    {"default_width_m", &ModelConfig::default_width_m},
    {"lookahead_accel_mps2", &ModelConfig::lookahead_accel_mps2},
    {"key_position_bin_m", &ModelConfig::key_position_bin_m},
    {"key_speed_bin_mps", &ModelConfig::key_speed_bin_mps},
    {"max_path_distance_m", &ModelConfig::max_path_distance_m},
    {"association_max_heading_deg", &ModelConfig::association_max_heading_deg},
    {"tracking_hysteresis_s", &ModelConfig::tracking_hysteresis_s},
    {"ess_threshold", &ModelConfig::ess_threshold},
    {"collapse_mahalanobis2", &ModelConfig::collapse_mahalanobis2},
    {"init_position_std_m", &ModelConfig::init_position_std_m},
    {"init_speed_std_mps", &ModelConfig::init_speed_std_mps},
};

constexpr IntField kIntFields[] = {
    {"crash_checks_per_step", &ModelConfig::crash_checks_per_step},
    {"lookahead_steps", &ModelConfig::lookahead_steps},
    {"goal_at_area_exit", &ModelConfig::goal_at_area_exit},
    {"others_v_des_per_lane", &ModelConfig::others_v_des_per_lane},
    {"association_by_lane", &ModelConfig::association_by_lane},
    {"track_by_relevance", &ModelConfig::track_by_relevance},
    {"priority_ignores_ego", &ModelConfig::priority_ignores_ego},
    {"leader_safety", &ModelConfig::leader_safety},
    {"mix_shared_intentions", &ModelConfig::mix_shared_intentions},
};

[[noreturn]] void bad(const char* key, double value, const char* why) {
  throw core::Error("model." + std::string(key) + " = " + format_double(value) + ": " + why);
}

void require_positive(const char* key, double value) {
  if (!(value > 0.0)) {
    bad(key, value, "must be > 0");
  }
}

void require_non_negative(const char* key, double value) {
  if (!(value >= 0.0)) {
    bad(key, value, "must be >= 0");
  }
}

}  // namespace

void validate(const ModelConfig& c) {
  for (const auto& f : kDoubleFields) {
    if (!std::isfinite(c.*f.field)) {
      bad(f.name, c.*f.field, "must be finite");
    }
  }
  if (c.actions_mps2.empty()) {
    throw core::Error("model.actions_mps2 is empty: needs at least one acceleration");
  }
  for (double a : c.actions_mps2) {
    if (!std::isfinite(a)) {
      bad("actions_mps2", a, "every action must be finite");
    }
  }
  require_positive("dt_s", c.dt_s);
  require_non_negative("q_position_m2", c.q_position_m2);
  require_non_negative("q_speed_m2ps2", c.q_speed_m2ps2);
  require_non_negative("r_position_m2", c.r_position_m2);
  require_non_negative("r_velocity_m2ps2", c.r_velocity_m2ps2);
  require_non_negative("r_heading", c.r_heading);
  require_non_negative("sigma_omega_mps2", c.sigma_omega_mps2);
  require_positive("tau_s", c.tau_s);
  require_positive("delta", c.delta);
  require_non_negative("d_min_m", c.d_min_m);
  require_positive("others_a_max_mps2", c.others_a_max_mps2);
  if (!(c.others_a_min_mps2 < 0.0)) {
    bad("others_a_min_mps2", c.others_a_min_mps2, "must be < 0 (a deceleration)");
  }
  require_positive("others_emergency_decel_mps2", c.others_emergency_decel_mps2);
  require_non_negative("priority_margin_m", c.priority_margin_m);
  require_non_negative("leader_min_gap_m", c.leader_min_gap_m);
  require_non_negative("others_desired_speed_mps", c.others_desired_speed_mps);
  require_non_negative("r_acc", c.r_acc);
  require_non_negative("r_vel", c.r_vel);
  require_non_negative("r_crash", c.r_crash);
  require_non_negative("r_courtesy", c.r_courtesy);
  require_positive("a_lat_max_mps2", c.a_lat_max_mps2);
  require_non_negative("curvature_window_m", c.curvature_window_m);
  require_non_negative("v_des_accel_mps2", c.v_des_accel_mps2);
  require_non_negative("speed_limit_mps", c.speed_limit_mps);
  require_positive("ego_length_m", c.ego_length_m);
  require_positive("ego_width_m", c.ego_width_m);
  require_positive("default_length_m", c.default_length_m);
  require_positive("default_width_m", c.default_width_m);
  if (c.crash_checks_per_step < 1 || c.crash_checks_per_step > 16) {
    bad("crash_checks_per_step", c.crash_checks_per_step, "must be in 1..16");
  }
  for (const auto& [name, value] : {std::pair{"goal_at_area_exit", c.goal_at_area_exit},
                                    std::pair{"others_v_des_per_lane", c.others_v_des_per_lane},
                                    std::pair{"leader_safety", c.leader_safety},
                                    std::pair{"mix_shared_intentions", c.mix_shared_intentions}}) {
    if (value != 0 && value != 1) {
      bad(name, value, "must be 0 or 1");
    }
  }
  if (c.lookahead_steps < 0 || c.lookahead_steps > 100) {
    bad("lookahead_steps", c.lookahead_steps, "must be in 0..100");
  }
  require_positive("key_position_bin_m", c.key_position_bin_m);
  require_positive("key_speed_bin_mps", c.key_speed_bin_mps);
  require_positive("max_path_distance_m", c.max_path_distance_m);
  if (!(c.association_max_heading_deg > 0.0 && c.association_max_heading_deg <= 180.0)) {
    bad("association_max_heading_deg", c.association_max_heading_deg, "must be in (0, 180]");
  }
  if (c.association_by_lane != 0 && c.association_by_lane != 1) {
    bad("association_by_lane", c.association_by_lane, "must be 0 or 1");
  }
  if (c.track_by_relevance != 0 && c.track_by_relevance != 1) {
    bad("track_by_relevance", c.track_by_relevance, "must be 0 or 1");
  }
  require_non_negative("tracking_hysteresis_s", c.tracking_hysteresis_s);
  if (!(c.ess_threshold >= 0.0 && c.ess_threshold <= 1.0)) {
    bad("ess_threshold", c.ess_threshold, "must be in [0, 1]");
  }
  require_positive("collapse_mahalanobis2", c.collapse_mahalanobis2);
  require_non_negative("init_position_std_m", c.init_position_std_m);
  require_non_negative("init_speed_std_mps", c.init_speed_std_mps);
}

void apply_setting(ModelConfig& config, std::string_view key, std::string_view value) {
  if (key == "actions_mps2") {
    config.actions_mps2 = parse_list(key, value);
    return;
  }
  for (const auto& f : kDoubleFields) {
    if (key == f.name) {
      config.*f.field = parse_double(key, value);
      return;
    }
  }
  for (const auto& f : kIntFields) {
    if (key == f.name) {
      config.*f.field = parse_int(key, value);
      return;
    }
  }
  throw core::Error("unknown key " + key_name(key));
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
  for (const auto& f : kDoubleFields) {
    out.emplace_back(key_name(f.name), format_double(config.*f.field));
  }
  for (const auto& f : kIntFields) {
    out.emplace_back(key_name(f.name), std::to_string(config.*f.field));
  }
  return out;
}

}  // namespace crossplan::model
