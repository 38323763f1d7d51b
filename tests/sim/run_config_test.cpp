#include "crossplan/sim/run_config.hpp"

#include <gtest/gtest.h>

#include <map>

#include "core/support/thrown_message.hpp"
#include "crossplan/core/error.hpp"

namespace crossplan::sim {
namespace {

using test_support::thrown_message;

ScenarioSpec spec_with(std::map<std::string, std::string> settings) {
  ScenarioSpec spec;
  spec.name = "test";
  spec.ini_file = "/scenarios/test/scenario.ini";
  spec.settings = std::move(settings);
  return spec;
}

std::map<std::string, std::string> as_map(
    const std::vector<std::pair<std::string, std::string>>& v) {
  return {v.begin(), v.end()};
}

TEST(RunConfig, DelegatesBothSections) {
  RunConfig config;
  apply_setting(config, "planner.episodes", "500");
  apply_setting(config, "model.r_crash", "5e4");
  apply_setting(config, "planner.dt_s", "0.3");
  EXPECT_EQ(config.planner.episodes, 500);
  EXPECT_DOUBLE_EQ(config.model.r_crash, 5e4);
  EXPECT_DOUBLE_EQ(config.model.dt_s, 0.3);  // the model follows the planner's period
  EXPECT_NO_THROW(validate(config));
}

TEST(RunConfig, UnknownSectionsAndKeysAreNamed) {
  RunConfig config;
  EXPECT_NE(thrown_message([&] {
              apply_setting(config, "solver.episodes", "5");
            }).find("solver.episodes"),
            std::string::npos);
  EXPECT_NE(thrown_message([&] {
              apply_setting(config, "model.no_such_key", "5");
            }).find("model.no_such_key"),
            std::string::npos);
  EXPECT_NE(thrown_message([&] { apply_setting(config, "model.dt_s", "1"); }).find("planner.dt_s"),
            std::string::npos);
}

TEST(RunConfig, ImpossibleModelValueLeavesConfigUnchanged) {
  RunConfig config;
  const std::string message = thrown_message([&] { apply_setting(config, "model.tau_s", "-1"); });
  EXPECT_NE(message.find("model.tau_s"), std::string::npos) << message;
  EXPECT_DOUBLE_EQ(config.model.tau_s, 2.0);
}

TEST(RunConfig, OverridesWinOverTheScenario) {
  const auto spec = spec_with({{"planner.episodes", "100"}, {"model.r_vel", "50"}});
  const RunConfig config = make_run_config(spec, {{"planner.episodes", "200"}});
  EXPECT_EQ(config.planner.episodes, 200);
  EXPECT_DOUBLE_EQ(config.model.r_vel, 50.0);
}

TEST(RunConfig, ErrorsNameTheirSource) {
  const auto bad_file = spec_with({{"planner.episodez", "100"}});
  const std::string from_file = thrown_message([&] { make_run_config(bad_file, {}); });
  EXPECT_NE(from_file.find("scenario.ini"), std::string::npos) << from_file;
  EXPECT_NE(from_file.find("planner.episodez"), std::string::npos) << from_file;
  const std::string from_set = thrown_message([&] {
    make_run_config(spec_with({}), {{"planner.dt_s", "0.25"}});
  });
  EXPECT_NE(from_set.find("planner.dt_s"), std::string::npos) << from_set;
  EXPECT_NE(from_set.find("multiple"), std::string::npos) << from_set;
}

TEST(RunConfig, EffectiveSettingsReproduceTheConfiguration) {
  auto spec = spec_with({});
  spec.ego = "ego";
  spec.junctions = {"J1", "J2"};
  const RunConfig config = make_run_config(spec, {{"planner.dt_s", "0.3"}, {"model.r_acc", "2"}});
  const auto settings = effective_settings(spec, config, 7);
  const auto map = as_map(settings);
  EXPECT_EQ(map.at("scenario.junctions"), "J1,J2");
  EXPECT_EQ(map.at("run.seed"), "7");
  EXPECT_EQ(map.at("planner.seed"), std::to_string(solver_seed(config.planner, 7)));
  EXPECT_EQ(map.count("model.dt_s"), 0u);
  RunConfig copy;
  for (const auto& [key, value] : settings) {
    if (key.rfind("planner.", 0) == 0 || key.rfind("model.", 0) == 0) {
      apply_setting(copy, key, value);
    }
  }
  EXPECT_DOUBLE_EQ(copy.planner.dt_s, 0.3);
  EXPECT_DOUBLE_EQ(copy.model.dt_s, 0.3);
  EXPECT_DOUBLE_EQ(copy.model.r_acc, 2.0);
  EXPECT_EQ(model::settings_of(copy.model), model::settings_of([&] {
              auto m = config.model;
              m.dt_s = config.planner.dt_s;
              return m;
            }()));
}

TEST(RunConfig, SumoStepIsSettableInEitherOrder) {
  const RunConfig a =
      make_run_config(spec_with({}), {{"planner.dt_s", "0.25"}, {"run.sumo_step_s", "0.05"}});
  EXPECT_DOUBLE_EQ(a.sumo_step_s, 0.05);
  EXPECT_DOUBLE_EQ(a.planner.dt_s, 0.25);
  const RunConfig b =
      make_run_config(spec_with({{"run.sumo_step_s", "0.05"}}), {{"planner.dt_s", "0.25"}});
  EXPECT_DOUBLE_EQ(b.sumo_step_s, 0.05);
  EXPECT_NE(thrown_message([&] {
              make_run_config(spec_with({}), {{"run.sumo_step_s", "0"}});
            }).find("run.sumo_step_s"),
            std::string::npos);
  EXPECT_NE(thrown_message([&] {
              make_run_config(spec_with({}), {{"run.sumo_step_s", "0.2"}, {"planner.dt_s", "0.3"}});
            }).find("run.sumo_step_s"),
            std::string::npos);
}

TEST(RunConfig, SolverSeedDependsOnTheRunSeedUnlessSet) {
  PlannerConfig planner;
  EXPECT_NE(solver_seed(planner, 1), solver_seed(planner, 2));
  planner.seed = 99;
  EXPECT_EQ(solver_seed(planner, 1), 99u);
}

}  // namespace
}  // namespace crossplan::sim
