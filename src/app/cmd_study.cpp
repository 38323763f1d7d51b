// `crossplan study paper SCENARIO_DIR --out DIR [--seeds N] [-j JOBS] [--set key=value ...]`
// (issue 10; README § Sweeps): the paper's parameter study — one parameter varied at a time
// around Table 1, each at Δt = 1, 0.5 and 0.25 s — as one sweep per parameter in DIR/<name>/,
// each followed by its report (DIR/<name>/summary.csv). Rerunning resumes. A run whose effective
// configuration an earlier part has run (Table 1's) is reused, not run again; the parts share one
// replay cache (DIR/replay_cache).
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
#include "crossplan/sim/run_output.hpp"
#include "crossplan/sim/sweep_report.hpp"
#include "sweep_driver.hpp"

namespace crossplan::app {
namespace {

namespace po = boost::program_options;
namespace fs = std::filesystem;

// One part of the study: a directory name and the swept parameter with its values (paper
// § Simulation; Table 1 defaults are N = 5, c = 20000, n_par = 300, n_ep = 3000).
struct StudyPart {
  const char* name;
  const char* grid;
};

constexpr StudyPart kPaperStudy[] = {
    {"horizon", "planner.horizon=1,2,3,5,8"},
    {"ucb_c", "planner.ucb_c=100,1000,5000,10000,20000,50000"},
    {"particles", "planner.particles=50,100,300,1000,2000"},
    {"episodes", "planner.episodes=100,500,1000,3000,10000"},
};
constexpr const char* kPaperTimesteps = "planner.dt_s=1,0.5,0.25";

int run_study(const std::vector<std::string>& args) {
  po::options_description options("crossplan study paper SCENARIO_DIR --out DIR [options]");
  int seeds = 50;
  int jobs = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  std::string out;
  std::vector<std::string> sets;
  options.add_options()("help,h", "this help")("seeds", number("seeds", seeds, 1, 1000000),
                                               "seeds 1..N per configuration")(
      "jobs,j", number("jobs", jobs, 1, 1024), "runs at once (default: the number of cores)")(
      "out", po::value(&out), "the study's directory: one sweep per parameter below it")(
      "set", po::value(&sets)->composing(), "a setting for every run, key=value; repeatable");
  std::vector<std::string> positional;
  const po::variables_map vm = parse_command_line(args, options, positional, 2);
  if (vm.count("help")) {
    std::cout << options
              << "\nThe paper's study: N in {1,2,3,5,8}, c in {100,...,50000}, n_par in "
                 "{50,...,2000}, n_ep in {100,...,10000}, one at a time around Table 1, each at "
                 "dt = 1, 0.5, 0.25 s, SUMO at a 0.05 s step; DIR/<parameter>/results.csv and "
                 "summary.csv (crossplan "
                 "report); tools/plot_sweep DIR/<parameter> draws them.\n";
    return 0;
  }
  if (positional.size() != 2 || positional[0] != "paper") {
    throw core::Error(
        "expected `crossplan study paper SCENARIO_DIR --out DIR` (the one study "
        "there is: the paper's)");
  }
  if (out.empty()) {
    throw core::Error("missing --out DIR");
  }
  SweepOptions base;
  base.spec.scenarios = {positional[1]};
  if (!fs::is_directory(positional[1])) {
    throw core::Error("scenario " + positional[1] + ": not a directory");
  }
  for (int s = 1; s <= seeds; ++s) {
    base.spec.seeds.push_back(static_cast<std::uint64_t>(s));
  }
  base.jobs = jobs;
  // One SUMO step for every Δt (0.25 s needs a step dividing it), so that the time steps are
  // compared in the same simulated traffic; a --set run.sumo_step_s=... replaces it.
  base.spec.fixed_sets = {"run.sumo_step_s=0.05"};
  base.spec.fixed_sets.insert(base.spec.fixed_sets.end(), sets.begin(), sets.end());
  // Shared by the parts: the Table 1 configuration is in every part and runs once per seed and
  // Δt (the other parts reuse it), and replay traffic is recorded once per seed, Δt and N.
  FinishedRuns finished;
  base.finished = &finished;
  base.replay_cache = fs::path(out) / "replay_cache";
  int failed = 0;
  for (const StudyPart& part : kPaperStudy) {
    SweepOptions o = base;
    o.out = fs::path(out) / part.name;
    o.spec.axes = {sim::parse_grid_axis(part.grid), sim::parse_grid_axis(kPaperTimesteps)};
    std::cerr << "study: " << part.name << " (" << part.grid << " × " << kPaperTimesteps
              << ") into " << o.out.string() << "\n";
    failed += run_sweep_plan(o);
    const sim::SweepReport report = sim::report_of({results_path(o)});
    sim::write_file_atomically(o.out / "summary.csv", sim::summary_csv(report));
  }
  std::cerr << "study: done, " << failed << " failed runs; summaries in " << out
            << "/*/summary.csv\n";
  return failed == 0 ? 0 : 1;
}

const CommandRegistration registration(
    "study", "the paper's parameter study (one parameter at a time, 3 time steps) as sweeps",
    run_study, /*forks_runs=*/true);

}  // namespace
}  // namespace crossplan::app
