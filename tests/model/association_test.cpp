// Association of measurements with paths (issue 8 item 2): heading and lane gates.
#include "crossplan/model/association.hpp"

#include <gtest/gtest.h>

#include "crossplan/model/belief.hpp"
#include "crossplan/model/intersection_model.hpp"
#include "model/support/synthetic_paths.hpp"

namespace crossplan::model {
namespace {

// A two-way road W-E through a junction at x = 0: path 0 "W>E" on the southern lane (the ego's,
// y = -1.6, from x = -100), path 1 "E>W" on the northern lane (y = +1.6) from x = 100 whose
// run-out ends at x = -30. Both carry their SUMO-like lane ids.
road::PathSet two_way_paths() {
  road::PathSet set;
  set.junctions = {"C"};
  auto make = [](const char* id, std::vector<core::Vec2> line, std::vector<std::string> lanes,
                 std::vector<double> starts) {
    road::RoadPath path{id,   "",  "",  std::move(lanes),  geometry::Path(line),
                        10.0, 0.0, 0.0, std::move(starts), {}};
    path.area_entry_m = 95.0;
    path.area_exit_m = 105.0;
    return path;
  };
  set.paths.push_back(make("W>E", testing::straight({-100.0, -1.6}, {100.0, -1.6}),
                           {"W_in_0", ":C_0_0", "E_out_0"}, {0.0, 95.0, 105.0}));
  set.paths.push_back(make("E>W", testing::straight({100.0, 1.6}, {-30.0, 1.6}),
                           {"E_in_0", ":C_1_0", "W_out_0"}, {0.0, 95.0, 105.0}));
  set.overlap_coefficient = {1.0, 1.0};
  return set;
}

// A car on W_out (the northern lane, driving west) at x, beyond the E>W path's run-out.
VehicleMeasurement leaving_car(double x, double v, const std::string& lane = "") {
  VehicleMeasurement z;
  z.id = "away";
  z.position_m = {x, 1.6};
  z.heading = {-1.0, 0.0};
  z.velocity_mps = {-v, 0.0};
  z.lane_id = lane;
  return z;
}

TEST(Association, CarLeavingOnTheOppositeLaneIsNotPlacedOnTheEgoLane) {
  const auto paths = two_way_paths();
  const IntersectionModel model(paths, 0, ModelConfig{});
  // 3.2 m from the ego's lane (within max_path_distance_m), 30 m past the run-out of its own.
  for (const std::string lane : {"", "W_out_0"}) {
    const auto p = model.intention_distribution(leaving_car(-60.0, 8.0, lane));
    EXPECT_EQ(p[0], 0.0) << "lane '" << lane << "'";
    EXPECT_EQ(p[1], 0.0) << "lane '" << lane << "'";
  }
  // Lane alone rules it out too (heading gate off: the paper's association).
  ModelConfig lanes_only;
  lanes_only.association_by_lane = 1;
  lanes_only.association_max_heading_deg = 180.0;
  const IntersectionModel by_lane(paths, 0, lanes_only);
  EXPECT_EQ(by_lane.intention_distribution(leaving_car(-60.0, 8.0, "W_out_0"))[0], 0.0);
  // Without either gate the car is the phantom of issue 8: on the ego's lane, heading east.
  lanes_only.association_by_lane = 0;
  const IntersectionModel paper(paths, 0, lanes_only);
  EXPECT_NEAR(paper.intention_distribution(leaving_car(-60.0, 8.0, "W_out_0"))[0], 1.0, 1e-12);

  // The belief does not track it.
  Belief belief(model, 100);
  core::Rng rng(1);
  belief.update(20.0, 8.0, 0.0, {leaving_car(-60.0, 8.0)}, rng);
  EXPECT_TRUE(belief.tracked_ids().empty());
  EXPECT_EQ(belief.last_update().ignored, 1);
}

TEST(Association, LaneGateKeepsTheMeasuredLanesPaths) {
  const auto paths = testing::fork_paths();  // hand-built without lanes: the lane gate is off
  ModelConfig config;
  config.association_by_lane = 1;
  std::vector<char> mask;
  VehicleMeasurement z;
  z.lane_id = "anything";
  lane_gate(paths, config, z, mask);
  EXPECT_EQ(mask, std::vector<char>(3, 1));
  const auto two_way = two_way_paths();
  lane_gate(two_way, config, z, mask);
  EXPECT_EQ(mask, (std::vector<char>{0, 0}));
  z.lane_id = ":C_1_0";
  lane_gate(two_way, config, z, mask);
  EXPECT_EQ(mask, (std::vector<char>{0, 1}));
  config.association_by_lane = 0;
  lane_gate(two_way, config, z, mask);
  EXPECT_EQ(mask, (std::vector<char>{1, 1}));
  EXPECT_NEAR(heading_gate_cos(ModelConfig{}), 0.5, 1e-12);  // 60°
}

// A bus lane's paths are for buses (road::RoadPath::vclasses): a car on lanes a bus path shares
// with car paths (Bologna's ring) is never put on the bus path; a bus, or a vehicle of unknown
// class, may be on either. Without the class gate the cars on Bologna's ring were spread over the
// bus paths from 77[0]_0 that run along it.
TEST(Association, ClassGateKeepsCarsOffBusPaths) {
  auto paths = testing::fork_paths();  // S>N and S>E share their first 90 m
  paths.paths[1].vclasses = road::vclass_bit("bus");
  const IntersectionModel model(paths, 0, ModelConfig{});
  VehicleMeasurement z;
  z.id = "v";
  z.position_m = {0.0, -60.0};  // on the shared part
  z.heading = {0.0, 1.0};
  z.velocity_mps = {0.0, 8.0};
  std::vector<char> mask;
  for (const char* vclass : {"passenger", "bus", ""}) {
    z.vclass = road::vclass_bit(vclass);
    const auto p = model.intention_distribution(z);
    lane_gate(paths, ModelConfig{}, z, mask);
    const bool car = std::string(vclass) == "passenger";
    EXPECT_EQ(mask, (std::vector<char>{1, car ? char{0} : char{1}, 1})) << vclass;
    EXPECT_GT(p[0], 0.0) << vclass;
    if (car) {
      EXPECT_EQ(p[1], 0.0);
    } else {
      EXPECT_GT(p[1], 0.0) << vclass;
    }
  }
  // The belief's particles of a tracked car stay off the bus path.
  z.vclass = road::kPassenger;
  Belief belief(model, 200);
  core::Rng rng(3);
  for (int step = 0; step < 5; ++step) {
    z.position_m.y() += 4.0;
    belief.update(20.0, 8.0, 0.0, {z}, rng);
    for (const auto& particle : belief.particles()) {
      for (int i = 0; i < particle.num_others; ++i) {
        const auto& v = particle.others[static_cast<std::size_t>(i)];
        EXPECT_TRUE(!v.active || v.path != 1) << "step " << step;
      }
    }
  }
}

// No particle ever points against its vehicle's measured heading by more than 90°: a car driving
// away on the opposite lane past the junction, slowing to a stop, and a car on the ego's lane
// ahead, standing at times (where velocity says nothing of the direction).
TEST(Association, NoParticlePointsAgainstItsMeasuredHeading) {
  const auto paths = two_way_paths();
  const IntersectionModel model(paths, 0, ModelConfig{});
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    Belief belief(model, 200);
    core::Rng rng(seed);
    core::Rng noise(seed + 100);
    double x_away = -20.0;
    double v_away = 8.0;
    for (int step = 0; step < 40; ++step) {
      std::vector<VehicleMeasurement> zs;
      VehicleMeasurement away = leaving_car(x_away, v_away);
      away.position_m += core::Vec2(0.1 * noise.normal(), 0.1 * noise.normal());
      zs.push_back(away);
      VehicleMeasurement ahead;
      ahead.id = "ahead";
      ahead.position_m = {-50.0 + 0.1 * noise.normal(), -1.6 + 0.1 * noise.normal()};
      ahead.heading = {1.0, 0.0};
      ahead.velocity_mps = {step % 10 < 5 ? 0.0 : 0.1 * noise.normal(), 0.0};
      zs.push_back(ahead);
      belief.update(10.0, 5.0, 0.0, zs, rng);
      const auto particles = belief.particles();
      for (std::size_t slot = 0; slot < belief.tracked_ids().size(); ++slot) {
        const auto& id = belief.tracked_ids()[slot];
        const core::Vec2 measured = id == "away" ? away.heading : ahead.heading;
        for (const auto& s : particles) {
          const auto& v = s.others[slot];
          const PathPose pose = model.table(v.path).pose(v.p_m);
          ASSERT_GE(pose.hx * measured.x() + pose.hy * measured.y(), 0.0)
              << id << " seed " << seed << " step " << step << " path " << v.path;
        }
      }
      x_away -= v_away * 0.5;
      v_away = std::max(0.0, v_away - 1.0);
    }
  }
}

}  // namespace
}  // namespace crossplan::model
