#include "crossplan/sim/controller.hpp"

#include <chrono>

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
  config.seed = seed;
  return config;
}

Controller::Controller(const model::IntersectionModel& model, const PlannerConfig& planner,
                       std::uint64_t solver_seed, std::uint64_t filter_seed)
    : model_(model),
      planner_(planner),
      belief_(model, planner.particles),
      filter_rng_(filter_seed) {
  if (planner.kind == PlannerKind::kAbt) {
    solver_.emplace(model_, solver_config(planner, solver_seed));
  }
}

Decision Controller::decide(double ego_p_m, double ego_v_mps,
                            const std::vector<model::VehicleMeasurement>& measurements) {
  const auto start = std::chrono::steady_clock::now();
  const double applied = last_ ? last_->accel_mps2 : 0.0;
  belief_.update(ego_p_m, ego_v_mps, applied, measurements, filter_rng_);

  Decision decision;
  if (!solver_) {
    decision.accel_mps2 = 0.0;  // the constant baseline holds its speed
    for (int a = 0; a < model_.num_actions(); ++a) {
      if (model_.action_accel_mps2(a) == 0.0) {
        decision.action = a;
      }
    }
  } else {
    const std::optional<pomdp::Action> applied_action =
        last_ && last_->action >= 0 ? std::optional<pomdp::Action>(last_->action) : std::nullopt;
    decision.tree_reset =
        advance_tree(*solver_, planner_.reuse, applied_action, last_tracked_, belief_).reset;
    const pomdp::PlanResult plan = solver_->plan();
    decision.action = plan.action;
    decision.accel_mps2 = model_.action_accel_mps2(plan.action);
    decision.episodes = plan.episodes;
    decision.value = plan.value;
  }
  decision.plan_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  decision.tracked = static_cast<int>(belief_.tracked_ids().size());
  last_tracked_ = belief_.tracked_ids();
  last_ = decision;
  ++decisions_;
  return decision;
}

std::vector<double> Controller::planned_accelerations_mps2() const {
  if (!last_) {
    return {};
  }
  if (!solver_) {
    return std::vector<double>(static_cast<std::size_t>(planner_.horizon), last_->accel_mps2);
  }
  std::vector<double> accelerations;
  for (const pomdp::Action a : solver_->best_action_sequence(planner_.horizon)) {
    accelerations.push_back(model_.action_accel_mps2(a));
  }
  return accelerations;
}

}  // namespace crossplan::sim
