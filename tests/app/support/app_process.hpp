#pragma once
// Test helpers of the app tests: run a shell command (crossplan, python3, xvfb-run) from the source
// directory with SUMO_HOME set, and read what a run wrote.

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace crossplan::app::testing {

struct CommandResult {
  int status = -1;     // exit status; -1 when killed by a signal
  std::string output;  // stdout and stderr
};

// `command` run by /bin/sh in CROSSPLAN_SOURCE_DIR with SUMO_HOME=/usr/share/sumo.
CommandResult run_command(const std::string& command);

// s in single quotes for /bin/sh.
std::string quoted(const std::string& s);

std::string crossplan_binary();
std::filesystem::path source_dir();
// A fresh, empty directory under the temp dir, named after the test.
std::filesystem::path fresh_dir(const std::string& name);

nlohmann::json read_json(const std::filesystem::path& path);
// A CSV file as rows of column name -> text (no quoting: crossplan's CSVs have none).
std::vector<std::map<std::string, std::string>> read_csv(const std::filesystem::path& path);

}  // namespace crossplan::app::testing
