// `crossplan run --sumocfg FILE --ego ID` on scenarios without a scenario.ini (issue 9): egos from
// <flow> and <trip>, gzipped nets, end_s counted from the ego's departure, and the errors when
// the ego or its area cannot be found. The scenarios are the bundled threeway and roundabout
// nets with route files written here.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include "sim/support/run_binary.hpp"

namespace crossplan::sim::testing {
namespace {

namespace fs = std::filesystem;

const char* kTypes =
    R"(<vType id="ego_car" length="5.0" width="1.8" accel="2.6" decel="4.5" sigma="0" speedDev="0"/>
  <vType id="car" length="5.0" width="1.8" accel="2.6" decel="4.5" sigma="0.5"/>)";

// A temporary scenario: `net_file` (absolute, e.g. a bundled net), the given <routes> body, and a
// sumocfg (end time `end` unless empty) naming both. Returns the sumocfg.
fs::path write_scenario(const std::string& name, const fs::path& net_file,
                        const std::string& routes, const std::string& end = "") {
  const fs::path dir = fresh_dir("any_" + name);
  std::ofstream(dir / "routes.rou.xml") << "<routes>\n"
                                        << kTypes << "\n"
                                        << routes << "\n</routes>\n";
  std::ofstream(dir / "run.sumocfg")
      << "<configuration><input><net-file value=\"" << net_file.string()
      << "\"/><route-files value=\"routes.rou.xml\"/></input>"
      << (end.empty() ? "" : "<time><end value=\"" + end + "\"/></time>") << "</configuration>\n";
  return dir / "run.sumocfg";
}

fs::path threeway_net() {
  return scenario_dir("threeway") / "threeway.net.xml";
}

struct SumocfgRun {
  ProcessResult process;
  nlohmann::json summary;
  fs::path out;
};

SumocfgRun run_sumocfg(const fs::path& sumocfg, const std::string& ego,
                       std::vector<std::string> extra = {}) {
  SumocfgRun run;
  run.out = sumocfg.parent_path() / "out";
  std::vector<std::string> args = {
      "run",   "--sumocfg",      sumocfg.string(), "--ego", ego,
      "--out", run.out.string(), "--quiet",        "--set", "planner.episodes=200"};
  args.insert(args.end(), extra.begin(), extra.end());
  run.process = run_crossplan(args);
  if (run.process.exit_status == 0) {
    run.summary = read_json(run.out / "summary.json");
  }
  return run;
}

void expect_error(const ProcessResult& r, const std::string& needle) {
  EXPECT_EQ(r.exit_status, 2) << r.out << r.err;
  EXPECT_NE(r.err.find(needle), std::string::npos) << "want '" << needle << "' in: " << r.err;
}

// The ego path's from and to edges as paths.json names them.
std::pair<std::string, std::string> ego_path_edges(const fs::path& out) {
  const auto paths = read_json(out / "paths.json");
  for (const auto& path : paths["paths"]) {
    if (path["id"] == paths["ego_path"]) {
      return {path["from_edge"], path["to_edge"]};
    }
  }
  return {};
}

TEST(AnyScenario, FlowVehicleIsTheEgoAndEndCountsFromItsDeparture) {
  // f.0 departs at 100 s, f.1 at 130 s; the sumocfg has no end, end_s (60 s) counts from 130 s.
  const auto cfg = write_scenario(
      "flow", threeway_net(),
      R"(<flow id="f" type="ego_car" begin="100" end="160" period="30" from="S_in" to="E_out"
               departPos="50" departSpeed="8"/>)");
  const SumocfgRun run = run_sumocfg(cfg, "f.1");
  ASSERT_EQ(run.process.exit_status, 0) << run.process.err;
  EXPECT_EQ(run.summary["outcome"], "goal") << run.summary.dump();
  EXPECT_NEAR(run.summary["handover_time_s"].get<double>(), 130.0, 0.1 + 1e-6);  // its first step
  EXPECT_EQ(ego_path_edges(run.out), (std::pair<std::string, std::string>{"S_in", "E_out"}));
}

TEST(AnyScenario, TripVehicleGetsItsRouteFromSumo) {
  // A <trip> has no route in the file: SUMO's router gives it S_in -> E_out.
  const auto cfg = write_scenario(
      "trip", threeway_net(),
      R"(<trip id="t" type="ego_car" depart="2" from="S_in" to="E_out" departPos="50" departSpeed="8"/>)");
  const SumocfgRun run = run_sumocfg(cfg, "t");
  ASSERT_EQ(run.process.exit_status, 0) << run.process.err;
  EXPECT_EQ(run.summary["outcome"], "goal") << run.summary.dump();
  EXPECT_EQ(ego_path_edges(run.out), (std::pair<std::string, std::string>{"S_in", "E_out"}));
}

TEST(AnyScenario, GzippedNetIsReadLikeAPlainOne) {
  const fs::path dir = fresh_dir("gz_net");
  const fs::path gz = dir / "threeway.net.xml.gz";
  const std::string command = "gzip -c '" + threeway_net().string() + "' > '" + gz.string() + "'";
  ASSERT_EQ(std::system(command.c_str()), 0);
  const auto cfg = write_scenario(
      "gz", gz,
      R"(<vehicle id="e" type="ego_car" depart="0" departPos="50" departSpeed="8"><route edges="S_in E_out"/></vehicle>)");
  const SumocfgRun run = run_sumocfg(cfg, "e");
  ASSERT_EQ(run.process.exit_status, 0) << run.process.err;
  EXPECT_EQ(run.summary["outcome"], "goal") << run.summary.dump();
}

TEST(AnyScenario, EgoThatNeverDepartsSaysWhenTheScenarioEnds) {
  const auto cfg = write_scenario(
      "never", threeway_net(),
      R"(<vehicle id="e" type="ego_car" depart="0"><route edges="S_in E_out"/></vehicle>)", "20");
  expect_error(run_sumocfg(cfg, "nobody").process, "ego 'nobody' never departed");
  expect_error(run_sumocfg(cfg, "nobody").process, "ends at 20 s");
  // Without an end time the scenario ends when its last vehicle has left.
  const auto open_end = write_scenario(
      "never_open", threeway_net(),
      R"(<vehicle id="e" type="ego_car" depart="0"><route edges="S_in E_out"/></vehicle>)");
  expect_error(run_sumocfg(open_end, "f.0").process, "no vehicle left to depart");
}

TEST(AnyScenario, RouteWithoutAYieldJunctionListsWhatItCrosses) {
  // The major road has the right of way at C.
  const auto cfg = write_scenario(
      "major", threeway_net(),
      R"(<vehicle id="e" type="ego_car" depart="0" departPos="50"><route edges="W_in E_out"/></vehicle>)");
  const ProcessResult r = run_sumocfg(cfg, "e").process;
  expect_error(r, "must yield to other vehicles");
  expect_error(r, "it crosses C (priority)");
}

TEST(AnyScenario, NamedJunctionNotOnTheRoute) {
  // The roundabout ego (south to north) never passes the west ring node.
  const auto cfg = write_scenario(
      "not_on_route", scenario_dir("roundabout") / "roundabout.net.xml",
      R"(<vehicle id="e" type="ego_car" depart="0" departPos="40"><route edges="S_in ring_SE ring_EN N_out"/></vehicle>)");
  const ProcessResult r = run_sumocfg(cfg, "e", {"--junctions", "rW"}).process;
  expect_error(r, "junctions rW: none lies on the route of ego 'e'");
  expect_error(r, "it crosses rS, rE, rN");
}

TEST(AnyScenario, CommandLineErrors) {
  expect_error(
      run_crossplan({"run", "--sumocfg", (scenario_dir("threeway") / "threeway.sumocfg").string()}),
      "--ego");
  expect_error(run_crossplan({"run", scenario_dir("threeway").string(), "--sumocfg",
                              (scenario_dir("threeway") / "threeway.sumocfg").string()}),
               "not both");
  expect_error(run_crossplan({"run", "--sumocfg", "/no/such.sumocfg", "--ego", "e"}),
               "/no/such.sumocfg");
}

}  // namespace
}  // namespace crossplan::sim::testing
