#pragma once
// The car-following rule of SUMO's default driver (Krauss 1998; SUMO's MSCFModel_Krauss): a
// driver goes no faster than the speed from which, after its reaction time, it can still stop
// behind its lead if the lead brakes as hard as it does. Here for the model's step: the speed
// at the end of a step of dt over which the acceleration is constant (IntersectionModel's
// integration), not SUMO's Euler step.

#include <algorithm>
#include <cmath>

namespace crossplan::model {

// The acceleration over one step of dt_s (> 0) of a vehicle at v_mps after which it can still
// stop within gap_m (bumper to bumper less the gap it keeps) behind a lead moving at
// v_lead_mps, both braking at decel_mps2 (> 0), reacting after reaction_s: the largest end
// speed v' with (v + v') dt / 2 + v' reaction + v'² / (2 b) <= gap + v_lead dt + v_lead² / (2 b)
// (the lead's travel over the step and its braking distance), as (v' - v) / dt. When even
// v' = 0 travels too far, the constant deceleration that stops the vehicle at the gap
// (v² / (2 gap); very large for gap near 0: the caller floors it). A standing lead
// (v_lead = 0) with reaction 0 is a stop point.
inline double krauss_accel_mps2(double gap_m, double v_mps, double v_lead_mps, double decel_mps2,
                                double reaction_s, double dt_s) {
  const double b = decel_mps2;
  const double room = gap_m + v_lead_mps * dt_s + v_lead_mps * v_lead_mps / (2.0 * b);
  const double left = room - 0.5 * v_mps * dt_s;
  if (left >= 0.0) {
    const double h = 0.5 * dt_s + reaction_s;
    const double v_next = b * (-h + std::sqrt(h * h + 2.0 * left / b));
    return (v_next - v_mps) / dt_s;
  }
  constexpr double kTiny_m = 1e-6;
  return -v_mps * v_mps / (2.0 * std::max(room, kTiny_m));
}

}  // namespace crossplan::model
