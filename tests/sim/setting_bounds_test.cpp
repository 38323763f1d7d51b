// Every setting a run takes is bounded (issue 13): each numeric key of every config section is in
// its section's bounds table, its bounds are finite, the bounds themselves are accepted, and
// anything beyond them (the next double, the next integer, 1e300, nan, inf, junk) is refused with
// a message naming the key. The keys come from effective_settings(), i.e. from config.ini of a
// run, so a key added to any section without bounds fails here.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <string>

#include <unistd.h>

#include "core/support/thrown_message.hpp"
#include "crossplan/core/error.hpp"
#include "crossplan/core/text.hpp"
#include "crossplan/model/model_config.hpp"
#include "crossplan/sim/planner_config.hpp"
#include "crossplan/sim/run_config.hpp"
#include "crossplan/sim/scenario.hpp"

namespace crossplan::sim {
namespace {

namespace fs = std::filesystem;

// Keys of config.ini that are not numbers set through apply_setting / [scenario].
const std::set<std::string> kNotNumeric = {
    "scenario.name",      "scenario.dir",     "scenario.sumocfg", "scenario.ego",
    "scenario.junctions", "scenario.traffic", "planner.kind",     "planner.backup",
    "planner.reuse",      "run.seed"};  // --seed: tests/sim/command_line_*

std::map<std::string, core::SettingBounds> all_bounds() {
  std::map<std::string, core::SettingBounds> out;
  for (const auto& table : {model::setting_bounds(), planner_setting_bounds(), run_setting_bounds(),
                            scenario_setting_bounds()}) {
    for (const auto& b : table) {
      EXPECT_FALSE(out.contains(b.key)) << b.key << " is in two bounds tables";
      out[b.key] = b;
    }
  }
  return out;
}

// A scenario directory whose [scenario] has `key = value` (for the scenario.* keys).
fs::path scenario_with(const std::string& key, const std::string& value) {
  // One directory per test process (ctest -j runs this file's tests side by side).
  const fs::path dir =
      fs::temp_directory_path() / ("crossplan_setting_bounds_" + std::to_string(getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "x.net.xml") << "<net/>";
  std::ofstream(dir / "x.sumocfg") << "<configuration><net-file value=\"x.net.xml\"/>"
                                      "</configuration>";
  std::ofstream(dir / "scenario.ini") << "[scenario]\nsumocfg = x.sumocfg\nego = e\n"
                                      << key << " = " << value << "\n";
  return dir;
}

// The error apply_setting (or read_scenario) gives for key = value; "" when accepted.
std::string error_of(const std::string& key, const std::string& value) {
  return test_support::thrown_message([&] {
    if (key.rfind("scenario.", 0) == 0) {
      read_scenario(scenario_with(key.substr(9), value));
    } else {
      RunConfig config;
      apply_setting(config, key, value);
    }
  });
}

std::string text_of(double value, bool integer) {
  if (integer) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.0f", value);
    return buffer;
  }
  return core::format_double(value);
}

TEST(SettingBounds, EveryKeyOfEverySectionIsBounded) {
  const auto bounds = all_bounds();
  ScenarioSpec spec;
  const auto settings = effective_settings(spec, RunConfig{}, 1);
  int checked = 0;
  for (const auto& [key, default_text] : settings) {
    if (kNotNumeric.contains(key)) {
      continue;
    }
    SCOPED_TRACE(key);
    ASSERT_TRUE(bounds.contains(key)) << key << " has no bounds (add it to its section's table)";
    const core::SettingBounds& b = bounds.at(key);
    EXPECT_TRUE(std::isfinite(b.min) && std::isfinite(b.max) && b.min <= b.max);
    if (key == "run.handover_m") {
      EXPECT_EQ(error_of(key, "auto"), "");
    }
    if (key != "planner.seed") {  // 2^64 - 1 is not a double
      EXPECT_EQ(error_of(key, text_of(b.min, b.integer)), "");
      EXPECT_EQ(error_of(key, text_of(b.max, b.integer)), "");
      const double below = b.integer ? b.min - 1 : std::nextafter(b.min, -1e308);
      const double above = b.integer ? b.max + 1 : std::nextafter(b.max, 1e308);
      for (const double outside : {below, above}) {
        const std::string message = error_of(key, text_of(outside, b.integer));
        EXPECT_NE(message.find(key.substr(key.find('.') + 1)), std::string::npos)
            << "value " << text_of(outside, b.integer) << ": '" << message << "'";
      }
    }
    const std::vector<std::string> absurd_values =
        key == "planner.seed"
            ? std::vector<std::string>{"-1", "1e300", "nan", "1x", "", "1.5"}
            : std::vector<std::string>{"1e300", "-1e300", "nan",        "inf",         "-inf",
                                       "1x",    "",       "2147483648", "-2147483649", "1e308"};
    for (const std::string& absurd : absurd_values) {
      const std::string message = error_of(key, absurd);
      EXPECT_NE(message.find(key.substr(key.find('.') + 1)), std::string::npos)
          << "value '" << absurd << "': '" << message << "'";
    }
    ++checked;
  }
  EXPECT_GT(checked, 50);
}

TEST(SettingBounds, TheIssuesCasesAreRefusedNamingTheKey) {
  for (const auto& [key, value] :
       std::vector<std::pair<std::string, std::string>>{{"model.actions_mps2", "-2,1e300"},
                                                        {"model.ego_length_m", "120"},
                                                        {"model.ego_length_m", "1e308"},
                                                        {"planner.dt_s", "1e9"},
                                                        {"model.r_vel", "1e308"},
                                                        {"planner.particles", "2147483647"},
                                                        {"planner.episodes", "2147483647"},
                                                        {"planner.seed", "-1"},
                                                        {"scenario.ego_speed_mps", "1e9"}}) {
    EXPECT_NE(error_of(key, value).find(key.substr(key.find('.') + 1)), std::string::npos)
        << key << " = " << value << ": " << error_of(key, value);
  }
}

TEST(SettingBounds, ValidateChecksTheSameBounds) {
  RunConfig config;
  config.model.ego_length_m = 120.0;
  EXPECT_THROW(validate(config), core::Error);
  config = RunConfig{};
  config.stuck_s = 1e300;
  EXPECT_THROW(validate(config), core::Error);
  config = RunConfig{};
  config.planner.particles = 2147483647;
  EXPECT_THROW(validate(config), core::Error);
  EXPECT_NO_THROW(validate(RunConfig{}));
}

}  // namespace
}  // namespace crossplan::sim
