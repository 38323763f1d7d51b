// `crossplan run --sumocfg FILE --ego ID` on scenarios without a scenario.ini (issue 9): egos from
// <flow> and <trip>, gzipped nets, end_s counted from the handover, and the errors when
// the ego or its area cannot be found. The scenarios are the bundled threeway and roundabout
// nets with route files written here.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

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

TEST(AnyScenario, FlowVehicleIsTheEgo) {
  // f.0 departs at 100 s, f.1 at 130 s; the sumocfg has no end.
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

// The model plans for the ego's size in SUMO (a 7.5 m x 2.3 m van here), not the default 5 m car:
// config.ini shows the size used; a size set that disagrees with SUMO's is refused naming the key.
TEST(AnyScenario, TheModelPlansForTheEgosSizeInSumo) {
  const auto cfg =
      write_scenario("van", threeway_net(),
                     R"(<vType id="van" length="7.5" width="2.3" accel="2.6" decel="4.5" sigma="0"/>
  <vehicle id="e" type="van" depart="0" departPos="50" departSpeed="8"><route edges="S_in E_out"/></vehicle>)",
                     "60");
  const SumocfgRun run = run_sumocfg(cfg, "e");
  ASSERT_EQ(run.process.exit_status, 0) << run.process.err;
  EXPECT_EQ(run.summary["outcome"], "goal") << run.summary.dump();
  const std::string ini = read_text(run.out / "config.ini");
  EXPECT_NE(ini.find("ego_length_m = 7.5\n"), std::string::npos) << ini;
  EXPECT_NE(ini.find("ego_width_m = 2.3\n"), std::string::npos) << ini;

  const SumocfgRun wrong = run_sumocfg(cfg, "e", {"--set", "model.ego_length_m=12", "--overwrite"});
  expect_error(wrong.process, "model.ego_length_m = 12 but the ego 'e' is 7.5 m long in SUMO");
  const SumocfgRun agreeing =
      run_sumocfg(cfg, "e", {"--set", "model.ego_width_m=2.3", "--overwrite"});
  EXPECT_EQ(agreeing.process.exit_status, 0) << agreeing.process.err;
}

// A car standing on the ego's departure position for longer than the scenario: SUMO keeps the
// ego in its insertion queue, and the error says so (not "is the id right?").
TEST(AnyScenario, EgoSumoCannotInsertIsNamedAsSuch) {
  const auto cfg =
      write_scenario("blocked", threeway_net(),
                     R"(<vehicle id="b" type="car" depart="0" departPos="50" departSpeed="0">
    <route edges="S_in E_out"/><stop lane="S_in_0" endPos="55" duration="100"/></vehicle>
  <vehicle id="e" type="ego_car" depart="1" departPos="50" departSpeed="8"><route edges="S_in E_out"/></vehicle>)",
                     "20");
  const SumocfgRun run = run_sumocfg(cfg, "e");
  expect_error(run.process, "ego 'e' never departed");
  expect_error(run.process, "SUMO could not insert it");
  EXPECT_EQ(run.process.err.find("is the id right"), std::string::npos) << run.process.err;
}

// crossplan runs SUMO with --no-warnings; SUMO's warnings and errors about the ego reach the user
// all the same: in the error of an ego SUMO dropped, and after a run (all of them in sumo.log).
TEST(AnyScenario, SumosWarningsAboutTheEgoArePassedOn) {
  const auto dropped =
      write_scenario("dropped", threeway_net(),
                     R"(<vehicle id="e" type="ego_car" depart="0" departPos="1000" departSpeed="8">
    <route edges="S_in E_out"/></vehicle>)",
                     "20");
  const SumocfgRun no_run = run_sumocfg(dropped, "e");
  expect_error(no_run.process, "SUMO said about 'e': Warning: Invalid departPos 1000.00");
  expect_error(no_run.process, "will not be able to depart");
  EXPECT_EQ(no_run.process.err.find("is the id right"), std::string::npos) << no_run.process.err;

  // Inserted at its lane's end (SUMO warns), 100 m before the junction: the run goes on.
  const auto warned =
      write_scenario("warned", threeway_net(),
                     R"(<vehicle id="e" type="ego_car" depart="0" departPos="1000" departSpeed="0">
    <route edges="S_in E_out"/></vehicle>)",
                     "60");
  const SumocfgRun run = run_sumocfg(warned, "e");
  ASSERT_EQ(run.process.exit_status, 0) << run.process.err;
  EXPECT_NE(run.process.err.find("SUMO said about the ego 'e'"), std::string::npos)
      << run.process.err;
  EXPECT_NE(run.process.err.find("Invalid departPos 1000.00 given for vehicle 'e'"),
            std::string::npos)
      << run.process.err;
  std::ifstream log(run.out / "sumo.log");
  std::stringstream text;
  text << log.rdbuf();
  EXPECT_NE(text.str().find("Invalid departPos"), std::string::npos) << text.str();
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

// Issue 13: a signal-controlled junction named as the area is refused, as the default area
// skips it (signal_approach: the ego passes the light L, then must yield at C).
TEST(AnyScenario, NamedSignalControlledJunctionIsRefused) {
  const fs::path dir = fresh_dir("signalized_area");
  fs::copy(scenario_dir("signal_approach"), dir, fs::copy_options::recursive);
  const fs::path cfg = dir / "signal_approach.sumocfg";
  const ProcessResult r = run_sumocfg(cfg, "ego", {"--junctions", "L"}).process;
  expect_error(r, "junction 'L' is signal-controlled (type traffic_light)");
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

// Replay (issue 9 § Traffic modes): the threeway net with major-road traffic both ways, and
// optionally a follower right behind the ego on the minor road. (SUMO reads route files in
// departure order.)
std::string replay_routes(bool follower) {
  return std::string(
             R"(<vehicle id="e" type="ego_car" depart="0" departPos="40" departSpeed="8"><route edges="S_in E_out"/></vehicle>
  <flow id="west" type="car" begin="0" end="40" period="5" departPos="30" departSpeed="max" from="W_in" to="E_out"/>
)") +
         (follower
              ? R"(  <vehicle id="follower" type="car" depart="1.5" departPos="20" departSpeed="8"><route edges="S_in E_out"/></vehicle>
)"
              : "") +
         R"(  <flow id="east" type="car" begin="2" end="40" period="6" departPos="30" departSpeed="max" from="E_in" to="W_out"/>)";
}

// The recording a replay run left in <out>/../replay_cache: per vehicle id, time (rounded to
// the ms) -> centre.
std::map<std::string, std::map<long, std::pair<double, double>>> read_recording_file(
    const fs::path& out) {
  std::map<std::string, std::map<long, std::pair<double, double>>> result;
  const fs::path cache = out.parent_path() / "replay_cache";
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(cache)) {
    files.push_back(entry.path());
  }
  EXPECT_EQ(files.size(), 1u);
  std::ifstream in(files.at(0));
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("time_s", 0) == 0) {
      continue;
    }
    std::vector<std::string> f;
    std::stringstream row(line);
    for (std::string field; std::getline(row, field, ',');) {
      f.push_back(field);
    }
    if (f.size() >= 4 && !f[2].empty()) {
      result[f[1]][std::lround(std::stod(f[0]) * 1000.0)] = {std::stod(f[2]), std::stod(f[3])};
    }
  }
  return result;
}

// The largest distance between the follower's centre in trajectory.csv and in the recording at
// the same times (-1 when they share no time).
double follower_deviation_m(const fs::path& out) {
  const auto recorded = read_recording_file(out).at("follower");
  double worst = -1.0;
  for (const auto& row : read_csv(out / "trajectory.csv")) {
    if (row.at("id") != "follower") {
      continue;
    }
    const auto it = recorded.find(std::lround(std::stod(row.at("time_s")) * 1000.0));
    if (it != recorded.end()) {
      worst = std::max(worst, std::hypot(std::stod(row.at("x_m")) - it->second.first,
                                         std::stod(row.at("y_m")) - it->second.second));
    }
  }
  return worst;
}

TEST(Replay, OthersFollowTheRecordingToOneCentimetre) {
  // Without the follower (replayed, it would run into the ego, which is slower than SUMO's
  // driver, and be handed to SUMO's driver): the run lasts until the ego has passed the
  // major-road traffic.
  const auto cfg = write_scenario("replay_fidelity", threeway_net(), replay_routes(false));
  const SumocfgRun run = run_sumocfg(cfg, "e", {"--traffic", "replay"});
  ASSERT_EQ(run.process.exit_status, 0) << run.process.err;
  const auto& s = run.summary;
  EXPECT_EQ(s["traffic"], "replay");
  EXPECT_LT(s["replay_max_error_m"].get<double>(), 0.01) << s.dump();
  EXPECT_EQ(s["replay_missing"], 0) << s.dump();
  EXPECT_GE(s["replayed_vehicles"].get<int>(), 4) << s.dump();   // follower, west and east cars
  ASSERT_FALSE(s["sumo_time_to_goal_s"].is_null()) << s.dump();  // SUMO's own driver got there
  EXPECT_GT(s["sumo_time_to_goal_s"].get<double>(), 0.0);
  // The same run again reads the cached recording (left as it was) and gives the same outcome.
  const fs::path cache = run.out.parent_path() / "replay_cache";
  ASSERT_TRUE(fs::is_directory(cache));
  const fs::path file = fs::directory_iterator(cache)->path();
  const auto written = fs::last_write_time(file);
  const SumocfgRun again = run_sumocfg(cfg, "e", {"--traffic", "replay", "--overwrite"});
  ASSERT_EQ(again.process.exit_status, 0) << again.process.err;
  EXPECT_EQ(again.summary["outcome"], s["outcome"]);
  EXPECT_EQ(again.summary["planning_steps"], s["planning_steps"]);
  EXPECT_EQ(fs::last_write_time(file), written);
}

// The recording depends on the sumocfg's additional files too (here a vType the others use):
// changing one records anew instead of replaying the old recording.
TEST(Replay, TheCacheKeyCoversTheAdditionalFiles) {
  const auto cfg = write_scenario("replay_additional", threeway_net(), replay_routes(false));
  const auto write_additional = [&](const std::string& accel) {
    std::ofstream(cfg.parent_path() / "types.add.xml")
        << "<additional><vType id=\"slow\" accel=\"" << accel << "\"/></additional>\n";
  };
  write_additional("1.0");
  std::string text = read_text(cfg);
  text.replace(text.find("</input>"), 8, "<additional-files value=\"types.add.xml\"/></input>");
  std::ofstream(cfg) << text;
  const fs::path cache = cfg.parent_path() / "replay_cache";
  const auto recordings = [&] {
    return std::distance(fs::directory_iterator(cache), fs::directory_iterator());
  };
  ASSERT_EQ(run_sumocfg(cfg, "e", {"--traffic", "replay"}).process.exit_status, 0);
  EXPECT_EQ(recordings(), 1);
  ASSERT_EQ(run_sumocfg(cfg, "e", {"--traffic", "replay", "--overwrite"}).process.exit_status, 0);
  EXPECT_EQ(recordings(), 1);  // unchanged input: the cached recording
  write_additional("2.0");
  ASSERT_EQ(run_sumocfg(cfg, "e", {"--traffic", "replay", "--overwrite"}).process.exit_status, 0);
  EXPECT_EQ(recordings(), 2);
}

TEST(Replay, AReplayedFollowerIgnoresTheEgoUntilItWouldRunIntoIt) {
  // Interactive: the follower reacts to crossplan's ego (which drives unlike SUMO's driver), so
  // it leaves its recorded trajectory. Replayed, it stays on it (fidelity below 1 cm) until the
  // recording would run it into the ego, which yields earlier than SUMO's driver did (before,
  // that ended the run as a crash at 6.5 s); then SUMO's driver takes it and stops behind the ego.
  const auto cfg = write_scenario("replay_follower", threeway_net(), replay_routes(true));
  const SumocfgRun replay = run_sumocfg(cfg, "e", {"--traffic", "replay"});
  ASSERT_EQ(replay.process.exit_status, 0) << replay.process.err;
  const auto& s = replay.summary;
  EXPECT_LT(s["replay_max_error_m"].get<double>(), 0.01) << s.dump();
  EXPECT_GE(s["replay_released"].get<int>(), 1) << s.dump();  // the follower (and others behind)
  EXPECT_FALSE(s["crashed"].get<bool>()) << s.dump();
  EXPECT_EQ(s["sumo_collisions"], 0) << s.dump();
  EXPECT_GT(follower_deviation_m(replay.out), 0.01);  // SUMO's driver, after the release
  const SumocfgRun interactive = run_sumocfg(cfg, "e", {"--overwrite"});
  ASSERT_EQ(interactive.process.exit_status, 0) << interactive.process.err;
  EXPECT_EQ(interactive.summary["traffic"], "interactive");
  EXPECT_TRUE(interactive.summary["replay_max_error_m"].is_null());
  EXPECT_TRUE(interactive.summary["replay_released"].is_null());
  EXPECT_GT(follower_deviation_m(interactive.out), 1.0);
}

TEST(Replay, UnknownTrafficModeIsNamed) {
  const auto cfg = write_scenario("replay_bad_mode", threeway_net(), replay_routes(false));
  expect_error(run_sumocfg(cfg, "e", {"--traffic", "recorded"}).process,
               "--traffic 'recorded': expected interactive or replay");
}

// The bundled signal_approach scenario copied to a temporary directory, its scenario.ini's
// end_s replaced.
fs::path signal_approach_copy(const std::string& name, const std::string& end_s) {
  const fs::path dir = fresh_dir(name) / "signal_approach";
  fs::copy(scenario_dir("signal_approach"), dir, fs::copy_options::recursive);
  std::ofstream(dir / "scenario.ini")
      << "[scenario]\nsumocfg = signal_approach.sumocfg\nego = ego\nend_s = " << end_s << "\n";
  return dir;
}

SumocfgRun run_scenario(const fs::path& dir, std::vector<std::string> extra = {}) {
  SumocfgRun run;
  run.out = dir.parent_path() / "out";
  std::vector<std::string> args = {
      "run", dir.string(), "--out", run.out.string(), "--quiet", "--set", "planner.episodes=200"};
  args.insert(args.end(), extra.begin(), extra.end());
  run.process = run_crossplan(args);
  if (run.process.exit_status == 0) {
    run.summary = read_json(run.out / "summary.json");
  }
  return run;
}

TEST(Handover, BehindATrafficLightSumoDrivesAndCrossplanTakesOverWithinHandoverM) {
  // The ego departs 420 m before C at 13.89 m/s; free, SUMO's driver would be 70 m before C at
  // about 25 s, but the light 220 m before C is red until 40 s.
  const SumocfgRun run =
      run_scenario(signal_approach_copy("handover_light", "60"), {"--set", "run.handover_m=70"});
  ASSERT_EQ(run.process.exit_status, 0) << run.process.err;
  EXPECT_EQ(run.summary["outcome"], "goal") << run.summary.dump();
  EXPECT_GT(run.summary["handover_time_s"].get<double>(), 40.0);  // it waited for green
  // The first planning step: the ego's front within 70 m of the entry (C's stop line, where the
  // ego path's entry lane ends), at most one SUMO step (13.89 m/s * 0.1 s) closer (and 1 m for
  // the spacing of paths.json's points).
  const auto paths = read_json(run.out / "paths.json");
  double entry_y = 0.0;
  for (const auto& path : paths["paths"]) {
    if (path["id"] == paths["ego_path"]) {
      const auto& points = path["points"];
      const auto index = static_cast<std::size_t>(std::lround(path["area_entry_m"].get<double>()));
      entry_y = points.at(std::min(index, points.size() - 1))[1].get<double>();
    }
  }
  const auto rows = read_csv(run.out / "trajectory.csv");
  ASSERT_FALSE(rows.empty());
  ASSERT_EQ(rows.front().at("id"), "ego");
  const double front_y = std::stod(rows.front().at("y_m")) + 2.5;  // centre + half its length
  EXPECT_LE(entry_y - front_y, 70.0 + 1e-6);
  EXPECT_GE(entry_y - front_y, 70.0 - 1.39 - 1.0);
}

// A handover farther out than the ego path's run-in (run.handover_m = 300 m; the path starts at
// y = -138.4, 131 m before C): between the two nothing is tracked, not even the ego's leader, so
// SUMO's speed checks stay on until the ego is on its path. "blocker" stands 20 s on S_in_0
// (starts at y = -220) with its front at y = -160 or -140, upstream of the path; the ego departs
// behind it at 13.89 m/s. Before, crossplan drove it blind (speed mode 32) into the blocker.
TEST(Handover, UpstreamOfItsPathTheEgoKeepsSumosSafetyChecks) {
  for (const int stop_end_m : {60, 80}) {
    SCOPED_TRACE("blocker's stop ends at " + std::to_string(stop_end_m) + " m on S_in_0");
    const std::string routes =
        R"(<vehicle id="blocker" type="car" depart="0" departPos=")" +
        std::to_string(stop_end_m - 5) +
        R"(" departSpeed="0"><route edges="S_in E_out"/><stop lane="S_in_0" endPos=")" +
        std::to_string(stop_end_m) + R"(" duration="20"/></vehicle>
<vehicle id="e" type="ego_car" depart="0" departPos="5" departSpeed="13.89"><route edges="S_in E_out"/></vehicle>)";
    const auto cfg =
        write_scenario("upstream_checks_" + std::to_string(stop_end_m),
                       scenario_dir("signal_approach") / "signal_approach.net.xml", routes);
    const SumocfgRun run = run_sumocfg(cfg, "e", {"--set", "run.handover_m=300"});
    ASSERT_EQ(run.process.exit_status, 0) << run.process.err;
    const auto paths = read_json(run.out / "paths.json");
    for (const auto& path : paths["paths"]) {
      if (path["id"] == paths["ego_path"]) {  // the blocker's front is upstream of the path
        EXPECT_GT(path["points"][0][1].get<double>(), -220.0 + stop_end_m);
      }
    }
    EXPECT_LT(run.summary["handover_time_s"].get<double>(), 1.0) << run.summary.dump();
    EXPECT_EQ(run.summary["outcome"], "goal") << run.summary.dump();
    EXPECT_FALSE(run.summary["crashed"].get<bool>()) << run.summary.dump();
    EXPECT_EQ(run.summary["sumo_collisions"], 0) << run.summary.dump();
  }
}

TEST(Handover, EndCountsFromTheHandover) {
  // The handover comes about 48 s after the ego's departure; 40 s from there are enough for the
  // goal (about 25 s); counted from the departure, the run would time out before the handover.
  const SumocfgRun run = run_scenario(signal_approach_copy("end_from_handover", "40"));
  ASSERT_EQ(run.process.exit_status, 0) << run.process.err;
  EXPECT_EQ(run.summary["outcome"], "goal") << run.summary.dump();
  EXPECT_GT(run.summary["handover_time_s"].get<double>(), 40.0);
}

TEST(Outputs, TrajectoryHoldsOnlyTheEgoAndTheVehiclesInTrackingRange) {
  // "parked" stands 410 m before C all the time; the paths reach out as far as the tracking
  // range, so no other vehicle's row may lie farther from C than their farthest point.
  const SumocfgRun run = run_scenario(signal_approach_copy("trajectory_view", "60"));
  ASSERT_EQ(run.process.exit_status, 0) << run.process.err;
  double reach_m = 0.0;
  const auto paths = read_json(run.out / "paths.json");
  for (const auto& path : paths["paths"]) {
    for (const auto& point : path["points"]) {
      reach_m = std::max(reach_m, std::hypot(point[0].get<double>(), point[1].get<double>()));
    }
  }
  ASSERT_LT(reach_m + 5.0, 410.0);
  std::set<std::string> others;
  for (const auto& row : read_csv(run.out / "trajectory.csv")) {
    if (row.at("role") == "ego") {
      continue;
    }
    others.insert(row.at("id"));
    EXPECT_LE(std::hypot(std::stod(row.at("x_m")), std::stod(row.at("y_m"))), reach_m + 5.0)
        << row.at("id") << " at " << row.at("time_s");
  }
  EXPECT_EQ(others.count("parked"), 0u);
  EXPECT_GE(others.size(), 2u);  // the cars from the west are there
}

TEST(Outcomes, EgoStuckAfterStandingForStuckS) {
  // An ego that can only brake stops about 3 s after the handover (8 m/s at -3 m/s²) with nothing
  // ahead: ego_stuck run.stuck_s = 5 s later, long before end_s (60 s).
  const auto cfg = write_scenario(
      "stuck", threeway_net(),
      R"(<vehicle id="e" type="ego_car" depart="0" departPos="20" departSpeed="8"><route edges="S_in E_out"/></vehicle>)");
  const SumocfgRun run =
      run_sumocfg(cfg, "e", {"--set", "model.actions_mps2=-3", "--set", "run.stuck_s=5"});
  ASSERT_EQ(run.process.exit_status, 0) << run.process.err;
  EXPECT_EQ(run.summary["outcome"], "ego_stuck") << run.summary.dump();
  const auto rows = read_csv(run.out / "trajectory.csv");
  const double controlled_s =
      std::stod(rows.back().at("time_s")) - std::stod(rows.front().at("time_s"));
  EXPECT_NEAR(controlled_s, 8.0 / 3.0 + 5.0, 1.0);
  // With a longer run.stuck_s the same ego times out instead.
  const SumocfgRun patient = run_sumocfg(
      cfg, "e", {"--set", "model.actions_mps2=-3", "--set", "run.stuck_s=100", "--overwrite"});
  ASSERT_EQ(patient.process.exit_status, 0) << patient.process.err;
  EXPECT_EQ(patient.summary["outcome"], "timeout") << patient.summary.dump();
}

}  // namespace
}  // namespace crossplan::sim::testing
