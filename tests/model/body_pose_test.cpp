// Vehicle bodies as SUMO places them (PathTable::body_pose): the box on the chord from the back to
// the front on the path, which in a tight turn lies well inside the centreline (town-228: the
// ego's U-turn, 1.6 m radius, reached into the opposite lane a metre before the model's
// centreline box did, and a priority car turning into that lane hit it).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "crossplan/model/intersection_model.hpp"
#include "crossplan/model/path_table.hpp"
#include "model/support/noise_free_config.hpp"
#include "model/support/synthetic_paths.hpp"

namespace crossplan::model {
namespace {

constexpr double kUturnRadius_m = 1.6;

// Path 0 "U": east along y = 0 to (0, 0), a U-turn to the left on kUturnRadius_m, then west along
// y = 3.2. Path 1 "W": west along y = 3.2 from x = 40, the lane the U-turn ends on.
road::PathSet uturn_paths() {
  auto uturn = testing::straight({-50.0, 0.0}, {0.0, 0.0});
  testing::append_arc(uturn, kUturnRadius_m, std::numbers::pi);
  testing::append_straight(uturn, 30.0);
  road::PathSet set;
  set.junctions = {"U"};
  for (auto [id, line] :
       {std::pair{"U", uturn}, std::pair{"W", testing::straight({40.0, 3.2}, {-30.0, 3.2})}}) {
    road::RoadPath path{id,  "",  "", {}, geometry::Path(line), testing::kSpeedLimit_mps,
                        0.0, 0.0, {}, {}};
    path.area_exit_m = path.centreline.length();
    set.paths.push_back(path);
  }
  set.overlap_coefficient = {1.0, 1.0};
  return set;
}

TEST(BodyPose, IsTheChordBetweenBackAndFront) {
  auto line = testing::straight({0.0, 0.0}, {50.0, 0.0});
  testing::append_arc(line, 10.0, 0.5 * std::numbers::pi);
  testing::append_straight(line, 50.0);
  const geometry::Path path(line);
  const PathTable table(path, 0.5);
  // On the straight: the centreline pose.
  const PathPose straight = table.body_pose(20.0, 5.0);
  EXPECT_NEAR(straight.x_m, 20.0, 1e-6);
  EXPECT_NEAR(straight.y_m, 0.0, 1e-6);
  EXPECT_NEAR(straight.hx, 1.0, 1e-6);
  // Mid-arc (p = 50 + 5π/2): the centre lies r (1 - cos(L / 2r)) = 0.31 m inside the arc, the
  // heading is the tangent there (by symmetry).
  const double mid = 50.0 + 0.25 * std::numbers::pi * 10.0;
  const PathPose body = table.body_pose(mid, 5.0);
  const core::Vec2 centre_of_turn(50.0, 10.0);
  const double from_centre = (core::Vec2(body.x_m, body.y_m) - centre_of_turn).norm();
  EXPECT_NEAR(10.0 - from_centre, 10.0 * (1.0 - std::cos(0.25)), 0.01);
  const core::Vec2 tangent = path.heading(mid);
  EXPECT_NEAR(body.hx * tangent.x() + body.hy * tangent.y(), 1.0, 1e-4);
  EXPECT_NEAR(std::hypot(body.hx, body.hy), 1.0, 1e-9);
  // Before the path's start the back is on the start's tangent: a straight box again.
  const PathPose start = table.body_pose(0.5, 5.0);
  EXPECT_NEAR(start.x_m, 0.5, 1e-6);
  EXPECT_NEAR(start.y_m, 0.0, 1e-6);
}

// The ego's front at the U-turn's apex, its back on the straight before it: SUMO's box reaches
// 2.5 m across, into the lane the U-turn ends on, where a car stands; the centreline box (centre
// at the start of the arc, pointing east) stays within 0.9 m of y = 0 and misses it.
ModelConfig sumo_bodies(int on) {
  ModelConfig config = testing::noise_free_config();
  config.sumo_bodies = on;
  return config;
}

TEST(BodyPose, AUturningBoxReachesIntoTheOppositeLane) {
  const IntersectionModel model(uturn_paths(), 0, sumo_bodies(1));
  State s;
  s.ego_p_m = 50.0 + 0.5 * std::numbers::pi * kUturnRadius_m - 2.5;  // front at the apex
  s.ego_v_mps = 2.0;
  s.num_others = 1;
  s.others[0].path = 1;
  s.others[0].p_m = 39.0;  // centre at x = 1, on y = 3.2
  s.others[0].v_mps = 0.0;
  const geometry::OrientedBox ego = model.ego_box(s);
  EXPECT_GT(ego.centre.y(), 0.6);
  EXPECT_TRUE(model.crashed(s));
  // The paper's box (model.sumo_bodies = 0) misses it.
  const IntersectionModel paper(uturn_paths(), 0, sumo_bodies(0));
  EXPECT_FALSE(paper.crashed(s));
  // Two metres further back along the straight the chord is short of that lane: no crash.
  s.ego_p_m -= 2.0;
  EXPECT_FALSE(model.crashed(s));
}

// A vehicle measured mid-U-turn as SUMO reports it (its chord's midpoint, 1 m and more inside the
// centreline, and the chord's heading) is associated with the U-turn at its true arc length.
TEST(BodyPose, AUturningVehicleIsAssociatedWhereItIs) {
  const IntersectionModel model(uturn_paths(), 1, sumo_bodies(1));
  const double p = 50.0 + 0.5 * std::numbers::pi * kUturnRadius_m;  // centre at the apex
  OtherVehicle v;
  v.path = 0;
  v.p_m = p;
  v.v_mps = 2.0;
  const VehicleObservation o = model.expected_observation(v);
  VehicleMeasurement z;
  z.id = "u";
  z.position_m = {o.x_m, o.y_m};
  z.heading = {o.hx, o.hy};
  z.velocity_mps = {o.vx_mps, o.vy_mps};
  z.length_m = 5.0;
  z.width_m = 1.8;
  EXPECT_GT((z.position_m - model.path_set().paths[0].centreline.position(p)).norm(), 1.0);
  const IntersectionModel::Association a = model.associate(z);
  EXPECT_NEAR(a.p_m[0], p, 0.1);
  EXPECT_GT(a.intention[0], 0.0);
}

}  // namespace
}  // namespace crossplan::model
