#include "control_phase.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <set>
#include <utility>

#include "crossplan/core/error.hpp"
#include "crossplan/core/rng.hpp"
#include "crossplan/model/intersection_model.hpp"
#include "crossplan/sim/controller.hpp"
#include "crossplan/sim/interrupt.hpp"
#include "ego_progress.hpp"
#include "episode_outputs.hpp"
#include "plan_drawing.hpp"

namespace crossplan::sim {
namespace {

geometry::OrientedBox box_of(const sumo::VehicleSnapshot& v) {
  return {v.centre_m, v.heading_rad, v.length_m, v.width_m};
}

// A noisy measurement of a SUMO vehicle under the observation model (observation_model.hpp).
model::VehicleMeasurement measure(const sumo::VehicleSnapshot& v, const model::ModelConfig& c,
                                  core::Rng& rng) {
  model::Kinematics truth;
  truth.position_m = v.centre_m;
  truth.heading = core::unit_from_heading(v.heading_rad);
  truth.velocity_mps = v.speed_mps * truth.heading;
  const model::Kinematics z =
      model::measure(truth, model::MeasurementNoise::of(c), [&] { return rng.normal(); });
  model::VehicleMeasurement out;
  out.id = v.id;
  out.position_m = z.position_m;
  out.velocity_mps = z.velocity_mps;
  out.heading = z.heading;
  out.length_m = v.length_m;
  out.width_m = v.width_m;
  out.tau_s = v.tau_s;
  out.decel_mps2 = v.decel_mps2;
  out.lane_id = v.lane_id;
  out.vclass = road::vclass_bit(v.vclass);
  return out;
}

// The model, controller and progress tracker of the ego's current path; rebuilt when the path
// changes before the area's entry (a lane change onto another entry lane).
class EgoPlanner {
 public:
  EgoPlanner(const Area& area, const RunConfig& config, std::uint64_t seed)
      : area_(area), config_(config), seed_(seed) {
    model_config_ = config.model;
    model_config_.dt_s = config.planner.dt_s;
    use_path(area.ego_path);
  }
  void use_path(int path) {
    if (model_ && path == progress_->path()) {
      return;
    }
    controller_.reset();
    model_ = std::make_unique<model::IntersectionModel>(area_.paths, path, model_config_);
    controller_ =
        std::make_unique<Controller>(*model_, config_.planner, solver_seed(config_.planner, seed_),
                                     seed_ * 0xd1b54a32d192ed03ULL + 17);
    controller_->set_ego_decel_mps2(ego_decel_mps2_);
    progress_ = std::make_unique<EgoProgress>(area_, path, model_config_.sumo_bodies == 1);
  }
  // The ego's vType decel for the safety shield (Controller::set_ego_decel_mps2).
  void set_ego_decel_mps2(double decel_mps2) {
    ego_decel_mps2_ = decel_mps2;
    controller_->set_ego_decel_mps2(decel_mps2);
  }
  const model::IntersectionModel& model() const { return *model_; }
  Controller& controller() { return *controller_; }
  const EgoProgress& progress() const { return *progress_; }
  const model::ModelConfig& model_config() const { return model_config_; }

 private:
  const Area& area_;
  const RunConfig& config_;
  std::uint64_t seed_;
  double ego_decel_mps2_ = 0.0;  // 0: unknown
  model::ModelConfig model_config_;
  std::unique_ptr<model::IntersectionModel> model_;
  std::unique_ptr<Controller> controller_;
  std::unique_ptr<EgoProgress> progress_;
};

// Is another vehicle ahead of the ego on its lane or on its path? (ego_stuck needs none.)
bool something_ahead(const EgoPlanner& planner, const Area& area, const sumo::VehicleSnapshot& ego,
                     double ego_p_m, const std::vector<sumo::VehicleSnapshot>& others) {
  const road::RoadPath& path = area.paths.paths.at(static_cast<size_t>(planner.progress().path()));
  const core::Vec2 heading = core::unit_from_heading(ego.heading_rad);
  for (const auto& v : others) {
    if (v.lane_id == ego.lane_id && (v.centre_m - ego.centre_m).dot(heading) > 0.0) {
      return true;
    }
    const bool on_path =
        std::find(path.lanes.begin(), path.lanes.end(), v.lane_id) != path.lanes.end();
    if (on_path && path.centreline.project(v.centre_m).p_m > ego_p_m) {
      return true;
    }
  }
  return false;
}

class ControlLoop {
 public:
  ControlLoop(sumo::World& world, const ControlInputs& in)
      : world_(world),
        in_(in),
        planner_(in.area, in.config, in.options.seed),
        drawing_(world, in.area, in.options.screenshot_dir),
        noise_rng_(in.options.seed * 0xa0761d6478bd642fULL + 3) {}

  ControlResult run() {
    ego_ = world_.vehicle(in_.ego);
    CROSSPLAN_ASSERT(ego_.has_value(), "control phase without the ego");
    v_cmd_ = ego_->speed_mps;  // SUMO's driver hands over at its current speed
    planner_.set_ego_decel_mps2(ego_->decel_mps2);
    result_.v_start_mps = v_cmd_;
    choose_path();
    ego_p_ = planner_.progress().progress_m(world_, *ego_);
    if (planner_.model().at_goal(ego_p_)) {
      outcome_ = Outcome::kGoal;  // handed over past the area: nothing to plan
      result_.goal_time_s = world_.time_s();
    }
    last_moving_s_ = world_.time_s();
    t_start_ = world_.time_s();
    try {
      while (!outcome_) {
        period();
      }
    } catch (const sumo::ConnectionLost&) {
      outcome_ = Outcome::kSumoClosed;  // the periods done are written; SUMO can't be read now
      ego_.reset();
    }
    if (ego_) {
      write_step_rows(in_.trajectory, in_.area.paths, planner_.controller().belief(),
                      world_.time_s(), *ego_, others_of(world_.vehicles(), in_.ego), std::nullopt,
                      std::nullopt);
    }
    result_.outcome = *outcome_;
    result_.sumo_collisions = static_cast<int>(sumo_pairs_.size());
    result_.ego_path = planner_.progress().path();
    return std::move(result_);
  }

 private:
  // Before the entry: the path of the lane the ego is on; at the entry, lane changes end.
  void choose_path() {
    if (entered_) {
      return;
    }
    if (planner_.progress().entered(*ego_)) {
      entered_ = true;
      if (controlled_) {
        set_modes();
      }
      return;
    }
    planner_.use_path(path_for_lane(in_.area, ego_->lane_id, planner_.progress().path()));
  }

  // One planning period: observe, decide, act over Δt, reward, log.
  void period() {
    const double t_k = world_.time_s();
    const sumo::VehicleSnapshot ego_k = *ego_;
    const std::vector<sumo::VehicleSnapshot> others_k = others_of(world_.vehicles(), in_.ego);
    std::vector<model::VehicleMeasurement> measurements;
    measurements.reserve(others_k.size());
    for (const auto& v : others_k) {
      measurements.push_back(measure(v, planner_.model_config(), noise_rng_));
    }
    Decision decision = planner_.controller().decide(ego_p_, ego_k.speed_mps, measurements);
    drawing_.update(planner_.model(), planner_.controller(), ego_p_, ego_k.speed_mps, others_k);
    if (result_.plan_ms.empty()) {
      result_.startup_s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - in_.run_start).count();
    }
    result_.plan_ms.push_back(decision.plan_ms);
    result_.plan_cpu_ms.push_back(decision.plan_cpu_ms);
    result_.tree_resets += decision.tree_reset ? 1 : 0;
    result_.tree_empty_starts += decision.tree_empty_start ? 1 : 0;
    result_.tree_approximate_matches += decision.tree_approximate_match ? 1 : 0;
    result_.shield_interventions += decision.shield != model::ShieldRule::kNone ? 1 : 0;
    if (in_.options.on_step) {
      in_.options.on_step({t_k - t_start_, ego_p_, ego_k.speed_mps, decision.accel_mps2,
                           decision.plan_ms,
                           static_cast<int>(planner_.controller().belief().tracked_ids().size())});
    }
    // The rows describe the period with the belief and path it was decided with.
    const road::PathSet& paths = in_.area.paths;
    control(!decision.sumo_drives, ego_k.speed_mps);
    const bool step_crash = act(decision);
    if (decision.sumo_drives || sumo_checks_) {
      // What SUMO's driver applied, or our command under SUMO's checks became (m/s², mean over
      // the period): for the reward, the log and the belief's next prediction of the ego.
      const double elapsed_s = world_.time_s() - t_k;
      decision.accel_mps2 =
          ego_ && elapsed_s > 0.0 ? (ego_->speed_mps - ego_k.speed_mps) / elapsed_s : 0.0;
      planner_.controller().applied_accel(decision.accel_mps2);
    }

    model::State end_state;
    end_state.ego_p_m = ego_p_;
    end_state.ego_v_mps = ego_ ? ego_->speed_mps : v_cmd_;
    end_state.crashed = step_crash;
    const double reward = planner_.model().reward(end_state, decision.accel_mps2);
    result_.reward_sum += reward;
    write_step_rows(in_.trajectory, paths, planner_.controller().belief(), t_k, ego_k, others_k,
                    decision, reward);
    write_status(in_.out.path() / "status.json", "running", world_.time_s(),
                 static_cast<int>(result_.plan_ms.size()));
    in_.out.commit();  // the run has started: it replaces an earlier one only now
    if (!outcome_ && pending_interrupt()) {
      outcome_ = Outcome::kInterrupted;  // this step is done and written
    }
    if (!outcome_ && ego_) {
      choose_path();
      ego_p_ = planner_.progress().progress_m(world_, *ego_);
    }
  }

  // Takes the ego from SUMO's driver (from its current speed) or gives it back, as the policy
  // wants. Upstream of its path's start (ego_p_ < 0: after a handover farther out than the
  // path's run-in) nothing there is tracked, not even the ego's leader, so SUMO's safety checks
  // stay on (safe speed, right of way, red lights); on its path crossplan alone decides.
  void control(bool wanted, double speed_mps) {
    const bool checks = ego_p_ < 0.0;
    if (wanted && (!controlled_ || checks != sumo_checks_)) {
      sumo_checks_ = checks;
      set_modes();
      if (!controlled_) {
        v_cmd_ = speed_mps;
      }
    } else if (!wanted && controlled_) {
      world_.release_control(in_.ego);
    }
    controlled_ = wanted;
    result_.ego_controlled = controlled_;
  }

  // The ego's modes under our control: lane changes strategic before the area's entry, off
  // inside; SUMO's speed checks as sumo_checks_ says.
  void set_modes() {
    world_.take_control(
        in_.ego, entered_ ? sumo::World::LaneChanges::kNone : sumo::World::LaneChanges::kStrategic,
        sumo_checks_ ? sumo::World::SpeedChecks::kSumo : sumo::World::SpeedChecks::kNone);
  }

  // Applies the decision over one planning period (the acceleration through set_speed, or SUMO's
  // driver drives), checking every SUMO step; returns whether the ego crashed.
  bool act(const Decision& decision) {
    const double dt_sumo = world_.step_length_s();
    const int substeps = static_cast<int>(std::lround(in_.config.planner.dt_s / dt_sumo));
    CROSSPLAN_ASSERT(substeps >= 1, "planning period shorter than a SUMO step");
    bool crash = false;
    for (int i = 0; i < substeps && !outcome_; ++i) {
      if (decision.sumo_drives) {
        v_cmd_ = ego_->speed_mps;  // for the arrival test of follow_ego
      } else {
        // Under SUMO's checks the speed driven may be below the command: go on from it.
        const double from_mps = sumo_checks_ ? ego_->speed_mps : v_cmd_;
        v_cmd_ = std::max(0.0, from_mps + decision.accel_mps2 * dt_sumo);
        world_.set_speed(in_.ego, v_cmd_);
      }
      world_.step();
      crash = sumo_collision() || crash;
      if (!follow_ego(dt_sumo, crash)) {
        break;
      }
      crash = check_step(crash);
    }
    return crash;
  }

  bool sumo_collision() {
    bool hit = false;
    for (const auto& c : world_.collisions()) {
      if (c.collider == in_.ego || c.victim == in_.ego) {
        sumo_pairs_.emplace(c.collider, c.victim);
        hit = true;
      }
    }
    return hit;
  }

  // Reads the ego after a step; false (with the outcome set) when it is gone or teleported.
  bool follow_ego(double dt_sumo, bool crash) {
    const auto teleported = world_.teleported();
    const auto arrived = world_.arrived();
    ego_ = world_.vehicle(in_.ego);
    const bool ego_teleported =
        std::find(teleported.begin(), teleported.end(), in_.ego) != teleported.end();
    if (ego_ && !ego_teleported) {
      ego_p_ = planner_.progress().progress_m(world_, *ego_);
      return true;
    }
    const bool arrived_ok = !ego_teleported && !crash &&
                            std::find(arrived.begin(), arrived.end(), in_.ego) != arrived.end() &&
                            planner_.model().at_goal(ego_p_ + v_cmd_ * dt_sumo);
    outcome_ = crash ? Outcome::kCrash : (arrived_ok ? Outcome::kGoal : Outcome::kEgoLost);
    if (arrived_ok) {
      result_.goal_time_s = world_.time_s();
    }
    if (ego_teleported) {
      ego_.reset();
    }
    return false;
  }

  // Whether SUMO has the ego and `other` one behind the other on the same lanes with a bumper gap
  // >= 0. Their boxes may still overlap in a tight turn: SUMO bends a vehicle along its lanes (its
  // back on the lane), while a rigid box from the front along SUMO's angle swings its rear out (a
  // 7 m van turning at a grid junction "hit" the car standing behind it, 2.5 m back along the
  // lane). SUMO's own collision check, lane-based there, is the authority for such a pair.
  bool apart_on_lanes(const std::string& other) const {
    constexpr double kLookahead_m = 20.0;
    const auto ahead = [&](const std::string& follower, const std::string& leader) {
      const std::optional<sumo::LaneLeader> l = world_.lane_leader(follower, kLookahead_m);
      return l && l->id == leader && l->gap_m >= 0.0;
    };
    return ahead(other, in_.ego) || ahead(in_.ego, other);
  }

  // Our crash check, the safety metrics and the outcome after one SUMO step.
  bool check_step(bool crash) {
    const geometry::OrientedBox ego_box = box_of(*ego_);
    const std::vector<sumo::VehicleSnapshot> others = others_of(world_.vehicles(), in_.ego);
    std::vector<FoeSample> foes;
    foes.reserve(others.size());
    for (const auto& v : others) {
      FoeSample foe{v.id, box_of(v), world_.acceleration_mps2(v.id),
                    in_.area.lanes.count(v.lane_id) > 0, v.decel_mps2};
      if (geometry::overlaps(ego_box, foe.box)) {
        if (apart_on_lanes(v.id)) {
          ++result_.lane_box_overlaps;
        } else {
          result_.crashed = true;
          crash = true;
        }
      }
      foes.push_back(std::move(foe));
    }
    result_.safety.observe(ego_box, ego_->speed_mps, foes);
    if (ego_->speed_mps > kStandingMps ||
        something_ahead(planner_, in_.area, *ego_, ego_p_, others)) {
      last_moving_s_ = world_.time_s();
    }
    if (crash) {
      outcome_ = Outcome::kCrash;
    } else if (planner_.model().at_goal(ego_p_)) {
      outcome_ = Outcome::kGoal;
      result_.goal_time_s = world_.time_s();
    } else if (world_.time_s() - last_moving_s_ >= in_.config.stuck_s - 1e-9) {
      outcome_ = Outcome::kEgoStuck;
    } else if (world_.time_s() >= in_.end_time_s - 1e-9) {
      outcome_ = Outcome::kTimeout;
    }
    return crash;
  }

  static constexpr double kStandingMps = 0.1;

  sumo::World& world_;
  const ControlInputs& in_;
  EgoPlanner planner_;
  PlanDrawing drawing_;  // sumo-gui's live view (nothing without a GUI)
  core::Rng noise_rng_;
  ControlResult result_;
  std::optional<sumo::VehicleSnapshot> ego_;
  std::optional<Outcome> outcome_;
  std::set<std::pair<std::string, std::string>> sumo_pairs_;
  double v_cmd_ = 0.0;
  double ego_p_ = 0.0;
  double last_moving_s_ = 0.0;
  double t_start_ = 0.0;  // the handover
  bool entered_ = false;
  bool controlled_ = false;   // crossplan sets the ego's speed (World::take_control)
  bool sumo_checks_ = false;  // ... with SUMO's speed checks on (upstream of the ego's path)
};

}  // namespace

ControlResult run_control_phase(sumo::World& world, const ControlInputs& in) {
  return ControlLoop(world, in).run();
}

}  // namespace crossplan::sim
