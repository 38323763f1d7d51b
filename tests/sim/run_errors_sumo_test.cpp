// `crossplan run` on bad input: a clear message naming what is wrong, and a non-zero exit.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>

#include "sim/support/run_binary.hpp"

namespace crossplan::sim::testing {
namespace {

// A copy of the bundled roundabout whose scenario.ini (and optionally one more file) is replaced.
std::filesystem::path broken_copy(const std::string& name, const std::string& ini,
                                  const std::string& file = "", const std::string& text = "") {
  const auto dir = fresh_dir("bad_" + name) / "roundabout";
  std::filesystem::copy(scenario_dir("roundabout"), dir, std::filesystem::copy_options::recursive);
  std::ofstream(dir / "scenario.ini") << ini;
  if (!file.empty()) {
    std::ofstream(dir / file) << text;
  }
  return dir;
}

const char* kGoodIni =
    "[scenario]\nsumocfg = roundabout.sumocfg\nego = ego\njunctions = rE,rN,rW,rS\n"
    "ego_speed_mps = 8\nend_s = 60\n";

ProcessResult run_dir(const std::filesystem::path& dir, std::vector<std::string> extra = {}) {
  std::vector<std::string> args = {"run", dir.string(), "--quiet", "--out",
                                   (dir.parent_path() / "out").string()};
  args.insert(args.end(), extra.begin(), extra.end());
  return run_crossplan(args);
}

void expect_error(const ProcessResult& r, const std::string& needle) {
  EXPECT_NE(r.exit_status, 0) << r.out;
  EXPECT_NE(r.err.find("crossplan run: error:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(needle), std::string::npos) << "want '" << needle << "' in: " << r.err;
}

TEST(RunErrors, UnknownWorldIsNamed) {
  expect_error(run_dir(broken_copy("world", kGoodIni), {"--world", "carla"}), "--world carla");
}

TEST(RunErrors, MissingScenarioIni) {
  const auto dir = fresh_dir("missing_ini");
  expect_error(run_dir(dir), "scenario.ini");
}

TEST(RunErrors, MalformedScenarioIni) {
  expect_error(run_dir(broken_copy("malformed", "[scenario\nsumocfg = roundabout.sumocfg\n")),
               "scenario.ini");
}

TEST(RunErrors, UnknownScenarioKeyIsNamed) {
  expect_error(run_dir(broken_copy("unknown_key", std::string(kGoodIni) + "ego_sped = 3\n")),
               "ego_sped");
}

TEST(RunErrors, UnknownPlannerKeyIsNamed) {
  expect_error(
      run_dir(broken_copy("unknown_planner", std::string(kGoodIni) + "[planner]\nepisodez = 5\n")),
      "planner.episodez");
}

TEST(RunErrors, UnknownSetKeyIsNamed) {
  expect_error(run_dir(broken_copy("unknown_set", kGoodIni), {"--set", "model.tua_s=2"}),
               "model.tua_s");
}

TEST(RunErrors, ImpossibleValues) {
  const auto dir = broken_copy("impossible", kGoodIni);
  expect_error(run_dir(dir, {"--set", "planner.episodes=0"}), "planner.episodes");
  expect_error(run_dir(dir, {"--set", "planner.dt_s=0.25"}), "planner.dt_s");
  expect_error(run_dir(dir, {"--set", "model.r_crash=lots"}), "model.r_crash");
  expect_error(run_dir(dir, {"--set", "planner.kind"}), "key=value");
}

TEST(RunErrors, SumoCannotLoadTheConfigAndSaysWhy) {
  // crossplan's own readers accept this sumocfg; SUMO does not, and its message must come through.
  const auto dir = broken_copy(
      "bad_cfg", kGoodIni, "roundabout.sumocfg",
      "<configuration>\n  <input>\n    <net-file value=\"roundabout.net.xml\"/>\n"
      "    <route-files value=\"roundabout.rou.xml\"/>\n  </input>\n"
      "  <processing>\n    <no-such-option value=\"1\"/>\n  </processing>\n</configuration>\n");
  expect_error(run_dir(dir), "no-such-option");
}

TEST(RunErrors, SumoRejectsTheRoutesAndSaysWhy) {
  // A foe of an unknown vehicle type: only SUMO checks that.
  const std::string routes = read_text(scenario_dir("roundabout") / "roundabout.rou.xml");
  const std::string broken = std::regex_replace(routes, std::regex("id=\"foe1\" type=\"car\""),
                                                "id=\"foe1\" type=\"no_such_type\"");
  ASSERT_NE(broken, routes);
  expect_error(run_dir(broken_copy("bad_routes", kGoodIni, "roundabout.rou.xml", broken)),
               "no_such_type");
}

TEST(RunErrors, EgoNotInTheRoutes) {
  std::string ini = kGoodIni;
  ini = std::regex_replace(ini, std::regex("ego = ego"), "ego = nobody");
  expect_error(run_dir(broken_copy("no_ego", ini)), "nobody");
}

TEST(RunErrors, JunctionNotInTheNet) {
  std::string ini = kGoodIni;
  ini = std::regex_replace(ini, std::regex("junctions = rE,rN,rW,rS"), "junctions = rE,Jx");
  expect_error(run_dir(broken_copy("no_junction", ini)), "Jx");
}

TEST(RunErrors, MissingScenarioArgument) {
  const ProcessResult r = run_crossplan({"run"});
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.err.find("SCENARIO_DIR"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace crossplan::sim::testing
