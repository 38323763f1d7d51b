#pragma once
// Phase 3 of a run (see handover.hpp): crossplan drives the ego through the area, one planning
// period Δt at a time (private to src/sim):
//   - observe: the ego's progress on its path, noisy measurements of the vehicles in view
//     (R of the model, seeded) -> Controller (filter, policy) -> an acceleration, or SUMO drives;
//   - act: v += a dt_sumo (clamped at 0) commanded with set_speed every SUMO step, from the ego's
//     speed at the handover; after every step: our box-overlap crash check, SUMO's collisions
//     involving the ego, the safety metrics, and the outcome;
//   - until the ego enters the area its path follows the lane SUMO's lane-change model put it on
//     (the model and controller are rebuilt when that changes), and SUMO may still change lanes
//     strategically; inside the area, lane changes are off and the path is fixed.
// Outcomes: goal (the ego's box has left the area past its exit, or its front reached the end of
// its path), crash (ours or SUMO's), ego_lost (teleported, or gone from SUMO before the goal),
// ego_stuck (it stood for run.stuck_s with nothing ahead on its path), timeout (end_time_s),
// interrupted (a SIGINT/SIGTERM, after the current planning step; interrupt.hpp), sumo_closed
// (SUMO closed the connection: sumo::ConnectionLost; the periods done are kept).

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "crossplan/sim/area.hpp"
#include "crossplan/sim/episode.hpp"
#include "crossplan/sim/metrics.hpp"
#include "crossplan/sim/run_config.hpp"
#include "crossplan/sim/run_directory.hpp"
#include "crossplan/sim/run_output.hpp"
#include "crossplan/sumo/world.hpp"

namespace crossplan::sim {

struct ControlInputs {
  const Area& area;
  const RunConfig& config;
  const RunOptions& options;
  std::string ego;
  double end_time_s = 0.0;                          // simulation time limit (timeout)
  std::chrono::steady_clock::time_point run_start;  // for startup_s
  TrajectoryWriter& trajectory;
  RunDirectory& out;  // committed after the first planning step
};

struct ControlResult {
  Outcome outcome = Outcome::kTimeout;
  std::optional<double> goal_time_s;  // simulation time of the goal
  std::vector<double> plan_ms;        // per decision
  std::vector<double> plan_cpu_ms;    // per decision: its thread CPU time
  int tree_resets = 0;                // decisions planned from an empty ABT tree
  int tree_empty_starts = 0;          // of those: reused trees that kept no stored episode
  int tree_approximate_matches = 0;   // trees advanced to the nearest child (planner.match_cells)
  int shield_interventions = 0;       // decisions the safety shield overrode (planner.shield)
  SafetyMetrics safety;
  int sumo_collisions = 0;    // distinct SUMO collision pairs involving the ego
  bool crashed = false;       // our box check
  int lane_box_overlaps = 0;  // SUMO steps with a box overlap SUMO has apart on lanes (not crashes)
  double reward_sum = 0.0;
  double startup_s = 0.0;       // wall time from run_start to the first decision
  int ego_path = -1;            // the path the ego drove last
  double v_start_mps = 0.0;     // the ego's speed at the handover
  bool ego_controlled = false;  // crossplan had the ego at the end (release it after the goal)
};

// Runs from the handover (the ego in the net, world stepped to that moment, SUMO's driver driving
// it) to an outcome. The ego is taken from SUMO's driver (World::take_control, strategic lane
// changes before the area's entry) when the policy first returns an acceleration; while the
// policy says "SUMO drives" (planner.kind = sumo: always) crossplan only measures. While the ego
// is upstream of its path's start (a handover farther out than the path's run-in), SUMO's speed
// checks stay on (World::SpeedChecks::kSumo): nothing there is tracked, not even its leader.
ControlResult run_control_phase(sumo::World& world, const ControlInputs& in);

}  // namespace crossplan::sim
