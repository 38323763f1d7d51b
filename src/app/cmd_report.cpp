// `crossplan report DIR` (issue 10; README § Sweeps): a sweep's results grouped by configuration
// into DIR/summary.csv (sim/sweep_report.hpp), and the same table on stdout.
#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

#include "command.hpp"
#include "command_line.hpp"
#include "crossplan/core/error.hpp"
#include "crossplan/sim/run_output.hpp"
#include "crossplan/sim/sweep_report.hpp"

namespace crossplan::app {
namespace {

namespace po = boost::program_options;
namespace fs = std::filesystem;

// DIR/results.csv, else every DIR/results-shard-*.csv (a sharded sweep), sorted by name.
std::vector<fs::path> results_tables(const fs::path& dir) {
  if (!fs::is_directory(dir)) {
    throw core::Error(dir.string() + ": not a directory (give a sweep's --out directory)");
  }
  if (fs::exists(dir / "results.csv")) {
    return {dir / "results.csv"};
  }
  std::vector<fs::path> shards;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("results-shard-", 0) == 0 && entry.path().extension() == ".csv") {
      shards.push_back(entry.path());
    }
  }
  if (shards.empty()) {
    throw core::Error(dir.string() +
                      ": no results.csv (nor results-shard-*.csv): not a sweep's "
                      "directory, or no run has finished yet");
  }
  std::sort(shards.begin(), shards.end());
  return shards;
}

void print_table(const sim::SweepReport& report) {
  for (const auto& key : report.key_columns) {
    std::cout << key << "  ";
  }
  std::cout << "| runs failed crash_rate [95% CI]  reward ± se  goal_rate  t_goal_s  "
               "foe_ebrakes  plan_ms\n";
  std::cout << std::fixed;
  for (const auto& f : report.configurations) {
    for (const auto& value : f.key) {
      std::cout << value << "  ";
    }
    std::cout << "| " << f.runs << " " << f.failed << " " << std::setprecision(2) << f.crash_rate
              << " [" << f.crash_rate_95.low << ", " << f.crash_rate_95.high << "]  "
              << std::setprecision(1) << f.mean_normalized_reward << " ± "
              << f.stderr_normalized_reward << "  " << std::setprecision(2) << f.goal_rate << "  "
              << std::setprecision(1) << f.mean_time_to_goal_s << "  " << f.foe_emergency_brakes
              << "  " << std::setprecision(2) << f.mean_planning_ms_median << "\n";
  }
}

int run_report(const std::vector<std::string>& args) {
  po::options_description options("crossplan report DIR");
  options.add_options()("help,h", "this help");
  std::string dir;
  const po::variables_map vm = parse_with_positional(args, options, dir);
  if (vm.count("help")) {
    std::cout << options
              << "\nReads DIR/results.csv (or DIR/results-shard-*.csv) of `crossplan sweep` and "
                 "writes DIR/summary.csv: per configuration runs, failures, crash rate with its "
                 "95 % Wilson interval, mean normalized reward ± standard error, goal rate, mean "
                 "time to goal, foe emergency brakes, planning ms.\n";
    return 0;
  }
  if (dir.empty()) {
    throw core::Error("missing DIR (a sweep's --out directory)");
  }
  const sim::SweepReport report = sim::report_of(results_tables(dir));
  sim::write_file_atomically(fs::path(dir) / "summary.csv", sim::summary_csv(report));
  print_table(report);
  std::cerr << "report: " << report.configurations.size() << " configurations in "
            << (fs::path(dir) / "summary.csv").string() << "\n";
  return 0;
}

const CommandRegistration registration("report",
                                       "summarise a sweep's results.csv per configuration",
                                       run_report);

}  // namespace
}  // namespace crossplan::app
