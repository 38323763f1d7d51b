// `crossplan merge DIR` (issue 10; README § Sweeps on a Slurm cluster): a sharded sweep's shard
// tables into DIR/results.csv (sim/sweep_merge.hpp). Exit 0 when every run of the plan is there,
// 1 when some are missing (listed on stderr; results.csv holds the rest), 2 on refusal.
#include <iostream>
#include <string>
#include <vector>

#include "command.hpp"
#include "command_line.hpp"
#include "crossplan/core/error.hpp"
#include "crossplan/sim/sweep_merge.hpp"

namespace crossplan::app {
namespace {

int run_merge(const std::vector<std::string>& args) {
  po::options_description options("crossplan merge DIR");
  options.add_options()("help,h", "this help");
  std::string dir;
  const po::variables_map vm = parse_with_positional(args, options, dir);
  if (vm.count("help")) {
    std::cout << options
              << "\nMerges DIR/results-shard-I-of-N.csv of a sharded sweep (`crossplan sweep "
                 "--shard I/N` or `--slurm`) into DIR/results.csv in plan order, keeping the rows "
                 "already there; checks every row against DIR/sweep-plan.json (a file of another "
                 "sweep is refused) and lists the runs still missing. Idempotent. Exit 0 when "
                 "complete, 1 when runs are missing, 2 on refusal.\n";
    return 0;
  }
  if (dir.empty()) {
    throw core::Error("missing DIR (a sharded sweep's --out directory)");
  }
  const sim::MergeReport report = sim::merge_shards(dir);
  std::cerr << sim::describe(report);
  return report.complete() ? 0 : 1;
}

const CommandRegistration registration(
    "merge", "merge a sharded sweep's results-shard-*.csv into results.csv", run_merge);

}  // namespace
}  // namespace crossplan::app
