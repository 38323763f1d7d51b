// `crossplan sweep SCENARIO_DIR --grid KEY=V1,V2 ... [--seeds N | --seed-list S1,S2] [-j JOBS]
// --out DIR [--shard I/N] [--set key=value ...]` (issue 10; README § Sweeps): every run of the
// plan (sim/sweep.hpp) in its own `crossplan run` process, at most JOBS at once, each row of
// DIR/results.csv appended as its run ends (sim/sweep_results.hpp); a rerun resumes.

#include <boost/program_options.hpp>
#include <filesystem>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include "command.hpp"
#include "command_line.hpp"
#include "crossplan/core/error.hpp"
#include "crossplan/core/text.hpp"
#include "crossplan/sim/sweep.hpp"
#include "sweep_driver.hpp"

namespace crossplan::app {
namespace {

namespace po = boost::program_options;
namespace fs = std::filesystem;

SweepOptions parse_options(const po::variables_map& vm, const std::string& scenario,
                           const std::vector<std::string>& grids, const std::string& seeds,
                           const std::string& seed_list, const std::string& scenarios) {
  SweepOptions o;
  if (!scenario.empty() && !scenarios.empty()) {
    throw core::Error("give SCENARIO_DIR or --scenarios, not both");
  }
  if (!scenario.empty()) {
    o.scenarios = {scenario};
  } else if (!scenarios.empty()) {
    o.scenarios = sim::parse_list(scenarios, "--scenarios " + scenarios);
  } else {
    throw core::Error("missing SCENARIO_DIR (or --scenarios DIR1,DIR2)");
  }
  for (const auto& s : o.scenarios) {
    if (!fs::is_directory(s)) {
      throw core::Error("scenario " + s + ": not a directory");
    }
  }
  for (const auto& g : grids) {
    o.axes.push_back(sim::parse_grid_axis(g));
  }
  if (!seeds.empty() && !seed_list.empty()) {
    throw core::Error("give --seeds or --seed-list, not both");
  }
  if (!seed_list.empty()) {
    o.seeds = sim::parse_seed_list(seed_list);
  } else {
    const int n = seeds.empty() ? 1 : core::parse_int(seeds, "--seeds", 1, 1000000);
    for (int s = 1; s <= n; ++s) {
      o.seeds.push_back(static_cast<std::uint64_t>(s));
    }
  }
  if (!vm.count("out")) {
    throw core::Error("missing --out DIR (where results.csv and the runs go)");
  }
  o.out = vm["out"].as<std::string>();
  o.jobs = vm.count("jobs") ? core::parse_int(vm["jobs"].as<std::string>(), "-j/--jobs", 1, 1024)
                            : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  if (vm.count("shard")) {
    o.shard = sim::parse_shard(vm["shard"].as<std::string>());
    o.sharded = true;
  }
  if (vm.count("set")) {
    o.fixed_sets = vm["set"].as<std::vector<std::string>>();
  }
  return o;
}

int run_sweep(const std::vector<std::string>& args) {
  po::options_description options(
      "crossplan sweep SCENARIO_DIR --grid KEY=V1,V2 [--grid ...] [--seeds N | --seed-list "
      "S1,S2] [-j JOBS] --out DIR [--shard I/N]");
  std::vector<std::string> grids;
  std::string seeds;
  std::string seed_list;
  std::string scenarios;
  options.add_options()("help,h", "this help")(
      "grid", po::value(&grids)->composing(),
      "a swept setting and its values, KEY=V1,V2,... (any key of `crossplan run --set`); "
      "repeatable: the runs are the cross product")(
      "seeds", po::value(&seeds), "seeds 1..N (default 1)")("seed-list", po::value(&seed_list),
                                                            "these seeds, comma-separated")(
      "scenarios", po::value(&scenarios), "sweep these scenario directories, comma-separated")(
      "set", po::value<std::vector<std::string>>()->composing(),
      "a setting for every run, key=value; repeatable")(
      "jobs,j", po::value<std::string>(), "runs at once (default: the number of cores)")(
      "out", po::value<std::string>(), "the sweep's directory (results.csv, runs/, logs/)")(
      "shard", po::value<std::string>(),
      "run only the I-th of N disjoint parts, I/N (results-shard-I-of-N.csv)");
  std::string scenario;
  const po::variables_map vm = parse_with_positional(args, options, scenario);
  if (vm.count("help")) {
    std::cout << options
              << "\nEach run is `crossplan run` in its own process, into DIR/runs/<id>; its row "
                 "of DIR/results.csv is appended when it ends. Rerunning the same command "
                 "resumes: runs already in results.csv are skipped. A failed run is recorded "
                 "with its error and does not stop the sweep. Exit 0 if every run succeeded, 1 "
                 "if some failed.\n";
    return 0;
  }
  const SweepOptions o = parse_options(vm, scenario, grids, seeds, seed_list, scenarios);
  return run_sweep_plan(o) == 0 ? 0 : 1;
}

const CommandRegistration registration(
    "sweep", "run a grid of settings times seeds, one process per run, into results.csv",
    run_sweep);

}  // namespace
}  // namespace crossplan::app
