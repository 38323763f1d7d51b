// planner.kind = gap: rule-based gap acceptance, the classic baseline of unsignalized-junction
// studies. The ego drives the model's IDM (intersection_model.hpp; desired speed v_des(p) of the
// reward, accelerations within the action set's range) behind its leader (the nearest
// IntersectionModel::ego_leader over the belief's particles). Before its yield line
// (IntersectionModel::ego_yield_line_m) it goes only when no tracked vehicle is a blocking
// priority vehicle: one whose time to the ego's yield zones (priority_arrival_s, at its speed) is
// below planner.critical_gap_s with a belief probability of at least kBlockingProbability; while
// one is, the yield line is a standing obstacle for the IDM, so the ego stops d_min before it.
// Past the line the ego is committed: it drives on (following its leader) and never stops in the
// junction for a gap. Vehicles the belief does not track are not seen.
#include <algorithm>

#include "crossplan/model/idm.hpp"
#include "crossplan/sim/policy.hpp"

namespace crossplan::sim {
namespace {

// The share of the belief's particles in which a vehicle must arrive within the critical gap for
// it to block the ego (its intention is the main uncertainty: a ring car that may still exit).
constexpr double kBlockingProbability = 0.05;

class GapPolicy final : public Policy {
 public:
  explicit GapPolicy(const PolicyContext& c)
      : model_(c.model),
        critical_gap_s_(c.planner.critical_gap_s),
        line_m_(c.model.ego_yield_line_m()) {
    const auto& actions = model_.config().actions_mps2;
    const auto [lo, hi] = std::minmax_element(actions.begin(), actions.end());
    a_min_ = *lo;
    a_max_ = *hi;
    const model::ModelConfig& m = model_.config();
    idm_ = {std::max(a_max_, 0.1), std::min(a_min_, -0.1), m.tau_s, m.delta, m.d_min_m};
  }

  PolicyDecision decide(const PolicyInputs& in) override {
    const std::vector<model::State> particles = in.belief.particles();
    double gap_m = model::kNoLead;
    double lead_v_mps = 0.0;
    for (const auto& s : particles) {
      const auto lead = model_.ego_leader(s);
      if (lead.vehicle != model::IntersectionModel::kNone && lead.gap_m < gap_m) {
        gap_m = lead.gap_m;
        lead_v_mps = lead.v_mps;
      }
    }
    const double front_m = in.ego_p_m + 0.5 * model_.config().ego_length_m;
    if (front_m < line_m_ && blocked(particles)) {
      const double line_gap_m = line_m_ - front_m;
      if (line_gap_m < gap_m) {
        gap_m = line_gap_m;
        lead_v_mps = 0.0;
      }
    }
    const double v_des = std::max(model_.v_des(in.ego_p_m), 0.1);
    const double a = idm_.a_max_mps2 * model::idm_rho(in.ego_v_mps, v_des, gap_m, lead_v_mps, idm_);
    last_mps2_ = std::clamp(a, a_min_, a_max_);
    PolicyDecision d;
    d.accel_mps2 = last_mps2_;
    return d;
  }

  std::vector<double> planned_accelerations_mps2(int horizon) const override {
    return std::vector<double>(static_cast<std::size_t>(horizon), last_mps2_);
  }

 private:
  // Is some tracked vehicle a blocking priority vehicle (see above)?
  bool blocked(const std::vector<model::State>& particles) const {
    if (particles.empty()) {
      return false;
    }
    const int vehicles = particles.front().num_others;
    for (int k = 0; k < vehicles; ++k) {
      int arriving = 0;
      for (const auto& s : particles) {
        const model::OtherVehicle& o = s.others[static_cast<std::size_t>(k)];
        arriving += o.active && model_.priority_arrival_s(o.path, o.p_m, 0.5 * o.length_m,
                                                          o.v_mps) < critical_gap_s_;
      }
      if (arriving >= kBlockingProbability * static_cast<double>(particles.size())) {
        return true;
      }
    }
    return false;
  }

  const model::IntersectionModel& model_;
  double critical_gap_s_;
  double line_m_;  // the ego's yield line (+inf: it never yields)
  double a_min_ = 0.0;
  double a_max_ = 0.0;
  model::IdmParameters idm_;
  double last_mps2_ = 0.0;
};

}  // namespace

std::unique_ptr<Policy> make_gap_policy(const PolicyContext& context) {
  return std::make_unique<GapPolicy>(context);
}

}  // namespace crossplan::sim
