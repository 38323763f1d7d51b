// planner.kind = constant: the ego holds the speed it had at the handover (acceleration 0).
#include "crossplan/sim/policy.hpp"

namespace crossplan::sim {
namespace {

class ConstantPolicy final : public Policy {
 public:
  explicit ConstantPolicy(const model::IntersectionModel& model) {
    for (int a = 0; a < model.num_actions(); ++a) {
      if (model.action_accel_mps2(a) == 0.0) {
        action_ = a;
      }
    }
  }
  PolicyDecision decide(const PolicyInputs&) override {
    PolicyDecision d;
    d.accel_mps2 = 0.0;
    d.action = action_;  // -1 if 0 is not in the action set
    return d;
  }
  std::vector<double> planned_accelerations_mps2(int horizon) const override {
    return std::vector<double>(static_cast<std::size_t>(horizon), 0.0);
  }

 private:
  int action_ = -1;
};

}  // namespace

std::unique_ptr<Policy> make_constant_policy(const PolicyContext& context) {
  return std::make_unique<ConstantPolicy>(context.model);
}

}  // namespace crossplan::sim
