// SUMO's link leaders at a merge (ModelConfig::others_follow_ego_on_junction): a priority car
// follows an entering ego as soon as the ego's front is on the junction, not only once the lanes
// overlap. Closed loop (sumo_scenarios/roundabout_random, Δt 0.25 s, seed 2): the ego crept onto
// its entry at 1.75 m/s, 6 m before the merge zone, and a ring car 13 m away braked at 9 m/s²;
// the model had it drive on, so creeping there cost nothing.
#include <gtest/gtest.h>

#include "crossplan/model/belief.hpp"
#include "crossplan/model/intersection_model.hpp"
#include "crossplan/pomdp/abt_solver.hpp"
#include "model/support/noise_free_config.hpp"
#include "model/support/synthetic_paths.hpp"

namespace crossplan::model {
namespace {

// The ring entry of synthetic_paths.hpp, with its SUMO junction's lanes.
using testing::kEntryJunction_m;
using testing::kEntryMerge_m;
using testing::kRingMerge_m;
using testing::ring_entry_paths_with_lanes;

// The ego (on the entry) standing with its front `front_past_entry_m` past its stop line; a ring
// car at 7 m/s with its front 20 m before the merge.
State creeping_ego(double front_past_entry_m) {
  State s;
  s.ego_p_m = kEntryJunction_m + front_past_entry_m - 2.5;
  s.ego_v_mps = 0.0;
  s.num_others = 1;
  s.others[0].path = 0;
  s.others[0].p_m = kRingMerge_m - 20.0 - 2.5;
  s.others[0].v_mps = 7.0;
  return s;
}

TEST(EgoOnJunction, PriorityCarFollowsAnEgoWhoseFrontIsOnTheJunction) {
  const auto paths = ring_entry_paths_with_lanes();
  const IntersectionModel model(paths, 1, testing::noise_free_config());
  const State on = creeping_ego(0.3);
  const auto lead = model.find_lead(on, 0);
  EXPECT_EQ(lead.vehicle, IntersectionModel::kEgo);
  EXPECT_FALSE(lead.yielding);
  EXPECT_LT(model.other_mean_accel_mps2(on, 0), -4.5);  // as SUMO's car: hard braking ...
  core::Rng rng(1);
  EXPECT_GT(model.step(on, 0, rng).next_state.courtesy_excess2, 0.0);  // ... which costs reward

  // Its front 0.5 m before the stop line: the ring car drives on.
  const State before = creeping_ego(-0.5);
  EXPECT_EQ(model.find_lead(before, 0).vehicle, IntersectionModel::kNone);
  EXPECT_GT(model.other_mean_accel_mps2(before, 0), -0.5);

  // The earlier rule: only once the ego is inside the merge zone.
  ModelConfig old = testing::noise_free_config();
  old.others_follow_ego_on_junction = 0;
  EXPECT_EQ(IntersectionModel(paths, 1, old).find_lead(on, 0).vehicle, IntersectionModel::kNone);
}

// Only the ego is seen that early: another car standing with its front just past its stop line
// (as a particle's noise puts it) does not become the ring ego's leader.
TEST(EgoOnJunction, OtherCarsOnTheJunctionCountOnlyInsideTheMerge) {
  const auto paths = ring_entry_paths_with_lanes();
  const IntersectionModel model(paths, 0, testing::noise_free_config());
  State s;
  s.ego_p_m = kRingMerge_m - 20.0 - 2.5;
  s.ego_v_mps = 7.0;
  s.num_others = 1;
  s.others[0].path = 1;
  s.others[0].p_m = kEntryJunction_m + 0.3 - 2.5;
  s.others[0].v_mps = 0.0;
  EXPECT_EQ(model.ego_leader(s).vehicle, IntersectionModel::kNone);
}

// A car that must yield to a priority ego on the junction keeps waiting at the merge for it; it
// does not "follow" the ego's projection (generated roundabout4 net 1 seed 2: the entry car was
// predicted to drive into the ring ahead of the ego, 15 m before the merge, and the ego stood for
// 18 s while SUMO's car waited for it).
TEST(EgoOnJunction, YieldingCarStillWaitsForAPriorityEgoOnTheJunction) {
  const auto paths = ring_entry_paths_with_lanes();
  const IntersectionModel model(paths, 0, testing::noise_free_config());
  State s;
  s.ego_p_m = 100.0 - 2.5;  // its front on the ring's junction, 2.7 m before the merge
  s.ego_v_mps = 0.0;
  s.num_others = 1;
  s.others[0].path = 1;
  s.others[0].p_m = kEntryJunction_m - 0.2 - 2.5;  // at its stop line
  s.others[0].v_mps = 0.0;
  const auto lead = model.find_lead(s, 0);
  EXPECT_EQ(lead.vehicle, IntersectionModel::kEgo);
  EXPECT_TRUE(lead.yielding);
  EXPECT_NEAR(lead.gap_m, kEntryMerge_m - kEntryJunction_m + 0.2,
              1e-9);  // its front to the merge start
}

// The standoff this rule ends (roundabout_random --seed 1 --set planner.dt_s=1 with
// model.others_tau_from_sumo=1): the ego stopped with its front 2.5 m past its stop line, 0.5 m
// short of the merge zone, and SUMO's ring car stopped 10-13 m behind it and stood for 55 s (the
// ring behind it gridlocked), while the model had that car drive off any moment. Δt = 1 s, the
// ring car measured standing 10 m before the merge, Table 1 otherwise: with the earlier rule the
// planner held the ego (-2, -1 or 0 m/s²) in 6 of 6 seeds; now it enters in every seed.
TEST(EgoOnJunction, EgoStandingOnTheJunctionEntersAheadOfTheRingCarWaitingForIt) {
  const auto paths = ring_entry_paths_with_lanes();
  ModelConfig config;
  config.dt_s = 1.0;
  const IntersectionModel model(paths, 1, config);
  State s = creeping_ego(kEntryMerge_m - 0.5 - kEntryJunction_m);
  s.others[0].p_m = kRingMerge_m - 10.0 - 2.5;
  s.others[0].v_mps = 0.0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    pomdp::SolverConfig solver_config;
    solver_config.seed = seed;
    Belief belief(model, solver_config.particles);
    core::Rng rng(seed * 31 + 7);
    VehicleMeasurement z;
    z.id = "ring";
    const auto& line = paths.paths[0].centreline;
    z.position_m = line.position(s.others[0].p_m);
    z.heading = line.heading(s.others[0].p_m);
    z.velocity_mps = 0.0 * z.heading;
    belief.update(s.ego_p_m, 0.0, 0.0, {z}, rng);
    pomdp::AbtSolver<IntersectionModel> solver(model, solver_config);
    solver.reset(belief.particles());
    EXPECT_GT(model.action_accel_mps2(solver.plan().action), 0.0) << "seed " << seed;
  }
}

}  // namespace
}  // namespace crossplan::model
