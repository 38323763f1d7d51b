// The safety shield (model/shield.hpp) on hand-built paths: the leader rule brakes beyond the
// action set for a vehicle that may be ahead on ANY path a measurement is associated with, the
// yield rule brakes only at the last point where the ego can still stop before its yield zone and
// only for a foe with enough probability, and past that point it does not brake at all.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "crossplan/core/error.hpp"
#include "crossplan/model/shield.hpp"
#include "model/support/measured_on_line.hpp"
#include "model/support/noise_free_config.hpp"
#include "model/support/synthetic_paths.hpp"

namespace crossplan::model {
namespace {

constexpr double kHalf_m = 2.5;  // half the 5 m boxes
constexpr int kHold = 2;         // action 0 m/s² of {-2, -1, 0, 1}

// `count` particles with the ego at (ego_p, ego_v); `foes` of them hold one vehicle on `path` at
// p_m doing v_mps, the rest hold it on `elsewhere` (same p_m and v).
std::vector<State> particles(double ego_p_m, double ego_v_mps, int path, double p_m, double v_mps,
                             int foes, int count = 100, int elsewhere = -1) {
  std::vector<State> out(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) {
    State& s = out[static_cast<std::size_t>(i)];
    s.ego_p_m = ego_p_m;
    s.ego_v_mps = ego_v_mps;
    s.num_others = 1;
    s.others[0].path = i < foes ? path : elsewhere;
    s.others[0].active = i < foes || elsewhere >= 0;
    s.others[0].p_m = p_m;
    s.others[0].v_mps = v_mps;
  }
  return out;
}

// A measurement of a vehicle at arc length p_m on `path`, heading along it at v_mps.
VehicleMeasurement measured(const IntersectionModel& model, int path, double p_m, double v_mps) {
  return testing::measured_on_line(
      model.path_set().paths[static_cast<std::size_t>(path)].centreline, "car", p_m, v_mps);
}

// --- leader rule ---

// A car standing 20 m (bumpers) ahead of the ego doing 12 m/s on its own lane: at the action
// set's -2 m/s² the ego cannot stop (36 m), at its vType 4.5 m/s² it can; the shield brakes
// harder than -2 m/s² but no harder than needed, and only when the car is there.
TEST(Shield, LeaderRuleBrakesBeyondTheActionSetForAMeasuredCarTheBeliefDoesNotHold) {
  const IntersectionModel model(testing::crossing_paths(), 0, testing::noise_free_config());
  const Shield shield(model, {});
  const double ego_p = 40.0;
  const double car_p = ego_p + 2.0 * kHalf_m + 20.0;
  const std::vector<State> none = particles(ego_p, 12.0, 0, 0.0, 0.0, 0);  // nobody tracked
  const std::vector<VehicleMeasurement> car = {measured(model, 0, car_p, 0.0)};
  const ShieldAction a = shield.supervise(ego_p, 12.0, 0.0, kHold, none, car);
  EXPECT_EQ(a.rule, ShieldRule::kLeader);
  EXPECT_EQ(a.action, -1);  // below the action set
  EXPECT_LT(a.accel_mps2, -2.0);
  EXPECT_GE(a.accel_mps2, -4.5);
  // The cap is the safe speed's: from there the ego stops at 4.5 m/s² leader_min_gap_m (2 m)
  // behind the car, and a little less braking would not.
  const auto stop_gap = [&](double accel) {
    double p = 0.0;
    double v = 12.0;
    const double dt = model.config().dt_s;
    p += v * dt + 0.5 * accel * dt * dt;
    v += accel * dt;
    return 20.0 - p - v * v / 9.0;
  };
  EXPECT_NEAR(stop_gap(a.accel_mps2), model.config().leader_min_gap_m, 0.01);
  // No car: the planner's action stands.
  const ShieldAction free = shield.supervise(ego_p, 12.0, 0.0, kHold, none, {});
  EXPECT_EQ(free.rule, ShieldRule::kNone);
  EXPECT_EQ(free.action, kHold);
  EXPECT_DOUBLE_EQ(free.accel_mps2, 0.0);
  // The same car only in the belief's particles counts the same.
  const ShieldAction believed =
      shield.supervise(ego_p, 12.0, 0.0, kHold, particles(ego_p, 12.0, 0, car_p, 0.0, 1), {});
  EXPECT_EQ(believed.rule, ShieldRule::kLeader);
  EXPECT_NEAR(believed.accel_mps2, a.accel_mps2, 1e-9);
}

// Within the action set's range the override is rounded down to an action (the tree can go on).
TEST(Shield, LeaderRuleRoundsDownToAnActionWithinTheSet) {
  const IntersectionModel model(testing::crossing_paths(), 0, testing::noise_free_config());
  const Shield shield(model, {});
  const double ego_p = 40.0;
  // A standing car 13 m ahead: 8 m/s holding for 0.5 s (4 m) then 4.5 m/s² (7.11 m) + 2 m need
  // 13.11 m; at -1 m/s² (3.875 m, then 7.5² / 9 = 6.25 m) 12.125 m.
  const double car_p = ego_p + 2.0 * kHalf_m + 13.0;
  const ShieldAction a = shield.supervise(ego_p, 8.0, 1.0, 3, {}, {measured(model, 0, car_p, 0.0)});
  EXPECT_EQ(a.rule, ShieldRule::kLeader);
  EXPECT_EQ(a.action, 1);  // -1 m/s²: the highest action at most the cap (between -1 and 0)
  EXPECT_DOUBLE_EQ(a.accel_mps2, -1.0);
}

// A U-turn (path 1: west along y = 3.2 from x = 100, a U-turn on a 1.6 m radius at x = 10, then
// east on the ego's lane y = 0) merges into the ego's path 0 from 2 m before its turn on (the
// lanes overlap there), so a car standing there, heading west, is projected ahead of the ego; it
// is across the ego's lane, not on it, and is no leader. The same car after its turn, heading
// east on the ego's lane, is.
road::PathSet uturn_paths() {
  road::PathSet set = testing::crossing_paths();
  std::vector<core::Vec2> line = testing::straight({100.0, 3.2}, {10.0, 3.2});
  testing::append_arc(line, 1.6, M_PI);
  testing::append_straight(line, 90.0);
  set.paths[1].id = "E>U>E";
  set.paths[1].centreline = geometry::Path(line);
  set.paths[1].area_exit_m = set.paths[1].centreline.length();
  const double length = set.paths[1].centreline.length();
  road::Conflict c;
  c.a = 0;
  c.b = 1;
  c.kind = road::ConflictKind::kMerge;
  c.b_from_m = 88.0;
  c.b_to_m = length;
  c.a_from_m = 200.0 - (length - 88.0);
  c.a_to_m = 200.0;
  set.conflicts = {c};
  return set;
}

TEST(Shield, LeaderRuleIgnoresACarAcrossTheEgosLane) {
  const IntersectionModel model(uturn_paths(), 0, testing::noise_free_config());
  const Shield shield(model, {});
  const double ego_p = 95.0;
  // Standing 1 m before its U-turn, heading west: projected about 4 m ahead of the ego's front.
  const std::vector<State> across = particles(ego_p, 8.0, 1, 89.0, 0.0, 100);
  ASSERT_EQ(model.ego_leader(across.front()).vehicle, 0);  // the model's projection
  EXPECT_LT(model.ego_leader(across.front()).gap_m, 5.0);
  EXPECT_EQ(shield.supervise(ego_p, 8.0, 0.0, kHold, across, {measured(model, 1, 89.0, 0.0)}).rule,
            ShieldRule::kNone);
  // 5 m past its turn, heading east on the ego's lane, standing 15 m ahead of the ego's front.
  const double on_lane = model.path_set().paths[1].centreline.length() - 85.0;
  EXPECT_EQ(
      shield.supervise(ego_p, 12.0, 0.0, kHold, particles(ego_p, 12.0, 1, on_lane, 0.0, 100), {})
          .rule,
      ShieldRule::kLeader);
}

// A car standing in the next lane (3.2 m beside the ego's, within the association's 3.5 m, as
// on a two-lane Bologna approach) 1.5 m ahead of the ego's front (less than leader_min_gap_m) is
// beside the ego, not ahead of it: it never holds the ego. The same car half a metre off the
// ego's centreline is ahead of it.
TEST(Shield, LeaderRuleIgnoresACarInTheNextLane) {
  const IntersectionModel model(testing::crossing_paths(), 0, testing::noise_free_config());
  const Shield shield(model, {});
  const double ego_p = 40.0;
  const double car_p = ego_p + 2.0 * kHalf_m + 1.5;
  const auto beside = [&](double offset_m) {
    const geometry::Path lane(testing::straight({-100.0, offset_m}, {100.0, offset_m}));
    return testing::measured_on_line(lane, "car", car_p, 0.0);
  };
  const VehicleMeasurement next_lane = beside(testing::kLaneWidth_m);
  ASSERT_GT(model.associate(next_lane).intention[0], 0.0);  // the association takes it
  const ShieldAction a = shield.supervise(ego_p, 0.0, 1.0, 3, {}, {next_lane});
  EXPECT_EQ(a.rule, ShieldRule::kNone);
  EXPECT_DOUBLE_EQ(a.accel_mps2, 1.0);
  EXPECT_EQ(shield.supervise(ego_p, 0.0, 1.0, 3, {}, {beside(0.5)}).rule, ShieldRule::kLeader);
}

// --- yield rule ---

struct Crossing {
  IntersectionModel model{testing::crossing_paths(), 0, testing::noise_free_config()};
  Shield shield{model, {}};
  double zone_m = model.commit_zones().front().from_m;  // where the ego's front must stop
  // The ego's centre with its front `room_m` before the zone.
  double ego_at(double room_m) const { return zone_m - room_m - kHalf_m; }
  // A priority car on path 1 with its front `time_s` at v_mps before its interval (98.4 m).
  static double car_at(double time_s, double v_mps) { return 98.4 - kHalf_m - time_s * v_mps; }
};

// At 10 m/s with its front 14 m before the zone the ego could stop at 4.5 m/s² (11.1 m), but not
// after another 0.5 s at 0 m/s² (9 m left): the last moment. A priority car 2 s out would be in
// the crossing with it: the shield brakes to stop at the zone (10² / 28 = 3.57 m/s²).
TEST(Shield, YieldRuleBrakesAtTheLastPointToStopForAPriorityCar) {
  const Crossing c;
  ASSERT_EQ(c.model.commit_zones().size(), 1u);
  const double ego_p = c.ego_at(14.0);
  const std::vector<State> car = particles(ego_p, 10.0, 1, Crossing::car_at(2.0, 10.0), 10.0, 100);
  const ShieldAction a = c.shield.supervise(ego_p, 10.0, 0.0, kHold, car, {});
  EXPECT_EQ(a.rule, ShieldRule::kYield);
  EXPECT_EQ(a.action, -1);
  EXPECT_NEAR(a.accel_mps2, -100.0 / 28.0, 1e-9);
  // A car 10 s out is no conflict: the ego crosses (about 2 s) well before it.
  const std::vector<State> far = particles(ego_p, 10.0, 1, Crossing::car_at(10.0, 10.0), 10.0, 100);
  EXPECT_EQ(c.shield.supervise(ego_p, 10.0, 0.0, kHold, far, {}).rule, ShieldRule::kNone);
}

// Before the last point the planner keeps its freedom: 40 m out, 0 m/s² for 0.5 s still leaves
// room to stop, so the shield lets it be whatever is coming.
TEST(Shield, YieldRuleLeavesThePlannerFreeBeforeTheLastPoint) {
  const Crossing c;
  const double ego_p = c.ego_at(40.0);
  const std::vector<State> car = particles(ego_p, 10.0, 1, Crossing::car_at(2.0, 10.0), 10.0, 100);
  const ShieldAction a = c.shield.supervise(ego_p, 10.0, 0.0, kHold, car, {});
  EXPECT_EQ(a.rule, ShieldRule::kNone);
  EXPECT_DOUBLE_EQ(a.accel_mps2, 0.0);
}

// Past the point of no return (8 m before the zone at 10 m/s: 11.1 m needed at 4.5 m/s²) the ego
// is committed: no braking for the zone, it goes on.
TEST(Shield, YieldRuleDoesNotBrakePastThePointOfNoReturn) {
  const Crossing c;
  const double ego_p = c.ego_at(8.0);
  const std::vector<State> car = particles(ego_p, 10.0, 1, Crossing::car_at(1.0, 10.0), 10.0, 100);
  const ShieldAction a = c.shield.supervise(ego_p, 10.0, 1.0, 3, car, {});
  EXPECT_EQ(a.rule, ShieldRule::kNone);
  EXPECT_DOUBLE_EQ(a.accel_mps2, 1.0);
}

// The foe counts with at least 5 % of the particles (policy_gap's share): 3 % do not stop the
// ego, 10 % do.
TEST(Shield, YieldRuleCountsAFoeWithFivePercentOfTheParticles) {
  const Crossing c;
  const double ego_p = c.ego_at(14.0);
  const double car_p = Crossing::car_at(2.0, 10.0);
  // The rest of the particles have the car gone (inactive).
  EXPECT_EQ(
      c.shield.supervise(ego_p, 10.0, 0.0, kHold, particles(ego_p, 10.0, 1, car_p, 10.0, 3), {})
          .rule,
      ShieldRule::kNone);
  EXPECT_EQ(
      c.shield.supervise(ego_p, 10.0, 0.0, kHold, particles(ego_p, 10.0, 1, car_p, 10.0, 10), {})
          .rule,
      ShieldRule::kYield);
}

// A standing ego at the zone is held (0 m/s²) while a priority car comes, and released once it
// has passed.
TEST(Shield, YieldRuleHoldsAStandingEgoUntilThePriorityCarHasPassed) {
  const Crossing c;
  const double ego_p = c.ego_at(0.1);
  const ShieldAction held = c.shield.supervise(
      ego_p, 0.0, 1.0, 3, particles(ego_p, 0.0, 1, Crossing::car_at(3.0, 10.0), 10.0, 100), {});
  EXPECT_EQ(held.rule, ShieldRule::kYield);
  EXPECT_EQ(held.action, kHold);
  EXPECT_DOUBLE_EQ(held.accel_mps2, 0.0);
  const double passed = 101.6 + kHalf_m + 0.5;
  EXPECT_EQ(
      c.shield.supervise(ego_p, 0.0, 1.0, 3, particles(ego_p, 0.0, 1, passed, 10.0, 100), {}).rule,
      ShieldRule::kNone);
}

TEST(Shield, RejectsImpossibleSettings) {
  const IntersectionModel model(testing::crossing_paths(), 0, testing::noise_free_config());
  EXPECT_THROW(Shield(model, {0.0, 1.0, 0.05}), core::Error);
  EXPECT_THROW(Shield(model, {4.5, -1.0, 0.05}), core::Error);
  EXPECT_THROW(Shield(model, {4.5, 1.0, 0.0}), core::Error);
}

}  // namespace
}  // namespace crossplan::model
