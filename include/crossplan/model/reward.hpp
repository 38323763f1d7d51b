#pragma once
// The reward pieces of paper § Reward Function. All are <= 0.

namespace crossplan::model {

// r_vel = -R_vel Δv if Δv >= 1, else -R_vel Δv², Δv = v_des - v (so driving faster than v_des is
// penalised quadratically).
double velocity_reward(double v_des_mps, double v_mps, double r_vel);

// r_acc = -R_acc a².
double acceleration_reward(double accel_mps2, double r_acc);

// v_des = min(sqrt(a_lat_max / |κ|), v_lim); κ = 0 gives v_lim.
double desired_speed(double curvature_per_m, double a_lat_max_mps2, double v_lim_mps);

}  // namespace crossplan::model
