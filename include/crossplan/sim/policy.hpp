#pragma once
// The ego's decision maker (DESIGN.md § sim: a Policy per planner.kind, one file each). Once per
// planning period, after the particle filter has taken this period's measurements, a policy
// returns an acceleration for the next Δt, or "SUMO drives": SUMO's own driver keeps (or gets
// back) the ego and crossplan only measures. The Controller (controller.hpp) owns the belief and
// the timing and calls the policy; the episode runner takes or releases control accordingly.
//
// The kinds (src/sim/policy_<kind>.cpp; the table in src/sim/policy.cpp):
//   abt      the POMDP planner: ABT on the belief's particles, its tree reused between periods
//   constant holds the ego's speed (acceleration 0)
//   sumo     SUMO's driver drives the ego all the way (the unmodified run, measured)
//   gap      rule-based gap acceptance (policy_gap.cpp): go when every priority vehicle's time to
//            the ego's yield zones exceeds planner.critical_gap_s, else stop at the yield line
// A new baseline is one new file with its factory, and a row in the table.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "crossplan/model/belief.hpp"
#include "crossplan/model/intersection_model.hpp"
#include "crossplan/sim/planner_config.hpp"

namespace crossplan::sim {

// What a policy sees in one period: the ego's state (arc length of its centre on the ego path,
// speed) and the belief, already updated with this period's measurements.
struct PolicyInputs {
  double ego_p_m = 0.0;
  double ego_v_mps = 0.0;
  const model::Belief& belief;
};

struct PolicyDecision {
  std::optional<double> accel_mps2;  // to apply over the next Δt; nullopt: SUMO's driver drives
  int action = -1;          // model action id; -1 when the acceleration is not one of the set
  int episodes = 0;         // ABT episodes run (0 for baselines)
  double value = 0.0;       // Q̂ of the chosen action (0 for baselines)
  bool tree_reset = false;  // ABT planned from an empty tree this period (new or nothing kept)
  bool tree_empty_start = false;  // of those: the tree was reused but kept no stored episode
  bool tree_approximate_match =
      false;  // the tree was advanced to the nearest child, not an equal key
};

class Policy {
 public:
  virtual ~Policy() = default;
  // One planning period.
  virtual PolicyDecision decide(const PolicyInputs& in) = 0;
  // The accelerations of the plan behind the last decision, one per Δt over `horizon` periods
  // (for display; empty when there is none, e.g. SUMO drives).
  virtual std::vector<double> planned_accelerations_mps2(int horizon) const = 0;
  // The safety shield (model/shield.hpp) replaced the last decision's acceleration: the ego
  // applies action `action` instead (-1: an acceleration outside the action set). abt advances
  // its tree with that action next period, or plans from a new tree for -1.
  virtual void overridden(int action) { (void)action; }
};

// What a policy is built from. `model` outlives the policy.
struct PolicyContext {
  const model::IntersectionModel& model;
  const PlannerConfig& planner;
  std::uint64_t solver_seed = 0;
};

// The policy of planner.kind; core::Error naming planner.kind for an unknown kind.
std::unique_ptr<Policy> make_policy(const std::string& kind, const PolicyContext& context);
// The kinds make_policy knows, in table order ("abt" first: the default).
std::vector<std::string> policy_kinds();
// core::Error naming planner.kind and the known kinds unless `kind` is one of them.
void check_policy_kind(const std::string& kind);

}  // namespace crossplan::sim
