#include "crossplan/sim/episode.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "crossplan/core/error.hpp"
#include "crossplan/core/rng.hpp"
#include "crossplan/model/intersection_model.hpp"
#include "crossplan/sim/area.hpp"
#include "crossplan/sim/controller.hpp"
#include "crossplan/sim/interrupt.hpp"
#include "crossplan/sim/metrics.hpp"
#include "crossplan/sim/run_directory.hpp"

namespace crossplan::sim {
namespace {

geometry::OrientedBox box_of(const sumo::VehicleSnapshot& v) {
  return {v.centre_m, v.heading_rad, v.length_m, v.width_m};
}

// z = [position, velocity, heading] + N(0, R), R from the model configuration.
model::VehicleMeasurement measure(const sumo::VehicleSnapshot& v, const model::ModelConfig& c,
                                  core::Rng& rng) {
  model::VehicleMeasurement z;
  z.id = v.id;
  const core::Vec2 heading = core::unit_from_heading(v.heading_rad);
  const double sd_p = std::sqrt(c.r_position_m2);
  const double sd_v = std::sqrt(c.r_velocity_m2ps2);
  const double sd_h = std::sqrt(c.r_heading);
  z.position_m = v.centre_m + core::Vec2(rng.normal(0.0, sd_p), rng.normal(0.0, sd_p));
  z.velocity_mps = v.speed_mps * heading + core::Vec2(rng.normal(0.0, sd_v), rng.normal(0.0, sd_v));
  z.heading = heading;
  if (sd_h > 0.0) {
    const core::Vec2 noisy = heading + core::Vec2(rng.normal(0.0, sd_h), rng.normal(0.0, sd_h));
    if (noisy.norm() > 1e-9) {
      z.heading = noisy.normalized();
    }
  }
  z.length_m = v.length_m;
  z.width_m = v.width_m;
  return z;
}

class EgoTracker {
 public:
  explicit EgoTracker(const road::RoadPath& path) : path_(path) {}
  // Arc length of the ego's centre along its path; before the path's start (the ego departs
  // upstream of the run-in) and past its end it is extrapolated along the end tangents.
  double progress_m(const sumo::VehicleSnapshot& ego) const {
    const auto& line = path_.centreline;
    const double p = line.project(ego.centre_m).p_m;
    if (p <= 0.0) {
      return std::min(0.0, (ego.centre_m - line.position(0.0)).dot(line.heading(0.0)));
    }
    if (p >= line.length()) {
      const double beyond =
          (ego.centre_m - line.position(line.length())).dot(line.heading(line.length()));
      return line.length() + std::max(0.0, beyond);
    }
    return p;
  }

 private:
  const road::RoadPath& path_;
};

// The rows of one planning step (see run_output.hpp), flushed.
void write_step_rows(TrajectoryWriter& trajectory, const road::PathSet& paths,
                     const model::Belief& belief, double time_s, const sumo::VehicleSnapshot& e,
                     const std::vector<sumo::VehicleSnapshot>& others,
                     const std::optional<Decision>& decision, std::optional<double> reward) {
  TrajectoryRow ego_row;
  ego_row.time_s = time_s;
  ego_row.id = e.id;
  ego_row.ego = true;
  ego_row.x_m = e.centre_m.x();
  ego_row.y_m = e.centre_m.y();
  ego_row.heading_rad = e.heading_rad;
  ego_row.speed_mps = e.speed_mps;
  ego_row.reward = reward;
  if (decision) {
    ego_row.action_mps2 = decision->accel_mps2;
    ego_row.plan_ms = decision->plan_ms;
    ego_row.tracked = decision->tracked;
  }
  trajectory.write(ego_row);
  const auto& tracked = belief.tracked_ids();
  for (const auto& v : others) {
    TrajectoryRow row;
    row.time_s = time_s;
    row.id = v.id;
    row.x_m = v.centre_m.x();
    row.y_m = v.centre_m.y();
    row.heading_rad = v.heading_rad;
    row.speed_mps = v.speed_mps;
    if (std::find(tracked.begin(), tracked.end(), v.id) != tracked.end()) {
      const auto probabilities = belief.intention_probabilities(v.id);
      for (size_t k = 0; k < probabilities.size(); ++k) {
        if (probabilities[k] > 0.0) {
          row.intentions.emplace_back(paths.paths[k].id, probabilities[k]);
        }
      }
    }
    trajectory.write(row);
  }
  trajectory.flush();
}

std::vector<sumo::VehicleSnapshot> others_of(const std::vector<sumo::VehicleSnapshot>& all,
                                             const std::string& ego) {
  std::vector<sumo::VehicleSnapshot> out;
  for (const auto& v : all) {
    if (v.id != ego) {
      out.push_back(v);
    }
  }
  return out;
}

// Closes the world however the episode ends (errors included).
class CloseOnExit {
 public:
  explicit CloseOnExit(sumo::World& world) : world_(world) {}
  ~CloseOnExit() { world_.close(); }
  CloseOnExit(const CloseOnExit&) = delete;
  CloseOnExit& operator=(const CloseOnExit&) = delete;

 private:
  sumo::World& world_;
};

}  // namespace

RunSummary run_episode(const ScenarioSpec& spec, const RunConfig& config, const RunOptions& options,
                       sumo::World& world) {
  validate(config);
  const std::vector<std::string> route = ego_route_edges(spec);
  const Area area = build_area(spec, route, config);
  model::ModelConfig model_config = config.model;
  model_config.dt_s = config.planner.dt_s;
  const model::IntersectionModel model(area.paths, area.ego_path, model_config);
  const road::RoadPath& ego_path = area.paths.paths.at(static_cast<size_t>(area.ego_path));
  const EgoTracker tracker(ego_path);

  // All input is checked above; the run goes to a temporary until it has started (run_directory).
  RunDirectory out(options.out_dir, options.overwrite);
  write_config_ini(out.path() / "config.ini", effective_settings(spec, config, options.seed));
  write_paths_json(out.path() / "paths.json", area.paths, area.ego_path);
  write_status(out.path() / "status.json", "starting", 0.0, 0);
  TrajectoryWriter trajectory(out.path() / "trajectory.csv");

  const std::uint64_t seed = options.seed;
  Controller controller(model, config.planner, solver_seed(config.planner, seed),
                        seed * 0xd1b54a32d192ed03ULL + 17);
  core::Rng noise_rng(seed * 0xa0761d6478bd642fULL + 3);

  sumo::WorldOptions world_options;
  world_options.sumocfg = spec.sumocfg;
  world_options.step_length_s = config.sumo_step_s;
  world_options.seed = seed;
  world_options.sumo_binary = options.sumo_binary;
  world_options.extra_args = options.sumo_extra_args;
  world.start(world_options);
  const CloseOnExit close_world(world);
  const double dt_sumo = world.step_length_s();
  const int substeps = static_cast<int>(std::lround(config.planner.dt_s / dt_sumo));
  CROSSPLAN_ASSERT(substeps >= 1, "planning period shorter than a SUMO step");

  // Wait for the ego to enter the simulation.
  std::optional<sumo::VehicleSnapshot> ego = world.vehicle(spec.ego);
  while (!ego) {
    if (const int signal = pending_interrupt()) {
      throw Interrupted(signal);
    }
    if (world.time_s() >= spec.end_s) {
      throw core::Error("ego '" + spec.ego + "' did not enter the simulation before end_s = " +
                        std::to_string(spec.end_s) + " s (" + spec.ini_file.string() + ")");
    }
    world.step();
    ego = world.vehicle(spec.ego);
  }
  world.take_control(spec.ego);
  const double t_start = world.time_s();
  double v_cmd = spec.ego_speed_mps;  // the scenario's start speed (the route file departs with it)

  SafetyMetrics safety;
  std::vector<double> plan_ms;
  int tree_resets = 0;
  std::set<std::pair<std::string, std::string>> sumo_pairs;
  bool crashed = false;
  std::optional<Outcome> outcome;
  std::optional<double> goal_time;
  double reward_sum = 0.0;
  double ego_p = tracker.progress_m(*ego);
  const double v_start = ego->speed_mps;

  if (model.at_goal(ego_p)) {
    outcome = Outcome::kGoal;  // spawned past the area: nothing to plan
    goal_time = t_start;
  }
  while (!outcome) {
    // --- observe, update, plan ---
    const double t_k = world.time_s();
    const sumo::VehicleSnapshot ego_k = *ego;
    const std::vector<sumo::VehicleSnapshot> others_k = others_of(world.vehicles(), spec.ego);
    std::vector<model::VehicleMeasurement> measurements;
    measurements.reserve(others_k.size());
    for (const auto& v : others_k) {
      measurements.push_back(measure(v, model_config, noise_rng));
    }
    const Decision decision = controller.decide(ego_p, ego_k.speed_mps, measurements);
    plan_ms.push_back(decision.plan_ms);
    tree_resets += decision.tree_reset ? 1 : 0;
    if (options.on_step) {
      options.on_step({t_k - t_start, ego_p, ego_k.speed_mps, decision.accel_mps2, decision.plan_ms,
                       static_cast<int>(controller.belief().tracked_ids().size())});
    }

    // --- act over Δt, checking every SUMO step ---
    bool step_crash = false;
    for (int i = 0; i < substeps && !outcome; ++i) {
      v_cmd = std::max(0.0, v_cmd + decision.accel_mps2 * dt_sumo);
      world.set_speed(spec.ego, v_cmd);
      world.step();
      for (const auto& c : world.collisions()) {
        if (c.collider == spec.ego || c.victim == spec.ego) {
          sumo_pairs.emplace(c.collider, c.victim);
          step_crash = true;
        }
      }
      const auto teleported = world.teleported();
      const auto arrived = world.arrived();
      ego = world.vehicle(spec.ego);
      const bool ego_teleported =
          std::find(teleported.begin(), teleported.end(), spec.ego) != teleported.end();
      if (!ego || ego_teleported) {
        const bool arrived_ok =
            !ego_teleported && !step_crash &&
            std::find(arrived.begin(), arrived.end(), spec.ego) != arrived.end() &&
            model.at_goal(ego_p + v_cmd * dt_sumo);
        outcome = step_crash ? Outcome::kCrash : (arrived_ok ? Outcome::kGoal : Outcome::kEgoLost);
        if (arrived_ok) {
          goal_time = world.time_s();
        }
        break;
      }
      ego_p = tracker.progress_m(*ego);
      const geometry::OrientedBox ego_box = box_of(*ego);
      std::vector<FoeSample> foes;
      for (const auto& v : others_of(world.vehicles(), spec.ego)) {
        FoeSample foe{v.id, box_of(v), world.acceleration_mps2(v.id),
                      area.lanes.count(v.lane_id) > 0, v.decel_mps2};
        if (geometry::overlaps(ego_box, foe.box)) {
          crashed = true;
          step_crash = true;
        }
        foes.push_back(std::move(foe));
      }
      safety.observe(ego_box, ego->speed_mps, foes);
      if (step_crash) {
        outcome = Outcome::kCrash;
      } else if (model.at_goal(ego_p)) {
        outcome = Outcome::kGoal;
        goal_time = world.time_s();
      } else if (world.time_s() >= spec.end_s - 1e-9) {
        outcome = Outcome::kTimeout;
      }
    }

    // --- reward of the period, from the state it ended in ---
    model::State end_state;
    end_state.ego_p_m = ego_p;
    end_state.ego_v_mps = ego ? ego->speed_mps : v_cmd;
    end_state.crashed = step_crash;
    const double reward = model.reward(end_state, decision.accel_mps2);
    reward_sum += reward;
    write_step_rows(trajectory, area.paths, controller.belief(), t_k, ego_k, others_k, decision,
                    reward);
    write_status(out.path() / "status.json", "running", world.time_s(),
                 static_cast<int>(plan_ms.size()));
    out.commit();  // the run has started: it replaces an earlier one only now
    if (!outcome && pending_interrupt()) {
      outcome = Outcome::kInterrupted;  // this step is done and written
    }
  }
  out.commit();
  if (ego) {
    write_step_rows(trajectory, area.paths, controller.belief(), world.time_s(), *ego,
                    others_of(world.vehicles(), spec.ego), std::nullopt, std::nullopt);
  }
  const double t_end = world.time_s();

  RunSummary summary;
  summary.scenario = spec.name;
  summary.seed = seed;
  summary.dt_s = config.planner.dt_s;
  summary.outcome = *outcome;
  summary.crashed = crashed;
  summary.sumo_collisions = static_cast<int>(sumo_pairs.size());
  summary.reached_goal = *outcome == Outcome::kGoal;
  if (goal_time) {
    summary.time_to_goal_s = *goal_time - t_start;
  }
  summary.normalized_reward = config.planner.dt_s * reward_sum;
  if (std::isfinite(safety.min_gap_m())) {
    summary.min_gap_m = safety.min_gap_m();
  }
  summary.foe_hard_brakes = safety.foe_hard_brakes();
  summary.foe_emergency_brakes = safety.foe_emergency_brakes();
  summary.max_foe_decel_mps2 = safety.max_foe_decel_mps2();
  summary.min_ego_speed_mps = std::min(safety.min_ego_speed_mps(), v_start);
  summary.planning_steps = static_cast<int>(plan_ms.size());
  summary.tree_resets = tree_resets;
  const TimingStats timing = timing_stats(plan_ms);
  summary.planning_ms_median = timing.median_ms;
  summary.planning_ms_p95 = timing.p95_ms;
  summary.planning_ms_max = timing.max_ms;
  const double controlled_s = t_end - t_start;
  summary.realtime_factor = controlled_s > 0.0 ? timing.total_ms / 1000.0 / controlled_s : 0.0;
  summary.peak_rss_mb = peak_rss_mb();
  write_summary(out.path() / "summary.json", summary);
  write_status(out.path() / "status.json",
               *outcome == Outcome::kInterrupted ? "interrupted" : "done", t_end,
               summary.planning_steps);
  return summary;
}

}  // namespace crossplan::sim
