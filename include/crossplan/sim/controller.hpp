#pragma once
// The ego's decision maker for one planning period (DESIGN.md § Data flow): measurements ->
// particle-filter update -> plan -> acceleration. Knows nothing of SUMO; the episode runner feeds
// it. The ABT tree is reused between periods (advance with the applied action and the belief's
// observation, then the root particles are replaced by the filter's posterior); it is rebuilt
// when the set of tracked vehicles (or their slot order) changes, since the tree's observations
// then no longer describe the same vehicles.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "crossplan/core/rng.hpp"
#include "crossplan/model/belief.hpp"
#include "crossplan/model/intersection_model.hpp"
#include "crossplan/pomdp/abt_solver.hpp"
#include "crossplan/sim/planner_config.hpp"

namespace crossplan::sim {

struct Decision {
  double accel_mps2 = 0.0;  // to apply over the next Δt
  int action = -1;          // model action id; -1 for a baseline acceleration outside the set
  double plan_ms = 0.0;     // wall time of the whole decision (filter + tree update + search)
  int episodes = 0;         // ABT episodes run (0 for baselines)
  double value = 0.0;       // Q̂ of the chosen action (0 for baselines)
  bool tree_reset = false;  // the tree was rebuilt this period
  int tracked = 0;          // vehicles the belief tracks after this period's update
};

class Controller {
 public:
  // `model` must outlive the controller. solver_seed seeds ABT, filter_seed the particle filter.
  Controller(const model::IntersectionModel& model, const PlannerConfig& planner,
             std::uint64_t solver_seed, std::uint64_t filter_seed);

  // One planning period. ego_p_m: arc length of the ego's centre along its path; ego_v_mps its
  // speed; measurements: the other vehicles now (noisy). The acceleration applied since the
  // previous call is the previous decision's.
  Decision decide(double ego_p_m, double ego_v_mps,
                  const std::vector<model::VehicleMeasurement>& measurements);

  // The accelerations of the plan behind the last decision, one per Δt over the horizon (its
  // first is the decision's; AbtSolver::best_action_sequence; the constant baseline: zeros).
  // Empty before the first decision. For display.
  std::vector<double> planned_accelerations_mps2() const;

  const model::Belief& belief() const { return belief_; }
  int decisions() const { return decisions_; }

 private:
  using Solver = pomdp::AbtSolver<model::IntersectionModel>;

  const model::IntersectionModel& model_;
  PlannerConfig planner_;
  model::Belief belief_;
  std::optional<Solver> solver_;
  core::Rng filter_rng_;
  std::optional<Decision> last_;
  std::vector<std::string> last_tracked_;
  int decisions_ = 0;
};

// The ABT configuration of a planner configuration.
pomdp::SolverConfig solver_config(const PlannerConfig& planner, std::uint64_t seed);

}  // namespace crossplan::sim
