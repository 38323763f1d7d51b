// A sweep's report: results.csv grouped by configuration (sweep_report.hpp).
#include "crossplan/sim/sweep_report.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>

#include "crossplan/core/error.hpp"
#include "crossplan/core/text.hpp"
#include "crossplan/sim/csv.hpp"
#include "crossplan/sim/sweep_results.hpp"

namespace crossplan::sim {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};

Table read_table(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) {
    throw core::Error("report: cannot read " + path.string());
  }
  Table t;
  std::string line;
  if (!std::getline(in, line)) {
    throw core::Error("report: " + path.string() + " is empty");
  }
  t.header = parse_csv_line(line);
  int number = 1;
  while (std::getline(in, line)) {
    ++number;
    t.rows.push_back(parse_csv_line(line));
    if (t.rows.back().size() != t.header.size()) {
      throw core::Error("report: " + path.string() + " line " + std::to_string(number) + " has " +
                        std::to_string(t.rows.back().size()) + " fields, the header " +
                        std::to_string(t.header.size()));
    }
  }
  return t;
}

std::size_t column(const Table& t, const std::string& name, const std::filesystem::path& path) {
  const auto it = std::find(t.header.begin(), t.header.end(), name);
  if (it == t.header.end()) {
    throw core::Error("report: " + path.string() + " has no column " + name +
                      " (not a crossplan sweep's results.csv?)");
  }
  return static_cast<std::size_t>(it - t.header.begin());
}

// Accumulates one configuration's rows.
struct Accumulator {
  ConfigurationFigures figures;
  int completed = 0;
  int goals = 0;
  std::vector<double> rewards;
  double time_to_goal_sum = 0.0;
  double planning_sum = 0.0;
  double realtime_sum = 0.0;
};

double number(const std::string& text, const std::string& what) {
  return text.empty() ? 0.0 : core::parse_double(text, what);
}

void finish(Accumulator& a) {
  ConfigurationFigures& f = a.figures;
  const double n = a.completed;
  f.crash_rate = a.completed > 0 ? f.crashes / n : kNaN;
  f.crash_rate_95 = wilson_interval(f.crashes, a.completed);
  f.goal_rate = a.completed > 0 ? a.goals / n : kNaN;
  f.mean_time_to_goal_s = a.goals > 0 ? a.time_to_goal_sum / a.goals : kNaN;
  f.mean_planning_ms_median = a.completed > 0 ? a.planning_sum / n : kNaN;
  f.mean_realtime_factor = a.completed > 0 ? a.realtime_sum / n : kNaN;
  double mean = 0.0;
  for (double r : a.rewards) {
    mean += r;
  }
  mean = a.rewards.empty() ? kNaN : mean / n;
  double ss = 0.0;
  for (double r : a.rewards) {
    ss += (r - mean) * (r - mean);
  }
  f.mean_normalized_reward = mean;
  f.stderr_normalized_reward = a.rewards.size() > 1 ? std::sqrt(ss / (n - 1.0)) / std::sqrt(n)
                                                    : (a.rewards.size() == 1 ? 0.0 : kNaN);
}

std::string cell(double v) {
  return std::isnan(v) ? "" : core::format_double(v);
}

}  // namespace

Interval wilson_interval(int successes, int n) {
  if (n <= 0) {
    return {kNaN, kNaN};
  }
  constexpr double z = 1.959963984540054;
  const double p = static_cast<double>(successes) / n;
  const double denominator = 1.0 + z * z / n;
  const double centre = (p + z * z / (2.0 * n)) / denominator;
  const double half = z * std::sqrt(p * (1.0 - p) / n + z * z / (4.0 * n * n)) / denominator;
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

SweepReport report_of(const std::vector<std::filesystem::path>& results) {
  if (results.empty()) {
    throw core::Error("report: no results table");
  }
  SweepReport report;
  std::vector<std::string> header;
  std::map<std::vector<std::string>, std::size_t> index;
  std::vector<Accumulator> acc;
  for (const auto& path : results) {
    const Table t = read_table(path);
    if (header.empty()) {
      header = t.header;
    } else if (t.header != header) {
      throw core::Error("report: " + path.string() + " has other columns than " +
                        results.front().string());
    }
    const std::size_t first = column(t, "scenario", path);
    const std::size_t seed = column(t, "seed", path);
    const std::size_t exit_code = column(t, "exit_code", path);
    const std::size_t crashed = column(t, "crashed", path);
    const std::size_t collisions = column(t, "sumo_collisions", path);
    const std::size_t goal = column(t, "reached_goal", path);
    const std::size_t time = column(t, "time_to_goal_s", path);
    const std::size_t reward = column(t, "normalized_reward", path);
    const std::size_t brakes = column(t, "foe_emergency_brakes", path);
    const std::size_t planning = column(t, "planning_ms_median", path);
    const std::size_t realtime = column(t, "realtime_factor", path);
    report.key_columns.assign(t.header.begin() + static_cast<long>(first),
                              t.header.begin() + static_cast<long>(seed));
    for (const auto& row : t.rows) {
      std::vector<std::string> key(row.begin() + static_cast<long>(first),
                                   row.begin() + static_cast<long>(seed));
      auto [it, added] = index.emplace(key, acc.size());
      if (added) {
        acc.emplace_back();
        acc.back().figures.key = key;
      }
      Accumulator& a = acc[it->second];
      ++a.figures.runs;
      if (row[exit_code] != "0") {
        ++a.figures.failed;
        continue;
      }
      ++a.completed;
      const std::string where = path.string() + " (" + row[0] + ")";
      if (row[crashed] == "true" || number(row[collisions], where) > 0.0) {
        ++a.figures.crashes;
      }
      if (row[goal] == "true") {
        ++a.goals;
        a.time_to_goal_sum += number(row[time], where);
      }
      a.rewards.push_back(number(row[reward], where));
      a.figures.foe_emergency_brakes += static_cast<int>(number(row[brakes], where));
      a.planning_sum += number(row[planning], where);
      a.realtime_sum += number(row[realtime], where);
    }
  }
  for (auto& a : acc) {
    finish(a);
    report.configurations.push_back(a.figures);
  }
  return report;
}

std::string summary_csv(const SweepReport& report) {
  std::vector<std::string> header = report.key_columns;
  for (const char* name :
       {"runs", "failed", "crashes", "crash_rate", "crash_rate_low95", "crash_rate_high95",
        "mean_normalized_reward", "stderr_normalized_reward", "goal_rate", "mean_time_to_goal_s",
        "foe_emergency_brakes", "planning_ms_median", "realtime_factor"}) {
    header.emplace_back(name);
  }
  std::string text = csv_row(header);
  for (const auto& f : report.configurations) {
    std::vector<std::string> row = f.key;
    for (const std::string& v :
         {std::to_string(f.runs), std::to_string(f.failed), std::to_string(f.crashes),
          cell(f.crash_rate), cell(f.crash_rate_95.low), cell(f.crash_rate_95.high),
          cell(f.mean_normalized_reward), cell(f.stderr_normalized_reward), cell(f.goal_rate),
          cell(f.mean_time_to_goal_s), std::to_string(f.foe_emergency_brakes),
          cell(f.mean_planning_ms_median), cell(f.mean_realtime_factor)}) {
      row.push_back(v);
    }
    text += csv_row(row);
  }
  return text;
}

}  // namespace crossplan::sim
