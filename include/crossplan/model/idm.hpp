#pragma once
// The intelligent driver model of the other vehicles (paper eq. IDM; Treiber et al. 2000).

#include <cmath>
#include <limits>

namespace crossplan::model {

struct IdmParameters {
  double a_max_mps2 = 2.6;   // maximal acceleration (> 0)
  double a_min_mps2 = -4.5;  // minimal acceleration = maximal deceleration (< 0)
  double tau_s = 2.0;        // time headway τ
  double delta = 4.0;        // acceleration exponent δ
  double d_min_m = 1.0;      // minimal gap
};

// No lead: the gap to pass to idm_rho.
inline constexpr double kNoLead = std::numeric_limits<double>::infinity();
// Gaps below this (bumpers touching or overlapping) are evaluated at this value.
inline constexpr double kMinGap_m = 0.1;

// d*(v, v_lead) = d_min + max(0, v τ + v (v - v_lead) / (2 sqrt(a_max |a_min|))). The paper
// writes it without the max; Treiber's original has it, and the two agree whenever the paper's
// d* >= d_min (the max only stops a fast-receding lead from producing a negative d*, which the
// square in ρ would turn into braking).
double idm_desired_gap(double v_mps, double v_lead_mps, const IdmParameters& idm);

// ρ_IDM = 1 - (v / v_des)^δ - (d*(v, v_lead) / d_lead)²; gap_m = bumper-to-bumper distance to
// the lead (kNoLead: free road, the interaction term is 0). v_des > 0.
double idm_rho(double v_mps, double v_des_mps, double gap_m, double v_lead_mps,
               const IdmParameters& idm);

// idm_rho with 1 / (2 sqrt(a_max |a_min|)) precomputed, inline for the planner's hot loop.
inline double idm_rho(double v_mps, double v_des_mps, double gap_m, double v_lead_mps,
                      const IdmParameters& idm, double inv_two_sqrt_ab) {
  const double ratio = v_mps / v_des_mps;
  const double free_term =
      idm.delta == 4.0 ? (ratio * ratio) * (ratio * ratio) : std::pow(ratio, idm.delta);
  if (gap_m == kNoLead) {
    return 1.0 - free_term;
  }
  const double dynamic = v_mps * idm.tau_s + v_mps * (v_mps - v_lead_mps) * inv_two_sqrt_ab;
  const double d_star = idm.d_min_m + (dynamic > 0.0 ? dynamic : 0.0);
  const double interaction = d_star / (gap_m > kMinGap_m ? gap_m : kMinGap_m);
  return 1.0 - free_term - interaction * interaction;
}

// The time (s) to cover distance_m from v_mps accelerating at accel_mps2 (> 0) up to
// top_speed_mps (>= v_mps), then at that speed; 0 for distance_m <= 0. Used for the arrival and
// clearing times of gap acceptance (the ego's and the others').
double time_to_cover_s(double distance_m, double v_mps, double accel_mps2, double top_speed_mps);

}  // namespace crossplan::model
