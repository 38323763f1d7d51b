#pragma once
// The safety supervisor ("shield") between the planner and the vehicle (README § The safety
// shield; planner.shield). Once per planning period it checks the planner's acceleration against
// two worst-case rules and, only when one is violated, replaces it by the weakest braking that
// satisfies both. It reads what the planner reads (the belief's particles, the noisy
// measurements, the IntersectionModel's paths and zones), never the simulator's truth, and brakes
// at most at the ego's own vType decel (ShieldSettings::ego_decel_mps2), not only the action
// set's -2 m/s².
//
// Leader rule: after one period with the acceleration the ego can still stop behind every vehicle
// that may be its leader (IntersectionModel::ego_leader) in ANY particle or on ANY path a
// measurement is associated with (the association gates, model/association.hpp; not only the
// belief's majority; a measurement counts on a path's lane only while its body would overlap the
// ego's there, Association::distance_m), that vehicle braking at |others_a_min_mps2| and the ego at
// ego_decel_mps2, leader_min_gap_m kept (Gipps' / Krauss' safe speed). Otherwise: the highest
// acceleration that can (braking at most at ego_decel_mps2, and no more than stops the ego within
// the period).
//
// Yield rule: the ego's yield zones are its crossing zones with priority foes
// (IntersectionModel::commit_zones) and its merge zones (merge_zones). For the first one whose
// start is still ahead of the ego's front, while the ego can still stop before it at
// ego_decel_mps2: when the planner's acceleration would take the ego past the last point where it
// can (after one period it could no longer stop before the zone), and in at least
// `probability` of the particles some vehicle on a foe path would be in its interval of the zone
// within margin_s of the time the ego is in the zone (the ego at the planned acceleration for the
// period, then at the action set's strongest acceleration up to v_des; the foe at
// others_a_max_mps2 up to its desired speed to arrive, at its speed (floored at 1 m/s) to leave),
// the ego brakes as needed to stop before the zone. Past that point (it can no longer stop at
// ego_decel_mps2) the ego is committed and the shield does not brake for the zone.
//
// An overriding acceleration within the action set's range is rounded down to an action (the
// tree can be advanced with it); below it, it is applied as it is (ShieldAction::action = -1).

#include <vector>

#include "crossplan/model/intersection_model.hpp"
#include "crossplan/model/measurement.hpp"
#include "crossplan/model/state.hpp"

namespace crossplan::model {

struct ShieldSettings {
  double ego_decel_mps2 = 4.5;  // the ego's own braking (its vType decel; SUMO's default)
  double margin_s = 1.0;        // the yield rule's time margin around the foe's interval
  double probability = 0.05;    // share of particles that makes a foe count (policy_gap's)
};

enum class ShieldRule { kNone, kLeader, kYield };
const char* to_string(ShieldRule rule);

struct ShieldAction {
  double accel_mps2 = 0.0;
  int action = -1;  // the action id of accel_mps2; -1 when it is not in the action set
  ShieldRule rule = ShieldRule::kNone;  // which rule overrode the planner (kNone: it did not)
};

class Shield {
 public:
  // `model` must outlive the shield. core::Error for ego_decel_mps2 <= 0, margin_s < 0 or a
  // probability outside (0, 1].
  Shield(const IntersectionModel& model, ShieldSettings settings);

  // The acceleration to apply instead of planned_mps2 (action planned_action), for the ego's
  // centre at arc length ego_p_m on its path moving at ego_v_mps.
  ShieldAction supervise(double ego_p_m, double ego_v_mps, double planned_mps2, int planned_action,
                         const std::vector<State>& particles,
                         const std::vector<VehicleMeasurement>& measurements) const;

  // The leader rule's highest acceleration (<= planned_mps2, >= -ego_decel_mps2).
  double leader_cap_mps2(double ego_p_m, double ego_v_mps, double planned_mps2,
                         const std::vector<State>& particles,
                         const std::vector<VehicleMeasurement>& measurements) const;
  // The yield rule's acceleration (planned_mps2 when it does not intervene).
  double yield_accel_mps2(double ego_p_m, double ego_v_mps, double planned_mps2,
                          const std::vector<State>& particles) const;

  const ShieldSettings& settings() const { return settings_; }

 private:
  struct Leader {
    double gap_m;
    double v_mps;
  };
  std::vector<Leader> possible_leaders(double ego_p_m, double ego_v_mps,
                                       const std::vector<State>& particles,
                                       const std::vector<VehicleMeasurement>& measurements) const;
  bool safe_behind(const Leader& leader, double ego_v_mps, double accel_mps2) const;
  const IntersectionModel::Zone* next_zone(double front_m) const;
  // When the ego's front reaches the zone and its rear leaves it (s from now; +inf: not within
  // the look-ahead), at planned_mps2 for one period, then accelerating towards v_des.
  void ego_interval(double ego_p_m, double ego_v_mps, double planned_mps2,
                    const IntersectionModel::Zone& zone, double& in_s, double& out_s) const;
  bool foe_conflicts(const OtherVehicle& o, const IntersectionModel::Zone::Foe& foe, double in_s,
                     double out_s) const;
  bool zone_conflicted(const IntersectionModel::Zone& zone, const std::vector<State>& particles,
                       double in_s, double out_s) const;
  ShieldAction to_action(double accel_mps2, double planned_mps2, int planned_action) const;

  const IntersectionModel& model_;
  ShieldSettings settings_;
  std::vector<IntersectionModel::Zone> zones_;  // yield zones (see above), sorted by start
};

}  // namespace crossplan::model
