#pragma once
// Parameters of the intersection POMDP (DESIGN.md § The POMDP; paper Table 1 for the defaults).
// The solver-side knobs (c = 20000, N = 5, n_ep = 3000, n_par = 300, γ = 1) live in
// pomdp::SolverConfig. Plain data; text I/O and validation beside it (keys without "model.").

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "crossplan/core/setting_bounds.hpp"

namespace crossplan::model {

struct ModelConfig {
  // The ego's action set A (m/s²); action id k is actions_mps2[k].
  std::vector<double> actions_mps2 = {-2.0, -1.0, 0.0, 1.0};
  double dt_s = 0.5;  // planning period Δt (s); the closed loop sets it

  // Process noise Q = diag(q_position, q_speed) on the others' p and v (variances, m², m²/s²).
  double q_position_m2 = 0.0;
  double q_speed_m2ps2 = 0.0;
  // Observation noise R = diag(r_position, r_velocity, r_heading): variances of each component
  // of the world position (m²), world velocity (m²/s²) and unit heading vector. A variance of 0
  // (the default for heading) means "noise-free": simulated observations copy the value, and the
  // component is left out of the likelihood (a density with zero variance has no finite value).
  double r_position_m2 = 1e-2;
  double r_velocity_m2ps2 = 1e-2;
  double r_heading = 0.0;

  // IDM of the other vehicles: u = a_max ρ_IDM + ω, ω ~ N(0, σ_ω²).
  double sigma_omega_mps2 = 1.0;
  double tau_s = 2.0;  // time headway τ
  // 1 = each vehicle's IDM uses its driver's own time headway, SUMO's vType tau read through the
  // World (VehicleMeasurement::tau_s; 1 s for SUMO's default drivers), where known; tau_s for
  // the rest (default, with SUMO's speed rules below: README § The intersection POMDP). 0 =
  // tau_s for every vehicle (Table 1's rule; a SUMO driver following at 1 s was predicted to brake
  // at about 4.7 m/s² at every step, so its paths' weights were decided by noise).
  int others_tau_from_sumo = 1;
  double delta = 4.0;               // acceleration exponent δ
  double d_min_m = 1.0;             // minimum gap d_min (bumper to bumper)
  double others_a_max_mps2 = 2.6;   // a_max (SUMO's default passenger accel)
  double others_a_min_mps2 = -4.5;  // a_min (< 0; SUMO's default passenger decel)
  // The deterministic IDM term a_max ρ is floored at -others_emergency_decel_mps2 (SUMO's
  // default emergency deceleration): ρ is unbounded below when a gap closes.
  double others_emergency_decel_mps2 = 9.0;
  // In a kCross or kMerge zone, a vehicle whose path has priority counts as occupying the zone
  // for the yielding path's vehicles from this distance before it (m; 0 = only once inside, the
  // DESIGN's pure occupancy rule). See intersection_model.hpp.
  double priority_margin_m = 3.0;
  // 1 = such a priority vehicle also occupies the zone once its front is on the SUMO junction the
  // zone lies in (past road::junction_entry_m of its path, when that is earlier than the margin):
  // SUMO's drivers wait for a foe already on the junction, whatever the priority; 0 = only the
  // margin. Default 0: on the generated junctions (commitment off) it gave 16/20 goals where the
  // last recorded main had 17/20 (roundabout4 net 1 seed 1 ended ego_stuck in a ring gridlock of
  // SUMO's drivers), not compared on one binary yet.
  int priority_occupies_junction = 0;
  // 1 = at a kMerge where the ego must yield, the vehicles with priority treat the ego as ahead of
  // them (their leader, when its projection is ahead) from where its front enters the SUMO
  // junction the merge lies in
  // (road::junction_entry_m of its path), not only once it is inside the merge zone: SUMO's drivers
  // follow a foe on a merging internal lane as a link leader, so a priority ring car brakes as soon
  // as an entering car's front is on the junction, metres before the lanes overlap
  // (roundabout_random at Δt 0.25 s, seed 2: a ring car braked at 9 m/s² for the ego creeping
  // 0.3 m onto the junction, which the model had predicted to cost nothing). Only towards the ego:
  // the others' positions are estimates, and a car standing at its stop line would become the
  // leader of everyone behind its projection through a particle's noise; and only for priority
  // vehicles: one that must yield to the ego keeps waiting at the zone for it (it would otherwise
  // "follow" the projection of a ring ego still metres before the merge, into the merge ahead of
  // it). 0 = only inside the merge zone (the earlier rule). This is SUMO 1.15's rule for a foe
  // whose front is on the junction: MSLink::getLeaderInfo ignores a foe on a merging internal lane
  // that is not in the way only when it "will not pass", and MSVehicle::planMoveInternal always
  // requests the exit link of the internal lane a vehicle's front is on (setRequest ... ||
  // leavingCurrentIntersection), so willPass is true for it, standing or not (spillback aside).
  // Generated fourway net 2 seed 2 (SUMO fcd at 0.1 s): the major-road car braked at its decel
  // 4.5-4.77 m/s² from 0.1 s after the ego's front entered the junction 19 m ahead of it.
  int others_follow_ego_on_junction = 1;
  // A vehicle (not the ego: its own leader keeps the projected gap) before a kMerge
  // zone whose lead in the zone has its rear, projected onto the vehicle's path, behind the
  // vehicle's front (it is beside it: its front only has passed the merge point) waits at its
  // stop line (the merge start once past it), as SUMO's drivers stop
  // at their stop line for a link leader at a negative gap (MSVehicle::adaptToJunctionLeader).
  // roundabout_random seed 1 at Δt 0.25 s: an entry car rolling to its yield point was predicted to
  // brake at -9 m/s² behind the ring ego's projection the moment the ego's front passed the merge
  // start, ~2000 of courtesy cost for driving on, and the ego stood before the entry for 70 s. 0 =
  // follow the projection at any gap (the earlier rule).
  int others_wait_beside_merge_lead = 1;
  // Gap acceptance of the others towards an approaching priority vehicle (issue 8 item 8): 1 = a
  // vehicle before a kCross or kMerge zone where the other path has priority, and able to stop
  // before it at its comfortable |others_a_min_mps2|, also waits at the zone start for a priority
  // vehicle not yet within priority_margin_m of it that would reach the zone (accelerating at
  // others_a_max_mps2 from its speed up to its desired speed) sooner than others_yield_gap_s after
  // the waiting vehicle has cleared it (rear past the crossing's end, or past a merge's start),
  // as SUMO's drivers at a minor link do (jmTimegapMinor); the ego counts like any priority
  // vehicle (default, with SUMO's speed rules and headways below). 0 = the old rule, only the
  // zone occupancy and priority_margin_m: the model lets an entering car (or Bologna's bus at its
  // yield line) drive off in front of a priority ego standing 3.2 m before the merge, where
  // SUMO's car waits for it, so the ego crawls (XXI_Aprile_12_169: 4 timeouts in 10 runs).
  // Where the others wait for a vehicle they yield to (a priority vehicle in or near a kCross or
  // kMerge zone, or one they let pass first): 1 = at their link's stop point, the start of the
  // internal lane the zone begins in (road::link_stop_m: the junction's stop line, or the
  // internal junction of a major-road left turn), while their front is not past it, as SUMO's
  // drivers wait at a closed link; 0 = at the zone start (the earlier rule). Generated fourway
  // net 2 seed 2 with model.r_courtesy=300: S_to_W.0 stood at its stop line for the whole run
  // (SUMO: waiting for the major flows), while the model had it roll 9 m into the junction to its
  // zone start for the ego's merge and then follow the passing ego at -9 m/s² (20 (m/s²)² of
  // courtesy per particle), so the ego crept at its stop line at 0.5 m/s for 5 s.
  int others_wait_at_stop_line = 0;
  int others_yield_to_approaching = 1;
  double others_yield_gap_s = 1.0;
  // Right of way towards the ego: 1 = a vehicle whose path has priority over the ego's in a
  // kCross zone does not yield to the ego there (it reacts to the ego only as a follower, once
  // the ego is ahead of it on its lane or merged lane); 0 = the old rule, every vehicle waits for
  // an ego that occupies a crossing zone ahead of it (which made cutting in the best plan).
  int priority_ignores_ego = 1;
  // Courtesy: a vehicle following the ego (its IDM lead is the ego, not a zone it waits at) whose
  // predicted deceleration exceeds its comfortable |others_a_min_mps2| costs r_courtesy per
  // (m/s²)² of the excess per step (0 = off, the paper's reward).
  double r_courtesy = 100.0;
  // The courtesy cost counts from this much below the comfortable deceleration below (m/s²,
  // clamped at 0): SUMO's vType decel is its drivers' normal maximum, braking beyond it is
  // SUMO's emergency braking, and the model's follower brakes a little softer than SUMO's Krauss
  // (generated roundabout3 net 1 seed 1: predicted 3.0-4.1 m/s², SUMO's car 4.59), so a brake
  // predicted just below decel costs nothing. 0 = from the comfortable deceleration itself (the
  // default). Opt-in: 1-2 left the generated runs' emergency brakes, 3 lost 7 of 100 goals
  // (docs/results.md § 5j).
  double courtesy_margin_mps2 = 0.0;
  // 1 = a vehicle's comfortable deceleration in the courtesy cost is its driver's own, SUMO's
  // vType decel read through the World (VehicleMeasurement::decel_mps2; braking harder is SUMO's
  // emergency braking, foe_emergency_brakes), where known; |others_a_min_mps2| for the rest.
  // roundabout_random (its cars' decel 2.5 m/s²) at Δt 1 s, seed 1: the ego entered ahead of a
  // ring car that the model had braking at 2.5-4.5 m/s² for it, within the 4.5 it took for
  // comfort, and SUMO's car braked at 2.7 m/s², beyond its decel. 0 = |others_a_min_mps2| for all.
  int others_decel_from_sumo = 1;
  // Leader safety (intersection_model.hpp § Leader safety): 1 = an action is legal only if the
  // ego can still stop behind its leader after it (at its strongest braking action, the leader
  // braking at |others_a_min_mps2|, leader_min_gap_m kept); 0 = every action is legal (the
  // paper's action set: the ego rear-ended leaders the model predicted to drive on).
  int leader_safety = 1;
  // The bumper gap the ego keeps to its leader when both stand (m; SUMO's minGap is 2.5). More
  // than d_min_m: the belief's estimate of a standing car can run up to ~1.4 m ahead of it
  // before the filter rebuilds it (its particles only move forward).
  double leader_min_gap_m = 2.0;
  // Commitment at crossings (intersection_model.hpp § Commitment; issue 8 item 8): 1 = an
  // action is legal only if, after it, the ego can still stop before every crossing zone of its
  // path it has not cleared, or, where it cannot, it drives on at commit_min_speed_mps or more
  // (or accelerates as hard as it can towards it) and its leader leaves room beyond the zone:
  // the ego never stops, nor creeps, inside a crossing; 0 = the paper's action set (the ego
  // crept into the junction at 1-2 m/s and stood there while priority cars came). Default 0 for
  // now: the zone starts where the lanes overlap, inside SUMO's junction, so on a generated
  // four-way junction the ego stood with its front on the internal lane and SUMO's priority
  // drivers waited for it (a standoff); the zone must start at the junction entry first.
  int commit_to_crossings = 0;
  double commit_min_speed_mps = 2.0;
  // The crossing zones begin this far before the junction entry (m), so the ego that stops before
  // one keeps its front that far from SUMO's stop line: standing right at it (0.3 mm before), the
  // ego made SUMO's priority drivers stop too, and all waited (generated four-way net 1 seed 1).
  double commit_stop_margin_m = 1.0;
  // Gap acceptance before committing (intersection_model.hpp § Commitment): a priority vehicle
  // must reach the crossing at least this long after the ego has cleared it (s; SUMO's
  // jmTimegapMinor default 1 s).
  double commit_gap_s = 1.0;
  // Gap acceptance at merges where the ego yields and its path crosses nothing before them in
  // that junction (intersection_model.hpp § Commitment; a roundabout entry, a right turn into a
  // major road): 1 = an action after which the ego could no longer stop before the junction of
  // such a merge (less commit_stop_margin_m) is legal only if every vehicle on a path with
  // priority there has passed the merge or, at its speed, leaves room behind the ego when the
  // ego's front reaches the merge (accelerating at the action set's strongest) to slow to the
  // ego's speed at its comfortable |others_a_min_mps2|, with d_min_m to spare
  // (merge_gap_accepted). The root action must be legal in every particle, so a priority vehicle
  // that may still come (P(stays on the ring) = 2/3) is not cut off. 0 = no such rule: the ego
  // entered ahead of ring cars, which braked at 9 m/s² (the courtesy cost of one emergency brake,
  // about 2000, was less than waiting, and the tree valued braking poorly). Committed, it must go
  // on (commit_min_speed_mps), not creep in. Default 0 for now (README § The intersection POMDP):
  // with tie_path_odds = 1, 100 generated runs had fewer crashes (1 vs 2) and foe emergency
  // brakes (3 vs 5 runs) and more goals (99 vs 97), but 7 runs over twice SUMO's driver's time.
  int commit_to_merges = 0;
  // IDM desired speed of the others; 0 = from the path set (see others_v_des_per_lane).
  double others_desired_speed_mps = 0.0;
  // 1 = the speed limit of the lane at the vehicle's position (RoadPath::lane_speed_mps), lowered
  // before a slower lane so that reaching its limit at its start takes at most the IDM's
  // comfortable deceleration |others_a_min_mps2| (SUMO's drivers brake for the next lane's limit
  // with their decel); 0 = one constant per path, its lowest lane limit in the area (the old
  // rule: a car at 13.9 m/s on an approach was predicted to brake at -9 m/s²).
  int others_v_des_per_lane = 1;
  // SUMO's speed rules for the others (README § The intersection POMDP; issue 8, random towns).
  // All three are on by default together with others_tau_from_sumo and
  // others_yield_to_approaching: alone they were worse on the generated junctions; the five
  // together give fewer crashes and foe emergency brakes on the generated junctions, the towns
  // and Bologna (docs/results.md § 5c). 0 / 0.0 restores each old rule.
  // Drivers' speed factors (OtherVehicle::speed_factor): sd > 0 = each particle of a newly
  // tracked vehicle draws one from N(1, sd²), clamped to [1 - 2 sd, 1 + 2 sd] (SUMO's default
  // passenger speedDev is 0.1), and the filter keeps those its motion fits, as it does its path;
  // 0 = every driver's desired speed is the lanes' limit (a SUMO car cruising at 9 m/s on a
  // 10 m/s road is predicted to accelerate at 0.9 m/s² at every step, 0.45 m/s per step against
  // a velocity noise of 0.1 m/s).
  double others_speed_factor_sd = 0.1;
  // Keeps the speed factors of a vehicle's particles apart (Belief::resample_slot): each further
  // copy of a particle that resampling duplicates gets its factor moved by N(0, sd²) (clamped to
  // the prior's ±2 others_speed_factor_sd), as a regularised particle filter does for a constant
  // parameter. 0 = plain copies: resampling, repeated every step or two, makes every particle of a
  // vehicle descend from one within a few seconds, so its factor is fixed from then on whatever
  // the vehicle does (generated tee net 1 seed 102: 1.19 for a driver holding 0.97 of its turn's
  // limit, predicted to accelerate through the turn and clear the ego's lane early), and paths the
  // vehicle cannot be told apart on are weighted by which ancestor their particles kept
  // (roundabout4 net 5 seed 103: P = 1 on the wrong exit on the approach). Default 0.05 with
  // Krauss following and SUMO's bodies (docs/results.md § 5i).
  double others_speed_factor_jitter_sd = 0.05;
  // 1 = with others_v_des_per_lane, that profile (times the speed factor) holds from where the
  // vehicle's front reaches a limit and is a cap: a vehicle above it brakes to it (down to
  // -others_emergency_decel_mps2), as SUMO's drivers brake for a slower lane or a minor link
  // ahead with their decel; 0 = the profile at the centre, as the IDM's desired speed only,
  // which lags: to brake at 4.5 m/s² the IDM needs v = 1.29 v_des.
  int others_speed_cap = 1;
  // 1 = with others_v_des_per_lane, a vehicle approaching a link that must yield
  // (road::RoadPath::minor_links) goes no faster than lets it stop at the link with
  // |others_a_min_mps2| until it is within the link's visibility distance (SUMO's drivers on a
  // minor link: 4.5 m, so they pass that point at <= 6.4 m/s, then speed up if no foe comes);
  // 0 = only the lane speeds: a car slowing for its minor link was best fitted by the path that
  // slows there for its own lane, the U-turn (3.65 m/s), and got P = 1 on it (town-228). The
  // envelope is the same for every driver (SUMO's stop speed does not depend on speedFactor).
  int others_minor_link_approach = 1;
  // Car following of the others (IntersectionModel::following_accel): 1 = SUMO's Krauss rule, as
  // SUMO's drivers follow: the IDM's free-road term, but behind a lead vehicle no faster than the
  // safe speed from which the driver, after its headway τ, can stop behind it braking as hard as
  // itself (|others_a_min_mps2|), others_min_gap_m (SUMO's minGap) short of it, and before a
  // point it waits at no faster than lets it stop d_min_m before it; 0 = the IDM's interaction
  // term (Table 1). With τ = 1 s the IDM brakes at 1-1.9 m/s² 13-22 m behind a lead where SUMO's
  // driver holds its speed, so the filter, which weights a vehicle's paths by how well they
  // predict its speed (σ_v = 0.1 m/s), favours the path on which it has no lead (generated
  // roundabout5 net 5 seed 1: a ring car 20 m behind another got P = 0.97 on the exit before the
  // ego's entry, and hit the ego). Default 1 together with sumo_bodies = 1 and
  // others_speed_factor_jitter_sd = 0.05 (docs/results.md § 5i: fewer crashes on every set than
  // the IDM; alone, Krauss following had 2 town crashes against 1 and a ring standoff at Δt 0.25 s,
  // since fixed by Lead::stop_point and the jitter).
  int others_follow_krauss = 1;
  double others_min_gap_m = 2.5;
  // 1 = the cap (others_speed_cap) as SUMO's drivers follow it: a driver's speed factor scales
  // the lanes' limits but not the stop envelope before a minor link (SUMO's stop speed does not
  // depend on speedFactor), and the cap is followed over SUMO's 0.1 s steps within the step, so
  // a car reaching the visibility point within the step brakes up to it (town-116: scaled, the
  // particles of fast drivers braked 4.5 m late; read one whole step on, every path but the slow
  // U-turn predicted no braking in that step); 0 = the profile times the factor, read one step
  // on. Default 0 for now (docs/results.md § 5e: the towns unchanged, the generated junctions
  // worse).
  int others_cap_as_sumo = 0;

  // Reward weights and the curvature speed limit (paper § Reward Function).
  double r_acc = 1.0;
  double r_vel = 100.0;
  double r_crash = 10000.0;
  double a_lat_max_mps2 = 0.5;
  // v_des(p) = min(sqrt(a_lat_max / |κ̄|), v_lim) with κ̄ the mean |κ| over this window centred
  // on p (m; the spline through a SUMO lane shape has curvature ripples at its vertices), ...
  double curvature_window_m = 4.0;
  // ... then limited so that following it needs at most this acceleration or deceleration
  // (m/s²; 0 = off, v_des pointwise as in the paper). Without it v_des jumps to v_lim at every
  // inflection of an S-bend (κ = 0), and the linear r_vel penalty there makes stopping in front
  // of the jump look better than driving into it.
  double v_des_accel_mps2 = 1.0;
  // v_lim of the ego; 0 = the ego path's speed limit from the path set.
  double speed_limit_mps = 0.0;
  // The goal (terminal, in the model and for the closed loop alike): 1 = the ego's whole box is
  // past the area's last junction (RoadPath::area_exit_m), or its front at the end of its path
  // if that comes first; 0 = the paper's rule, the front at the end of the path. With the paper's
  // goal 25-30 m of run-out lie beyond the area, past what the tree sees from the last curve, so
  // nothing there rewards driving on (the ego stopped on a roundabout ring at Δt = 1 s).
  int goal_at_area_exit = 1;

  // 1 = vehicle bodies as SUMO places them (PathTable::body_pose: the box on the chord from the
  // back to the front on the path) for the crash check, the expected observation and the heading
  // gate, and vehicles placed half a length behind their front's projection (measurements, and
  // the ego in the closed loop); 0 = the paper's box centred on the centreline, tangent to it,
  // and the centre's projection. In a turn of radius r SUMO's centre lies L²/(8r) inside the
  // centreline (0.3 m on 10 m, a metre and more on a U-turn: town-228). Default 1 with Krauss
  // following and the speed-factor jitter (docs/results.md § 5i).
  int sumo_bodies = 1;
  // Vehicle boxes (m). The ego's (a run takes them from the ego's vehicle in SUMO); others'
  // when a measurement does not give them.
  double ego_length_m = 5.0;
  double ego_width_m = 1.8;
  double default_length_m = 5.0;
  double default_width_m = 1.8;
  // Crash checks per step, evenly spaced in (t, t + Δt] (1 = at the sample time only, as in the
  // paper; 2 also checks the midpoint so fast crossings cannot tunnel through the ego).
  int crash_checks_per_step = 2;

  // Leaf heuristic: lookahead_steps more steps with the ego at lookahead_accel_mps2 (hold speed).
  int lookahead_steps = 3;
  double lookahead_accel_mps2 = 0.0;

  // Observation key for the tree: per other vehicle the cell of its observed position on a square
  // world grid (m) and its observed speed bin (m/s).
  double key_position_bin_m = 3.0;
  double key_speed_bin_mps = 2.0;

  // Belief (particle filter).
  // Association of a measurement with paths (issue 8 item 2): a path is a candidate only when
  // the measurement is within max_path_distance_m of it, its heading there is within
  // association_max_heading_deg of the measured heading (180 = no heading gate: the paper's
  // association, by distance alone with f2 weighting), and, with association_by_lane = 1 and a
  // measured lane, the path runs on that lane (0 = lanes ignored). A measurement no path passes
  // is not tracked; a particle whose path fails the heading or lane gate gets weight 0.
  // The lane gate is off by default: in closed loop on roundabout_random (seed 1, Δt 0.5 and
  // 0.25 s) it left the ego standing at the ring (timeout / ego_stuck), cause not found yet.
  double max_path_distance_m = 3.5;
  double association_max_heading_deg = 60.0;
  int association_by_lane = 0;
  // Which vehicles the belief tracks (belief.hpp § Which vehicles): 1 = the one directly ahead
  // of the ego, then by time to a conflict zone with the ego's path, vehicles of no relevance
  // left out; 0 = the kMaxOthers nearest to the ego by straight-line distance (the old rule).
  int track_by_relevance = 1;
  // A tracked vehicle keeps its slot against a new one unless the new one is expected at a
  // conflict zone with the ego's path this much sooner (s).
  double tracking_hysteresis_s = 1.0;
  // Intention on lanes several paths share (issue 8 item 6): 0 = the paper's rule, every particle
  // keeps its μ and is weighted by its measurement, so a car braking for a turn (its predicted
  // speed differs per path through the lane speed limits ahead) raises P(turn) before the paths
  // split; 1 = the old rule, μ re-drawn ∝ q among the sharing paths after every update (P stays
  // at the prior until the split).
  int mix_shared_intentions = 0;
  // Which paths keep their odds through an update on a shared lane (Belief's
  // keep_tied_path_odds): 1 = those whose desired speeds there differ by less than one velocity
  // measurement can resolve (Belief::tie_speed_mps; paths through the same lanes differ by
  // ~0.005 m/s where their splines put a slow lane's start a few cm apart), their odds restored
  // before resampling (which dissolves a path below 1e-3); 0 = exactly equal desired speeds,
  // restored after resampling. On a roundabout approach 0 let Monte Carlo noise put P = 1 on the
  // exit at the ego's arm for a car that stayed on the ring (generated roundabout3 net 2 seed 2).
  // Default 0 for now: with 1 alone, the planner, seeing P(stays on the ring) = 2/3, still entered
  // ahead of such cars (more emergency brakes, a crash in roundabout4 net 1 seed 1 of the CI set);
  // use it with commit_to_merges = 1 (README § The intersection POMDP).
  int tie_path_odds = 0;
  // Resample a vehicle's particles when ESS < ess_threshold * n_par.
  double ess_threshold = 0.5;
  // A vehicle's weights have collapsed when the best particle's squared Mahalanobis distance to
  // its measurement exceeds this; its particles are then rebuilt from the measurement.
  double collapse_mahalanobis2 = 200.0;
  // A vehicle rebuilt after a collapse (Belief § Collapse) that was tracked before: 1 = its new
  // particles are on paths from the entry edges its particles were on (where the measurement
  // fits any), what is known of where it came from; 0 = on every path the measurement fits, as
  // a vehicle seen for the first time (Bologna XXI_Aprile_12_169 replay seed 10: a ring car from
  // 56b was re-created on paths from 127 and 59 as well, its odds of passing the ego's merge
  // spread over ten paths).
  int rebuild_keeps_entry = 0;
  // The belief's prior probability, per step, that a vehicle moves unaware of the ego (Belief
  // § Reaction to the ego): each particle's prediction is a mixture of the model's (reacting to
  // the ego: following it, yielding to it) and one with the ego left out, weighted by how well
  // each fits the measurement. 0 = the model's reaction is certain (the old filter): a ring car
  // that did not brake for an ego creeping into its merge fitted only the exit before the merge,
  // P = 1 on it, and the ego merged ahead of it (Bologna XXI_Aprile_12_169 replay seed 10).
  double filter_ego_unaware_p = 0.0;
  // The share of a tracked vehicle's particles, drawn at first sight, whose driver ignores the
  // ego where the driver has priority over it (OtherVehicle::unaware_of_ego), in the filter and
  // in planning: the planner does not count on every priority driver braking for an ego that
  // enters ahead of it (SUMO's drivers ignore a yielding foe until it is in their way; replayed
  // traffic ignores the ego). 0 = every driver reacts as the model says (the old model).
  double others_unaware_of_ego_p = 0.0;
  // The least probability a path of a tracked vehicle keeps while the measurement fits it (its
  // association gates; Belief § Path floor), with particles from the measurement when it had
  // less: one mispredicted step cannot make another path certain. 0 = none (resampling dissolves
  // a path below 1e-3; the old filter).
  double path_floor = 0.0;
  // Spread of particles generated from a measurement (std dev; 0 = from R).
  double init_position_std_m = 0.0;
  double init_speed_std_mps = 0.0;
};

// Throws core::Error naming the key at fault, e.g. "model.tau_s: must be in [0.05, 10], got 0":
// every key must lie within its bounds (setting_bounds()).
void validate(const ModelConfig& config);

// The bounds table of the model.* keys (the one definition apply_setting and validate use).
std::vector<core::SettingBounds> setting_bounds();

// Sets one key given without its "model." prefix ("tau_s", "2.5"; "actions_mps2", "-2,-1,0,1").
// Unknown key, a value that does not parse or lies outside the key's bounds -> core::Error naming
// "model.<key>". Does not validate the whole configuration (call validate()).
void apply_setting(ModelConfig& config, std::string_view key, std::string_view value);

// Every key as ("model.<key>", text) in a fixed order; apply_setting of each (without the prefix)
// reproduces the configuration exactly.
std::vector<std::pair<std::string, std::string>> settings_of(const ModelConfig& config);

}  // namespace crossplan::model
