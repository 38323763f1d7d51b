// `crossplan bench-pomdp`: AbtSolver on Tiger, RockSample(7,8) or Tag (issues 3 and 12): R
// independent simulated runs with N episodes (and/or a deadline) per planning step, optionally
// with TAPIR's obstacle changes handled by revision, rebuilding or not at all; mean discounted
// return, its standard error, planning time per step and episodes per second.
#include <algorithm>
#include <boost/program_options.hpp>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "command.hpp"
#include "command_line.hpp"
#include "crossplan/core/error.hpp"
#include "crossplan/core/rng.hpp"
#include "crossplan/pomdp/abt_solver.hpp"
#include "crossplan/pomdp/problems/grid_changes.hpp"
#include "crossplan/pomdp/problems/rock_sample.hpp"
#include "crossplan/pomdp/problems/simulate.hpp"
#include "crossplan/pomdp/problems/tag.hpp"
#include "crossplan/pomdp/problems/tiger.hpp"

namespace crossplan::app {
namespace {

namespace po = boost::program_options;
using pomdp::EpisodeMode;
using pomdp::SolverConfig;
using pomdp::problems::ChangeHandling;
using pomdp::problems::ChangeSchedule;

// Bounds of the numeric options: far beyond any benchmark, small enough to fit in memory.
constexpr int kMaxEpisodes = 1000000;
constexpr int kMaxRuns = 100000;
constexpr int kMaxSteps = 100000;
constexpr int kMaxHorizon = 10000;
constexpr double kMaxUcbC = 1e9;
constexpr int kMaxParticles = 1000000;
constexpr double kMaxDeadlineMs = 3600000.0;  // one hour per planning step

// The change schedule and how the solver handles it (no schedule: plain runs).
struct Changes {
  std::string path;  // empty = none
  ChangeSchedule schedule;
  ChangeHandling handling = ChangeHandling::kRevise;
};

ChangeHandling parse_handling(const std::string& text) {
  if (text == "revise") {
    return ChangeHandling::kRevise;
  }
  if (text == "rebuild") {
    return ChangeHandling::kRebuild;
  }
  if (text == "ignore") {
    return ChangeHandling::kIgnore;
  }
  throw core::Error("--change-handling '" + text + "': expected revise, rebuild or ignore");
}

ChangeSchedule read_changes(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    throw core::Error("--changes '" + path + "': cannot open the file");
  }
  return pomdp::problems::parse_changes(in, path);
}

// Per-problem solver defaults (tuned on short runs; see README § POMDP solver).
struct ProblemDefaults {
  EpisodeMode mode;
  int horizon;
  double ucb_c;
  int particles;
  int max_steps;
};

ProblemDefaults defaults_for(const std::string& problem) {
  if (problem == "tiger") {
    return {EpisodeMode::kFullDepth, 4, 100.0, 1000, 50};
  }
  if (problem == "rocksample") {
    return {EpisodeMode::kNodeExpansion, 100, 5.0, 1000, 100};
  }
  if (problem == "tag") {
    return {EpisodeMode::kNodeExpansion, 100, 10.0, 1000, 100};
  }
  throw core::Error("--problem '" + problem + "': expected tiger, rocksample or tag");
}

EpisodeMode parse_mode(const std::string& text) {
  if (text == "full-depth") {
    return EpisodeMode::kFullDepth;
  }
  if (text == "node-expansion") {
    return EpisodeMode::kNodeExpansion;
  }
  throw core::Error("--mode '" + text + "': expected full-depth or node-expansion");
}

struct Summary {
  std::vector<double> returns;
  std::vector<double> step_ms;
  std::vector<double> step_cpu_ms;
  long long episodes = 0;
  long long episodes_revised = 0;
  long long episodes_deleted = 0;
  long long steps = 0;
  int terminal_runs = 0;
  int empty_belief_runs = 0;
};

template <class Problem>
pomdp::problems::RunResult run_one(const Problem& problem, const Changes& changes,
                                   const SolverConfig& config, int max_steps, core::Rng& world) {
  if constexpr (requires(Problem p, const pomdp::problems::GridChange& c) { p.apply(c); }) {
    if (!changes.path.empty()) {
      return pomdp::problems::simulate_run_with_changes(problem, changes.schedule, changes.handling,
                                                        config, max_steps, world);
    }
  }
  return pomdp::problems::simulate_run(problem, config, max_steps, world);
}

template <class Problem>
Summary run_all(const Problem& problem, const Changes& changes, const SolverConfig& config,
                int runs, int max_steps, std::uint64_t seed, bool progress) {
  Summary summary;
  core::Rng master(seed);
  auto last_report = std::chrono::steady_clock::now();
  for (int r = 0; r < runs; ++r) {
    core::Rng world = master.split();
    SolverConfig run_config = config;
    run_config.seed = master.next();
    const auto run = run_one(problem, changes, run_config, max_steps, world);
    summary.returns.push_back(run.discounted_return);
    summary.step_ms.insert(summary.step_ms.end(), run.plan_ms.begin(), run.plan_ms.end());
    summary.step_cpu_ms.insert(summary.step_cpu_ms.end(), run.plan_cpu_ms.begin(),
                               run.plan_cpu_ms.end());
    summary.episodes += run.episodes;
    summary.episodes_revised += run.episodes_revised;
    summary.episodes_deleted += run.episodes_deleted;
    summary.steps += run.steps;
    summary.terminal_runs += run.terminal ? 1 : 0;
    summary.empty_belief_runs += run.belief_empty ? 1 : 0;
    const auto now = std::chrono::steady_clock::now();
    if (progress && (now - last_report > std::chrono::seconds(2) || r + 1 == runs)) {
      double mean = 0.0;
      for (double v : summary.returns) {
        mean += v;
      }
      std::cerr << "bench-pomdp: run " << r + 1 << "/" << runs << ", mean discounted return "
                << mean / static_cast<double>(summary.returns.size()) << "\n";
      last_report = now;
    }
  }
  return summary;
}

double mean_of(const std::vector<double>& v) {
  double sum = 0.0;
  for (double x : v) {
    sum += x;
  }
  return v.empty() ? 0.0 : sum / static_cast<double>(v.size());
}

double median_of(std::vector<double> v) {
  if (v.empty()) {
    return 0.0;
  }
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  if (v.size() % 2 == 1) {
    return *mid;
  }
  return 0.5 * (*mid + *std::max_element(v.begin(), mid));
}

int run_bench_pomdp(const std::vector<std::string>& args) {
  std::string problem_name;
  int episodes = 10000;
  int runs = 100;
  std::uint64_t seed = 1;
  std::optional<int> max_steps_option;
  std::string format = "text";
  std::string mode_text;
  std::string backup_text = "mean";
  std::optional<int> horizon;
  std::optional<double> ucb_c;
  std::optional<int> particles;
  int max_node_particles = 0;
  std::optional<double> deadline_ms;
  std::string changes_path;
  std::string handling_text = "revise";
  bool quiet = false;

  po::options_description options("crossplan bench-pomdp options");
  options.add_options()("help,h", "show this help")("problem", po::value(&problem_name)->required(),
                                                    "tiger | rocksample | tag")(
      "episodes", number("episodes", episodes, 1, kMaxEpisodes), "episodes per planning step")(
      "runs", number("runs", runs, 1, kMaxRuns), "independent simulated runs")(
      "seed", number("seed", seed, 0, UINT64_MAX), "master seed (runs derive theirs from it)")(
      "max-steps", optional_number("max-steps", max_steps_option, 1, kMaxSteps),
      "steps per run (default: tiger 50, rocksample 100, tag 100)")(
      "format", po::value(&format)->default_value(format), "text | json")(
      "mode", po::value(&mode_text), "full-depth | node-expansion (default: per problem)")(
      "backup", po::value(&backup_text)->default_value(backup_text),
      "value backup: mean (the paper's Q̂) | max (TAPIR's max())")(
      "horizon", optional_number("horizon", horizon, 1, kMaxHorizon),
      "depth limit N (default: per problem)")("ucb-c",
                                              optional_number("ucb-c", ucb_c, 0.0, kMaxUcbC),
                                              "UCB constant c (default: per problem)")(
      "particles", optional_number("particles", particles, 1, kMaxParticles),
      "n_par (default: 1000)")("max-node-particles",
                               number("max-node-particles", max_node_particles, 0, kMaxParticles),
                               "states kept per belief node (0 = all)")(
      "deadline-ms", optional_number("deadline-ms", deadline_ms, 0.001, kMaxDeadlineMs),
      "wall-clock budget per planning step (without --episodes: the only budget)")(
      "changes", po::value(&changes_path),
      "TAPIR change file (rocksample, tag): obstacles added/removed at given steps")(
      "change-handling", po::value(&handling_text)->default_value(handling_text),
      "revise | rebuild | ignore (with --changes)")("quiet", po::bool_switch(&quiet),
                                                    "no progress lines on stderr");
  const po::variables_map vm = parse_command_line(args, options, nullptr);
  if (vm.count("help")) {
    std::cout << "usage: crossplan bench-pomdp --problem tiger|rocksample|tag [options]\n"
              << options;
    return 0;
  }

  const ProblemDefaults defaults = defaults_for(problem_name);
  const int max_steps = max_steps_option.value_or(defaults.max_steps);
  if (format != "text" && format != "json") {
    throw core::Error("--format '" + format + "': expected text or json");
  }
  Changes changes;
  changes.handling = parse_handling(handling_text);
  if (!changes_path.empty()) {
    if (problem_name == "tiger") {
      throw core::Error("--changes: tiger has no map to change (rocksample or tag)");
    }
    changes.path = changes_path;
    changes.schedule = read_changes(changes_path);
  } else if (vm.count("change-handling") && !vm["change-handling"].defaulted()) {
    throw core::Error("--change-handling needs --changes FILE");
  }
  SolverConfig config;
  // With a deadline and no explicit --episodes, the deadline is the only budget.
  config.episodes_per_step = deadline_ms && vm["episodes"].defaulted() ? 0 : episodes;
  config.deadline_ms = deadline_ms.value_or(0.0);
  config.mode = mode_text.empty() ? defaults.mode : parse_mode(mode_text);
  const std::optional<pomdp::ValueBackup> backup = pomdp::parse_value_backup(backup_text);
  if (!backup) {
    throw core::Error("--backup '" + backup_text + "': expected mean or max");
  }
  config.backup = *backup;
  config.horizon = horizon.value_or(defaults.horizon);
  config.ucb_c = ucb_c.value_or(defaults.ucb_c);
  config.particles = particles.value_or(defaults.particles);
  config.max_node_particles = max_node_particles;
  try {
    pomdp::validate(config);
  } catch (const core::Error& e) {
    throw core::Error(std::string("solver options: ") + e.what());
  }

  Summary summary;
  double discount = 1.0;
  const bool progress = !quiet && runs > 1;
  if (problem_name == "tiger") {
    const pomdp::problems::Tiger problem;
    config.discount = discount = problem.discount();
    summary = run_all(problem, changes, config, runs, max_steps, seed, progress);
  } else if (problem_name == "rocksample") {
    const pomdp::problems::RockSample problem;
    config.discount = discount = problem.discount();
    summary = run_all(problem, changes, config, runs, max_steps, seed, progress);
  } else {
    const pomdp::problems::Tag problem;
    config.discount = discount = problem.discount();
    summary = run_all(problem, changes, config, runs, max_steps, seed, progress);
  }

  const double mean = mean_of(summary.returns);
  double variance = 0.0;
  for (double v : summary.returns) {
    variance += (v - mean) * (v - mean);
  }
  const double stderr_value =
      runs > 1 ? std::sqrt(variance / static_cast<double>(runs - 1) / static_cast<double>(runs))
               : 0.0;
  double total_ms = 0.0;
  for (double ms : summary.step_ms) {
    total_ms += ms;
  }
  const double ms_per_step = mean_of(summary.step_ms);
  const double median_ms = median_of(summary.step_ms);
  const double episodes_per_second =
      total_ms > 0.0 ? static_cast<double>(summary.episodes) / (total_ms / 1000.0) : 0.0;

  if (format == "json") {
    nlohmann::json out;
    out["problem"] = problem_name;
    out["runs"] = runs;
    out["episodes_per_step"] = config.episodes_per_step;
    out["deadline_ms"] = config.deadline_ms;
    out["mean_episodes_per_step"] =
        summary.steps > 0 ? static_cast<double>(summary.episodes) / summary.steps : 0.0;
    out["changes"] = changes.path;
    out["change_handling"] = changes.path.empty() ? "" : to_string(changes.handling);
    out["episodes_revised"] = summary.episodes_revised;
    out["episodes_deleted"] = summary.episodes_deleted;
    out["mean_discounted_return"] = mean;
    out["stderr"] = stderr_value;
    out["ms_per_step"] = ms_per_step;
    out["median_ms_per_step"] = median_ms;
    out["cpu_ms_per_step"] = mean_of(summary.step_cpu_ms);
    out["median_cpu_ms_per_step"] = median_of(summary.step_cpu_ms);
    out["episodes_per_second"] = episodes_per_second;
    out["seed"] = seed;
    out["max_steps"] = max_steps;
    out["mean_steps"] = static_cast<double>(summary.steps) / runs;
    out["terminal_runs"] = summary.terminal_runs;
    out["empty_belief_runs"] = summary.empty_belief_runs;
    out["solver"] = {{"mode", pomdp::to_string(config.mode)},
                     {"backup", pomdp::to_string(config.backup)},
                     {"horizon", config.horizon},
                     {"ucb_c", config.ucb_c},
                     {"particles", config.particles},
                     {"discount", discount},
                     {"replenish_attempts", config.replenish_attempts},
                     {"max_node_particles", config.max_node_particles}};
    std::cout << out.dump(2) << "\n";
  } else {
    std::cout << std::fixed << std::setprecision(3) << "problem                 " << problem_name
              << "\nruns                    " << runs << "\nepisodes per step       "
              << config.episodes_per_step << " (0 = none), deadline " << config.deadline_ms
              << " ms (0 = none), mean run "
              << (summary.steps > 0 ? static_cast<double>(summary.episodes) / summary.steps : 0.0)
              << "\nchanges                 "
              << (changes.path.empty()
                      ? std::string("none")
                      : changes.path + " (" + to_string(changes.handling) + ", " +
                            std::to_string(summary.episodes_revised) + " episodes revised)")
              << "\nsolver                  " << pomdp::to_string(config.mode) << ", "
              << pomdp::to_string(config.backup) << " backup, N " << config.horizon << ", c "
              << config.ucb_c << ", n_par " << config.particles << ", gamma " << discount
              << "\nmean discounted return  " << mean << " +- " << stderr_value
              << " (stderr)\nmean steps per run      " << static_cast<double>(summary.steps) / runs
              << " (max " << max_steps << ", " << summary.terminal_runs << " runs terminal, "
              << summary.empty_belief_runs
              << " stopped on an empty belief)\nms per step             " << ms_per_step
              << " mean, " << median_ms << " median (wall clock)\ncpu ms per step         "
              << mean_of(summary.step_cpu_ms) << " mean, " << median_of(summary.step_cpu_ms)
              << " median (process CPU time)\nepisodes per second     " << std::setprecision(0)
              << episodes_per_second << "\n";
  }
  return 0;
}

const CommandRegistration kRegistration("bench-pomdp",
                                        "benchmark the ABT solver on Tiger, RockSample, Tag",
                                        run_bench_pomdp);

}  // namespace
}  // namespace crossplan::app
