#include "crossplan/sim/controller.hpp"

#include <chrono>

#include "crossplan/sim/metrics.hpp"

namespace crossplan::sim {

Controller::Controller(const model::IntersectionModel& model, const PlannerConfig& planner,
                       std::uint64_t solver_seed, std::uint64_t filter_seed)
    : planner_(planner),
      belief_(model, planner.particles),
      policy_(make_policy(planner.kind, {model, planner_, solver_seed})),
      model_(model),
      filter_rng_(filter_seed) {
  set_ego_decel_mps2(0.0);
}

void Controller::set_ego_decel_mps2(double decel_mps2) {
  constexpr double kSumoDefaultDecel_mps2 = 4.5;
  if (planner_.shield == 0 || planner_.kind != "abt") {
    return;
  }
  model::ShieldSettings settings;
  settings.ego_decel_mps2 = decel_mps2 > 0.0 ? decel_mps2 : kSumoDefaultDecel_mps2;
  settings.margin_s = planner_.shield_margin_s;
  shield_.emplace(model_, settings);
}

Decision Controller::decide(double ego_p_m, double ego_v_mps,
                            const std::vector<model::VehicleMeasurement>& measurements) {
  const auto start = std::chrono::steady_clock::now();
  const double cpu_start = thread_cpu_ms();
  belief_.update(ego_p_m, ego_v_mps, applied_mps2_.value_or(0.0), measurements, filter_rng_);
  PolicyDecision chosen = policy_->decide({ego_p_m, ego_v_mps, belief_});
  model::ShieldRule rule = model::ShieldRule::kNone;
  if (shield_ && chosen.accel_mps2) {
    const model::ShieldAction safe = shield_->supervise(
        ego_p_m, ego_v_mps, *chosen.accel_mps2, chosen.action, belief_.particles(), measurements);
    if (safe.rule != model::ShieldRule::kNone) {
      chosen.accel_mps2 = safe.accel_mps2;
      chosen.action = safe.action;
      rule = safe.rule;
      policy_->overridden(safe.action);
    }
  }
  Decision decision;
  decision.shield = rule;
  decision.sumo_drives = !chosen.accel_mps2.has_value();
  decision.accel_mps2 = chosen.accel_mps2.value_or(0.0);
  decision.action = chosen.action;
  decision.episodes = chosen.episodes;
  decision.value = chosen.value;
  decision.tree_reset = chosen.tree_reset;
  decision.tree_empty_start = chosen.tree_empty_start;
  decision.tree_approximate_match = chosen.tree_approximate_match;
  decision.plan_cpu_ms = thread_cpu_ms() - cpu_start;  // read inside the wall interval: <= it
  decision.plan_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  decision.tracked = static_cast<int>(belief_.tracked_ids().size());
  applied_mps2_ = decision.accel_mps2;
  ++decisions_;
  return decision;
}

void Controller::applied_accel(double accel_mps2) {
  applied_mps2_ = accel_mps2;
}

std::vector<double> Controller::planned_accelerations_mps2() const {
  if (decisions_ == 0) {
    return {};
  }
  return policy_->planned_accelerations_mps2(planner_.horizon);
}

}  // namespace crossplan::sim
