// A sweep's plan (grid expansion, ids, shards) and its results table (rows, resume, partial
// lines, quoting), against hand-computed expectations.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <unistd.h>

#include "crossplan/core/error.hpp"
#include "crossplan/sim/sweep.hpp"
#include "crossplan/sim/sweep_report.hpp"
#include "crossplan/sim/sweep_results.hpp"

namespace crossplan::sim {
namespace {

namespace fs = std::filesystem;

std::vector<GridAxis> two_axes() {
  return {parse_grid_axis("planner.horizon=1,3"), parse_grid_axis("model.r_crash=100, 1e4,5")};
}

TEST(SweepPlan, CrossProductInOrder) {
  const auto runs = expand_sweep({"sumo_scenarios/roundabout"}, two_axes(), {1, 2});
  ASSERT_EQ(runs.size(), 2u * 3u * 2u);
  EXPECT_EQ(runs[0].id, "roundabout__planner.horizon=1__model.r_crash=100__seed1");
  EXPECT_EQ(runs[1].seed, 2u);
  EXPECT_EQ(runs[2].settings[1].second, "1e4");  // values trimmed
  EXPECT_EQ(runs[6].settings[0].second, "3");    // the first axis is the outer one
  EXPECT_EQ(runs.back().id, "roundabout__planner.horizon=3__model.r_crash=5__seed2");
  std::set<std::string> ids;
  for (const auto& r : runs) {
    ids.insert(r.id);
    EXPECT_EQ(r.scenario, "sumo_scenarios/roundabout");
  }
  EXPECT_EQ(ids.size(), runs.size());
  // No axes: one run per seed and scenario.
  EXPECT_EQ(expand_sweep({"a", "b/"}, {}, {7}).size(), 2u);
  EXPECT_EQ(expand_sweep({"b/"}, {}, {7})[0].id, "b__seed7");
}

TEST(SweepPlan, BadGridsAndSeedsNameTheCulprit) {
  EXPECT_THROW(parse_grid_axis("planner.horizon"), core::Error);
  EXPECT_THROW(parse_grid_axis("=1,2"), core::Error);
  EXPECT_THROW(parse_grid_axis("k=1,,2"), core::Error);
  try {
    parse_grid_axis("planner.horizon=3,3");
    FAIL();
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("planner.horizon=3,3"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parse_seed_list("1,x"), core::Error);
  EXPECT_THROW(parse_seed_list("1,1"), core::Error);
  EXPECT_THROW(parse_seed_list("-1"), core::Error);
  EXPECT_EQ(parse_seed_list(" 4, 2"), (std::vector<std::uint64_t>{4, 2}));
  EXPECT_THROW(expand_sweep({"a"}, {parse_grid_axis("k=1"), parse_grid_axis("k=2")}, {1}),
               core::Error);
  EXPECT_THROW(expand_sweep({"a"}, {parse_grid_axis("k=a/b,a_b")}, {1}), core::Error);  // same id
  EXPECT_THROW(expand_sweep({}, {}, {1}), core::Error);
  EXPECT_THROW(expand_sweep({"a"}, {}, {}), core::Error);
}

TEST(SweepPlan, ShardsAreDisjointCompleteAndBalanced) {
  const auto runs = expand_sweep({"s"}, two_axes(), {1, 2, 3, 4, 5});  // 30 runs
  for (int n : {1, 2, 4, 7, 30, 31}) {
    std::multiset<std::string> seen;
    std::size_t smallest = runs.size(), largest = 0;
    for (int i = 1; i <= n; ++i) {
      const auto part =
          select_shard(runs, parse_shard(std::to_string(i) + "/" + std::to_string(n)));
      smallest = std::min(smallest, part.size());
      largest = std::max(largest, part.size());
      for (const auto& r : part) {
        seen.insert(r.id);
      }
    }
    EXPECT_EQ(seen.size(), runs.size()) << n;
    for (const auto& r : runs) {
      EXPECT_EQ(seen.count(r.id), 1u) << n << " " << r.id;
    }
    EXPECT_LE(largest - smallest, 1u) << n;
  }
  EXPECT_THROW(parse_shard("0/3"), core::Error);
  EXPECT_THROW(parse_shard("4/3"), core::Error);
  EXPECT_THROW(parse_shard("1"), core::Error);
  EXPECT_THROW(parse_shard("a/b"), core::Error);
}

std::vector<std::string> lines_of(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> out;
  std::string line;
  while (std::getline(in, line)) {
    out.push_back(line);
  }
  return out;
}

TEST(SweepResults, AppendsResumesAndDropsAPartialLine) {
  const fs::path dir =
      fs::temp_directory_path() / ("sweep_results_test_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path file = dir / "results.csv";
  const auto runs = expand_sweep({"s"}, {parse_grid_axis("planner.horizon=1,3")}, {1});
  {
    SweepResults results(file, {"planner.horizon"});
    EXPECT_EQ(results.rows(), 0u);
    nlohmann::json summary = {{"outcome", "goal"},         {"crashed", false},
                              {"time_to_goal_s", nullptr}, {"normalized_reward", -12.5},
                              {"scenario", "ignored"},     {"seed", 99}};
    results.append(runs[0], 0, "", summary);
    results.append(runs[1], 2, "error: model.r_crash = -1: must be >= 0,\nsecond line", nullptr);
  }
  auto lines = lines_of(file);
  ASSERT_EQ(lines.size(), 3u);
  const std::vector<std::string> columns = summary_columns();
  EXPECT_EQ(std::find(columns.begin(), columns.end(), "scenario"), columns.end());
  EXPECT_NE(std::find(columns.begin(), columns.end(), "foe_emergency_brakes"), columns.end());
  EXPECT_EQ(lines[0].rfind("id,scenario,planner.horizon,seed,exit_code,error,", 0), 0u) << lines[0];
  // Keys the summary lacks (dt_s) are empty; scenario and seed come from the plan.
  EXPECT_EQ(lines[1].rfind("s__planner.horizon=1__seed1,s,1,1,0,,,goal,false,", 0), 0u) << lines[1];
  // The failed run: quoted error on one line, empty figures.
  EXPECT_NE(lines[2].find(",2,\"error: model.r_crash = -1: must be >= 0, second line\","),
            std::string::npos)
      << lines[2];
  // A kill mid-write leaves a partial line: dropped on reopening; done ids are resumed.
  {
    std::ofstream append(file, std::ios::app);
    append << "s__planner.horizon=9__seed1,s,9";
  }
  SweepResults resumed(file, {"planner.horizon"});
  EXPECT_EQ(resumed.rows(), 2u);
  EXPECT_TRUE(resumed.done(runs[0].id));
  EXPECT_TRUE(resumed.done(runs[1].id));
  EXPECT_FALSE(resumed.done("s__planner.horizon=9__seed1"));
  EXPECT_EQ(lines_of(file).size(), 3u);
  // Another sweep's table is refused.
  EXPECT_THROW(SweepResults(file, {"model.r_crash"}), core::Error);
  fs::remove_all(dir);
}

TEST(SweepResults, CsvFieldQuotesOnlyWhenNeeded) {
  EXPECT_EQ(csv_field("plain"), "plain");
  EXPECT_EQ(csv_field("a,b"), "\"a,b\"");
  EXPECT_EQ(csv_field("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csv_field(""), "");
}

// The report against hand-computed figures: 1 crash in 3 completed runs has the Wilson interval
// [0.0615, 0.7923] (the published value for 1/3 at 95 %).
TEST(SweepReport, FiguresPerConfigurationMatchAHandComputation) {
  const fs::path dir =
      fs::temp_directory_path() / ("sweep_report_test_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto runs = expand_sweep({"s"}, {parse_grid_axis("planner.horizon=1,3")}, {1, 2, 3, 4});
  {
    SweepResults results(dir / "results.csv", {"planner.horizon"});
    const auto summary = [](double reward, bool crashed, bool goal, double t) {
      nlohmann::json j = {{"crashed", crashed},
                          {"sumo_collisions", 0},
                          {"reached_goal", goal},
                          {"time_to_goal_s", goal ? nlohmann::json(t) : nlohmann::json(nullptr)},
                          {"normalized_reward", reward},
                          {"foe_emergency_brakes", crashed ? 2 : 0},
                          {"planning_ms_median", 4.0},
                          {"realtime_factor", 0.01}};
      return j;
    };
    results.append(runs[0], 0, "", summary(-10.0, false, true, 10.0));
    results.append(runs[1], 0, "", summary(-20.0, true, false, 0.0));
    results.append(runs[2], 0, "", summary(-30.0, false, true, 20.0));
    results.append(runs[3], 2, "error: bad, really", nullptr);
    for (int k = 4; k < 8; ++k) {
      results.append(runs[static_cast<std::size_t>(k)], 0, "", summary(-5.0, false, true, 8.0));
    }
  }
  const SweepReport report = report_of({dir / "results.csv"});
  ASSERT_EQ(report.key_columns, (std::vector<std::string>{"scenario", "planner.horizon"}));
  ASSERT_EQ(report.configurations.size(), 2u);
  const ConfigurationFigures& a = report.configurations[0];
  EXPECT_EQ(a.key, (std::vector<std::string>{"s", "1"}));
  EXPECT_EQ(a.runs, 4);
  EXPECT_EQ(a.failed, 1);
  EXPECT_EQ(a.crashes, 1);
  EXPECT_NEAR(a.crash_rate, 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(a.crash_rate_95.low, 0.0615, 5e-5);
  EXPECT_NEAR(a.crash_rate_95.high, 0.7923, 5e-5);
  EXPECT_NEAR(a.mean_normalized_reward, -20.0, 1e-12);
  EXPECT_NEAR(a.stderr_normalized_reward, 10.0 / std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(a.goal_rate, 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(a.mean_time_to_goal_s, 15.0, 1e-12);
  EXPECT_EQ(a.foe_emergency_brakes, 2);
  const ConfigurationFigures& b = report.configurations[1];
  EXPECT_EQ(b.crashes, 0);
  EXPECT_NEAR(b.crash_rate_95.low, 0.0, 1e-12);
  EXPECT_NEAR(b.crash_rate_95.high, 0.4899, 5e-5);  // Wilson 0/4
  EXPECT_NEAR(b.stderr_normalized_reward, 0.0, 1e-12);
  const std::string csv = summary_csv(report);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "scenario,planner.horizon,runs,failed,crashes,crash_rate,crash_rate_low95,"
            "crash_rate_high95,mean_normalized_reward,stderr_normalized_reward,goal_rate,"
            "mean_time_to_goal_s,foe_emergency_brakes,planning_ms_median,realtime_factor");
  EXPECT_NE(csv.find("\ns,1,4,1,1,"), std::string::npos) << csv;
  EXPECT_EQ(parse_csv_line("a,\"b,\"\"c\"\"\",,d"),
            (std::vector<std::string>{"a", "b,\"c\"", "", "d"}));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace crossplan::sim
