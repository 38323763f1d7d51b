#include "crossplan/sim/planner_config.hpp"

#include <gtest/gtest.h>

#include "core/support/thrown_message.hpp"
#include "crossplan/core/error.hpp"
#include "crossplan/sim/policy.hpp"

namespace crossplan::sim {
namespace {

using test_support::thrown_message;

TEST(PlannerConfig, DefaultsAreTable1) {
  const PlannerConfig config;
  EXPECT_EQ(config.horizon, 5);
  EXPECT_EQ(config.episodes, 3000);
  EXPECT_EQ(config.particles, 300);
  EXPECT_DOUBLE_EQ(config.ucb_c, 20000.0);
  EXPECT_DOUBLE_EQ(config.discount, 1.0);
  EXPECT_DOUBLE_EQ(config.dt_s, 0.5);
  EXPECT_EQ(config.kind, "abt");
  EXPECT_DOUBLE_EQ(config.critical_gap_s, 4.0);
  EXPECT_DOUBLE_EQ(config.match_cells, 2.0);  // not Table 1: chosen by measurement
  EXPECT_NO_THROW(validate(config, 0.1));
}

TEST(PlannerConfig, AppliesEveryKey) {
  PlannerConfig config;
  apply_planner_setting(config, "dt_s", "0.25");
  apply_planner_setting(config, "horizon", "7");
  apply_planner_setting(config, "episodes", " 10000 ");
  apply_planner_setting(config, "particles", "2000");
  apply_planner_setting(config, "ucb_c", "1e4");
  apply_planner_setting(config, "discount", "0.95");
  apply_planner_setting(config, "seed", "42");
  apply_planner_setting(config, "kind", "constant");
  apply_planner_setting(config, "deadline_ms", "50");
  apply_planner_setting(config, "critical_gap_s", "3.5");
  apply_planner_setting(config, "backup", "max");
  apply_planner_setting(config, "reuse", "rebuild");
  apply_planner_setting(config, "match_cells", "1.5");
  EXPECT_DOUBLE_EQ(config.dt_s, 0.25);
  EXPECT_EQ(config.horizon, 7);
  EXPECT_EQ(config.episodes, 10000);
  EXPECT_EQ(config.particles, 2000);
  EXPECT_DOUBLE_EQ(config.ucb_c, 10000.0);
  EXPECT_DOUBLE_EQ(config.discount, 0.95);
  ASSERT_TRUE(config.seed.has_value());
  EXPECT_EQ(*config.seed, 42u);
  EXPECT_EQ(config.kind, "constant");
  EXPECT_DOUBLE_EQ(config.deadline_ms, 50.0);
  EXPECT_DOUBLE_EQ(config.critical_gap_s, 3.5);
  EXPECT_EQ(config.backup, pomdp::ValueBackup::kMax);
  EXPECT_EQ(config.reuse, TreeReuse::kRebuild);
  EXPECT_DOUBLE_EQ(config.match_cells, 1.5);
}

TEST(PlannerConfig, SettingsRoundTrip) {
  PlannerConfig config;
  apply_planner_setting(config, "dt_s", "0.3");
  apply_planner_setting(config, "seed", "9");
  apply_planner_setting(config, "kind", "constant");
  apply_planner_setting(config, "backup", "max");
  apply_planner_setting(config, "reuse", "rebuild");
  apply_planner_setting(config, "match_cells", "2");
  PlannerConfig copy;
  for (const auto& [key, value] : settings_of(config)) {
    ASSERT_EQ(key.rfind("planner.", 0), 0u) << key;
    apply_planner_setting(copy, key.substr(8), value);
  }
  EXPECT_EQ(settings_of(copy), settings_of(config));
  EXPECT_DOUBLE_EQ(copy.dt_s, 0.3);
}

// Every kind of the policy table (policy.hpp) is accepted; others are refused listing them.
TEST(PlannerConfig, KindsAreThePolicyTable) {
  EXPECT_EQ(policy_kinds(), (std::vector<std::string>{"abt", "constant", "sumo", "gap"}));
  for (const auto& kind : policy_kinds()) {
    PlannerConfig config;
    apply_planner_setting(config, "kind", kind);
    EXPECT_EQ(config.kind, kind);
  }
  PlannerConfig config;
  const std::string message =
      thrown_message([&] { apply_planner_setting(config, "kind", "greedy"); });
  EXPECT_NE(message.find("'greedy' is not a planner kind (abt | constant | sumo | gap)"),
            std::string::npos)
      << message;
  EXPECT_EQ(config.kind, "abt");
}

TEST(PlannerConfig, UnknownKeyIsNamed) {
  PlannerConfig config;
  const std::string message =
      thrown_message([&] { apply_planner_setting(config, "episode", "3"); });
  EXPECT_NE(message.find("planner.episode"), std::string::npos) << message;
  EXPECT_NE(message.find("unknown"), std::string::npos) << message;
}

TEST(PlannerConfig, MalformedAndImpossibleValuesAreNamed) {
  PlannerConfig config;
  for (const auto& [key, value] :
       std::vector<std::pair<std::string, std::string>>{{"episodes", "many"},
                                                        {"episodes", "3000x"},
                                                        {"episodes", "0"},
                                                        {"horizon", "-1"},
                                                        {"particles", "1.5"},
                                                        {"dt_s", "0"},
                                                        {"dt_s", ""},
                                                        {"discount", "1.5"},
                                                        {"ucb_c", "-1"},
                                                        {"kind", "greedy"},
                                                        {"backup", "maximum"},
                                                        {"backup", ""},
                                                        {"reuse", "reset"},
                                                        {"seed", "-3"},
                                                        {"deadline_ms", "nan"},
                                                        {"critical_gap_s", "-1"},
                                                        {"match_cells", "-1"}}) {
    const std::string message = thrown_message([&] { apply_planner_setting(config, key, value); });
    EXPECT_NE(message.find("planner." + key), std::string::npos) << key << "=" << value;
  }
  EXPECT_EQ(config.episodes, 3000);  // untouched by the failed parses
}

// Issue 13: physically meaningless or unaffordable values are refused, naming the key and range.
TEST(PlannerConfig, ValuesAreBounded) {
  PlannerConfig config;
  for (const auto& [key, value] :
       std::vector<std::pair<std::string, std::string>>{{"dt_s", "1e9"},
                                                        {"dt_s", "11"},
                                                        {"episodes", "2147483647"},
                                                        {"episodes", "2147483648"},
                                                        {"particles", "2147483647"},
                                                        {"horizon", "1000"},
                                                        {"ucb_c", "1e300"},
                                                        {"deadline_ms", "1e300"},
                                                        {"critical_gap_s", "61"},
                                                        {"match_cells", "4096"}}) {
    const std::string message = thrown_message([&] { apply_planner_setting(config, key, value); });
    EXPECT_NE(message.find("planner." + key + ": must be in ["), std::string::npos)
        << key << "=" << value << ": " << message;
  }
  EXPECT_NO_THROW(apply_planner_setting(config, "dt_s", "10"));
  EXPECT_NO_THROW(apply_planner_setting(config, "episodes", std::to_string(kMaxEpisodes)));
}

TEST(PlannerConfig, PeriodMustBeAMultipleOfTheSumoStep) {
  PlannerConfig config;
  config.dt_s = 0.25;
  EXPECT_NO_THROW(validate(config, 0.05));
  const std::string message = thrown_message([&] { validate(config, 0.1); });
  EXPECT_NE(message.find("planner.dt_s"), std::string::npos) << message;
  EXPECT_NE(message.find("multiple"), std::string::npos) << message;
  config.dt_s = 0.05;
  EXPECT_FALSE(thrown_message([&] { validate(config, 0.1); }).empty());  // shorter than a step
  config.dt_s = 0.3;  // 0.3 / 0.1 is 2.9999999999999996 in binary
  EXPECT_NO_THROW(validate(config, 0.1));
}

}  // namespace
}  // namespace crossplan::sim
