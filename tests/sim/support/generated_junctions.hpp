#pragma once
// Test helpers for the generated-junction property test: tools/gen_junction (random T, four-way
// and roundabout scenarios) and tools/sumo_driver_time (the time SUMO's own driver takes for the
// ego, measured as summary.json's time_to_goal_s), run as subprocesses.

#include <filesystem>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

namespace crossplan::sim::testing {

// A layout for tools/gen_junction: "tee", "fourway" or "roundabout" (with 3-5 arms).
struct JunctionLayout {
  std::string kind;
  int arms = 0;              // roundabouts only
  std::string name() const;  // "tee", "fourway", "roundabout3", ...
};

// Writes a generated scenario directory `out` (scenario.ini and the rest) for `layout` drawn from
// `net_seed`. Throws std::runtime_error with the generator's message when it fails.
void generate_junction(const JunctionLayout& layout, int net_seed,
                       const std::filesystem::path& out);

// SUMO's own driver on the same scenario and SUMO seed: tools/sumo_driver_time's JSON
// (time_to_goal_s, reached_goal, sumo_collisions, ...). `paths_json` is a crossplan run's
// paths.json (the ego's path and its area exit). Throws std::runtime_error when the tool fails.
nlohmann::json sumo_driver_time(const std::filesystem::path& scenario,
                                const std::filesystem::path& paths_json, int seed);

// A positive integer from the environment variable `name`, else `fallback` (for local sweeps
// bigger than CI's). Throws std::runtime_error when it is set but not a positive integer.
int env_count(const char* name, int fallback);

}  // namespace crossplan::sim::testing
