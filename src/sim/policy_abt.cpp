// planner.kind = abt (the default): the POMDP planner. ABT searches from the belief's particles;
// its tree is reused between periods (advanced with the applied action and the belief's
// observation, then the root particles are replaced by the filter's posterior) and, when the set
// of tracked vehicles changes, revised across the change or rebuilt (planner.reuse;
// sim/tree_reuse.hpp).
#include <optional>

#include "crossplan/pomdp/abt_solver.hpp"
#include "crossplan/sim/policy.hpp"
#include "crossplan/sim/tree_reuse.hpp"

namespace crossplan::sim {

pomdp::SolverConfig solver_config(const PlannerConfig& planner, std::uint64_t seed) {
  pomdp::SolverConfig config;
  config.episodes_per_step = planner.episodes;
  config.deadline_ms = planner.deadline_ms;
  config.horizon = planner.horizon;
  config.ucb_c = planner.ucb_c;
  config.discount = planner.discount;
  config.particles = planner.particles;
  config.backup = planner.backup;
  config.match_distance = planner.match_cells;
  config.seed = seed;
  return config;
}

namespace {

class AbtPolicy final : public Policy {
 public:
  explicit AbtPolicy(const PolicyContext& c)
      : model_(c.model),
        solver_(c.model, solver_config(c.planner, c.solver_seed)),
        reuse_(c.planner.reuse) {}

  PolicyDecision decide(const PolicyInputs& in) override {
    PolicyDecision decision;
    const model::Belief& belief = in.belief;
    const std::optional<pomdp::Action> applied = reset_next_ ? std::nullopt : last_action_;
    reset_next_ = false;
    const TreeStep step = advance_tree(solver_, reuse_, applied, last_tracked_, belief);
    decision.tree_reset = step.reset || step.empty_start;
    decision.tree_empty_start = step.empty_start;
    decision.tree_approximate_match = step.approximate_match;
    const pomdp::PlanResult plan = solver_.plan();
    decision.action = plan.action;
    decision.accel_mps2 = model_.action_accel_mps2(plan.action);
    decision.episodes = plan.episodes;
    decision.value = plan.value;
    last_action_ = plan.action;
    last_tracked_ = belief.tracked_ids();
    return decision;
  }

  void overridden(int action) override {
    if (action >= 0) {
      last_action_ = action;
    } else {
      reset_next_ = true;  // the tree holds no branch for it: the next period plans anew
    }
  }

  std::vector<double> planned_accelerations_mps2(int horizon) const override {
    std::vector<double> accelerations;
    if (!last_action_) {
      return accelerations;
    }
    for (const pomdp::Action a : solver_.best_action_sequence(horizon)) {
      accelerations.push_back(model_.action_accel_mps2(a));
    }
    return accelerations;
  }

 private:
  using Solver = pomdp::AbtSolver<model::IntersectionModel>;
  const model::IntersectionModel& model_;
  Solver solver_;
  TreeReuse reuse_;
  std::optional<pomdp::Action> last_action_;
  bool reset_next_ = false;  // the applied acceleration was not an action (overridden(-1))
  std::vector<std::string> last_tracked_;
};

}  // namespace

std::unique_ptr<Policy> make_abt_policy(const PolicyContext& context) {
  return std::make_unique<AbtPolicy>(context);
}

}  // namespace crossplan::sim
