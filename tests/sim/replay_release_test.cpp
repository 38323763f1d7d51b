// When replayed traffic hands a vehicle back to SUMO's driver (sim/replay_release.hpp): only
// when the ego, not the recording, made its recorded move unsafe.
#include "crossplan/sim/replay_release.hpp"

#include <gtest/gtest.h>

namespace crossplan::sim {
namespace {

// A 5 m × 1.8 m car heading east (+x) at x with speed v, decel 4.5 m/s².
sumo::VehicleSnapshot car(double x, double v, double heading_rad = 0.0, double y = 0.0) {
  sumo::VehicleSnapshot s;
  s.centre_m = core::Vec2(x, y);
  s.heading_rad = heading_rad;
  s.speed_mps = v;
  s.length_m = 5.0;
  s.width_m = 1.8;
  s.decel_mps2 = 4.5;
  return s;
}

TEST(RearMargin, IsTheGapMinusBrakingHeadwayAndOneMetre) {
  // Follower at 9 m/s, 12 m bumper to bumper behind a standing leader: 12 - 81/9 - 4.5 - 1.
  const auto m = rear_margin_m(car(0.0, 9.0), car(17.0, 0.0));
  ASSERT_TRUE(m.has_value());
  EXPECT_NEAR(*m, 12.0 - 9.0 - 4.5 - 1.0, 1e-9);
  // As fast as the leader: no braking term.
  EXPECT_NEAR(*rear_margin_m(car(0.0, 9.0), car(17.0, 9.0)), 12.0 - 4.5 - 1.0, 1e-9);
  // Not behind the leader in its lane: ahead of it, beside it, or crossing it.
  EXPECT_FALSE(rear_margin_m(car(20.0, 9.0), car(17.0, 0.0)));
  EXPECT_FALSE(rear_margin_m(car(0.0, 9.0, 0.0, 2.0), car(17.0, 0.0)));
  EXPECT_FALSE(rear_margin_m(car(0.0, 9.0, 1.2), car(17.0, 0.0)));
}

TEST(MustRelease, OnlyWhenTheEgoMadeTheRecordedMoveUnsafe) {
  const auto follower = car(0.0, 9.0);    // its recorded pose after the step
  const auto ego_close = car(10.0, 0.0);  // 5 m ahead, standing: margin -9.5 m
  const auto ego_far = car(40.0, 9.0);    // well ahead
  // No recorded ego (it had left the net in the recording): the margin alone decides.
  EXPECT_TRUE(must_release(follower, ego_close, std::nullopt));
  EXPECT_FALSE(must_release(follower, ego_far, std::nullopt));
  // The ego exactly where (and as fast as) it was recorded: the recorded move is as safe as it
  // was in SUMO's own run, even with a negative margin (planner.kind=sumo in replay traffic).
  EXPECT_FALSE(must_release(follower, ego_close, ego_close));
  // The ego ahead of or faster than its recorded self: safer than recorded, not released.
  EXPECT_FALSE(must_release(follower, car(10.5, 0.0), ego_close));
  EXPECT_FALSE(must_release(follower, car(10.0, 2.0), ego_close));
  // The ego behind or slower than its recorded self, with a negative margin: released.
  EXPECT_TRUE(must_release(follower, ego_close, car(12.0, 0.0)));
  EXPECT_TRUE(must_release(follower, ego_close, car(10.0, 3.0)));
  // The recorded ego was not in the follower's lane (it had turned away): released.
  EXPECT_TRUE(must_release(follower, ego_close, car(10.0, 0.0, 1.5, 6.0)));
  // A positive margin never releases.
  EXPECT_FALSE(must_release(follower, ego_far, car(60.0, 9.0)));
}

// Bologna XXI_Aprile_12_169 replay seed 3 (issue 9): our ego creeps (2.5 m/s) from its yield line
// into the ring merge 4 m ahead of a ring car (priority) while SUMO's recorded ego still stood at
// the yield line behind it; the ring car's recorded braking was for the queue ahead of it on the
// ring, not for any ego. That is the ego taking a gap the priority car never gave: the paper's
// protocol (replayed cars ignore the ego) counts it against the planner, so it is not released,
// whatever the angle at which the ego is merging. Release is for a vehicle that runs into the ego
// in its own lane because the recording had the ego elsewhere.
TEST(MustRelease, NotForAPriorityCarTheEgoMergesInFrontOf) {
  const auto ring_car = car(0.0, 3.7);  // its recorded pose after the step, on the ring (east)
  const auto recorded_ego = car(3.0, 0.0, 1.1, -6.0);  // standing at its yield line, 60° off
  for (const double heading : {1.35, 1.1, 0.9}) {      // 77°..52° into the merge
    EXPECT_FALSE(must_release(ring_car, car(5.0, 2.5, heading, -1.5), recorded_ego)) << heading;
  }
}

}  // namespace
}  // namespace crossplan::sim
