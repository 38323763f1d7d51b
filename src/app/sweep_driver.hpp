#pragma once
// Running a sweep's plan (issue 10; README § Sweeps), shared by `crossplan sweep` and
// `crossplan study`: every pending run of the plan (sim/sweep.hpp) in its own `crossplan run`
// process, at most `jobs` at once, each row of the results table appended as its run ends
// (sim/sweep_results.hpp).

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "crossplan/sim/sweep.hpp"

namespace crossplan::app {

struct SweepOptions {
  sim::SweepSpec spec;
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
