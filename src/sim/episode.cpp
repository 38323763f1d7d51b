#include "crossplan/sim/episode.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "control_phase.hpp"
#include "crossplan/core/error.hpp"
#include "crossplan/core/file.hpp"
#include "crossplan/core/text.hpp"
#include "crossplan/model/intersection_model.hpp"
#include "crossplan/road/net.hpp"
#include "crossplan/sim/area.hpp"
#include "crossplan/sim/interrupt.hpp"
#include "crossplan/sim/metrics.hpp"
#include "crossplan/sim/run_directory.hpp"
#include "ego_progress.hpp"
#include "handover.hpp"
#include "replay.hpp"
#include "sumo_log.hpp"

namespace crossplan::sim {
namespace {

// The ego never departed: closes the world, so that SUMO writes its log, and rethrows with what
// SUMO said about the ego there.
[[noreturn]] void rethrow_with_sumo_log(sumo::World& world, const EgoNeverDeparted& e,
                                        const std::filesystem::path& log, const std::string& ego) {
  try {
    world.close();
  } catch (const core::Error&) {  // NOLINT(bugprone-empty-catch): the original error stands
  }
  const std::string sumo_said = sumo_said_about(log, ego);
  const bool hint = sumo_said.empty() && !e.in_insertion_queue();
  throw core::Error(e.what() + sumo_said + (hint ? kEgoIdHint : ""));
}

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

// SUMO's log file (--error-log) of the run's load, and of the recording's in replay.
constexpr const char* kSumoLog = "sumo.log";
constexpr const char* kRecordingSumoLog = "sumo-recording.log";

// error_log: where SUMO writes its warnings and errors (none when attached to another's SUMO).
sumo::WorldOptions world_options(const ScenarioSpec& spec, const RunConfig& config,
                                 const RunOptions& options,
                                 const std::filesystem::path& error_log) {
  sumo::WorldOptions w;
  if (!options.attach) {
    w.error_log = error_log;
  }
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
// The longest SUMO's driver may take from the ego's departure to the handover (simulated s; then
// the outcome is timeout). end_s counts from the handover: in Bologna, Pepoli_3_351 needs more
// than the default 60 s in the queues before its junction.
constexpr double kMaxApproachS = 600.0;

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
  summary.lane_box_overlaps = r.lane_box_overlaps;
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
  summary.tree_empty_starts = r.tree_empty_starts;
  summary.tree_approximate_matches = r.tree_approximate_matches;
  summary.shield_interventions = r.shield_interventions;
  const TimingStats timing = timing_stats(r.plan_ms);
  summary.planning_ms_median = timing.median_ms;
  summary.planning_ms_p95 = timing.p95_ms;
  summary.planning_ms_max = timing.max_ms;
  const TimingStats cpu = timing_stats(r.plan_cpu_ms);
  summary.planning_cpu_ms_median = cpu.median_ms;
  summary.planning_cpu_ms_p95 = cpu.p95_ms;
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

// Phases 1 and 2 in a started world: the ego's departure, its area, SUMO's driver to the handover.
struct Approached {
  Area area;
  double end_time_s = 0.0;  // the run's simulation time limit
  Approach approach = Approach::kTimeout;
};

Approached approach_area(sumo::World& world, const ScenarioSpec& spec, const RunConfig& config,
                         const road::Net& net, const std::string& context) {
  // Phase 1: the scenario runs until the ego departs; its route comes from SUMO.
  const sumo::VehicleSnapshot departed = wait_for_departure(world, spec.ego, context);
  Approached a;
  // SUMO's driver gets kMaxApproachS (or until the scenario's end) to reach the handover.
  const std::optional<double> scenario_end_s = world.end_time_s();
  const double approach_limit_s =
      std::min(world.time_s() + kMaxApproachS, scenario_end_s.value_or(1e300));
  a.area = build_area(net, spec.junctions, spec.ego, world.route_edges(spec.ego), config, context,
                      departed.lane_id);
  world.set_view(a.area.centre_m, a.area.radius_m + a.area.tracking_range_m);
  // Phase 2: SUMO's driver brings the ego to the handover distance.
  const double handover_m =
      config.handover_m.value_or(std::max(kMinHandoverM, a.area.tracking_range_m));
  a.approach = drive_to_handover(world, a.area, spec.ego, handover_m, approach_limit_s);
  a.end_time_s = world.time_s() + spec.end_s;  // end_s counts from the handover
  return a;
}

// The configuration for the ego's size in SUMO (the model plans for the vehicle SUMO simulates).
// A size set in the configuration must agree with it (to 1 cm): else core::Error naming the key.
RunConfig for_ego_size(const RunConfig& config, const sumo::VehicleSnapshot& ego,
                       const std::string& ego_id, const std::string& context) {
  const auto check = [&](bool given, double set_m, double sumo_m, const char* key,
                         const char* what) {
    if (given && std::abs(set_m - sumo_m) > 0.01) {
      throw core::Error(context + ": " + key + " = " + core::format_double(set_m) +
                        " but the ego '" + ego_id + "' is " + core::format_double(sumo_m) + " m " +
                        what +
                        " in SUMO; crossplan plans for the vehicle SUMO simulates: drop the "
                        "setting or change the ego's vType");
    }
  };
  check(config.ego_length_given, config.model.ego_length_m, ego.length_m, "model.ego_length_m",
        "long");
  check(config.ego_width_given, config.model.ego_width_m, ego.width_m, "model.ego_width_m", "wide");
  RunConfig out = config;
  out.model.ego_length_m = ego.length_m;
  out.model.ego_width_m = ego.width_m;
  try {
    validate(out);
  } catch (const core::Error& e) {
    throw core::Error(context + ": the ego '" + ego_id + "' (" + core::format_double(ego.length_m) +
                      " m x " + core::format_double(ego.width_m) +
                      " m in SUMO) is beyond the model's vehicle sizes: " + e.what());
  }
  return out;
}

// The goal test of the ego as the control phase applies it (the model's, on the path of the
// lane the ego is on until it enters the area), for SUMO's own driver of the ego.
class SumoDriverGoal {
 public:
  SumoDriverGoal(const sumo::World& world, const Area& area, const RunConfig& config)
      : world_(world), area_(area), config_(config), path_(area.ego_path) {}
  bool operator()(const sumo::VehicleSnapshot& ego) {
    if (!EgoProgress(area_, path_, config_.model.sumo_bodies == 1).entered(ego)) {
      path_ = path_for_lane(area_, ego.lane_id, path_);
    }
    model::ModelConfig model_config = config_.model;
    model_config.dt_s = config_.planner.dt_s;
    if (!model_ || model_path_ != path_) {
      model_ = std::make_shared<model::IntersectionModel>(area_.paths, path_, model_config);
      model_path_ = path_;
    }
    return model_->at_goal(
        EgoProgress(area_, path_, config_.model.sumo_bodies == 1).progress_m(world_, ego));
  }

 private:
  const sumo::World& world_;
  const Area& area_;
  const RunConfig& config_;
  int path_;
  int model_path_ = -1;
  std::shared_ptr<model::IntersectionModel> model_;  // shared: std::function copies it
};

// Everything a recording depends on: the scenario's files, the ego, seed, SUMO options and the
// settings that decide the area, the handover and the run's length.
std::string replay_key(const ScenarioSpec& spec, const RunConfig& config,
                       const RunOptions& options) {
  std::vector<std::string> parts = {core::read_file(spec.sumocfg), core::read_file(spec.net_file)};
  for (const auto* files : {&spec.route_files, &spec.additional_files}) {
    for (const auto& file : *files) {
      parts.push_back(core::read_file(file));
    }
  }
  for (const auto& [key, value] : effective_settings(spec, config, options.seed)) {
    const bool relevant = key.rfind("scenario.", 0) == 0 || key.rfind("run.", 0) == 0 ||
                          key.rfind("model.", 0) == 0 || key == "planner.dt_s" ||
                          key == "planner.horizon";
    if (relevant && key != "scenario.name" && key != "scenario.dir" && key != "scenario.sumocfg" &&
        key != "scenario.traffic") {
      parts.push_back(key + "=" + value);
    }
  }
  parts.insert(parts.end(), options.sumo_extra_args.begin(), options.sumo_extra_args.end());
  return recording_key(parts);
}

std::filesystem::path replay_cache_file(const ScenarioSpec& spec, const RunOptions& options,
                                        const std::string& key) {
  std::string ego = spec.ego;
  for (char& c : ego) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '-' && c != '_') {
      c = '_';
    }
  }
  const std::filesystem::path dir = options.replay_cache_dir.empty()
                                        ? options.out_dir.parent_path() / "replay_cache"
                                        : options.replay_cache_dir;
  return dir / (ego + "-seed" + std::to_string(options.seed) + "-" + key + ".csv");
}

// The recording of the unmodified scenario: from the cache, or recorded now (and cached).
Recording recorded_traffic(sumo::World& world, const ScenarioSpec& spec, const RunConfig& config,
                           const RunOptions& options, const road::Net& net,
                           const std::string& context, const std::filesystem::path& sumo_log) {
  const std::string key = replay_key(spec, config, options);
  const std::filesystem::path file = replay_cache_file(spec, options, key);
  if (std::filesystem::exists(file)) {
    Recording cached = read_recording(file);
    if (cached.key == key) {
      return cached;
    }
  }
  world.start(world_options(spec, config, options, sumo_log));
  const CloseOnExit close_world(world);
  Approached a;
  try {
    a = approach_area(world, spec, config, net, context);
  } catch (const EgoNeverDeparted& e) {
    rethrow_with_sumo_log(world, e, sumo_log, spec.ego);
  }
  Recording recording;
  if (a.approach == Approach::kHandover) {
    const RunConfig sized =
        for_ego_size(config, world.vehicle(spec.ego).value(), spec.ego, context);
    recording = record_traffic(world, spec.ego, a.end_time_s, SumoDriverGoal(world, a.area, sized));
  } else {
    recording.handover_s = world.time_s();
  }
  recording.key = key;
  write_recording(file, recording);
  return recording;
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
  const Approached a = approach_area(world, spec, config, c.net, c.context);
  const Area& area = a.area;
  const double end_time_s = a.end_time_s;
  write_paths_json(c.out.path() / "paths.json", area.paths, area.ego_path);
  progress.handover_s = world.time_s();
  progress.result = without_control(a.approach);
  if (a.approach != Approach::kHandover) {
    return;
  }
  // Phase 3: crossplan drives through the area (or only measures: planner.kind = sumo),
  // planning for the ego's size in SUMO.
  const RunConfig sized =
      for_ego_size(config, world.vehicle(spec.ego).value(), spec.ego, c.context);
  write_config_ini(c.out.path() / "config.ini", effective_settings(spec, sized, options.seed));
  progress.result = run_control_phase(
      world, {area, sized, options, spec.ego, end_time_s, c.run_start, c.trajectory, c.out});
  // Phase 4: SUMO's driver takes the ego back.
  if (progress.result.outcome == Outcome::kGoal && world.vehicle(spec.ego)) {
    if (progress.result.ego_controlled) {
      world.release_control(spec.ego);
    }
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

  // Replay: the unmodified scenario first (or its cached recording), then the rerun replays it.
  std::optional<Recording> recording;
  std::optional<ReplayWorld> replay_world;
  LaneLinks links;
  if (spec.traffic == Traffic::kReplay) {
    if (options.attach) {
      throw core::Error(context +
                        ": traffic replay runs the scenario twice in a SUMO of its own; it cannot "
                        "attach to another's (--traci-port)");
    }
    recording = recorded_traffic(world, spec, config, options, net, context,
                                 out.path() / kRecordingSumoLog);
    links = lane_links(net);
    replay_world.emplace(world, *recording, spec.ego, links);
  }
  sumo::World& w = replay_world ? static_cast<sumo::World&>(*replay_world) : world;
  w.start(world_options(spec, config, options, out.path() / kSumoLog));
  const CloseOnExit close_world(world);
  EpisodeProgress progress;
  try {
    run_phases(spec, config, options, w, {context, net, run_start, trajectory, out}, progress);
  } catch (const sumo::ConnectionLost&) {
    progress.result.outcome = Outcome::kSumoClosed;  // the results so far stand
  } catch (const EgoNeverDeparted& e) {
    rethrow_with_sumo_log(world, e, out.path() / kSumoLog, spec.ego);
  }
  const double handover_s = progress.handover_s.value_or(w.time_s());
  const ControlResult& result = progress.result;
  out.commit();
  const double t_end = w.time_s();
  RunSummary summary = summarize(spec, config, options, result, handover_s, t_end);
  summary.traffic = to_string(spec.traffic);
  if (replay_world) {
    if (recording->sumo_goal_s) {
      summary.sumo_time_to_goal_s = *recording->sumo_goal_s - recording->handover_s;
    }
    summary.replay_max_error_m = replay_world->max_error_m();
    summary.replay_missing = replay_world->missing();
    summary.replayed_vehicles = replay_world->replayed_vehicles();
    summary.replay_released = replay_world->released();
  }
  write_summary(out.path() / "summary.json", summary);
  write_status(out.path() / "status.json",
               summary.outcome == Outcome::kInterrupted ? "interrupted" : "done", t_end,
               summary.planning_steps);
  world.close();  // SUMO writes its log now (with sumo-gui: once its window is closed)
  summary.sumo_said_about_ego = sumo_log_lines_about(out.path() / kSumoLog, spec.ego);
  return summary;
}

}  // namespace crossplan::sim
