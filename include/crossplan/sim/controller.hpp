#pragma once
// One planning period of the ego (DESIGN.md § Data flow): measurements -> particle-filter update
// -> the policy of planner.kind (policy.hpp) -> an acceleration, or "SUMO drives". Knows nothing
// of SUMO; the episode runner feeds it. The belief is updated for every kind (the trajectory logs
// it), with the acceleration the ego applied over the previous period.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "crossplan/core/rng.hpp"
#include "crossplan/model/belief.hpp"
#include "crossplan/model/intersection_model.hpp"
#include "crossplan/model/shield.hpp"
#include "crossplan/pomdp/solver_config.hpp"
#include "crossplan/sim/planner_config.hpp"
#include "crossplan/sim/policy.hpp"

namespace crossplan::sim {

struct Decision {
  // To apply over the next Δt. When sumo_drives, 0 until the runner replaces it with what SUMO's
  // driver applied (applied_accel).
  double accel_mps2 = 0.0;
  bool sumo_drives = false;  // the policy leaves the ego to SUMO's driver this period
  int action = -1;           // model action id; -1 for an acceleration outside the set
  double plan_ms = 0.0;      // wall time of the whole decision (filter + policy)
  double plan_cpu_ms = 0.0;  // the same decision's thread CPU time (no waits for other processes)
  int episodes = 0;          // ABT episodes run (0 for baselines)
  double value = 0.0;        // Q̂ of the chosen action (0 for baselines)
  bool tree_reset = false;   // ABT planned from an empty tree this period (new or nothing kept)
  bool tree_empty_start = false;  // of those: the tree was reused but kept no stored episode
  bool tree_approximate_match =
      false;        // the tree was advanced to the nearest child, not an equal key
  int tracked = 0;  // vehicles the belief tracks after this period's update
  // The safety shield's rule that replaced the policy's acceleration (kNone: it did not).
  model::ShieldRule shield = model::ShieldRule::kNone;
};

class Controller {
 public:
  // `model` must outlive the controller. solver_seed seeds ABT, filter_seed the particle filter.
  // core::Error for an unknown planner.kind.
  Controller(const model::IntersectionModel& model, const PlannerConfig& planner,
             std::uint64_t solver_seed, std::uint64_t filter_seed);

  // One planning period. ego_p_m: arc length of the ego's centre along its path; ego_v_mps its
  // speed; measurements: the other vehicles now (noisy). The acceleration applied since the
  // previous call is the previous decision's (or what applied_accel set).
  Decision decide(double ego_p_m, double ego_v_mps,
                  const std::vector<model::VehicleMeasurement>& measurements);

  // The ego's own braking (its vType decel, m/s²) for the safety shield; <= 0: unknown, SUMO's
  // default 4.5. Until set, 4.5.
  void set_ego_decel_mps2(double decel_mps2);

  // What the ego really applied over the period of the last decision (m/s²; SUMO's driver's,
  // measured): the next update propagates the ego with it.
  void applied_accel(double accel_mps2);

  // The accelerations of the plan behind the last decision, one per Δt over the horizon (its
  // first is the decision's; ABT: AbtSolver::best_action_sequence). Empty before the first
  // decision and when SUMO drives. For display.
  std::vector<double> planned_accelerations_mps2() const;

  const model::Belief& belief() const { return belief_; }
  int decisions() const { return decisions_; }

 private:
  PlannerConfig planner_;
  model::Belief belief_;
  std::unique_ptr<Policy> policy_;
  const model::IntersectionModel& model_;
  std::optional<model::Shield> shield_;  // planner.shield = 1 and kind abt
  core::Rng filter_rng_;
  std::optional<double> applied_mps2_;
  int decisions_ = 0;
};

// The ABT configuration of a planner configuration (policy_abt.cpp).
pomdp::SolverConfig solver_config(const PlannerConfig& planner, std::uint64_t seed);

}  // namespace crossplan::sim
