// planner.kind = sumo: SUMO's own driver drives the ego after the handover as before it (all its
// safety checks, its speed and lane-change modes never changed); crossplan only measures, so the
// run's outputs describe the unmodified SUMO run.
#include "crossplan/sim/policy.hpp"

namespace crossplan::sim {
namespace {

class SumoPolicy final : public Policy {
 public:
  PolicyDecision decide(const PolicyInputs&) override { return {}; }  // accel nullopt
  std::vector<double> planned_accelerations_mps2(int) const override { return {}; }
};

}  // namespace

std::unique_ptr<Policy> make_sumo_policy(const PolicyContext&) {
  return std::make_unique<SumoPolicy>();
}

}  // namespace crossplan::sim
