#pragma once
// A sweep's results table (issue 10; README § Sweeps): one CSV row per finished run, appended
// and flushed as each run ends, so a killed sweep loses nothing it finished and a rerun of the
// same command resumes (runs whose id is already in the file are skipped).
//
// Columns: id, scenario, for an --ego-list sweep sumocfg, ego and junctions (ego_case_columns()),
// every grid key (in axis order), seed, exit_code, error, then every scalar
// key of the run's summary.json (sim::to_json(RunSummary), without scenario and seed). A run that
// failed (exit code != 0, or no summary) has its error text (one line) and empty figures.
// Every row is written whole in one write; a partial last line (a kill mid-write) is dropped on
// reopening, so that run is done again.

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <memory>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "crossplan/sim/csv.hpp"
#include "crossplan/sim/file_lock.hpp"
#include "crossplan/sim/sweep.hpp"

namespace crossplan::sim {

// The lock of one process writing the results table `path` (a sweep or a shard of one, or
// `crossplan merge`), held while it writes: `<dir>/.<file name>.lock` (sim/file_lock.hpp). A
// second writer is refused (core::Error naming the holder) instead of recording its runs as
// failed ("output directory in use") and appending to the same file.
std::unique_ptr<FileLock> lock_results(const std::filesystem::path& path);

// The summary.json keys that become columns, in to_json's order.
std::vector<std::string> summary_columns();

// The header of a sweep's results table with these key columns (SweepSpec::key_columns(): the
// ego case's columns if any, then the grid keys; the columns above).
std::vector<std::string> results_header(const std::vector<std::string>& key_columns);

// A results table as it is on disk, read without changing it: the header's fields (empty for an
// empty file), every complete row as (id, line without its '\n') in file order, and whether a
// last line without '\n' (a writer killed mid-row) was left out. core::Error if unreadable.
struct ResultsTable {
  std::vector<std::string> header;
  std::vector<std::pair<std::string, std::string>> rows;
  bool partial_last_line = false;
  std::uintmax_t complete_bytes = 0;  // the length of the complete lines, header included
};
ResultsTable read_results_table(const std::filesystem::path& path);

class SweepResults {
 public:
  // Opens `path` for appending, creating it with the header if it does not exist. An existing
  // file must have exactly this header (else core::Error: it belongs to another sweep).
  SweepResults(std::filesystem::path path, const std::vector<std::string>& key_columns);

  bool done(const std::string& run_id) const { return done_.count(run_id) != 0; }
  std::size_t rows() const { return done_.size(); }
  const std::vector<std::string>& header() const { return header_; }

  // Appends one row and flushes it. summary: the run's summary.json, or null when it wrote none.
  void append(const SweepRun& run, int exit_code, std::string_view error,
              const nlohmann::json& summary);

 private:
  std::filesystem::path path_;
  std::vector<std::string> header_;
  std::set<std::string> done_;
  std::ofstream out_;
};

}  // namespace crossplan::sim
