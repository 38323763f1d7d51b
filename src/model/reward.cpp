// Reward pieces of paper § Reward Function.
#include "crossplan/model/reward.hpp"

#include <algorithm>
#include <cmath>

namespace crossplan::model {

double velocity_reward(double v_des_mps, double v_mps, double r_vel) {
  const double dv = v_des_mps - v_mps;
  return dv >= 1.0 ? -r_vel * dv : -r_vel * dv * dv;
}

double acceleration_reward(double accel_mps2, double r_acc) {
  return -r_acc * accel_mps2 * accel_mps2;
}

double desired_speed(double curvature_per_m, double a_lat_max_mps2, double v_lim_mps) {
  const double k = std::abs(curvature_per_m);
  if (k == 0.0) {
    return v_lim_mps;
  }
  return std::min(std::sqrt(a_lat_max_mps2 / k), v_lim_mps);
}

}  // namespace crossplan::model
