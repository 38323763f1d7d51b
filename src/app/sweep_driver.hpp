#pragma once
// Running a sweep's plan (issue 10; README § Sweeps), shared by `crossplan sweep` and
// `crossplan study`: every pending run of the plan (sim/sweep.hpp) in its own `crossplan run`
// process, at most `jobs` at once, each row of the results table appended as its run ends
// (sim/sweep_results.hpp).

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "crossplan/sim/sweep.hpp"

namespace crossplan::app {

// Finished runs by their effective configuration (effective_run_settings), so that a run that
// another sweep has already done is reused instead of run again. `crossplan study` shares one
// between its parts: the Table 1 configuration is in every part.
class FinishedRuns {
 public:
  using Settings = std::vector<std::pair<std::string, std::string>>;
  // The directory of a finished run (with its summary.json) of these settings, if any.
  std::optional<std::filesystem::path> find(const Settings& settings) const;
  void add(Settings settings, std::filesystem::path run_dir);

 private:
  std::map<Settings, std::filesystem::path> runs_;
};

struct SweepOptions {
  sim::SweepSpec spec;
  // If set: runs done before (of this sweep or another) are looked up here, reused (runs/<id> a
  // symbolic link to the earlier run, its row copied) and every run this sweep finishes is added.
  FinishedRuns* finished = nullptr;
  // Passed to every run as --replay-cache (empty: the run's default, DIR/runs/replay_cache).
  std::filesystem::path replay_cache;
  int jobs = 1;
  std::filesystem::path out;
  sim::Shard shard;
  bool sharded = false;
};

// DIR/results.csv, or DIR/results-shard-I-of-N.csv for a shard.
std::filesystem::path results_path(const SweepOptions& o);

// Runs the runs of the plan (its shard) not yet in the results table; progress on stderr. A
// sharded sweep records DIR/sweep-plan.json, and every sweep into a DIR that has one must be
// that sweep (sim/sweep_plan.hpp; core::Error otherwise).
// Returns how many of them failed. On SIGINT/SIGTERM: starts nothing new, forwards the signal to
// the running ones, waits for them, does not record them (a rerun does them again) and throws
// sim::Interrupted.
int run_sweep_plan(const SweepOptions& o);

}  // namespace crossplan::app
