// `crossplan run --traci-port` (issue 11): crossplan as the second TraCI client of a SUMO that a
// Python TraCI script (tests/app/data/cosim_client.py) starts with --num-clients 2 and steps too.
// Oracles: SUMO itself (the vehicle the script holds at 5 m/s is seen at exactly 5 m/s by
// crossplan), the script's own record (it steps on after crossplan has left), and the files.
#include <gtest/gtest.h>

#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <string>

#include "app/support/app_process.hpp"

namespace crossplan::app::testing {
namespace {

struct CoSimulation {
  CommandResult script;
  nlohmann::json report;  // the script's
  std::filesystem::path run_dir;
  std::string crossplan_log;  // its stdout and stderr
};

// Runs the script on a bundled scenario; crossplan_args after the scenario dir (or, with
// `sumocfg_and_ego`, after --sumocfg FILE --ego ego instead of the dir).
CoSimulation cosimulate(const std::string& name, const std::string& scenario,
                        const std::string& script_args, const std::string& crossplan_args = "",
                        bool sumocfg_and_ego = false) {
  const auto dir = fresh_dir("attach_" + name);
  const auto scenario_dir = source_dir() / "sumo_scenarios" / scenario;
  const auto sumocfg = scenario_dir / (scenario + ".sumocfg");
  const std::string target = sumocfg_and_ego
                                 ? "--sumocfg " + quoted(sumocfg.string()) + " --ego ego"
                                 : quoted(scenario_dir.string());
  CoSimulation c;
  c.run_dir = dir / "run";
  c.script = run_command("/usr/bin/python3 tests/app/data/cosim_client.py --crossplan " +
                         quoted(crossplan_binary()) + " --sumocfg " + quoted(sumocfg.string()) +
                         " --report " + quoted((dir / "report.json").string()) + " --log-dir " +
                         quoted((dir / "log").string()) + " " + script_args + " -- " + target +
                         " --quiet --out " + quoted(c.run_dir.string()) + " " + crossplan_args);
  if (std::filesystem::exists(dir / "report.json")) {
    c.report = read_json(dir / "report.json");
  }
  for (const char* file : {"out", "err"}) {
    std::ifstream in(dir / "log" / file);
    c.crossplan_log += std::string(std::istreambuf_iterator<char>(in), {});
  }
  return c;
}

// trajectory.csv is complete rows only (every column present, times non-decreasing, not after
// `last_time_s`); returns them.
std::vector<std::map<std::string, std::string>> valid_rows(const std::filesystem::path& dir,
                                                           double last_time_s) {
  const auto rows = read_csv(dir / "trajectory.csv");
  double t = -1.0;
  for (const auto& row : rows) {
    EXPECT_EQ(row.size(), 13u);  // TrajectoryWriter::header()'s columns
    const double time = std::stod(row.at("time_s"));
    EXPECT_GE(time, t);
    EXPECT_LE(time, last_time_s + 1e-9);
    EXPECT_FALSE(row.at("id").empty());
    std::stod(row.at("speed_mps"));
    t = time;
  }
  return rows;
}

TEST(Attach, TwoClientsCoSimulateAndBothFinish) {
  const CoSimulation c = cosimulate("two_clients", "roundabout", "--hold foe2 --hold-speed 5");
  ASSERT_EQ(c.script.status, 0) << c.script.output;
  ASSERT_EQ(c.report["crossplan_status"], 0) << c.crossplan_log;
  EXPECT_EQ(c.report["sumo_status"], 0);
  const nlohmann::json summary = read_json(c.run_dir / "summary.json");
  EXPECT_EQ(summary["outcome"], "goal");
  // crossplan saw what the other client did: foe2 held at 5 m/s (it brakes at its decel,
  // 2.5 m/s², from its departure speed first).
  const auto rows = valid_rows(c.run_dir, c.report["last_time_s"]);
  int held = 0;
  double last_row_s = 0.0;
  for (const auto& row : rows) {
    last_row_s = std::stod(row.at("time_s"));
    if (row.at("id") == "foe2" && last_row_s >= 2.0) {
      EXPECT_NEAR(std::stod(row.at("speed_mps")), 5.0, 1e-6) << "t = " << last_row_s;
      ++held;
    }
  }
  EXPECT_GT(held, 10);
  // The script stepped on alone after crossplan left (SUMO was not closed under it), to the
  // scenario's end (60 s) or its last vehicle.
  EXPECT_GT(c.report["last_time_s"].get<double>(), last_row_s + 1.0);
  // A headless SUMO gets no drawings.
  EXPECT_EQ(c.report["most_drawings"], 0);
}

TEST(Attach, AnySumocfgWithItsEgo) {
  const CoSimulation c =
      cosimulate("sumocfg", "roundabout", "--hold foe2 --hold-speed 5", "", true);
  ASSERT_EQ(c.script.status, 0) << c.script.output;
  ASSERT_EQ(c.report["crossplan_status"], 0) << c.crossplan_log;
  EXPECT_EQ(read_json(c.run_dir / "summary.json")["outcome"], "goal");
  EXPECT_GT(c.report["last_time_s"].get<double>(),
            std::stod(valid_rows(c.run_dir, c.report["last_time_s"]).back().at("time_s")));
}

// SUMO killed mid-run (in each phase): outcome sumo_closed, exit 0, the files of the steps done.
nlohmann::json killed_run(const std::string& name, const std::string& scenario, double kill_at,
                          const std::string& crossplan_args = "") {
  const CoSimulation c =
      cosimulate(name, scenario, "--kill-at " + std::to_string(kill_at), crossplan_args);
  EXPECT_EQ(c.script.status, 0) << c.script.output;
  EXPECT_EQ(c.report["killed"], true);
  EXPECT_EQ(c.report["crossplan_status"], 0) << c.crossplan_log;
  EXPECT_NE(c.crossplan_log.find("SUMO closed the connection"), std::string::npos)
      << c.crossplan_log;
  const nlohmann::json summary = read_json(c.run_dir / "summary.json");
  EXPECT_EQ(summary["outcome"], "sumo_closed");
  EXPECT_EQ(read_json(c.run_dir / "status.json")["status"], "done");
  const auto rows = valid_rows(c.run_dir, kill_at);
  int ego_rows = 0;
  for (const auto& row : rows) {
    ego_rows += row.at("role") == "ego" ? 1 : 0;
  }
  // Every decision has its row but the one of the period SUMO closed in.
  EXPECT_GE(ego_rows, summary["planning_steps"].get<int>() - 1);
  return summary;
}

TEST(Attach, SumoKilledBeforeTheEgoDeparts) {
  // roundabout_random's ego departs at 20 s.
  const nlohmann::json s = killed_run("killed_startup", "roundabout_random", 5.0);
  EXPECT_EQ(s["planning_steps"], 0);
}

TEST(Attach, SumoKilledDuringControl) {
  const nlohmann::json s = killed_run("killed_control", "roundabout", 3.0);
  EXPECT_GT(s["planning_steps"].get<int>(), 0);
  EXPECT_EQ(s["reached_goal"], false);
}

TEST(Attach, SumoKilledAfterTheGoal) {
  // The roundabout's ego reaches its goal at about 35 s; --continue lets SUMO drive it on.
  const nlohmann::json s = killed_run("killed_after", "roundabout", 40.0, "--continue");
  EXPECT_EQ(s["reached_goal"], true);
  EXPECT_FALSE(s["time_to_goal_s"].is_null());
}

TEST(Attach, BenchWorldTimesTheSecondClient) {
  const auto dir = fresh_dir("attach_bench");
  const auto scenario = source_dir() / "sumo_scenarios" / "roundabout";
  const CommandResult r = run_command(
      "/usr/bin/python3 tests/app/data/cosim_client.py --idle --command bench-world --crossplan " +
      quoted(crossplan_binary()) + " --sumocfg " +
      quoted((scenario / "roundabout.sumocfg").string()) + " --end 5 --report " +
      quoted((dir / "report.json").string()) + " --log-dir " + quoted((dir / "log").string()) +
      " -- " + quoted(scenario.string()) + " --seconds 5");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(read_json(dir / "report.json")["crossplan_status"], 0);
  std::ifstream in(dir / "log" / "out");
  const std::string out(std::istreambuf_iterator<char>(in), {});
  EXPECT_NE(out.find("\nattached "), std::string::npos) << out;
  EXPECT_EQ(out.find("libsumo"), std::string::npos) << out;
}

int unused_port() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  address.sin_port = 0;
  socklen_t length = sizeof address;
  EXPECT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address), 0);
  EXPECT_EQ(::getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length), 0);
  ::close(fd);  // nothing listens there now
  return ntohs(address.sin_port);
}

TEST(Attach, UnreachablePortIsAClearError) {
  const int port = unused_port();
  const auto dir = fresh_dir("attach_unreachable");
  const CommandResult r =
      run_command(quoted(crossplan_binary()) + " run sumo_scenarios/roundabout --quiet --out " +
                  quoted((dir / "run").string()) + " --traci-port " + std::to_string(port) +
                  " --traci-timeout 1");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("cannot reach SUMO at localhost:" + std::to_string(port)),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "run" / "summary.json"));
}

TEST(Attach, ConnectionOptionsAreChecked) {
  const std::string run = quoted(crossplan_binary()) + " run sumo_scenarios/roundabout --quiet ";
  const struct {
    std::string args;
    std::string needle;
  } cases[] = {
      {"--client-order 2", "--client-order needs --traci-port"},
      {"--traci-timeout 3", "--traci-timeout needs --traci-port"},
      {"--traci-port 0", "--traci-port: must be in [1, 65535], got 0"},
      {"--traci-port 8813 --client-order 0", "--client-order: must be in [1, 1000], got 0"},
      {"--traci-port 8813 --traci-timeout 0", "--traci-timeout: must be in [0.001, 3600], got 0"},
      {"--traci-port 8813 --traci-timeout inf", "--traci-timeout: 'inf' is not a finite number"},
      {"--traci-port -1", "--traci-port: must be in [1, 65535], got -1"},
      {"--gui --delay 3600001", "--delay: must be in [0, 3600000], got 3600001"},
      {"--traci-port 8813 --gui", "give one of them"},
      {"--traci-port 8813 --world libsumo", "needs --world libtraci"},
      {"--delay 10", "--delay needs --gui"},
      {"--quit-on-end", "--quit-on-end needs --gui"},
      {"--world carla", "--world carla"},
  };
  for (const auto& c : cases) {
    const CommandResult r = run_command(run + c.args);
    EXPECT_EQ(r.status, 2) << c.args << ": " << r.output;
    EXPECT_NE(r.output.find(c.needle), std::string::npos) << c.args << ": " << r.output;
  }
}

TEST(Attach, GuiWithoutDisplaySuggestsXvfbRun) {
  const CommandResult r = run_command("env -u DISPLAY " + quoted(crossplan_binary()) +
                                      " run sumo_scenarios/roundabout --quiet --gui");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("DISPLAY is not set"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("xvfb-run"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace crossplan::app::testing
