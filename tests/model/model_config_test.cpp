#include "crossplan/model/model_config.hpp"

#include <gtest/gtest.h>

#include <string>

#include "core/support/thrown_message.hpp"
#include "crossplan/core/error.hpp"

namespace crossplan::model {
namespace {

TEST(ModelConfig, DefaultsAreTable1) {
  const ModelConfig c;
  EXPECT_EQ(c.actions_mps2, (std::vector<double>{-2.0, -1.0, 0.0, 1.0}));
  EXPECT_EQ(c.q_position_m2, 0.0);
  EXPECT_EQ(c.q_speed_m2ps2, 0.0);
  EXPECT_EQ(c.r_position_m2, 1e-2);
  EXPECT_EQ(c.r_velocity_m2ps2, 1e-2);
  EXPECT_EQ(c.r_heading, 0.0);
  EXPECT_EQ(c.sigma_omega_mps2, 1.0);
  EXPECT_EQ(c.tau_s, 2.0);
  EXPECT_EQ(c.delta, 4.0);
  EXPECT_EQ(c.d_min_m, 1.0);
  EXPECT_EQ(c.r_acc, 1.0);
  EXPECT_EQ(c.r_vel, 100.0);
  EXPECT_EQ(c.r_crash, 10000.0);
  EXPECT_EQ(c.a_lat_max_mps2, 0.5);
  EXPECT_EQ(c.lookahead_steps, 3);
  EXPECT_EQ(c.dt_s, 0.5);
  EXPECT_NO_THROW(validate(c));
}

std::string error_of(const ModelConfig& c) {
  return test_support::thrown_message([&] { validate(c); });
}

TEST(ModelConfig, ValidateNamesTheKey) {
  ModelConfig c;
  c.tau_s = 0.0;
  EXPECT_NE(error_of(c).find("model.tau_s"), std::string::npos) << error_of(c);
  c = ModelConfig{};
  c.others_a_min_mps2 = 1.0;
  EXPECT_NE(error_of(c).find("model.others_a_min_mps2"), std::string::npos);
  c = ModelConfig{};
  c.actions_mps2.clear();
  EXPECT_NE(error_of(c).find("model.actions_mps2"), std::string::npos);
  c = ModelConfig{};
  c.ess_threshold = 1.5;
  EXPECT_NE(error_of(c).find("model.ess_threshold"), std::string::npos);
  c = ModelConfig{};
  c.lookahead_steps = -1;
  EXPECT_NE(error_of(c).find("model.lookahead_steps"), std::string::npos);
  c = ModelConfig{};
  c.r_vel = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(error_of(c).find("model.r_vel"), std::string::npos);
}

TEST(ModelConfig, ApplySettingParsesAndRejects) {
  ModelConfig c;
  apply_setting(c, "tau_s", "2.5");
  EXPECT_EQ(c.tau_s, 2.5);
  apply_setting(c, "lookahead_steps", "4");
  EXPECT_EQ(c.lookahead_steps, 4);
  apply_setting(c, "actions_mps2", "-3,0, 2");
  EXPECT_EQ(c.actions_mps2, (std::vector<double>{-3.0, 0.0, 2.0}));
  try {
    apply_setting(c, "no_such_key", "1");
    FAIL();
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("model.no_such_key"), std::string::npos);
  }
  try {
    apply_setting(c, "tau_s", "fast");
    FAIL();
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("model.tau_s"), std::string::npos);
  }
  EXPECT_THROW(apply_setting(c, "lookahead_steps", "2.5"), core::Error);
  EXPECT_THROW(apply_setting(c, "tau_s", "inf"), core::Error);
  EXPECT_THROW(apply_setting(c, "actions_mps2", "1,,2"), core::Error);
}

TEST(ModelConfig, SettingsRoundTrip) {
  ModelConfig c;
  c.tau_s = 1.0 / 3.0;
  c.actions_mps2 = {-2.5, 0.1};
  c.crash_checks_per_step = 3;
  ModelConfig d;
  for (const auto& [key, value] : settings_of(c)) {
    ASSERT_EQ(key.rfind("model.", 0), 0u) << key;
    apply_setting(d, key.substr(6), value);
  }
  EXPECT_EQ(settings_of(c), settings_of(d));
  EXPECT_EQ(d.tau_s, c.tau_s);
  EXPECT_EQ(d.actions_mps2, c.actions_mps2);
  EXPECT_EQ(d.crash_checks_per_step, 3);
}

}  // namespace
}  // namespace crossplan::model
