// Planning with the model on the synthetic crossing (no SUMO): the ego (no priority) brakes for a
// priority vehicle that reaches the conflict zone when it would, and goes when the gap is large.
#include <gtest/gtest.h>

#include "crossplan/model/belief.hpp"
#include "crossplan/pomdp/abt_solver.hpp"
#include "model/support/synthetic_paths.hpp"

namespace crossplan::model {
namespace {

// The first action of a plan at Table 1 defaults, the other vehicle measured on path 1 at
// arc length other_p_m doing 10 m/s (its desired speed), the ego at p = 75 m doing 8 m/s.
double first_accel(double other_p_m, std::uint64_t seed) {
  const auto paths = testing::crossing_paths();
  const IntersectionModel model(paths, 0, ModelConfig{});
  pomdp::SolverConfig solver_config;  // n_ep 3000, N 5, c 20000, n_par 300, γ 1
  solver_config.seed = seed;
  Belief belief(model, solver_config.particles);
  core::Rng rng(seed * 31 + 7);
  VehicleMeasurement z;
  z.id = "priority";
  const auto& line = paths.paths[1].centreline;
  z.position_m = line.position(other_p_m);
  z.heading = line.heading(other_p_m);
  z.velocity_mps = 10.0 * z.heading;
  belief.update(75.0, 8.0, 0.0, {z}, rng);
  pomdp::AbtSolver<IntersectionModel> solver(model, solver_config);
  solver.reset(belief.particles());
  const auto plan = solver.plan();
  return model.action_accel_mps2(plan.action);
}

TEST(Planning, BrakesForAPriorityVehicleArrivingAtTheSameTime) {
  // Both fronts reach the zone (98.4 m) after about 2.6 s.
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    EXPECT_LT(first_accel(69.9, seed), 0.0) << "seed " << seed;
  }
}

TEST(Planning, GoesWhenTheGapIsLarge) {
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    // Far away: reaches the zone after 8.6 s, when the ego is long through.
    EXPECT_GE(first_accel(10.0, seed), 0.0) << "far, seed " << seed;
    // Already through the zone.
    EXPECT_GE(first_accel(120.0, seed), 0.0) << "passed, seed " << seed;
  }
}

}  // namespace
}  // namespace crossplan::model
