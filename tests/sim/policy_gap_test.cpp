// planner.kind = gap (src/sim/policy_gap.cpp) through the Controller on a hand-built crossing,
// against hand-computed cases: a priority car 3 s from the ego's yield zone stops the ego at its
// yield line, one 5 s out lets it go; past the line the ego is committed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "crossplan/sim/controller.hpp"
#include "sim/support/roundabout_fixture.hpp"

namespace crossplan::sim {
namespace {

// Path 0 "W>E" (-100, 0) -> (100, 0), the ego's, yields to path 1 "S>N" (0, -100) -> (0, 100) in
// the zone [98.4, 101.6] on both (3.2 m lanes), speed limits 10 m/s.
road::PathSet crossing() {
  const auto line = [](core::Vec2 from, core::Vec2 to) {
    std::vector<core::Vec2> points;
    for (int i = 0; i <= 200; ++i) {
      points.push_back(from + (to - from) * (i / 200.0));
    }
    road::RoadPath path{"", "", "", {}, geometry::Path(points), 10.0, 0.0, 200.0, {}, {}};
    return path;
  };
  road::PathSet set;
  set.junctions = {"C"};
  set.paths = {line({-100.0, 0.0}, {100.0, 0.0}), line({0.0, -100.0}, {0.0, 100.0})};
  set.paths[0].id = "W>E";
  set.paths[1].id = "S>N";
  set.conflicts.push_back(
      {0, 1, road::ConflictKind::kCross, 98.4, 101.6, 98.4, 101.6, road::Priority::kB});
  set.overlap_coefficient = {1.0, 1.0};
  return set;
}

constexpr double kLine_m = 98.4;  // the ego's yield line (its front stops before it)
constexpr double kHalf_m = 2.5;   // half the 5 m boxes

// The car on path 1 with its front `time_s` at v_mps before the zone.
model::VehicleMeasurement priority_car(const road::PathSet& paths, double time_s, double v_mps) {
  const double p = kLine_m - kHalf_m - time_s * std::max(v_mps, 1.0);
  return testing::measured_on_path(paths, "car", 1, p, v_mps);
}

PlannerConfig gap_planner() {
  PlannerConfig planner;
  planner.kind = "gap";
  return planner;
}

struct GapFixture {
  road::PathSet paths = crossing();
  model::IntersectionModel model{paths, 0, model::ModelConfig{}};
};

// The ego stands with its front d_min (1 m) before the line: the IDM holds it there while the
// gap is too short, and accelerates at the action set's maximum (1 m/s²) once it is long enough.
TEST(GapPolicy, StopsForAPriorityCarThreeSecondsOutAndGoesAtFive) {
  const GapFixture f;
  const double ego_p = kLine_m - 1.0 - kHalf_m;
  for (const double v : {10.0, 6.0}) {
    Controller at_three(f.model, gap_planner(), 1, 2);
    const Decision stop = at_three.decide(ego_p, 0.0, {priority_car(f.paths, 3.0, v)});
    EXPECT_FALSE(stop.sumo_drives);
    EXPECT_LE(stop.accel_mps2, 1e-9) << v;
    EXPECT_EQ(stop.episodes, 0);
    Controller at_five(f.model, gap_planner(), 1, 2);
    EXPECT_DOUBLE_EQ(at_five.decide(ego_p, 0.0, {priority_car(f.paths, 5.0, v)}).accel_mps2, 1.0)
        << v;
  }
  // The critical gap is planner.critical_gap_s: at 2.5 s the 3 s car is far enough.
  PlannerConfig shorter = gap_planner();
  shorter.critical_gap_s = 2.5;
  Controller with_shorter(f.model, shorter, 1, 2);
  EXPECT_DOUBLE_EQ(with_shorter.decide(ego_p, 0.0, {priority_car(f.paths, 3.0, 10.0)}).accel_mps2,
                   1.0);
}

// Closed loop on the point-mass kinematics (0.1 s steps, Δt 0.5 s): from 8 m/s 70 m before the
// line, a priority car standing 2 m before the zone (2 s at the 1 m/s floor) holds the ego
// before the line for good; without it the ego drives through.
struct Approach {
  double max_front_m = -1e9;
  double final_v_mps = 0.0;
  double final_front_m = 0.0;
};

Approach approach(const GapFixture& f, bool car) {
  Controller controller(f.model, gap_planner(), 1, 2);
  double p = 30.0;
  double v = 8.0;
  Approach out;
  for (int period = 0; period < 120 && p < 180.0; ++period) {
    std::vector<model::VehicleMeasurement> z;
    if (car) {
      z.push_back(priority_car(f.paths, 2.0, 0.0));
    }
    const double a = controller.decide(p, v, z).accel_mps2;
    for (int i = 0; i < 5; ++i) {
      const double v_next = std::max(0.0, v + a * 0.1);
      p += 0.5 * (v + v_next) * 0.1;
      v = v_next;
      out.max_front_m = std::max(out.max_front_m, p + kHalf_m);
    }
  }
  out.final_v_mps = v;
  out.final_front_m = p + kHalf_m;
  return out;
}

TEST(GapPolicy, ClosedLoopStopsAtTheYieldLineWhileThePriorityCarIsThere) {
  const GapFixture f;
  const Approach blocked = approach(f, true);
  EXPECT_LT(blocked.max_front_m, kLine_m);
  EXPECT_GT(blocked.final_front_m, kLine_m - 1.5);  // it came up to the line (d_min = 1 m)
  EXPECT_LT(blocked.final_v_mps, 0.05);
  const Approach free = approach(f, false);
  EXPECT_GT(free.final_front_m, 180.0);
}

// Past the line the ego is committed: a priority car 1 s out does not stop it in the crossing.
TEST(GapPolicy, CommittedPastTheLine) {
  const GapFixture f;
  Controller controller(f.model, gap_planner(), 1, 2);
  const Decision d =
      controller.decide(kLine_m + 0.5 - kHalf_m, 5.0, {priority_car(f.paths, 1.0, 10.0)});
  EXPECT_GT(d.accel_mps2, 0.0);
}

}  // namespace
}  // namespace crossplan::sim
