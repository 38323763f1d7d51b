#pragma once
// What `crossplan run ARGS` would run, without running it (defined in cmd_run.cpp, beside the
// command's own parsing, so there is one definition of how its arguments resolve).

#include <string>
#include <utility>
#include <vector>

namespace crossplan::app {

// The effective configuration ("section.key", text) of `crossplan run ARGS` (ARGS without
// "crossplan run"): sim::effective_settings of the scenario and configuration the command line
// resolves to, i.e. the run's first config.ini (before the ego's size in SUMO is known). Equal
// settings and seed mean the same run. Throws like `crossplan run` for bad arguments.
std::vector<std::pair<std::string, std::string>> effective_run_settings(
    const std::vector<std::string>& run_args);

}  // namespace crossplan::app
