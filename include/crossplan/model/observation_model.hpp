#pragma once
// The observation model (paper § Observation Model; DESIGN.md § The POMDP), defined once: what
// the ego measures of one other vehicle and how noisy it is. Used by the model's simulated
// observations (IntersectionModel::observe), the belief's likelihood
// (IntersectionModel::mahalanobis2), the closed loop's measurements of SUMO's vehicles and
// bench-model's synthetic ones.
//
// z = [position, velocity, heading] + ζ, ζ ~ N(0, R), R = diag(r_position_m2 I, r_velocity_m2ps2 I,
// r_heading I) (ModelConfig), world frame. Position is the centre of the vehicle's box, velocity
// its speed times its heading, heading a unit vector; the noisy heading is renormalised to unit
// length (it stays the noise-free one if the noise cancels it). A component with zero variance
// is exact and takes no part in the likelihood.

#include <cmath>

#include "crossplan/core/vec2.hpp"
#include "crossplan/model/model_config.hpp"

namespace crossplan::model {

// One vehicle's kinematics as the observation model sees it (world frame).
struct Kinematics {
  core::Vec2 position_m = core::Vec2::Zero();
  core::Vec2 velocity_mps = core::Vec2::Zero();
  core::Vec2 heading = core::Vec2::UnitX();  // unit
};

// The standard deviations of R.
struct MeasurementNoise {
  double position_m = 0.0;
  double velocity_mps = 0.0;
  double heading = 0.0;

  static MeasurementNoise of(const ModelConfig& c) {
    return {std::sqrt(c.r_position_m2), std::sqrt(c.r_velocity_m2ps2), std::sqrt(c.r_heading)};
  }
};

// A noisy measurement of `truth`. standard_normal() draws N(0, 1); it is called twice per
// component with non-zero variance, in the order position, velocity, heading (x then y).
template <class StandardNormal>
Kinematics measure(const Kinematics& truth, const MeasurementNoise& sd,
                   StandardNormal&& standard_normal) {
  Kinematics z = truth;
  if (sd.position_m > 0.0) {
    const double dx = standard_normal();
    z.position_m += sd.position_m * core::Vec2(dx, standard_normal());
  }
  if (sd.velocity_mps > 0.0) {
    const double dx = standard_normal();
    z.velocity_mps += sd.velocity_mps * core::Vec2(dx, standard_normal());
  }
  if (sd.heading > 0.0) {
    const double dx = standard_normal();
    const core::Vec2 noisy = truth.heading + sd.heading * core::Vec2(dx, standard_normal());
    if (noisy.norm() > 1e-9) {
      z.heading = noisy.normalized();
    }
  }
  return z;
}

// Squared Mahalanobis distance of measurement z from the expected kinematics under R, over the
// components with non-zero variance: log Z(z | s) = -½ of it + a constant.
inline double mahalanobis2(const Kinematics& z, const Kinematics& expected, const ModelConfig& c) {
  double d2 = 0.0;
  if (c.r_position_m2 > 0.0) {
    d2 += (z.position_m - expected.position_m).squaredNorm() / c.r_position_m2;
  }
  if (c.r_velocity_m2ps2 > 0.0) {
    d2 += (z.velocity_mps - expected.velocity_mps).squaredNorm() / c.r_velocity_m2ps2;
  }
  if (c.r_heading > 0.0) {
    d2 += (z.heading - expected.heading).squaredNorm() / c.r_heading;
  }
  return d2;
}

}  // namespace crossplan::model
