// The Slurm job of `crossplan sweep --slurm` (slurm_job.hpp).
#include "crossplan/sim/slurm_job.hpp"

#include <algorithm>
#include <cctype>
#include <regex>

#include "crossplan/core/error.hpp"

namespace crossplan::sim {
namespace {

namespace fs = std::filesystem;

std::string joined(const std::vector<std::string>& items, const std::string& separator) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0) {
      out += separator;
    }
    out += items[i];
  }
  return out;
}

std::string command_line(const fs::path& binary, const std::vector<std::string>& args) {
  std::string out = shell_word(binary.string());
  for (const auto& a : args) {
    out += ' ';
    out += shell_word(a);
  }
  return out;
}

// The #SBATCH lines both scripts share: partition, the extra options, the working directory.
std::string common_options(const SlurmOptions& o, const fs::path& out) {
  std::string text;
  if (!o.partition.empty()) {
    text += "#SBATCH --partition=" + o.partition + "\n";
  }
  for (const auto& extra : o.extra_sbatch) {
    text += "#SBATCH " + extra + "\n";
  }
  return text + "#SBATCH --chdir=" + out.string() + "\n";
}

std::string job_name(const fs::path& out) {
  std::string name = out.filename().string();
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-' && c != '.') {
      c = '_';
    }
  }
  return "crossplan-" + name;
}

}  // namespace

std::string shell_word(const std::string& s) {
  std::string out = "'";
  for (const char c : s) {
    out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  }
  return out + "'";
}

int default_shards(std::size_t runs) {
  const std::size_t per_shard = 8;
  return static_cast<int>(std::clamp<std::size_t>((runs + per_shard - 1) / per_shard, 1, 1000));
}

int shard_count(const SlurmOptions& options, std::size_t runs) {
  if (options.shards == 0) {
    return default_shards(runs);
  }
  if (static_cast<std::size_t>(options.shards) > runs) {
    throw core::Error("--slurm-shards " + std::to_string(options.shards) +
                      ": more shards than the " + std::to_string(runs) + " runs of the sweep");
  }
  return options.shards;
}

void validate(const SlurmOptions& o, const fs::path& out) {
  static const std::regex time("[0-9]+(:[0-9]+){0,2}|[0-9]+-[0-9]+(:[0-9]+){0,2}|UNLIMITED");
  if (!std::regex_match(o.time, time)) {
    throw core::Error("--slurm-time " + o.time +
                      ": not a Slurm time limit (M, M:S, H:M:S, D-H, D-H:M, D-H:M:S or UNLIMITED)");
  }
  static const std::regex partition("[A-Za-z0-9_.,-]*");
  if (!std::regex_match(o.partition, partition)) {
    throw core::Error("--slurm-partition " + o.partition +
                      ": a partition name has only letters, digits and _.,-");
  }
  for (const auto& extra : o.extra_sbatch) {
    if (extra.empty() || extra[0] != '-' || extra.find_first_of("\r\n") != std::string::npos) {
      throw core::Error("--slurm-sbatch '" + extra +
                        "': expected one sbatch option such as --mem-per-cpu=2G (starting with "
                        "'-', one line)");
    }
  }
  if (out.string().find_first_of(" \t\r\n'\"%\\") != std::string::npos) {
    throw core::Error("--out " + out.string() +
                      ": the Slurm job needs a directory path without blanks, quotes, '%' or "
                      "backslashes (sbatch reads it from #SBATCH lines)");
  }
}

std::vector<std::string> sweep_arguments(const SweepSpec& spec, const fs::path& out, int jobs) {
  std::vector<std::string> args = {"sweep"};
  if (!spec.egos.empty()) {
    args.insert(args.end(), {"--ego-list", spec.ego_list});
  } else if (spec.scenarios.size() == 1) {
    args.push_back(spec.scenarios.front());
  } else {
    args.insert(args.end(), {"--scenarios", joined(spec.scenarios, ",")});
  }
  for (const auto& axis : spec.axes) {
    args.insert(args.end(), {"--grid", axis.key + "=" + joined(axis.values, ",")});
  }
  std::vector<std::string> seeds;
  for (const auto s : spec.seeds) {
    seeds.push_back(std::to_string(s));
  }
  args.insert(args.end(), {"--seed-list", joined(seeds, ",")});
  for (const auto& set : spec.fixed_sets) {
    args.insert(args.end(), {"--set", set});
  }
  args.insert(args.end(), {"-j", std::to_string(jobs), "--out", out.string()});
  return args;
}

namespace {

std::string shards_script(const SweepPlan& plan, const SlurmOptions& o, const fs::path& binary,
                          const fs::path& out) {
  const std::string n = std::to_string(plan.shards);
  return "#!/bin/bash\n"
         "# The sweep into " +
         out.string() +
         " as a job array (written by `crossplan sweep ... "
         "--slurm`):\n# array task T runs shard T+1 of " +
         n +
         "; a task run again resumes its "
         "shard. Submit with submit.sh.\n"
         "#SBATCH --job-name=" +
         job_name(out) +
         "\n"
         "#SBATCH --array=0-" +
         std::to_string(plan.shards - 1) +
         "\n"
         "#SBATCH --ntasks=1\n"
         "#SBATCH --cpus-per-task=" +
         std::to_string(o.cpus_per_task) +
         "\n"
         "#SBATCH --time=" +
         o.time + "\n" + common_options(o, out) +
         "#SBATCH --output=" + (out / "slurm" / "logs" / "shard-%A_%a.out").string() +
         "\n"
         "set -euo pipefail\n"
         "if [ -z \"${SLURM_ARRAY_TASK_ID:-}\" ]; then\n"
         "  echo \"shards.sbatch: SLURM_ARRAY_TASK_ID is not set: submit it with sbatch\" >&2\n"
         "  exit 2\n"
         "fi\n" +
         (o.sumo_home.empty() ? ""
                              : "if [ -z \"${SUMO_HOME:-}\" ]; then export SUMO_HOME=" +
                                    shell_word(o.sumo_home) + "; fi\n") +
         "exec " + command_line(binary, sweep_arguments(plan.spec, out, o.cpus_per_task)) +
         " --shard \"$((SLURM_ARRAY_TASK_ID + 1))/" + n + "\"\n";
}

std::string merge_script(const SlurmOptions& o, const fs::path& binary, const fs::path& out) {
  return "#!/bin/bash\n"
         "# Merges the shards of the sweep into " +
         out.string() +
         " (results.csv) and writes its\n"
         "# report (summary.csv). Exits 1 when runs are missing (the log says which), 2 on "
         "refusal.\n"
         "#SBATCH --job-name=" +
         job_name(out) +
         "-merge\n"
         "#SBATCH --ntasks=1\n"
         "#SBATCH --cpus-per-task=1\n"
         "#SBATCH --time=00:30:00\n" +
         common_options(o, out) +
         "#SBATCH --output=" + (out / "slurm" / "logs" / "merge-%j.out").string() +
         "\n"
         "set -uo pipefail\n"
         "status=0\n" +
         command_line(binary, {"merge", out.string()}) +
         " || status=$?\n"
         "if [ \"$status\" -le 1 ]; then\n  " +
         command_line(binary, {"report", out.string()}) +
         " || status=$?\n"
         "fi\n"
         "exit \"$status\"\n";
}

std::string submit_script(const SweepPlan& plan, const fs::path& out) {
  const fs::path slurm = out / "slurm";
  return "#!/bin/bash\n"
         "# Submits the sweep into " +
         out.string() +
         " to Slurm: the shards as a job array, "
         "then\n# the merge, which starts when every shard task has ended (afterany: a shard "
         "with a failed\n# run exits 1 and its rows still count). Prints both job ids.\n"
         "set -euo pipefail\n"
         "if ! command -v sbatch > /dev/null; then\n"
         "  echo \"submit.sh: sbatch not found (run this where Slurm's commands are)\" >&2\n"
         "  exit 2\n"
         "fi\n"
         "shards=$(sbatch --parsable " +
         shell_word((slurm / "shards.sbatch").string()) +
         ")\n"
         "shards=${shards%%;*}\n"
         "echo \"shards job: $shards (array tasks 0-" +
         std::to_string(plan.shards - 1) +
         ")\"\n"
         "merge=$(sbatch --parsable --dependency=afterany:\"$shards\" " +
         shell_word((slurm / "merge.sbatch").string()) +
         ")\n"
         "merge=${merge%%;*}\n"
         "echo \"merge job: $merge (after every shard task)\"\n";
}

}  // namespace

SlurmJob slurm_job(const SweepPlan& plan, const SlurmOptions& o, const fs::path& binary,
                   const fs::path& out) {
  return {shards_script(plan, o, binary, out), merge_script(o, binary, out),
          submit_script(plan, out)};
}

}  // namespace crossplan::sim
