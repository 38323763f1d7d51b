#pragma once
// `crossplan merge DIR` (issue 10; README § Sweeps on a Slurm cluster): the rows of a sharded
// sweep's DIR/results-shard-I-of-N.csv files (and of an earlier DIR/results.csv) into
// DIR/results.csv, in plan order, checked against DIR/sweep-plan.json (sim/sweep_plan.hpp).
//
// - A row whose id is not a run of that shard of the plan, a table with other columns, or a shard
//   file of another split (I/M with M != N) is refused: core::Error naming the file (and the row),
//   nothing is written.
// - What a shard wrote is kept even when it died halfway: its complete rows count, a partial last
//   line is left out (the file is not changed), its missing runs are reported.
// - Idempotent: rows already in DIR/results.csv are kept (so running a missing run again, as a
//   shard or with a plain `crossplan sweep` into DIR, and merging again completes it), the same
//   inputs give the same file.

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace crossplan::sim {

struct ShardMerge {
  int index = 0;                     // I of I/N
  bool file_present = false;         // DIR/results-shard-I-of-N.csv exists
  bool partial_last_line = false;    // it ends in a cut row (left out)
  std::size_t planned = 0;           // runs of the plan in this shard
  std::vector<std::string> missing;  // their ids in neither this shard's file nor results.csv
};

struct MergeReport {
  std::filesystem::path results;  // DIR/results.csv
  int shards = 0;                 // N
  std::size_t planned = 0;        // runs of the plan
  std::size_t merged = 0;         // rows now in results.csv
  std::size_t failed = 0;         // of which a failed run (exit_code != 0)
  std::vector<ShardMerge> per_shard;
  bool complete() const { return merged == planned; }
};

MergeReport merge_shards(const std::filesystem::path& dir);

// The merge's account for a human: one line of totals, then one line per incomplete shard with
// what is missing (at most `max_ids` ids each) and how to complete it.
std::string describe(const MergeReport& report, std::size_t max_ids = 5);

}  // namespace crossplan::sim
