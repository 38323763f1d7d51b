// `crossplan merge DIR`: a sharded sweep's shard tables into results.csv (sweep_merge.hpp).
#include "crossplan/sim/sweep_merge.hpp"

#include <algorithm>
#include <map>
#include <optional>
#include <regex>

#include "crossplan/core/error.hpp"
#include "crossplan/sim/csv.hpp"
#include "crossplan/sim/run_output.hpp"
#include "crossplan/sim/sweep_plan.hpp"
#include "crossplan/sim/sweep_results.hpp"

namespace crossplan::sim {
namespace {

namespace fs = std::filesystem;

// The rows being merged: per run of the plan (plan order) its results line, once found.
class Rows {
 public:
  Rows(const SweepPlan& plan, fs::path plan_file)
      : plan_file_(std::move(plan_file)),
        runs_(plan.spec.runs()),
        header_(results_header(plan.spec.key_columns())),
        shards_(plan.shards),
        lines_(runs_.size()) {
    for (std::size_t k = 0; k < runs_.size(); ++k) {
      position_[runs_[k].id] = k;
    }
  }

  // Takes the rows of `file`, which must all belong to shard `shard` (0: to any shard); a row of
  // a run already taken is skipped (the first source wins). Returns the table read.
  ResultsTable take(const fs::path& file, int shard) {
    ResultsTable table = read_results_table(file);
    if (!table.header.empty() && table.header != header_) {
      throw core::Error(file.string() + " holds another sweep's results (its columns differ from " +
                        plan_file_.string() + "'s)");
    }
    for (const auto& [id, line] : table.rows) {
      const auto it = position_.find(id);
      if (it == position_.end()) {
        throw core::Error(file.string() + ": row " + id + " is not a run of this sweep (" +
                          plan_file_.string() + "): a file of another sweep?");
      }
      if (shard > 0 && shard_of(it->second) != shard) {
        throw core::Error(file.string() + ": row " + id + " belongs to shard " +
                          std::to_string(shard_of(it->second)) + ", not " + std::to_string(shard) +
                          " (" + plan_file_.string() + ")");
      }
      if (!lines_[it->second]) {
        lines_[it->second] = line;
      }
    }
    return table;
  }

  int shard_of(std::size_t k) const { return static_cast<int>(k % shards_) + 1; }
  const std::vector<SweepRun>& runs() const { return runs_; }
  const std::vector<std::optional<std::string>>& lines() const { return lines_; }
  const std::vector<std::string>& header() const { return header_; }

 private:
  fs::path plan_file_;
  std::vector<SweepRun> runs_;
  std::vector<std::string> header_;
  std::size_t shards_;
  std::map<std::string, std::size_t> position_;
  std::vector<std::optional<std::string>> lines_;
};

// DIR's shard tables by shard index; core::Error for a shard file of another split.
std::map<int, fs::path> shard_files(const fs::path& dir, int shards) {
  static const std::regex name("results-shard-([0-9]+)-of-([0-9]+)\\.csv");
  std::map<int, fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string file = entry.path().filename().string();
    std::smatch m;
    if (!std::regex_match(file, m, name)) {
      continue;
    }
    const int count = std::stoi(m[2].str());
    const int index = std::stoi(m[1].str());
    if (count != shards || index < 1 || index > count) {
      throw core::Error(entry.path().string() + ": a shard of a split into " + m[2].str() +
                        ", but " + plan_path(dir).string() + " splits this sweep into " +
                        std::to_string(shards) + " (a file of another sweep? remove it)");
    }
    files[index] = entry.path();
  }
  return files;
}

std::size_t failed_rows(const std::vector<std::optional<std::string>>& lines,
                        const std::vector<std::string>& header) {
  const auto column = static_cast<std::size_t>(
      std::find(header.begin(), header.end(), "exit_code") - header.begin());
  std::size_t failed = 0;
  for (const auto& line : lines) {
    if (line && parse_csv_line(*line).at(column) != "0") {
      ++failed;
    }
  }
  return failed;
}

}  // namespace

MergeReport merge_shards(const fs::path& dir) {
  if (!fs::is_directory(dir)) {
    throw core::Error(dir.string() + ": not a directory (give a sweep's --out directory)");
  }
  const SweepPlan plan = read_plan(dir);
  Rows rows(plan, plan_path(dir));
  MergeReport report;
  report.results = dir / "results.csv";
  const auto lock = lock_results(report.results);
  report.shards = plan.shards;
  report.planned = rows.runs().size();
  if (fs::exists(report.results)) {
    rows.take(report.results, 0);
  }
  const std::map<int, fs::path> files = shard_files(dir, plan.shards);
  for (int i = 1; i <= plan.shards; ++i) {
    ShardMerge shard;
    shard.index = i;
    const auto file = files.find(i);
    if (file != files.end()) {
      shard.file_present = true;
      shard.partial_last_line = rows.take(file->second, i).partial_last_line;
    }
    report.per_shard.push_back(shard);
  }
  std::string text = csv_row(rows.header());
  for (std::size_t k = 0; k < rows.runs().size(); ++k) {
    ShardMerge& shard = report.per_shard[static_cast<std::size_t>(rows.shard_of(k) - 1)];
    ++shard.planned;
    if (rows.lines()[k]) {
      text += *rows.lines()[k] + "\n";
      ++report.merged;
    } else {
      shard.missing.push_back(rows.runs()[k].id);
    }
  }
  report.failed = failed_rows(rows.lines(), rows.header());
  write_file_atomically(report.results, text);
  return report;
}

std::string describe(const MergeReport& report, std::size_t max_ids) {
  std::string text = "merge: " + std::to_string(report.merged) + " of " +
                     std::to_string(report.planned) + " runs in " + report.results.string() + " (" +
                     std::to_string(report.failed) + " of them failed runs)";
  if (report.complete()) {
    text += ", complete\n";
  } else {
    text += "; ";
    text += std::to_string(report.planned - report.merged) + " runs missing:\n";
  }
  const std::string of = std::string("/") + std::to_string(report.shards);
  for (const ShardMerge& s : report.per_shard) {
    if (s.missing.empty() && !s.partial_last_line) {
      continue;
    }
    text += "  shard " + std::to_string(s.index) + of + " (array task " +
            std::to_string(s.index - 1) + "): ";
    if (!s.file_present) {
      text += "no results-shard-" + std::to_string(s.index) + "-of-" +
              std::to_string(report.shards) + ".csv (never started, or wrote nothing); ";
    } else if (s.partial_last_line) {
      text += "its file ends in a cut row (left out); ";
    }
    text += std::to_string(s.missing.size()) + " of " + std::to_string(s.planned) + " runs missing";
    for (std::size_t i = 0; i < s.missing.size() && i < max_ids; ++i) {
      text += i == 0 ? ": " : ", ";
      text += s.missing[i];
    }
    if (s.missing.size() > max_ids) {
      text += ", ... (" + std::to_string(s.missing.size() - max_ids) + " more)";
    }
    text += "\n";
  }
  if (!report.complete()) {
    text +=
        "  to complete: run the incomplete shards again (`crossplan sweep ... --shard I/N` "
        "resumes; on Slurm `sbatch --array=TASKS DIR/slurm/shards.sbatch`), then merge again\n";
  }
  return text;
}

}  // namespace crossplan::sim
