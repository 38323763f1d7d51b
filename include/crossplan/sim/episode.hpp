#pragma once
// One closed-loop run with SUMO (issue 5 § The loop, issue 9 § Handover):
//   1. SUMO loads the scenario and runs it until the ego departs (any <vehicle>, <flow> vehicle
//      "f.N" or <trip>); the ego's route is read from SUMO then, and the area is the named
//      junctions or the first junction/roundabout on that route where it must yield to vehicles.
//   2. SUMO's own driver drives the ego until it is within run.handover_m of the area's entry
//      (at most 600 s after its departure, and not past the scenario's end: else timeout).
//   3. crossplan takes over its longitudinal control (control_phase.hpp: planning period, crash
//      checks, outcomes goal, crash, ego_lost, ego_stuck, timeout; end_s counts from the
//      handover; interrupted: SIGINT/SIGTERM under an InterruptScope, see interrupt.hpp).
//   4. After the goal SUMO's driver takes it back; the run ends (RunOptions::continue_after_goal:
//      SUMO drives on to the end of the scenario first).
// Time to goal counts from the handover. Outputs in options.out_dir: see run_output.hpp.
// Traffic replay (ScenarioSpec::traffic, issue 9 § Traffic modes): phases 1-2 run first with
// SUMO driving the ego on to the run's end time, recording the others near the area (replay.hpp);
// the recording is cached in RunOptions::replay_cache_dir (default: <out_dir>/../replay_cache) as
// <ego>-seed<S>-<key>.csv, the key a digest of the sumocfg, net and route files, the ego, the seed,
// SUMO's extra options and the scenario/run/model settings (and planner.dt_s, planner.horizon).
// Then the run proper, the others replayed exactly (moveToXY, speed mode 32): they ignore the ego.
// SUMO closing the connection (sumo::ConnectionLost, libtraci) in any phase ends the run with
// outcome sumo_closed and the results so far (reached_goal stays true if the goal came first).

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "crossplan/sim/run_config.hpp"
#include "crossplan/sim/run_output.hpp"
#include "crossplan/sim/scenario.hpp"
#include "crossplan/sumo/world.hpp"

namespace crossplan::sim {

// One planning step, for progress lines.
struct StepReport {
  double time_s = 0.0;  // since the handover
  double ego_p_m = 0.0;
  double ego_speed_mps = 0.0;
  double action_mps2 = 0.0;
  double plan_ms = 0.0;
  int others = 0;  // vehicles the belief tracks
};

struct RunOptions {
  std::uint64_t seed = 1;  // SUMO's seed, the measurement noise's, and (unless planner.seed) ABT's
  std::filesystem::path out_dir = "run";
  // Replace an earlier run in out_dir (once the new one has started); false = refuse it. See
  // run_directory.hpp for the whole contract (lock, temporary, commit).
  bool overwrite = false;
  std::function<void(const StepReport&)> on_step;  // optional; called after each decision
  // For a World that starts its own SUMO process (libtraci): the binary and extra SUMO options
  // (e.g. "sumo-gui" with "--start", "--quit-on-end"). Ignored by embedded libsumo.
  std::string sumo_binary = "sumo";
  std::vector<std::string> sumo_extra_args;
  // libtraci: attach to a SUMO someone else started instead (sumo::TraciAttach); it is left
  // running for its other clients when the run ends.
  std::optional<sumo::TraciAttach> attach;
  // With a GUI (sumo-gui): save the view with the planner's drawings once per planning period
  // as DIR/plan_NNNN.png (empty: none).
  std::filesystem::path screenshot_dir;
  bool continue_after_goal = false;        // --continue: SUMO drives the ego on after the goal
  std::filesystem::path replay_cache_dir;  // traffic replay: empty = out_dir's parent/replay_cache
};

// Runs one episode in `world` (started and closed here). Throws core::Error for bad input (net,
// junctions, ego route, SUMO load failure, an unwritable output directory); a completed run of
// any outcome returns its summary (also written to out_dir/summary.json).
RunSummary run_episode(const ScenarioSpec& spec, const RunConfig& config, const RunOptions& options,
                       sumo::World& world);

}  // namespace crossplan::sim
