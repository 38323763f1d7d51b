// Gap acceptance at merges where the ego yields (issue 8; model.commit_to_merges,
// intersection_model § Commitment). Generated roundabout3 net 2 seed 2 and roundabout5 net 1 seed
// 1: the ego entered ahead of a ring car that stayed on the ring, which braked at 9 (5.02) m/s².
// With a spread belief (P(stays) = 2/3, model.tie_path_odds = 1) the planner still went: the model
// did predict the -9 m/s² of the ring car, but one emergency brake cost about 2000 (courtesy), less
// than waiting for it, and the tree valued braking poorly (its episodes after braking accelerated
// into the car). Entering now needs a gap in every root particle.
#include <gtest/gtest.h>

#include "crossplan/model/intersection_model.hpp"
#include "crossplan/pomdp/abt_solver.hpp"
#include "model/support/noise_free_config.hpp"
#include "model/support/synthetic_paths.hpp"

namespace crossplan::model {
namespace {

constexpr double kJunctionEntry_m = 90.0;  // the ego's internal lane starts here
constexpr double kRingMerge_m = 108.0;     // merge_paths: the merge start on the ring (path 0)

// merge_paths as a roundabout entry: the ring (path 0) has priority; the ego's path (1) enters
// the junction at 90 m, 13.7 m before the merge (103.708 m).
road::PathSet entry_paths() {
  road::PathSet paths = testing::merge_paths();
  paths.conflicts[0].priority = road::Priority::kA;
  road::RoadPath& entry = paths.paths[1];
  entry.lanes = {"S_0", ":M_0_0", "E_0"};
  entry.lane_start_m = {0.0, kJunctionEntry_m, 110.0};
  return paths;
}

ModelConfig merging(int commit_to_merges = 1) {
  ModelConfig c = testing::noise_free_config();
  c.commit_to_merges = commit_to_merges;
  c.a_lat_max_mps2 = 5.5;  // the turn at about 7 m/s, as the generated junctions
  return c;
}

// The ego at 7 m/s with its front 13 m before the zone (1 m before the junction entry): braking
// at -2 m/s² it stops before it; after any other action it no longer can.
State approaching(double ring_front_to_merge_m, double ring_v_mps = 8.0) {
  State s;
  s.ego_p_m = kJunctionEntry_m - 1.0 - 13.0 - 2.5;
  s.ego_v_mps = 7.0;
  s.num_others = 1;
  s.others[0].path = 0;
  s.others[0].p_m = kRingMerge_m - ring_front_to_merge_m - 2.5;
  s.others[0].v_mps = ring_v_mps;
  return s;
}

std::vector<bool> legal(const IntersectionModel& model, const State& s) {
  std::vector<bool> out;
  for (int a = 0; a < model.num_actions(); ++a) {
    out.push_back(model.is_legal(s, a));
  }
  return out;
}

const std::vector<bool> kAll = {true, true, true, true};
const std::vector<bool> kBrakeOnly = {true, false, false, false};  // actions -2, -1, 0, +1

TEST(MergeGap, ZoneFromTheJunctionEntryToTheMerge) {
  const IntersectionModel model(entry_paths(), 1, merging());
  ASSERT_EQ(model.merge_zones().size(), 1u);
  const auto& z = model.merge_zones()[0];
  EXPECT_NEAR(z.from_m, kJunctionEntry_m - 1.0, 1e-9);  // commit_stop_margin_m
  EXPECT_NEAR(z.to_m, entry_paths().conflicts[0].b_from_m, 1e-9);
  ASSERT_EQ(z.foes.size(), 1u);
  EXPECT_EQ(z.foes[0].path, 0);
  EXPECT_NEAR(z.foes[0].from_m, kRingMerge_m, 1e-9);
  // On the ring (the priority path) the ego yields to nobody: no merge zone.
  EXPECT_TRUE(IntersectionModel(entry_paths(), 0, merging()).merge_zones().empty());
}

TEST(MergeGap, NoCommittingAheadOfAPriorityCarThatWouldHaveToBrakeHard) {
  const IntersectionModel model(entry_paths(), 1, merging());
  // 20 m out at 8 m/s: it reaches the merge about when the ego does.
  EXPECT_EQ(legal(model, approaching(20.0)), kBrakeOnly);
  // 80 m out: room enough to follow the ego at a comfortable deceleration.
  EXPECT_EQ(legal(model, approaching(80.0)), kAll);
  // Past the merge (ahead of the ego on the ring), or standing: no constraint.
  EXPECT_EQ(legal(model, approaching(-6.0)), kAll);
  EXPECT_EQ(legal(model, approaching(20.0, 0.0)), kAll);
  // The old rule: every action legal.
  EXPECT_EQ(legal(IntersectionModel(entry_paths(), 1, merging(0)), approaching(20.0)), kAll);
}

TEST(MergeGap, OnceCommittedTheRuleNoLongerBinds) {
  const IntersectionModel model(entry_paths(), 1, merging());
  State s = approaching(20.0);
  s.ego_p_m += 4.0;  // even -2 m/s² cannot stop it before the zone: nothing to decide
  EXPECT_EQ(legal(model, s), kAll);
}

TEST(MergeGap, CommittedItGoesOnRatherThanCreepIn) {
  // Generated roundabout5 net 2 seed 2: committed at walking pace, it crept towards the merge at
  // 0.5-1 m/s while a ring car closed up, and that car braked at 9 m/s².
  const IntersectionModel model(entry_paths(), 1, merging());
  State s = approaching(80.0);
  s.ego_p_m = kJunctionEntry_m - 1.0 + 0.5 - 2.5;  // its front 0.5 m into the zone
  s.ego_v_mps = 1.0;
  EXPECT_EQ(legal(model, s), (std::vector<bool>{false, false, false, true}));
  // Its front at the merge: the rule is done.
  s.ego_p_m = entry_paths().conflicts[0].b_from_m - 2.5;
  EXPECT_EQ(legal(model, s), kAll);
}

// The planner's first action when `coming` of every `of` root particles have the ring car coming
// (20 m out unless told) and in the others it has left (it took an exit before the merge).
double first_accel_with_the_car_maybe_coming(int commit_to_merges,
                                             double courtesy_margin_mps2 = 0.0, int coming = 2,
                                             int of = 3, double ring_front_to_merge_m = 20.0) {
  ModelConfig model_config = merging(commit_to_merges);
  model_config.courtesy_margin_mps2 = courtesy_margin_mps2;
  const IntersectionModel model(entry_paths(), 1, model_config);
  pomdp::SolverConfig config;
  config.episodes_per_step = 500;
  config.seed = 5;
  std::vector<State> particles;
  for (int k = 0; k < config.particles; ++k) {
    State s = approaching(ring_front_to_merge_m);
    s.others[0].active = (k + 1) * coming / of > k * coming / of;
    particles.push_back(s);
  }
  pomdp::AbtSolver<IntersectionModel> solver(model, config);
  solver.reset(particles);
  return model.action_accel_mps2(solver.plan().action);
}

TEST(MergeGap, PlannerBrakesForAPriorityCarThatMayStillCome) {
  EXPECT_EQ(first_accel_with_the_car_maybe_coming(1), -2.0);
  // The old rule: it goes (the model has the ring car brake at up to -9 m/s² behind it).
  EXPECT_GE(first_accel_with_the_car_maybe_coming(0), 0.0);
}

// model.courtesy_margin_mps2 without the gap acceptance: the ring car 40 m out at 8 m/s in 3 of 10
// root particles (generated roundabout3 net 2 seed 2: P 0.28 on the staying paths) reaches the
// merge just after an ego that goes, and the model has it brake at -9 m/s² for one step. Counted
// from its decel (4.5), that emergency brake costs 100 x 4.5² ~ 2000, x 0.3 less than waiting:
// the ego goes. Counted from 3 m/s² below decel (100 x 7.5² ~ 5600), it waits. With the car 5 m
// farther out it still goes with the margin: not every follower makes it wait.
TEST(MergeGap, CourtesyMarginWaitsForAPriorityCarThatMayBeForcedToEmergencyBrake) {
  EXPECT_GE(first_accel_with_the_car_maybe_coming(0, 0.0, 3, 10, 40.0), 0.0);
  EXPECT_EQ(first_accel_with_the_car_maybe_coming(0, 3.0, 3, 10, 40.0), -2.0);
  EXPECT_GE(first_accel_with_the_car_maybe_coming(0, 3.0, 3, 10, 45.0), 0.0);
}

}  // namespace
}  // namespace crossplan::model
