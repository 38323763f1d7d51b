// `crossplan sweep SCENARIO_DIR|--scenarios D1,D2|--ego-list FILE --grid KEY=V1,V2 ... [--seeds N |
// --seed-list S1,S2] [-j JOBS]
// --out DIR [--shard I/N] [--set key=value ...]` (issue 10; README § Sweeps): every run of the
// plan (sim/sweep.hpp) in its own `crossplan run` process, at most JOBS at once, each row of
// DIR/results.csv appended as its run ends (sim/sweep_results.hpp); a rerun resumes.
// With --slurm it runs nothing but writes the Slurm job of the sweep (sim/slurm_job.hpp; README
// § Sweeps on a Slurm cluster), and with --submit also submits it.

#include <sys/wait.h>

#include <boost/program_options.hpp>
#include <cstdlib>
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
#include "crossplan/sim/slurm_job.hpp"
#include "crossplan/sim/sweep.hpp"
#include "crossplan/sim/sweep_ego_list.hpp"
#include "crossplan/sim/sweep_plan.hpp"
#include "sweep_driver.hpp"

namespace crossplan::app {
namespace {

namespace po = boost::program_options;
namespace fs = std::filesystem;

// SCENARIO_DIR, --scenarios or --ego-list (exactly one) into o.spec.
void parse_scenarios(const std::string& scenario, const std::string& scenarios,
                     const std::string& ego_list, SweepOptions& o) {
  if (static_cast<int>(!scenario.empty()) + static_cast<int>(!scenarios.empty()) +
          static_cast<int>(!ego_list.empty()) >
      1) {
    throw core::Error("give one of SCENARIO_DIR, --scenarios and --ego-list");
  }
  if (!scenario.empty()) {
    o.spec.scenarios = {scenario};
  } else if (!scenarios.empty()) {
    o.spec.scenarios = sim::parse_list(scenarios, "--scenarios " + scenarios);
  } else if (!ego_list.empty()) {
    o.spec.egos = sim::read_ego_list(ego_list);
    o.spec.ego_list = sim::canonical_scenario(ego_list);
  } else {
    throw core::Error("missing SCENARIO_DIR (or --scenarios DIR1,DIR2, or --ego-list FILE)");
  }
}

SweepOptions parse_options(const po::variables_map& vm, const std::string& scenario,
                           const std::vector<std::string>& grids, const std::string& seeds,
                           const std::string& seed_list, const std::string& scenarios,
                           const std::string& ego_list) {
  SweepOptions o;
  parse_scenarios(scenario, scenarios, ego_list, o);
  for (const auto& s : o.spec.scenarios) {
    if (!fs::is_directory(s)) {
      throw core::Error("scenario " + s + ": not a directory");
    }
  }
  for (const auto& g : grids) {
    o.spec.axes.push_back(sim::parse_grid_axis(g));
  }
  if (!seeds.empty() && !seed_list.empty()) {
    throw core::Error("give --seeds or --seed-list, not both");
  }
  if (!seed_list.empty()) {
    o.spec.seeds = sim::parse_seed_list(seed_list);
  } else {
    const int n = seeds.empty() ? 1 : core::parse_int(seeds, "--seeds", 1, 1000000);
    for (int s = 1; s <= n; ++s) {
      o.spec.seeds.push_back(static_cast<std::uint64_t>(s));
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
    o.spec.fixed_sets = vm["set"].as<std::vector<std::string>>();
  }
  return o;
}

// --out as an absolute path without a trailing '/'.
fs::path absolute_out(const fs::path& out) {
  return fs::path(sim::canonical_scenario(out.string()));
}

// --slurm: writes DIR/sweep-plan.json and DIR/slurm/{shards.sbatch,merge.sbatch,submit.sh};
// with `submit`, runs submit.sh (its output, the job ids, on stdout). Returns the exit status.
int write_slurm_job(const SweepOptions& o, sim::SlurmOptions slurm, bool submit) {
  const fs::path out = absolute_out(o.out);
  sim::validate(slurm, out);
  const sim::SweepSpec spec = sim::canonical(o.spec);
  const std::size_t runs = spec.runs().size();
  const sim::SweepPlan plan{spec, sim::shard_count(slurm, runs)};
  if (const char* home = std::getenv("SUMO_HOME")) {
    slurm.sumo_home = home;
  }
  sim::check_or_record_plan(out, spec, plan.shards);
  const sim::SlurmJob job = sim::slurm_job(plan, slurm, fs::read_symlink("/proc/self/exe"), out);
  fs::create_directories(out / "slurm" / "logs");
  const std::pair<const char*, const std::string*> files[] = {{"shards.sbatch", &job.shards_script},
                                                              {"merge.sbatch", &job.merge_script},
                                                              {"submit.sh", &job.submit_script}};
  for (const auto& [name, text] : files) {
    sim::write_file_atomically(out / "slurm" / name, *text);
    fs::permissions(out / "slurm" / name, fs::perms::owner_exec | fs::perms::group_exec,
                    fs::perm_options::add);
  }
  const fs::path submit_sh = out / "slurm" / "submit.sh";
  std::cerr << "sweep: " << runs << " runs in " << plan.shards << " shards (a Slurm job array, "
            << slurm.cpus_per_task << " CPUs and " << slurm.time
            << " per task) and a merge job: " << (out / "slurm").string()
            << "/{shards.sbatch,merge.sbatch,submit.sh}\n";
  if (!submit) {
    std::cerr << "sweep: submit with `bash " << submit_sh.string()
              << "` (or add --submit); the merged results will be in "
              << (out / "results.csv").string() << "\n";
    return 0;
  }
  std::cout << std::flush;
  const int status = std::system(("/bin/bash " + sim::shell_word(submit_sh.string())).c_str());
  if (status != 0) {
    std::cerr << "sweep: the submission failed (" << submit_sh.string() << " exited "
              << (WIFEXITED(status) ? WEXITSTATUS(status) : 128) << ")\n";
    return 1;
  }
  std::cerr << "sweep: submitted; logs in " << (out / "slurm" / "logs").string()
            << ", merged results in " << (out / "results.csv").string() << "\n";
  return 0;
}

int run_sweep(const std::vector<std::string>& args) {
  po::options_description options(
      "crossplan sweep SCENARIO_DIR --grid KEY=V1,V2 [--grid ...] [--seeds N | --seed-list "
      "S1,S2] [-j JOBS] --out DIR [--shard I/N]");
  std::vector<std::string> grids;
  std::string seeds;
  std::string seed_list;
  std::string scenarios;
  std::string ego_list;
  options.add_options()("help,h", "this help")(
      "grid", po::value(&grids)->composing(),
      "a swept setting and its values, KEY=V1,V2,... (any key of `crossplan run --set`); "
      "repeatable: the runs are the cross product")(
      "seeds", po::value(&seeds), "seeds 1..N (default 1)")("seed-list", po::value(&seed_list),
                                                            "these seeds, comma-separated")(
      "scenarios", po::value(&scenarios), "sweep these scenario directories, comma-separated")(
      "ego-list", po::value(&ego_list),
      "sweep these SUMO configurations and egos instead: one `SUMOCFG EGO [JUNCTIONS]` per line "
      "(# comments; SUMOCFG relative to the file)")(
      "set", po::value<std::vector<std::string>>()->composing(),
      "a setting for every run, key=value; repeatable")(
      "jobs,j", po::value<std::string>(), "runs at once (default: the number of cores)")(
      "out", po::value<std::string>(), "the sweep's directory (results.csv, runs/, logs/)")(
      "shard", po::value<std::string>(),
      "run only the I-th of N disjoint parts, I/N (results-shard-I-of-N.csv)");
  sim::SlurmOptions slurm;
  po::options_description cluster("Slurm (run nothing here: write the sweep as a Slurm job)");
  cluster.add_options()("slurm",
                        "write DIR/slurm/shards.sbatch (a job array, one task per "
                        "shard), merge.sbatch and submit.sh")(
      "submit", "with --slurm: submit the job (sbatch) and print its ids")(
      "slurm-shards", given_number("slurm-shards", slurm.shards, 1, 1000000),
      "shards = array tasks (default: one per 8 runs, at most 1000)")(
      "slurm-cpus", number("slurm-cpus", slurm.cpus_per_task, 1, 1024),
      "CPUs per task = runs at once in a task")("slurm-time",
                                                po::value(&slurm.time)->default_value(slurm.time),
                                                "time limit per task (sbatch --time)")(
      "slurm-partition", po::value(&slurm.partition), "partition (default: the cluster's)")(
      "slurm-sbatch", po::value(&slurm.extra_sbatch)->composing(),
      "one more sbatch option for both jobs, e.g. --slurm-sbatch=--account=proj; repeatable");
  options.add(cluster);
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
  const SweepOptions o = parse_options(vm, scenario, grids, seeds, seed_list, scenarios, ego_list);
  if (vm.count("slurm")) {
    if (vm.count("shard")) {
      throw core::Error("--slurm makes the shards itself: give --slurm-shards N, not --shard");
    }
    return write_slurm_job(o, slurm, vm.count("submit") != 0);
  }
  for (const char* option :
       {"submit", "slurm-shards", "slurm-time", "slurm-partition", "slurm-sbatch", "slurm-cpus"}) {
    if (vm.count(option) && !vm[option].defaulted()) {
      throw core::Error(std::string("--") + option + " needs --slurm");
    }
  }
  return run_sweep_plan(o) == 0 ? 0 : 1;
}

const CommandRegistration registration(
    "sweep", "run a grid of settings times seeds, one process per run, into results.csv", run_sweep,
    /*forks_runs=*/true);

}  // namespace
}  // namespace crossplan::app
