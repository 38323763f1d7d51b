#pragma once
// The files a run writes into its output directory (issue 5 § Command):
//   summary.json    the run's figures (RunSummary), written at the end
//   status.json     {"status": "starting" | "running" | "done" | "interrupted", "time_s",
//                   "planning_steps"}, rewritten every planning step, so a killed run shows how
//                   far it got
//   trajectory.csv  long format, one row per vehicle per planning step, flushed every step:
//                     time_s,id,role,x_m,y_m,heading_rad,speed_mps,action_mps2,reward,plan_ms,
//                     tracked,intentions
//                   role is "ego" or "other". Ego rows carry the action applied from time_s on
//                   and the reward r of that planning step (normalized reward = dt_s * Σ reward),
//                   the wall time of that decision (ms) and the number of vehicles the belief
//                   tracked (tracked);
//                   other rows carry the ego's belief of that vehicle's intention as
//                   "<path id>=<probability>" items (6 significant digits, paths with p > 0)
//                   joined by ';' (empty when not tracked).
//                   The run's final state is one more ego row with empty action and reward.
//   config.ini      the effective configuration ([scenario], [run], [planner], [model])
//   paths.json      the area's paths (sampled centrelines) for plotting
// JSON and status files are replaced atomically (write to a temporary, then rename). Where the
// directory comes from (lock, temporary sibling, overwrite): run_directory.hpp.

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "crossplan/road/path_set.hpp"

namespace crossplan::sim {

// kSumoClosed: SUMO ended the connection mid-run (a libtraci World; sumo::ConnectionLost).
enum class Outcome { kGoal, kCrash, kTimeout, kEgoLost, kInterrupted, kEgoStuck, kSumoClosed };
std::string to_string(Outcome outcome);

struct RunSummary {
  std::string scenario;
  std::uint64_t seed = 0;
  double dt_s = 0.0;
  Outcome outcome = Outcome::kTimeout;
  bool crashed = false;     // our box-overlap check
  int sumo_collisions = 0;  // distinct SUMO collision pairs involving the ego
  // SUMO steps in which the ego's box overlapped the box of its direct leader or follower on its
  // lanes while SUMO had the two apart along those lanes: rigid boxes in a tight turn, not a crash.
  int lane_box_overlaps = 0;
  bool reached_goal = false;
  std::optional<double> time_to_goal_s;  // from the handover; null unless the goal was reached
  double normalized_reward = 0.0;        // Δt Σ r
  std::optional<double> min_gap_m;       // null when no other vehicle was ever present
  int foe_hard_brakes = 0;
  int foe_emergency_brakes = 0;  // vehicles braking harder than their vType decel (metrics.hpp)
  double max_foe_decel_mps2 = 0.0;
  double min_ego_speed_mps = 0.0;
  int planning_steps = 0;
  int tree_resets = 0;  // planning steps that started from an empty ABT tree (new or nothing kept)
  int tree_empty_starts = 0;         // of those: the tree was reused but kept no stored episode
  int tree_approximate_matches = 0;  // trees advanced to the nearest child (planner.match_cells)
  int shield_interventions = 0;      // planning steps the safety shield overrode (planner.shield)
  double planning_ms_median = 0.0;
  double planning_ms_p95 = 0.0;
  double planning_ms_max = 0.0;
  double planning_cpu_ms_median =
      0.0;  // thread CPU time: the figures without other processes' load
  double planning_cpu_ms_p95 = 0.0;
  double realtime_factor = 0.0;  // planning time / controlled simulated time
  double peak_rss_mb = 0.0;
  // Issue 9: when crossplan took the ego over from SUMO's driver (simulation time, s), and the
  // wall time from the start of the run to the first planning step (s).
  double handover_time_s = 0.0;
  double startup_s = 0.0;
  // Issue 9 § Traffic modes: "interactive" or "replay". Replay only (else null): when SUMO's own
  // driver of the ego reached the goal in the unmodified (recorded) run, from the same handover
  // (s; null if it did not within the recording); the largest distance (m) between a replayed
  // vehicle's centre and its recorded one over the run (replay fidelity), how many (vehicle,
  // step) pairs of the recording were missing from the net, and how many vehicles were replayed.
  std::string traffic = "interactive";
  std::optional<double> sumo_time_to_goal_s;
  std::optional<double> replay_max_error_m;
  std::optional<int> replay_missing;
  std::optional<int> replayed_vehicles;
  std::optional<int> replay_released;  // replayed vehicles handed to SUMO's driver behind the ego
  // SUMO's warnings and errors naming the ego, from its log (sumo.log in the run directory),
  // which SUMO writes when it closes: known only after summary.json is written, so not in it.
  std::vector<std::string> sumo_said_about_ego;
};

// Exactly the keys of issue 5, in its order, then those of issue 9 (handover_time_s, startup_s,
// traffic, sumo_time_to_goal_s, replay_max_error_m, replay_missing, replayed_vehicles,
// replay_released).
nlohmann::ordered_json to_json(const RunSummary& summary);

// Writes text to path atomically (path.tmp, then rename). Throws core::Error naming the path.
void write_file_atomically(const std::filesystem::path& path, const std::string& text);

void write_summary(const std::filesystem::path& path, const RunSummary& summary);
void write_status(const std::filesystem::path& path, const std::string& status, double time_s,
                  int planning_steps);

// settings: ("section.key", value) pairs; sections appear in the order of their first key.
void write_config_ini(const std::filesystem::path& path,
                      const std::vector<std::pair<std::string, std::string>>& settings);

// The paths' centrelines sampled every step_m, plus which one the ego drives.
void write_paths_json(const std::filesystem::path& path, const road::PathSet& paths, int ego_path,
                      double step_m = 1.0);

struct TrajectoryRow {
  double time_s = 0.0;
  std::string id;
  bool ego = false;
  double x_m = 0.0;
  double y_m = 0.0;
  double heading_rad = 0.0;
  double speed_mps = 0.0;
  std::optional<double> action_mps2;                       // ego only
  std::optional<double> reward;                            // ego only
  std::optional<double> plan_ms;                           // ego only
  std::optional<int> tracked;                              // ego only
  std::vector<std::pair<std::string, double>> intentions;  // others: (path id, probability)
  std::string shield;  // ego: the safety shield's rule that set action_mps2 ("" = the planner's)
};

// trajectory.csv writer; rows become visible on disk at every flush().
class TrajectoryWriter {
 public:
  // Creates (truncates) the file and writes the header. Throws core::Error naming the path.
  explicit TrajectoryWriter(const std::filesystem::path& path);
  void write(const TrajectoryRow& row);
  void flush();

  static const char* header();

 private:
  std::filesystem::path path_;
  std::ofstream out_;
};

}  // namespace crossplan::sim
