// Issue 8 item 8, the creeping standoff in SUMO's closed loop: on the bundled four-way junction
// the ego creeps at 1.5 m/s, 4 m before its stop line (the minor road S_in), while a priority car
// from E_in turns left across its path (E_in -> S_out). The ego must decide before the junction:
// it never stands with its front past the stop line until its rear has left the junction (SUMO's
// drivers wait for a vehicle already on the junction, so standing there is a standoff), and it
// reaches the goal. Run with model.commit_to_crossings=1 (commitment with zones from the junction
// entry). With the paper's action set (the default, commit_to_crossings=0) the ego crept 6.3 m
// (seed 1) and 4.3 m (seed 2) into the junction and stood there until the time limit while the
// turner waited for it; with commitment zones starting where the lanes overlap (before 18 Dec) it
// stood 2.3 m in (seeds 1 and 2, timeout).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "sim/support/run_binary.hpp"

namespace crossplan::sim::testing {
namespace {

namespace fs = std::filesystem;

constexpr double kEgoLength_m = 5.0;
constexpr double kStandingMps = 0.1;

fs::path standoff_scenario(const fs::path& dir) {
  fs::create_directories(dir);
  const fs::path source = scenario_dir("fourway");
  for (const char* name : {"fourway.net.xml", "fourway.sumocfg"}) {
    fs::copy_file(source / name, dir / name);
  }
  // S_in is 112.8 m long: the ego's front departs 4 m before the stop line.
  std::ofstream(dir / "fourway.rou.xml") << R"(<?xml version="1.0" encoding="UTF-8"?>
<routes>
  <vType id="ego_car" length="5.0" width="1.8" minGap="2.5" accel="2.6" decel="4.5" sigma="0" speedDev="0"/>
  <vType id="car" length="5.0" width="1.8" minGap="2.5" accel="2.6" decel="4.5" sigma="0.5" speedDev="0.1"/>
  <route id="ego_route" edges="S_in N_out"/>
  <route id="left_across" edges="E_in S_out"/>
  <vehicle id="turner" type="car" route="left_across" depart="0" departPos="95" departSpeed="10"/>
  <vehicle id="ego" type="ego_car" route="ego_route" depart="0" departPos="108.8" departSpeed="1.5"/>
</routes>
)";
  std::ofstream(dir / "scenario.ini")
      << "[scenario]\nsumocfg = fourway.sumocfg\nego = ego\njunctions = C\nend_s = 40\n";
  return dir;
}

// A path of paths.json: its points (evenly spaced along the centreline) and area interval.
struct PathLine {
  std::vector<std::pair<double, double>> points;
  double area_entry_m = 0.0;
  double area_exit_m = 0.0;

  // Arc length of the point of the polyline closest to (x, y).
  double project(double x, double y) const {
    double best_d2 = std::numeric_limits<double>::infinity();
    double best_s = 0.0;
    double s = 0.0;
    for (std::size_t i = 0; i + 1 < points.size(); ++i) {
      const auto [ax, ay] = points[i];
      const auto [bx, by] = points[i + 1];
      const double len = std::hypot(bx - ax, by - ay);
      const double t =
          len > 0.0
              ? std::clamp(((x - ax) * (bx - ax) + (y - ay) * (by - ay)) / (len * len), 0.0, 1.0)
              : 0.0;
      const double d2 = std::pow(ax + t * (bx - ax) - x, 2) + std::pow(ay + t * (by - ay) - y, 2);
      if (d2 < best_d2) {
        best_d2 = d2;
        best_s = s + t * len;
      }
      s += len;
    }
    return best_s;
  }
};

PathLine ego_path(const fs::path& run) {
  const auto j = read_json(run / "paths.json");
  for (const auto& p : j["paths"]) {
    if (p["id"] == j["ego_path"]) {
      PathLine line;
      for (const auto& xy : p["points"]) {
        line.points.emplace_back(xy[0].get<double>(), xy[1].get<double>());
      }
      line.area_entry_m = p["area_entry_m"].get<double>();
      line.area_exit_m = p["area_exit_m"].get<double>();
      return line;
    }
  }
  ADD_FAILURE() << "no ego path in " << run / "paths.json";
  return {};
}

// The first time the ego stood inside the junction (front past the stop line, rear not yet past
// the junction's exit), as "t = ... s, front ... m past the stop line"; empty if it never did.
std::string stood_inside(const fs::path& run) {
  const PathLine line = ego_path(run);
  for (const auto& row : read_csv(run / "trajectory.csv")) {
    if (row.at("role") != "ego" || std::stod(row.at("speed_mps")) >= kStandingMps) {
      continue;
    }
    const double centre = line.project(std::stod(row.at("x_m")), std::stod(row.at("y_m")));
    const double front = centre + 0.5 * kEgoLength_m;
    const double rear = centre - 0.5 * kEgoLength_m;
    if (front > line.area_entry_m + 0.05 && rear < line.area_exit_m) {
      return "t = " + row.at("time_s") + " s, front " + std::to_string(front - line.area_entry_m) +
             " m past the stop line";
    }
  }
  return "";
}

class CreepingStandoff : public ::testing::TestWithParam<int> {};

TEST_P(CreepingStandoff, EgoNeverStandsInsideTheJunctionAndGetsThrough) {
  const int seed = GetParam();
  const fs::path dir = fresh_dir("creeping_standoff_" + std::to_string(seed));
  const fs::path scenario = standoff_scenario(dir / "scenario");
  const fs::path out = dir / "run";
  const ProcessResult run =
      run_crossplan({"run", scenario.string(), "--seed", std::to_string(seed), "--out",
                     out.string(), "--quiet", "--set", "model.commit_to_crossings=1"});
  ASSERT_EQ(run.exit_status, 0) << run.err;
  const auto s = read_json(out / "summary.json");
  EXPECT_EQ(stood_inside(out), "") << s.dump();
  EXPECT_FALSE(s["crashed"].get<bool>()) << s.dump();
  EXPECT_EQ(s["sumo_collisions"].get<int>(), 0) << s.dump();
  EXPECT_EQ(s["foe_emergency_brakes"].get<int>(), 0) << s.dump();
  EXPECT_EQ(s["outcome"], "goal") << s.dump();
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Commitment, CreepingStandoff, ::testing::Values(1, 2, 3));

}  // namespace
}  // namespace crossplan::sim::testing
