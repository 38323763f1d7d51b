#pragma once
// The Slurm job of `crossplan sweep ... --slurm` (issue 10; README § Sweeps on a Slurm cluster):
// DIR/slurm/shards.sbatch, a job array whose task T runs shard T+1 of N of the sweep
// (`crossplan sweep <the sweep's arguments> --shard $((SLURM_ARRAY_TASK_ID + 1))/N`);
// DIR/slurm/merge.sbatch, which runs `crossplan merge DIR` and `crossplan report DIR`; and
// DIR/slurm/submit.sh, which submits both (`sbatch --parsable`, the merge with
// --dependency=afterany on the array: a shard with a failed run exits 1, its rows still count, and
// the merge says what is missing). Pure text: writing and submitting is app/cmd_sweep.cpp's job.

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "crossplan/sim/sweep_plan.hpp"

namespace crossplan::sim {

struct SlurmOptions {
  int shards = 0;                         // array size N; 0: default_shards(runs)
  int cpus_per_task = 2;                  // --cpus-per-task, and -j of the sweep in a task
  std::string time = "02:00:00";          // --time of a shard task
  std::string partition;                  // --partition; empty: the cluster's default
  std::vector<std::string> extra_sbatch;  // more sbatch options, one "#SBATCH ..." line each
  std::string sumo_home;  // SUMO_HOME for the tasks when their environment has none; "": none
};

// About 8 runs per shard, at most 1000 shards (Slurm's default MaxArraySize is 1001), at most
// one shard per run.
int default_shards(std::size_t runs);

// The array size: options.shards, or default_shards(runs) when it is 0; core::Error naming
// --slurm-shards if it exceeds the runs (a shard would have none).
int shard_count(const SlurmOptions& options, std::size_t runs);

// core::Error naming the option (--slurm-time, --slurm-partition, --slurm-sbatch) when a value
// would not make a valid #SBATCH line: a time not in Slurm's forms (M, M:S, H:M:S, D-H, D-H:M,
// D-H:M:S, UNLIMITED), a partition with characters other than [A-Za-z0-9_.,-], an extra option
// that does not start with '-' or holds a line break; and naming --out when `out` holds a blank,
// a quote, '%' or a backslash (sbatch reads #SBATCH lines without a shell, and '%' is its pattern
// character).
void validate(const SlurmOptions& options, const std::filesystem::path& out);

// The arguments after `crossplan` that run `spec` into `out` with `jobs` runs at once (the
// scenarios as given, one per --scenarios item unless there is exactly one).
std::vector<std::string> sweep_arguments(const SweepSpec& spec, const std::filesystem::path& out,
                                         int jobs);

struct SlurmJob {
  std::string shards_script;  // DIR/slurm/shards.sbatch
  std::string merge_script;   // DIR/slurm/merge.sbatch
  std::string submit_script;  // DIR/slurm/submit.sh
};

// The scripts for `plan` (plan.shards tasks; canonical scenarios), run by the crossplan binary
// `binary` into `out` (both absolute); task logs go to DIR/slurm/logs/.
SlurmJob slurm_job(const SweepPlan& plan, const SlurmOptions& options,
                   const std::filesystem::path& binary, const std::filesystem::path& out);

// s in single quotes for bash (embedded quotes as '\'').
std::string shell_word(const std::string& s);

}  // namespace crossplan::sim
