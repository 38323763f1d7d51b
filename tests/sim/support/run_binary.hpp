#pragma once
// Test helpers: run the crossplan binary as a subprocess (libsumo is one simulation per process)
// and read what a run wrote.

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace crossplan::sim::testing {

struct ProcessResult {
  int exit_status = -1;  // -1 when killed by a signal
  std::string out;
  std::string err;
};

// Runs `crossplan <args...>` from CROSSPLAN_BINARY_DIR with SUMO_HOME set; arguments are quoted.
ProcessResult run_crossplan(const std::vector<std::string>& args);

std::string read_text(const std::filesystem::path& path);
nlohmann::json read_json(const std::filesystem::path& path);

// A fresh, empty directory under the temp dir, named after the test.
std::filesystem::path fresh_dir(const std::string& name);

// A bundled scenario directory, sumo_scenarios/<name>.
std::filesystem::path scenario_dir(const std::string& name);

// The keys of summary.json, in order, as issues 5 and 9 list them (the tests' oracle; deliberately not
// taken from the production code).
const std::vector<std::string>& issue_summary_keys();

// trajectory.csv as rows of column name -> text.
std::vector<std::map<std::string, std::string>> read_csv(const std::filesystem::path& path);

}  // namespace crossplan::sim::testing
