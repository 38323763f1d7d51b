// sumo-gui (issue 11), under xvfb-run (a virtual display; tools/setup installs xvfb): a `--gui`
// run finishes and the screenshots it takes through TraCI (GUI::screenshot) show the planner's
// drawings in their colours (tests/app/data/png_colours.py; a view without drawings has none of
// them); with crossplan attached to a sumo-gui that another client started, the drawings exist
// during the run and are all gone once crossplan has left (counted by that client).
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "app/support/app_process.hpp"

namespace crossplan::app::testing {
namespace {

// xvfb-run with a 24-bit screen (its default is 8 bits, which would change the colours). -a
// searches a free display from -n on: start at one of our own (the default 99 races with other
// xvfb-runs started at the same time, e.g. by parallel test runs).
std::string xvfb() {
  return "xvfb-run -a -n " + std::to_string(100 + ::getpid() % 4000) +
         " -s '-screen 0 1280x1024x24' ";
}

bool have_xvfb() {
  return run_command("command -v xvfb-run").status == 0;
}

TEST(Gui, RunFinishesAndItsScreenshotsShowThePlannersView) {
  if (!have_xvfb()) {
    GTEST_SKIP() << "xvfb-run is not installed (tools/setup installs xvfb)";
  }
  const auto dir = fresh_dir("gui_run");
  const CommandResult r = run_command(xvfb() + quoted(crossplan_binary()) +
                                      " run sumo_scenarios/roundabout --gui --quit-on-end " +
                                      "--quiet --out " + quoted((dir / "run").string()) +
                                      " --screenshots " + quoted((dir / "shots").string()));
  ASSERT_EQ(r.status, 0) << r.output;
  const nlohmann::json summary = read_json(dir / "run" / "summary.json");
  EXPECT_EQ(summary["outcome"], "goal");
  const int steps = summary["planning_steps"];
  ASSERT_GT(steps, 10);
  // A screenshot from the middle of the planning steps at which the belief tracked other
  // vehicles (from trajectory.csv; SUMO writes each screenshot when it draws the next step, so
  // all but perhaps the last are there).
  std::vector<int> tracking_steps;
  int step = 0;
  for (const auto& row : read_csv(dir / "run" / "trajectory.csv")) {
    if (row.at("role") == "ego" && !row.at("tracked").empty()) {
      ++step;
      if (std::stoi(row.at("tracked")) > 0) {
        tracking_steps.push_back(step);
      }
    }
  }
  ASSERT_FALSE(tracking_steps.empty());
  char name[32];
  std::snprintf(name, sizeof name, "plan_%04d.png", tracking_steps[tracking_steps.size() / 2]);
  const auto png = dir / "shots" / name;
  ASSERT_TRUE(std::filesystem::exists(png)) << png;
  EXPECT_GT(std::filesystem::file_size(png), 1000u);
  const CommandResult colours =
      run_command("/usr/bin/python3 tests/app/data/png_colours.py " + quoted(png.string()));
  ASSERT_EQ(colours.status, 0) << colours.output;
  const nlohmann::json counts = nlohmann::json::parse(colours.output);
  EXPECT_GE(counts["width"].get<int>(), 500);
  EXPECT_GT(counts["plan"].get<int>(), 50) << "the ego's plan (green) is not drawn";
  EXPECT_GT(counts["intention"].get<int>(), 50) << "no other vehicle's path (red/magenta)";
}

TEST(Gui, AttachedSumoGuiGetsTheDrawingsAndLosesThemAtTheEnd) {
  if (!have_xvfb()) {
    GTEST_SKIP() << "xvfb-run is not installed (tools/setup installs xvfb)";
  }
  const auto dir = fresh_dir("gui_attach");
  const auto scenario = source_dir() / "sumo_scenarios" / "roundabout";
  const CommandResult r = run_command(
      xvfb() + std::string("/usr/bin/python3 tests/app/data/cosim_client.py --gui --crossplan ") +
      quoted(crossplan_binary()) + " --sumocfg " +
      quoted((scenario / "roundabout.sumocfg").string()) + " --report " +
      quoted((dir / "report.json").string()) + " --log-dir " + quoted((dir / "log").string()) +
      " -- " + quoted(scenario.string()) + " --quiet --out " + quoted((dir / "run").string()));
  ASSERT_EQ(r.status, 0) << r.output;
  const nlohmann::json report = read_json(dir / "report.json");
  std::ifstream err(dir / "log" / "err");
  const std::string why = "report " + report.dump() +
                          "\ncrossplan: " + std::string(std::istreambuf_iterator<char>(err), {});
  EXPECT_EQ(report["crossplan_status"], 0) << why;
  EXPECT_EQ(read_json(dir / "run" / "summary.json")["outcome"], "goal");
  // The plan (a polyline and one disc per step of the horizon, N = 5) and the other vehicles'
  // paths were drawn; nothing is left once crossplan has gone.
  EXPECT_GE(report["most_drawings"].get<int>(), 7) << why;
  EXPECT_EQ(report["drawings_left"], 0) << why;
}

// Without --quit-on-end the window stays open: sumo-gui runs with --delay and without
// --quit-on-end (its command line), crossplan waits after writing its files, and returns 0 once
// the window is gone (here: sumo-gui killed, as closing it would end it).
TEST(Gui, WindowStaysOpenUntilClosedWithoutQuitOnEnd) {
  if (!have_xvfb()) {
    GTEST_SKIP() << "xvfb-run is not installed (tools/setup installs xvfb)";
  }
  const auto dir = fresh_dir("gui_open");
  const auto scenario = dir / "scen";
  std::filesystem::copy(source_dir() / "sumo_scenarios" / "roundabout", scenario);
  const std::string d = dir.string();
  // Waits (polling, bounded at 300 s) for status.json to say done, then inspects and kills the
  // sumo-gui of this scenario copy.
  const std::string script =
      quoted(crossplan_binary()) + " run " + quoted(scenario.string()) +
      " --gui --delay 1 --quiet --out " + quoted(d + "/run") + " 2>" + quoted(d + "/err") +
      " & c=$!; i=0; while [ $i -lt 3000 ] && ! grep -q '\"done\"' " +
      quoted(d + "/run/status.json") + " 2>/dev/null; do sleep 0.1; i=$((i+1)); done; " +
      "g=$(pgrep -f " + quoted("^sumo-gui -c " + (scenario / "roundabout.sumocfg").string()) +
      " | head -n 1); tr '\\0' ' ' < /proc/$g/cmdline > " + quoted(d + "/gui_cmdline") +
      "; kill -0 $c && echo yes > " + quoted(d + "/waiting") + "; kill $g; wait $c; echo $? > " +
      quoted(d + "/status");
  const CommandResult r = run_command(xvfb() + "sh -c " + quoted(script));
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream cmdline_in(dir / "gui_cmdline");
  const std::string cmdline(std::istreambuf_iterator<char>(cmdline_in), {});
  EXPECT_NE(cmdline.find(" --delay 1"), std::string::npos) << cmdline;
  EXPECT_NE(cmdline.find(" --start"), std::string::npos) << cmdline;
  EXPECT_EQ(cmdline.find("--quit-on-end"), std::string::npos) << cmdline;
  EXPECT_TRUE(std::filesystem::exists(dir / "waiting")) << "crossplan returned before the window";
  std::ifstream status_in(dir / "status");
  int status = -1;
  status_in >> status;
  EXPECT_EQ(status, 0);
  EXPECT_EQ(read_json(dir / "run" / "summary.json")["outcome"], "goal");
  std::ifstream err_in(dir / "err");
  const std::string err(std::istreambuf_iterator<char>(err_in), {});
  EXPECT_NE(err.find("close the window to return"), std::string::npos) << err;
}

}  // namespace
}  // namespace crossplan::app::testing
