#include "crossplan/sim/run_output.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "sim/support/run_binary.hpp"

// RoadPath has no default constructor (Path), and fields are being added: tests name the ones
// they need.
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"

namespace crossplan::sim {
namespace {

std::string read_all(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("crossplan_sim_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(RunSummary, HasExactlyTheIssueKeysInOrder) {
  RunSummary summary;
  summary.scenario = "roundabout";
  summary.seed = 3;
  summary.outcome = Outcome::kEgoLost;
  const auto j = to_json(summary);
  std::vector<std::string> keys;
  for (const auto& item : j.items()) {
    keys.push_back(item.key());
  }
  const std::vector<std::string>& expected = testing::issue_summary_keys();
  EXPECT_EQ(keys, expected);
  EXPECT_EQ(j["outcome"], "ego_lost");
  EXPECT_TRUE(j["time_to_goal_s"].is_null());
  EXPECT_TRUE(j["min_gap_m"].is_null());
}

TEST(RunSummary, WrittenFileParsesBack) {
  const auto dir = fresh_dir("summary");
  RunSummary summary;
  summary.scenario = "threeway";
  summary.outcome = Outcome::kGoal;
  summary.reached_goal = true;
  summary.time_to_goal_s = 12.5;
  summary.min_gap_m = 3.25;
  summary.normalized_reward = -1234.5;
  write_summary(dir / "summary.json", summary);
  EXPECT_FALSE(std::filesystem::exists(dir / "summary.json.tmp"));
  const auto j = nlohmann::json::parse(read_all(dir / "summary.json"));
  EXPECT_EQ(j["outcome"], "goal");
  EXPECT_DOUBLE_EQ(j["time_to_goal_s"].get<double>(), 12.5);
  EXPECT_DOUBLE_EQ(j["normalized_reward"].get<double>(), -1234.5);
  EXPECT_EQ(j.size(), testing::issue_summary_keys().size());
}

TEST(TrajectoryWriter, LongFormatRows) {
  const auto dir = fresh_dir("trajectory");
  {
    TrajectoryWriter writer(dir / "trajectory.csv");
    writer.write({0.5, "ego", true, 1.0, 2.0, 0.25, 8.0, -1.0, -12.5, 3.5, 2, {}, "leader"});
    writer.write(
        {0.5, "car1", false, 3.0, 4.0, -0.5, 7.0, {}, {}, {}, {}, {{"A>B", 0.75}, {"A>C", 0.25}}});
    writer.flush();
    // Visible before the writer closes: a killed run keeps its rows.
    const std::string partial = read_all(dir / "trajectory.csv");
    EXPECT_NE(partial.find("car1"), std::string::npos);
  }
  std::istringstream lines(read_all(dir / "trajectory.csv"));
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line, TrajectoryWriter::header());
  std::getline(lines, line);
  EXPECT_EQ(line, "0.5,ego,ego,1,2,0.25,8,-1,-12.5,3.5,2,,leader");  // the shield's rule last
  std::getline(lines, line);
  EXPECT_EQ(line, "0.5,car1,other,3,4,-0.5,7,,,,,A>B=0.75;A>C=0.25,");
}

TEST(ConfigIni, GroupsKeysBySection) {
  const auto dir = fresh_dir("config");
  write_config_ini(dir / "config.ini", {{"scenario.ego", "ego"},
                                        {"planner.episodes", "3000"},
                                        {"scenario.end_s", "60"},
                                        {"model.r_vel", "100"}});
  const std::string text = read_all(dir / "config.ini");
  const auto scenario = text.find("[scenario]\nego = ego\nend_s = 60\n");
  const auto planner = text.find("[planner]\nepisodes = 3000\n");
  const auto model = text.find("[model]\nr_vel = 100\n");
  ASSERT_NE(scenario, std::string::npos) << text;
  ASSERT_NE(planner, std::string::npos) << text;
  ASSERT_NE(model, std::string::npos) << text;
  EXPECT_LT(scenario, planner);
  EXPECT_LT(planner, model);
}

TEST(PathsJson, SamplesCentrelines) {
  const auto dir = fresh_dir("paths");
  road::PathSet set;
  set.junctions = {"J1"};
  road::RoadPath path{"a>b", "a", "b", {"a_0", ":J1_0_0", "b_0"}, geometry::Path({{0, 0}, {10, 0}}),
                      13.9,  2.0, 8.0};
  set.paths.push_back(path);
  set.overlap_coefficient = {1.0};
  write_paths_json(dir / "paths.json", set, 0, 2.5);
  const auto j = nlohmann::json::parse(read_all(dir / "paths.json"));
  EXPECT_EQ(j["ego_path"], "a>b");
  ASSERT_EQ(j["paths"].size(), 1u);
  const auto& points = j["paths"][0]["points"];
  ASSERT_EQ(points.size(), 5u);
  EXPECT_NEAR(points[4][0].get<double>(), 10.0, 1e-6);
  EXPECT_NEAR(points[2][0].get<double>(), 5.0, 1e-6);
}

}  // namespace
}  // namespace crossplan::sim
