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

double time_to_cover_s(double distance_m, double v_mps, double accel_mps2, double top_speed_mps) {
  if (distance_m <= 0.0) {
    return 0.0;
  }
  const double d_accel = (top_speed_mps * top_speed_mps - v_mps * v_mps) / (2.0 * accel_mps2);
  if (distance_m <= d_accel) {
    return (std::sqrt(v_mps * v_mps + 2.0 * accel_mps2 * distance_m) - v_mps) / accel_mps2;
  }
  return (top_speed_mps - v_mps) / accel_mps2 + (distance_m - d_accel) / top_speed_mps;
}

}  // namespace crossplan::model
