#pragma once
// The intersection POMDP of DESIGN.md § The POMDP (paper § Dynamics Model, § Observation Model,
// § Reward Function) as a pomdp::Model for AbtSolver.
//
// Dynamics, one step of Δt: every vehicle moves as a point mass along its path,
// p += v Δt + ½ u Δt², v += u Δt; a vehicle whose speed would go negative stops where it reaches
// 0 (so it never rolls backwards). The ego's u is the action; another vehicle's u is
// max(a_max ρ_IDM, -emergency decel) + ω, ω ~ N(0, σ_ω²), plus process noise Q on p and v. All
// accelerations are computed from the state at the start of the step (simultaneous update).
// The lead of another vehicle i on path μ_i is the one with the smallest bumper gap among:
//   - vehicles ahead on μ_i itself;
//   - vehicles inside a kShare or kMerge zone of μ_i with their path, projected onto μ_i (share:
//     aligned at the zone start, merge: aligned at the zone end) and ahead of i; but when such a
//     merge lead's projected rear is behind i's front while i is still before the merge start,
//     it is beside i, not ahead on i's lane: i (never the ego: its leader keeps the projected
//     gap) waits at its stop line (the entry of the SUMO
//     junction the merge starts in; the merge start once past it or without lanes), a standing
//     lead there, as SUMO's drivers stop at their stop line for a link leader at a negative gap
//     (MSVehicle::adaptToJunctionLeader; ModelConfig::others_wait_beside_merge_lead). An entry
//     car waiting at a ring entry is thus not asked for -9 m/s² when a ring car passes the
//     merge point in front of it;
//   - vehicles whose box occupies a kCross zone that i has not entered yet (front bumper before
//     the zone start): a standing lead (v = 0) at the zone start. A vehicle whose path has
//     priority over μ_i in the zone occupies it already when its box is within
//     priority_margin_m before it (ModelConfig; 0 = occupancy only); the same holds at a kMerge
//     zone for a priority vehicle within that margin or in the zone but not ahead of i;
//   - gap acceptance (ModelConfig::others_yield_to_approaching): at a kCross or kMerge zone where
//     the other path has priority, a priority vehicle still farther out that would reach the zone
//     sooner than others_yield_gap_s after i has cleared it (both accelerating at
//     others_a_max_mps2 from their speeds up to their desired speeds), while i can still stop
//     before the zone at its comfortable |others_a_min_mps2|: a standing lead at the zone start
//     (waits_for_approaching; SUMO's drivers at a minor link, jmTimegapMinor).
// The ego takes part like any other vehicle, so others ignore the ego until its box is inside a
// zone they are about to enter (they do not yield to an approaching ego), except that where the
// ego has priority (e.g. it is on a roundabout's ring and they are entering) they also wait for
// an ego standing or creeping within priority_margin_m of the zone: without that, an ego that
// stopped just short of a merge waits for vehicles that in SUMO wait for it (a deadlock seen in
// closed loop). Right of way (priority_ignores_ego): a vehicle whose path has priority over the
// ego's in a kCross zone never yields to the ego there; it meets the ego only as a follower
// (same, shared or merged lane with the ego ahead). A vehicle past the end of its path becomes
// inactive. The others' IDM desired speed: others_v_des(path, p).
//
// Reward of a step (s, a) -> s': reward() = r_vel(v_des(p'_0), v'_0) + r_acc(a) + r_courtesy
// term (followers of the ego braking beyond their comfortable deceleration,
// OtherVehicle::decel_mps2 or |others_a_min|, by the deceleration they can apply down to a stop
// within a 0.1 s SUMO step, not more) + r_crash(s'). Crash (the ego's box overlaps an active
// other's, checked crash_checks_per_step times within the step) and goal (at_goal) are terminal.
//
// Observation: per active other z_i = [φ_μ(p), v ψ_μ(p), ψ_μ(p)] + N(0, R) from s'; with
// ModelConfig::sumo_bodies φ and ψ are those of its body (PathTable::body_pose: the chord from its
// back to its front on the path, as SUMO places a vehicle; the paper's centreline pose on
// straight lanes), and the boxes of the crash check are the same bodies. Its key:
// per vehicle the world-grid cell of the observed position (key_position_bin_m) and the bin of
// the observed speed |v| (key_speed_bin_mps). The grid is world-fixed rather than along each
// particle's path, so particles with different (hidden) paths that are at the same place give
// the same key (on roundabout rings such paths have different arc lengths for the same point).
//
// Leader safety (is_legal; ModelConfig::leader_safety): the ego's leader is the vehicle it
// follows (ego_leader: ahead on its path, or on a shared or merged lane, projected as in the lead
// search; not a vehicle it would yield to in a crossing). An action is legal only if, after one
// step with it, the ego can still stop behind the leader braking at the strongest braking of the
// action set while the leader brakes at its comfortable |others_a_min| from the start of the step
// (Gipps' / Krauss' safe-speed condition), keeping leader_min_gap_m: the tree never plans to
// accelerate into a leader it cannot stop behind, whatever it predicts the leader to do. The
// strongest braking action is always legal.
//
// Commitment (is_legal; ModelConfig::commit_to_crossings, off by default): the ego's crossing zones
// are the kCross zones of its path, each starting where the ego enters the SUMO junction the
// crossing lies in (road::junction_entry_m: the start of its internal lanes; SUMO's drivers wait
// for a vehicle whose front is on the junction), less commit_stop_margin_m, and ending where the
// lanes stop overlapping
// (commit_zones(): merged where they overlap or leave less than the ego's length between them, so
// that it cannot stand between them). After one step with an
// action the ego is committed to a zone it has not cleared (rear before the zone end) when it can
// no longer stop before it (front + v'² / (2 b) > zone start, b the strongest braking of the action
// set). An action that leaves the ego committed is legal only if v' >= min(commit_min_speed_mps, v
// + a_max Δt) (it drives on, at least as hard as it can towards that speed) and the ego's leader,
// braking at |others_a_min|, leaves room for the whole ego plus leader_min_gap_m beyond the zone
// (SUMO's drivers do not enter a junction they cannot leave). So the ego decides before the zone:
// go, or stop outside it. Leader safety comes first: when no action satisfies both rules (a leader
// stopped in front of an ego already inside), the leader-safe actions are legal. Gap acceptance
// (SUMO's drivers' rule at a minor link, jmTimegapMinor): an action after which the ego is newly
// committed to a zone (it could stop before it in s) is legal only if every active vehicle on a
// path with priority over the ego's there has either passed its interval of the crossing (rear past
// its end) or, at its current speed (floored at 0.1 m/s), reaches it no sooner than commit_gap_s
// after the ego, accelerating at the action set's strongest acceleration from its state after the
// action up to v_lim, has its rear past the zone. The same holds for a vehicle on a path with
// priority that merges into the ego's path (kMerge) where the merge begins inside the zone or less
// than the ego's length after it (a left turn into a major road crosses one direction and merges
// with the other): it counts from its merge start and has passed once its rear is past it.
//
// Gap acceptance at merges (ModelConfig::commit_to_merges, off by default): merge_zones() are the
// ego's kMerge conflicts with paths that have priority there and that no crossing zone of the
// ego overlaps, each from the junction entry (less commit_stop_margin_m) to the ego's merge start.
// An action after which the ego could no longer stop before such a zone (it could in s) is legal
// only if every active vehicle on a priority path there has passed the merge start (rear past
// it) or, at its current speed, when the ego's front reaches the merge (strongest acceleration of
// the action set, counted from one step after s), still has room before the ego's rear, less
// d_min_m, to slow to the ego's speed at |others_a_min_mps2| (merge_gap_accepted). While it cannot
// stop before such a zone and its front is not at the merge yet, an action is legal only if
// v' >= min(commit_min_speed_mps, v + a_max Δt): it goes on, as the gap assumed, not creep in.
//
// Leaf heuristic: lookahead_steps (3) more steps with the ego at lookahead_accel_mps2 (0: hold
// the current speed), summing the rewards undiscounted, stopping at a terminal state.

#include <algorithm>
#include <cstdint>
#include <vector>

#include "crossplan/core/rng.hpp"
#include "crossplan/geometry/oriented_box.hpp"
#include "crossplan/model/idm.hpp"
#include "crossplan/model/measurement.hpp"
#include "crossplan/model/model_config.hpp"
#include "crossplan/model/observation_model.hpp"
#include "crossplan/model/path_table.hpp"
#include "crossplan/model/state.hpp"
#include "crossplan/pomdp/model.hpp"
#include "crossplan/road/path_set.hpp"

namespace crossplan::model {

class IntersectionModel {
 public:
  using State = model::State;
  using Observation = model::Observation;
  using ObservationKey = model::ObservationKey;

  // Copies what it needs from `paths`. ego_path: index into paths.paths. Throws core::Error for
  // a bad config (validate), a bad ego_path, a path set without q for every path, or a path
  // whose speed limit is needed (ego v_lim, others' v_des) but is not > 0.
  IntersectionModel(const road::PathSet& paths, int ego_path, ModelConfig config);

  // --- pomdp::Model ---
  int num_actions() const { return static_cast<int>(config_.actions_mps2.size()); }
  pomdp::StepResult<State, Observation> step(const State& s, pomdp::Action a, core::Rng& rng) const;
  ObservationKey observation_key(const Observation& o) const;
  // Approximate observation matching (pomdp::SolverConfig::match_distance): the largest
  // difference, over the slots and their grid x cell, grid y cell and speed bin, in cells; 0 for
  // equal keys; +infinity if the slot counts differ or a vehicle is present in one key only.
  double key_distance(const ObservationKey& a, const ObservationKey& b) const;
  // The initial belief when the solver has no particles from a Belief: the point mass
  // initial_state() (default: ego at p = 0, v = 0, no others).
  State sample_initial_state(core::Rng& rng) const;
  // The 3-step lookahead (see above).
  double heuristic_value(const State& s, core::Rng& rng) const;
  // Leader safety and commitment (see above); every action is legal with
  // ModelConfig::leader_safety = 0, commit_to_crossings = 0 and commit_to_merges = 0.
  bool is_legal(const State& s, pomdp::Action a) const;

  // --- pieces, for the belief, tests and logging ---
  double action_accel_mps2(pomdp::Action a) const;
  // Dynamics only (no reward, no crash flag), with the ego at accel_mps2.
  State propagate(const State& s, double ego_accel_mps2, core::Rng& rng) const;
  // The same with the others unaware of the ego: it is nobody's leader and nobody yields to it
  // (the belief's alternative prediction, Belief § Reaction to the ego). With a copy of the same
  // rng, a vehicle the ego does not influence gets exactly propagate()'s next state.
  State propagate_unaware_of_ego(const State& s, double ego_accel_mps2, core::Rng& rng) const;

  struct Lead {
    double gap_m = kNoLead;  // bumper-to-bumper; kNoLead when there is none
    double v_mps = 0.0;
    int vehicle = kNone;  // index into State::others, kEgo, or kNone
    // true when the lead is a standing one at a zone the vehicle waits at (it yields), false when
    // it follows the lead vehicle on its own, shared or merged lane
    bool yielding = false;
    // true when the gap is to a point it stops at, not to a body it follows: a zone it yields at,
    // or its stop line beside a merging lead (ModelConfig::others_wait_beside_merge_lead)
    bool stop_point = false;
  };
  static constexpr int kEgo = -1;
  static constexpr int kNone = -2;
  Lead find_lead(const State& s, int other) const;
  // The vehicle the ego follows in s (see Leader safety); vehicle kNone when there is none.
  Lead ego_leader(const State& s) const;
  // The leader-safety condition for a leader gap_m ahead (bumper to bumper) at leader_v_mps, the
  // ego at ego_v_mps applying accel_mps2 for one step (see Leader safety).
  bool can_stop_behind(double gap_m, double leader_v_mps, double ego_v_mps,
                       double accel_mps2) const;
  // The same with the ego braking at ego_brake_mps2 (> 0) afterwards instead of the action set's
  // strongest braking (the safety shield: the ego's vType decel).
  bool can_stop_behind(double gap_m, double leader_v_mps, double ego_v_mps, double accel_mps2,
                       double ego_brake_mps2) const;
  // The ego's crossing zones as arc-length intervals on its path (see Commitment), sorted.
  struct Zone {
    double from_m = 0.0;
    double to_m = 0.0;
    // The paths with priority over the ego's in it, each with its own interval of the crossing
    // (a merging path: from = to = its merge start; add_merging_foes).
    struct Foe {
      int path = 0;
      double from_m = 0.0;
      double to_m = 0.0;
    };
    std::vector<Foe> foes;
  };
  const std::vector<Zone>& commit_zones() const { return commit_zones_; }
  // The ego's merge zones (see Commitment, gap acceptance at merges): per merge start of its path
  // where other paths with priority join it, from the junction entry (less commit_stop_margin_m)
  // to that merge start, with those paths as foes (from = to = their merge start); sorted.
  const std::vector<Zone>& merge_zones() const { return merge_zones_; }
  // The commitment condition for action a in s, the ego's leader in s being `lead` (see
  // Commitment): crossings with commit_to_crossings = 1, merges with commit_to_merges = 1.
  // Defined in commitment.cpp.
  bool commitment_allows(const State& s, pomdp::Action a, const Lead& lead) const;
  // a_max ρ_IDM for others[other] in s, floored at -emergency decel (no noise).
  double other_mean_accel_mps2(const State& s, int other) const;
  // An other vehicle's mean acceleration from its car-following acceleration accel_mps2
  // (following_accel) at (path, p, v) with its driver's speed factor: accel_mps2 floored at
  // -others_emergency_decel_mps2 and, with ModelConfig::others_speed_cap, no more than keeps it
  // at or below its desired speed (others_v_des with its speed factor) one step on.
  double others_accel(int path, double p_m, double v_mps, double speed_factor,
                      double accel_mps2) const;
  // The car-following acceleration of vehicle v at speed v_mps, desired speed v_des_mps, behind
  // `lead` (unfloored): a_max ρ_IDM (Table 1) or, with ModelConfig::others_follow_krauss, the
  // IDM's free-road term a_max (1 - (v / v_des)^δ) limited by SUMO's Krauss safe speed over the
  // step (krauss.hpp), braking at |others_a_min_mps2|: behind a lead vehicle at the gap less
  // others_min_gap_m after v's headway τ; before a point it waits at (a yielding lead) at the
  // gap less d_min_m without headway.
  double following_accel(double v_mps, double v_des_mps, const Lead& lead,
                         const OtherVehicle& v) const;

  bool crashed(const State& s) const;  // ego box overlaps an active other's box now
  // The goal, the one definition the model's episodes and the closed loop share: the ego's box
  // centre at arc length >= ego_goal_m() (ModelConfig::goal_at_area_exit says where that is).
  bool at_goal(double ego_p_m) const { return ego_p_m >= ego_goal_m_; }
  bool at_goal(const State& s) const { return at_goal(s.ego_p_m); }
  double ego_goal_m() const { return ego_goal_m_; }
  // v_des on the ego path at arc length p (curvature limit and v_lim). Upstream of the path
  // (p < 0) with ModelConfig::v_des_accel_mps2 > 0: v_lim, limited by the ramp at v_des_accel
  // down to v_des(0); without the ramp, v_des(0).
  double v_des(double ego_p_m) const;
  // The reward of a step that applied ego acceleration accel_mps2 and ended in `next`:
  // r_vel(v_des(p'), v') + r_acc(a) - r_courtesy next.courtesy_excess2 - R_crash if
  // next.crashed. The one definition used by step(),
  // the leaf lookahead and the closed loop's per-period reward.
  double reward(const State& next, double accel_mps2) const;
  double velocity_reward(const State& s) const;
  double acceleration_reward(double accel_mps2) const;
  double crash_reward(const State& s) const;  // -R_crash if crashed(s), else 0

  geometry::OrientedBox ego_box(const State& s) const;
  geometry::OrientedBox other_box(const OtherVehicle& v) const;

  // The observation model is observation_model.hpp; these apply it to the model's vehicles.
  // Noise-free kinematics of one vehicle at its body_pose (the mean of z_i).
  Kinematics kinematics(const OtherVehicle& v) const;
  // The same as a VehicleObservation (default, not present, if v is inactive).
  VehicleObservation expected_observation(const OtherVehicle& v) const;
  Observation observe(const State& s, core::Rng& rng) const;  // z with noise N(0, R)
  // Squared Mahalanobis distance of a measurement from a vehicle's expected observation, over
  // the components of R with non-zero variance; log Z(z | s) = -½ of it + a constant.
  double mahalanobis2(const VehicleMeasurement& z, const OtherVehicle& v) const;

  // P(i, μ) for a measurement, one entry per path (intention.hpp); D and α from each path's
  // closest point to the measured position and the measured heading, over the paths that pass
  // the association gates (association.hpp: distance, heading, lane); the others get 0. All
  // zeros when no path passes. Defined in association.cpp.
  std::vector<double> intention_distribution(const VehicleMeasurement& z) const {
    return associate(z).intention;
  }
  // The same, with the arc length of the measured position's projection onto every path.
  struct Association {
    std::vector<double> intention;  // P(i, μ), per path
    // The centre's arc length per path, in [0, the path's length]: the measured centre's
    // projection; with ModelConfig::sumo_bodies half the length behind the measured front's
    // projection (PathTable::body_pose).
    std::vector<double> p_m;
    // Per path, how far the measured front (the centre without sumo_bodies) is from the path's
    // centreline: the lateral offset beside the path.
    std::vector<double> distance_m;
  };
  Association associate(const VehicleMeasurement& z) const;

  // Relevance of another vehicle to the ego (relevance.cpp; Belief § Which vehicles). For a
  // vehicle whose box centre is at arc length p_m on `path`, half_length_m, moving at v_mps, with
  // the ego's centre at ego_p_m:
  //   - gap_m: the bumper gap from the ego's front to its rear when it is ahead of the ego on lanes
  //     the ego will drive (the ego's own path, or a kShare / kMerge zone it has not left where
  //     its projection is ahead); kNoLead otherwise;
  //   - time_s: when it is not ahead there, the time until it reaches a kCross zone (or, while the
  //     ego has not entered it, a kMerge zone) with the ego's path that neither it nor the ego has
  //     left (0 inside one, and 0 alongside the ego in a kMerge zone; speed floored at 1 m/s);
  //     for a vehicle ahead, the time the ego (at ego_v_mps, floored at 1 m/s) needs to close
  //     the gap; +inf when there is no such zone (it drives away, or queues behind the ego on
  //     its lanes). A kMerge zone whose lanes the vehicle has left (its rear past the zone's end;
  //     on a ring a path can share lanes with the ego's twice) counts for nothing.
  struct Relevance {
    double time_s = kNoLead;
    double gap_m = kNoLead;
  };
  Relevance relevance(int path, double p_m, double half_length_m, double v_mps, double ego_p_m,
                      double ego_v_mps) const;

  // Right of way as a rule-based driver reads it (yielding.cpp; the gap-acceptance baseline,
  // sim/policy_gap.cpp). A yield zone is a kCross or kMerge zone between the ego's path and
  // another whose path has priority over the ego's there (road::Conflict::priority).
  // ego_yield_line_m: arc length on the ego path where its first yield zone begins (the ego's
  // front stops before it); +inf when the ego never yields.
  double ego_yield_line_m() const;
  // For a vehicle at arc length p_m (box centre) on `path`, half_length_m, moving at v_mps: the
  // time (s) until its front reaches the nearest yield zone of the ego's that it has not cleared,
  // at its current speed floored at 1 m/s (as relevance()); 0 while its box is in a kCross yield
  // zone; +inf when there is none (no priority over the ego, zones cleared, or in a kMerge zone
  // already: it is ahead of the merging ego then, a leader, not a gap).
  double priority_arrival_s(int path, double p_m, double half_length_m, double v_mps) const;

  // The paths a vehicle at arc length p_m on `path` cannot be told apart from yet: `path` itself
  // and every path it shares its lanes with at p_m (kShare zones, which start at the paths'
  // beginnings), each with the arc length of the same point on it. Writes at most `capacity`
  // entries (path itself first) and returns how many. Allocation-free.
  int indistinguishable_paths(int path, double p_m, int* paths, double* p_on_m, int capacity) const;

  // Desired speed of the IDM for a vehicle at arc length p_m on this path whose driver has
  // speed factor `speed_factor` (m/s; the profile of ModelConfig::others_v_des_per_lane, sampled
  // on the path's table grid, p clamped to the path): the factor scales the lanes' limits (and
  // the ramps down to them) but not the stop envelope before a minor link
  // (ModelConfig::others_minor_link_approach), as in SUMO, where a driver's speedFactor scales
  // the lanes' limits and its stop speed before a link does not depend on it.
  double others_v_des(int path, double p_m, double speed_factor) const {
    const VdesSpan& span = others_v_des_[static_cast<std::size_t>(path)];
    const double s = p_m * span.inv_step;
    const std::uint32_t i =
        s <= 0.0
            ? 0u
            : (s >= static_cast<double>(span.last) ? span.last : static_cast<std::uint32_t>(s));
    const VdesSample& v = others_v_des_samples_[span.begin + i];
    return std::min(speed_factor * v.lanes_mps, v.stop_mps);
  }
  // The same for a driver at the limits (speed factor 1).
  double others_v_des(int path, double p_m) const { return others_v_des(path, p_m, 1.0); }

  // The pose of the box of a vehicle of length_m with its centre at p_m on `path`: with
  // ModelConfig::sumo_bodies PathTable::body_pose (SUMO's chord), else the centreline pose.
  PathPose body_pose(int path, double p_m, double length_m) const {
    const PathTable& t = tables_[static_cast<std::size_t>(path)];
    return config_.sumo_bodies == 1 ? t.body_pose(p_m, length_m) : t.pose(p_m);
  }

  const road::PathSet& path_set() const { return paths_; }
  int ego_path() const { return ego_path_; }
  int num_paths() const { return static_cast<int>(paths_.paths.size()); }
  const ModelConfig& config() const { return config_; }
  const PathTable& table(int path) const { return tables_[static_cast<std::size_t>(path)]; }

  const State& initial_state() const { return initial_state_; }
  void set_initial_state(const State& s) { initial_state_ = s; }

 private:
  // A conflict seen from one path ("own") towards another, intervals oriented accordingly.
  struct Relation {
    road::ConflictKind kind = road::ConflictKind::kCross;
    double own_from_m = 0.0;
    double own_to_m = 0.0;
    double other_from_m = 0.0;
    double other_to_m = 0.0;
    // How far before other_from_m a vehicle on the other path already counts as occupying the
    // zone for this one: priority_margin_m when the other path has priority here, else 0.
    double other_margin_m = 0.0;
    // From where the ego on the other path counts as on a kMerge for this path's vehicles: its
    // junction entry before other_from_m with others_follow_ego_on_junction, else other_from_m.
    double ego_lead_from_m = 0.0;
    bool own_priority = false;    // the own path has priority over the other here
    bool other_priority = false;  // the other path has priority over the own here
    // The own path's stop line before the zone: the entry of the SUMO junction own_from_m lies
    // in (road::junction_entry_m; own_from_m without lanes or on a normal lane).
    double own_stop_m = 0.0;
    // Where a vehicle on the own path waits for one it yields to here: the start of the internal
    // lane own_from_m lies in (road::link_stop_m: the stop line, or an internal junction) with
    // others_wait_at_stop_line, else own_from_m.
    double own_wait_m = 0.0;
  };
  struct Span {
    std::uint32_t begin = 0;
    std::uint32_t end = 0;
  };
  // A vehicle as the lead search sees it.
  struct Body {
    double p_m;
    double v_mps;
    double half_length_m;
    int path;
    double speed_factor;  // OtherVehicle::speed_factor (1 for the ego)
  };

  // propagate() and propagate_unaware_of_ego(): ego_seen false = the ego takes no part.
  State propagate(const State& s, double ego_accel_mps2, core::Rng& rng, bool ego_seen) const;
  // following_only: only vehicles ahead on the own, shared or merged lanes (no yielding leads).
  // sees_ego false: in a merge or crossing where self has priority over the ego, the ego does not
  // count (OtherVehicle::unaware_of_ego); it still does ahead on self's own or shared lanes, and
  // where the ego has priority.
  Lead find_lead(const Body* bodies, int count, int self, bool following_only = false,
                 bool sees_ego = true) const;
  // Gap acceptance of `me` towards `o`, approaching the zone of r (own = me's path) with priority
  // and not yet within its margin (ModelConfig::others_yield_to_approaching): true when me, before
  // the zone and able to stop before it comfortably, would not clear it others_yield_gap_s before
  // o reaches it.
  bool waits_for_approaching(const Body& me, const Body& o, const Relation& r) const;
  void integrate(double& p_m, double& v_mps, double accel_mps2) const;
  bool crashed_at(const State& s, double fraction, const State& next) const;
  bool boxes_overlap(const PathPose& a, double a_len, double a_wid, const PathPose& b, double b_len,
                     double b_wid) const;
  const Relation* relations_begin(int own, int other) const;
  const Relation* relations_end(int own, int other) const;

  road::PathSet paths_;
  int ego_path_ = 0;
  ModelConfig config_;
  // The others' IDM (Table 1), and vehicle v's: idm_ with v's own time headway, if it has one.
  IdmParameters idm_of(const OtherVehicle& v) const {
    IdmParameters idm = idm_;
    if (v.tau_s > 0.0f) {
      idm.tau_s = static_cast<double>(v.tau_s);
    }
    return idm;
  }
  IdmParameters idm_;
  double idm_inv_two_sqrt_ab_ = 0.0;
  std::vector<PathTable> tables_;
  bool speed_cap_ = false;         // ModelConfig::others_speed_cap in effect
  int cap_substeps_ = 1;           // SUMO steps per step over which others_accel's cap is followed
  std::vector<double> ego_v_des_;  // on tables_[ego_path_]'s grid
  struct VdesSpan {
    std::uint32_t begin;  // into others_v_des_samples_
    std::uint32_t last;   // index of the path's last sample
    double inv_step;      // 1 / the table step
  };
  struct VdesSample {
    double lanes_mps;  // the lanes' limits with the ramps down to them (times the speed factor)
    double stop_mps;   // the stop envelope before minor links (infinite where none holds)
  };
  std::vector<VdesSpan> others_v_des_;            // per path
  std::vector<VdesSample> others_v_des_samples_;  // every path's profile, concatenated
  std::vector<Relation> relations_;               // grouped by (own, other)
  std::vector<Span> relation_spans_;              // [own * num_paths + other]
  struct SharePartner {
    int path;
    double own_from_m;
    double own_to_m;
    double other_from_m;
  };
  std::vector<std::vector<SharePartner>> share_partners_;  // per path
  double ego_goal_m_ = 0.0;
  double ego_half_diagonal_m_ = 0.0;
  int strongest_brake_action_ = 0;     // the action with the lowest acceleration
  double strongest_accel_mps2_ = 0.0;  // the highest acceleration of the action set
  std::vector<Zone> commit_zones_;
  std::vector<Zone> merge_zones_;
  bool leader_allows(const State& s, pomdp::Action a, const Lead& lead) const;
  static std::vector<Zone> crossing_zones(const road::PathSet& paths, int ego_path,
                                          double ego_length_m, double stop_margin_m);
  // Adds to `zones` the priority paths of the ego's kMerge conflicts that begin inside a zone or
  // less than the ego's length after it (see Commitment).
  static void add_merging_foes(const road::PathSet& paths, int ego_path, double ego_length_m,
                               std::vector<Zone>& zones);
  static std::vector<Zone> yielding_merge_zones(const road::PathSet& paths, int ego_path,
                                                double stop_margin_m);
  bool gap_accepted(const State& s, const Zone& zone, double ego_p_m, double ego_v_mps) const;
  bool crossings_allow(const State& s, pomdp::Action a, const Lead& lead) const;
  bool merges_allow(const State& s, pomdp::Action a) const;
  bool merge_gap_accepted(const State& s, const Zone& zone, double ego_p_m, double ego_v_mps) const;
  double ego_v_lim_mps_ = 0.0;
  double grid_x0_m_ = 0.0;
  double grid_y0_m_ = 0.0;
  double inv_position_bin_ = 1.0;
  double inv_speed_bin_ = 1.0;
  MeasurementNoise noise_;  // R's standard deviations (observation_model.hpp)
  State initial_state_;
};

static_assert(pomdp::Model<IntersectionModel>);
static_assert(pomdp::HasHeuristic<IntersectionModel>);

}  // namespace crossplan::model
