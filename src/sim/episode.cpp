#include "crossplan/sim/episode.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <string>

#include "control_phase.hpp"
#include "crossplan/core/error.hpp"
#include "crossplan/road/net.hpp"
#include "crossplan/sim/area.hpp"
#include "crossplan/sim/interrupt.hpp"
#include "crossplan/sim/metrics.hpp"
#include "crossplan/sim/run_directory.hpp"
#include "handover.hpp"

namespace crossplan::sim {
namespace {

// Closes the world however the episode ends (errors included; a connection SUMO has closed
// meanwhile is no error then).
class CloseOnExit {
 public:
  explicit CloseOnExit(sumo::World& world) : world_(world) {}
  ~CloseOnExit() {
    try {
      world_.close();
    } catch (const core::Error&) {  // NOLINT(bugprone-empty-catch): the run's results stand
    }
  }
  CloseOnExit(const CloseOnExit&) = delete;
  CloseOnExit& operator=(const CloseOnExit&) = delete;

 private:
  sumo::World& world_;
};

sumo::WorldOptions world_options(const ScenarioSpec& spec, const RunConfig& config,
                                 const RunOptions& options) {
  sumo::WorldOptions w;
  w.sumocfg = spec.sumocfg;
  w.step_length_s = config.sumo_step_s;
  w.seed = options.seed;
  w.sumo_binary = options.sumo_binary;
  w.extra_args = options.sumo_extra_args;
  w.attach = options.attach;
  return w;
}

// The shortest default handover distance (m; issue 9: derived from the tracking range, >= 60 m).
constexpr double kMinHandoverM = 60.0;

// With --continue: SUMO's driver drives the ego on until it leaves or the scenario ends.
void drive_on(sumo::World& world, const std::string& ego) {
  const std::optional<double> end_s = world.end_time_s();
  while (world.vehicle(ego) && world.expected_vehicles() > 0 && !pending_interrupt() &&
         !(end_s && world.time_s() >= *end_s - 1e-9)) {
    world.step();
  }
}

RunSummary summarize(const ScenarioSpec& spec, const RunConfig& config, const RunOptions& options,
                     const ControlResult& r, double handover_s, double t_end) {
  RunSummary summary;
  summary.scenario = spec.name;
  summary.seed = options.seed;
  summary.dt_s = config.planner.dt_s;
  summary.outcome = r.outcome;
  summary.crashed = r.crashed;
  summary.sumo_collisions = r.sumo_collisions;
  summary.reached_goal = r.goal_time_s.has_value();
  if (r.goal_time_s) {
    summary.time_to_goal_s = *r.goal_time_s - handover_s;
  }
  summary.normalized_reward = config.planner.dt_s * r.reward_sum;
  if (std::isfinite(r.safety.min_gap_m())) {
    summary.min_gap_m = r.safety.min_gap_m();
  }
  summary.foe_hard_brakes = r.safety.foe_hard_brakes();
  summary.foe_emergency_brakes = r.safety.foe_emergency_brakes();
  summary.max_foe_decel_mps2 = r.safety.max_foe_decel_mps2();
  summary.min_ego_speed_mps = std::min(r.safety.min_ego_speed_mps(), r.v_start_mps);
  summary.planning_steps = static_cast<int>(r.plan_ms.size());
  summary.tree_resets = r.tree_resets;
  const TimingStats timing = timing_stats(r.plan_ms);
  summary.planning_ms_median = timing.median_ms;
  summary.planning_ms_p95 = timing.p95_ms;
  summary.planning_ms_max = timing.max_ms;
  const double controlled_s = t_end - handover_s;
  summary.realtime_factor = controlled_s > 0.0 ? timing.total_ms / 1000.0 / controlled_s : 0.0;
  summary.peak_rss_mb = peak_rss_mb();
  summary.handover_time_s = handover_s;
  summary.startup_s = r.startup_s;
  return summary;
}

// The summary of a run that ended before the handover (the ego left, or time ran out).
ControlResult without_control(Approach approach) {
  ControlResult r;
  r.outcome = approach == Approach::kGone ? Outcome::kEgoLost : Outcome::kTimeout;
  return r;
}

// What the phases have done so far (kept when SUMO closes the connection midway).
struct EpisodeProgress {
  std::optional<double> handover_s;  // simulation time of the handover, once it happened
  ControlResult result;
};

struct EpisodeContext {
  const std::string& context;  // names the scenario in errors
  const road::Net& net;
  std::chrono::steady_clock::time_point run_start;
  TrajectoryWriter& trajectory;
  RunDirectory& out;
};

// Phases 1-4 in a started world. Throws sumo::ConnectionLost when SUMO closes the connection
// outside the control phase (which ends with outcome sumo_closed itself); `progress` then holds
// what was done.
void run_phases(const ScenarioSpec& spec, const RunConfig& config, const RunOptions& options,
                sumo::World& world, const EpisodeContext& c, EpisodeProgress& progress) {
  // Phase 1: the scenario runs until the ego departs; its route comes from SUMO.
  const sumo::VehicleSnapshot departed = wait_for_departure(world, spec.ego, c.context);
  const double end_time_s = world.time_s() + spec.end_s;
  const Area area = build_area(c.net, spec.junctions, spec.ego, world.route_edges(spec.ego), config,
                               c.context, departed.lane_id);
  write_paths_json(c.out.path() / "paths.json", area.paths, area.ego_path);
  world.set_view(area.centre_m, area.radius_m + area.tracking_range_m);

  // Phase 2: SUMO's driver brings the ego to the handover distance.
  const double handover_m =
      config.handover_m.value_or(std::max(kMinHandoverM, area.tracking_range_m));
  const Approach approach = drive_to_handover(world, area, spec.ego, handover_m, end_time_s);
  progress.handover_s = world.time_s();
  progress.result = without_control(approach);
  if (approach != Approach::kHandover) {
    return;
  }
  // Phase 3: crossplan drives through the area.
  world.take_control(spec.ego, sumo::World::LaneChanges::kStrategic);
  progress.result = run_control_phase(
      world, {area, config, options, spec.ego, end_time_s, c.run_start, c.trajectory, c.out});
  // Phase 4: SUMO's driver takes the ego back.
  if (progress.result.outcome == Outcome::kGoal && world.vehicle(spec.ego)) {
    world.release_control(spec.ego);
    if (options.continue_after_goal) {
      drive_on(world, spec.ego);
    }
  }
}

}  // namespace

RunSummary run_episode(const ScenarioSpec& spec, const RunConfig& config, const RunOptions& options,
                       sumo::World& world) {
  const auto run_start = std::chrono::steady_clock::now();
  validate(config);
  const std::string context =
      spec.ini_file.empty() ? spec.sumocfg.string() : spec.ini_file.string();
  const road::Net net = road::read_net(spec.net_file);
  // The run goes to a temporary until it has started (run_directory.hpp): an error before that
  // (the ego never departs, no area on its route) leaves the target untouched.
  RunDirectory out(options.out_dir, options.overwrite);
  write_config_ini(out.path() / "config.ini", effective_settings(spec, config, options.seed));
  write_status(out.path() / "status.json", "starting", 0.0, 0);
  TrajectoryWriter trajectory(out.path() / "trajectory.csv");

  world.start(world_options(spec, config, options));
  const CloseOnExit close_world(world);
  EpisodeProgress progress;
  try {
    run_phases(spec, config, options, world, {context, net, run_start, trajectory, out}, progress);
  } catch (const sumo::ConnectionLost&) {
    progress.result.outcome = Outcome::kSumoClosed;  // the results so far stand
  }
  const double handover_s = progress.handover_s.value_or(world.time_s());
  const ControlResult& result = progress.result;
  out.commit();
  const double t_end = world.time_s();
  const RunSummary summary = summarize(spec, config, options, result, handover_s, t_end);
  write_summary(out.path() / "summary.json", summary);
  write_status(out.path() / "status.json",
               summary.outcome == Outcome::kInterrupted ? "interrupted" : "done", t_end,
               summary.planning_steps);
  return summary;
}

}  // namespace crossplan::sim
