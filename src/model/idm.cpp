// The IDM factor ρ of the other vehicles.
#include "crossplan/model/idm.hpp"

#include <algorithm>
#include <cmath>

namespace crossplan::model {

double idm_desired_gap(double v_mps, double v_lead_mps, const IdmParameters& idm) {
  const double dynamic =
      v_mps * idm.tau_s +
      v_mps * (v_mps - v_lead_mps) / (2.0 * std::sqrt(idm.a_max_mps2 * std::abs(idm.a_min_mps2)));
  return idm.d_min_m + std::max(0.0, dynamic);
}

double idm_rho(double v_mps, double v_des_mps, double gap_m, double v_lead_mps,
               const IdmParameters& idm) {
  return idm_rho(v_mps, v_des_mps, gap_m, v_lead_mps, idm,
                 1.0 / (2.0 * std::sqrt(idm.a_max_mps2 * std::abs(idm.a_min_mps2))));
}

}  // namespace crossplan::model
