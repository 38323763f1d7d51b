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

// s in single quotes for /bin/sh (embedded quotes escaped).
std::string shell_quoted(const std::string& s);

// Runs `crossplan <args...>` from CROSSPLAN_BINARY_DIR with SUMO_HOME set; arguments are quoted.
ProcessResult run_crossplan(const std::vector<std::string>& args);

std::string read_text(const std::filesystem::path& path);
nlohmann::json read_json(const std::filesystem::path& path);

// `crossplan <args...>` started in the background (stdout/stderr to /dev/null), for tests that
// signal a run while it is going. No wall-clock timing: callers wait for conditions.
class BackgroundRun {
 public:
  explicit BackgroundRun(const std::vector<std::string>& args);
  ~BackgroundRun();  // kills (SIGKILL) and reaps the process if it is still running
  BackgroundRun(const BackgroundRun&) = delete;
  BackgroundRun& operator=(const BackgroundRun&) = delete;

  // Waits until <dir>/status.json reports at least `steps` planning steps (true), or the process
  // ends first (false). Polls; no time limit of its own (ctest's timeout is the backstop).
  bool wait_for_planning_steps(const std::filesystem::path& dir, int steps);
  void signal(int signal) const;
  int pid() const { return pid_; }
  // Waits for the process to end: its exit status, or 128 + the signal that killed it.
  int wait();

 private:
  int pid_ = -1;
  bool reaped_ = false;
  int status_ = -1;
  bool poll_exit();  // true when it has ended (then status_ is set)
};

// A fresh, empty directory under the temp dir, named after the test.
std::filesystem::path fresh_dir(const std::string& name);

// A bundled scenario directory, sumo_scenarios/<name>.
std::filesystem::path scenario_dir(const std::string& name);

// The keys of summary.json, in order, as issues 5 and 9 list them (the tests' oracle; deliberately
// not taken from the production code).
const std::vector<std::string>& issue_summary_keys();

// trajectory.csv as rows of column name -> text.
std::vector<std::map<std::string, std::string>> read_csv(const std::filesystem::path& path);

}  // namespace crossplan::sim::testing
