#pragma once
// A sweep's report (issue 10; README § Sweeps): results.csv rows grouped by configuration (the
// scenario and every swept key: the columns between `scenario` and `seed`), with the figures
// the paper reports per configuration.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace crossplan::sim {

// The 95 % Wilson score interval (z = 1.959964) of a binomial proportion, successes of n; both
// bounds NaN for n = 0.
struct Interval {
  double low = 0.0;
  double high = 0.0;
};
Interval wilson_interval(int successes, int n);

struct ConfigurationFigures {
  std::vector<std::string> key;  // scenario, then the swept values (the table's key columns)
  int runs = 0;                  // rows, failed ones included
  int failed = 0;                // exit code != 0
  int crashes = 0;               // completed runs with crashed or sumo_collisions > 0
  Interval crash_rate_95;        // Wilson, over the completed runs
  double crash_rate = 0.0;
  double mean_normalized_reward = 0.0;  // over the completed runs
  double stderr_normalized_reward = 0.0;
  double goal_rate = 0.0;
  double mean_time_to_goal_s = 0.0;  // over the runs that reached the goal (NaN if none)
  int foe_emergency_brakes = 0;      // total
  double mean_planning_ms_median = 0.0;
  double mean_realtime_factor = 0.0;
};

struct SweepReport {
  std::vector<std::string> key_columns;              // "scenario", then the swept keys
  std::vector<ConfigurationFigures> configurations;  // in the order they first appear
};

// Reads one or more results tables (e.g. a sweep's shard files) with the same header; core::Error
// naming the file if one is missing, empty or has another header, or a row has the wrong number
// of fields.
SweepReport report_of(const std::vector<std::filesystem::path>& results);

// DIR/summary.csv: the key columns, then runs, failed, crashes, crash_rate, crash_rate_low95,
// crash_rate_high95, mean_normalized_reward, stderr_normalized_reward, goal_rate,
// mean_time_to_goal_s, foe_emergency_brakes, planning_ms_median, realtime_factor.
std::string summary_csv(const SweepReport& report);

}  // namespace crossplan::sim
