#pragma once
// One closed-loop run with SUMO (issue 5 § The loop):
//   - SUMO loads the scenario; control starts at the first step where the ego exists (it departs
//     from the route file at the scenario's start speed) and SUMO hands it to crossplan.
//   - Every planning period Δt: noisy measurements of the other vehicles (R of the model,
//     seeded) -> Controller (filter, ABT) -> the ego applies the chosen acceleration over the
//     next Δt, v += a dt_sumo (clamped at 0) commanded with set_speed every SUMO step.
//   - After every SUMO step: our box-overlap crash check, SUMO's collisions involving the ego,
//     and the safety metrics.
//   - The run ends at goal (the ego's box has left the area past its exit, or its front reached
//     the end of its path), crash (ours or SUMO's), ego_lost (teleported, or gone from SUMO
//     before the goal), timeout (simulation time >= end_s) or interrupted (SIGINT/SIGTERM under
//     an InterruptScope, after the current step; see interrupt.hpp).
// Outputs in options.out_dir: see run_output.hpp.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "crossplan/sim/run_config.hpp"
#include "crossplan/sim/run_output.hpp"
#include "crossplan/sim/scenario.hpp"
#include "crossplan/sumo/world.hpp"

namespace crossplan::sim {

// One planning step, for progress lines.
struct StepReport {
  double time_s = 0.0;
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
};

// Runs one episode in `world` (started and closed here). Throws core::Error for bad input (net,
// junctions, ego route, SUMO load failure, an unwritable output directory); a completed run of
// any outcome returns its summary (also written to out_dir/summary.json).
RunSummary run_episode(const ScenarioSpec& spec, const RunConfig& config, const RunOptions& options,
                       sumo::World& world);

}  // namespace crossplan::sim
