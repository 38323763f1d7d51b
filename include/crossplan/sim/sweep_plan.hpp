#pragma once
// DIR/sweep-plan.json (issue 10; README § Sweeps on a Slurm cluster): what a sharded sweep is —
// its spec and into how many shards it is split — written by the first `crossplan sweep --shard
// I/N` (or `--slurm`) into DIR and checked by every later sweep into DIR, so that the shards of
// one sweep agree, a shard of another sweep is refused, and `crossplan merge` knows which runs
// every shard must hold.

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "crossplan/sim/sweep.hpp"

namespace crossplan::sim {

struct SweepPlan {
  SweepSpec spec;  // scenarios as absolute, normalized paths (canonical_scenario)
  int shards = 1;  // 1: not split
};

// `scenario` as an absolute, lexically normal path without a trailing '/' (relative to the
// current directory), so that the same directory named two ways is the same plan.
std::string canonical_scenario(const std::string& scenario);

// The spec with canonical scenario paths.
SweepSpec canonical(SweepSpec spec);

std::filesystem::path plan_path(const std::filesystem::path& dir);

nlohmann::ordered_json to_json(const SweepPlan& plan);
// core::Error naming `where` if a key is missing or has the wrong type.
SweepPlan plan_from_json(const nlohmann::json& json, const std::string& where);

// Reads DIR/sweep-plan.json; core::Error naming it if it is missing or malformed.
SweepPlan read_plan(const std::filesystem::path& dir);

// Before a sweep runs into DIR: if DIR/sweep-plan.json exists, its spec must equal `spec`
// (canonical scenarios) and, when `shards` > 0, its shard count must be `shards`; core::Error
// saying what differs otherwise (DIR holds another sweep). If it does not exist and `shards` > 0
// (a sharded sweep), it is written (atomically: concurrent shards write the same text).
void check_or_record_plan(const std::filesystem::path& dir, const SweepSpec& spec, int shards);

}  // namespace crossplan::sim
