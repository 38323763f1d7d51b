#include "crossplan/sim/area.hpp"

#include <gtest/gtest.h>

#include "crossplan/core/error.hpp"

// RoadPath has no default constructor (Path), and fields are being added: tests name the ones
// they need.
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"

namespace crossplan::sim {
namespace {

road::RoadPath path(std::string id, std::vector<std::string> lanes) {
  return {.id = std::move(id),
          .lanes = std::move(lanes),
          .centreline = geometry::Path({{0, 0}, {10, 0}}),
          .speed_limit_mps = 10,
          .area_entry_m = 2,
          .area_exit_m = 8};
}

TEST(Area, EdgeOfLane) {
  EXPECT_EQ(edge_of_lane("S_in_0"), "S_in");
  EXPECT_EQ(edge_of_lane(":rS_3_1"), ":rS_3");
}

TEST(Area, FindsThePathAlongTheRoute) {
  road::PathSet set;
  set.paths.push_back(path("to_east", {"S_in_0", ":rS_0_0", "ring_SE_0", ":rE_1_0", "E_out_0"}));
  set.paths.push_back(path("to_north", {"S_in_0", ":rS_0_0", "ring_SE_0", ":rE_0_0", "ring_EN_0",
                                        ":rN_1_0", "N_out_0"}));
  set.paths.push_back(path("to_north_l1", {"S_in_1", ":rS_0_1", "ring_SE_1", ":rE_0_1", "ring_EN_1",
                                           ":rN_1_1", "N_out_1"}));
  const std::vector<std::string> route = {"S_in", "ring_SE", "ring_EN", "N_out"};
  EXPECT_EQ(find_route_path(set, route), 1);
  EXPECT_EQ(find_route_path(set, route, "S_in_1"), 2);
  EXPECT_EQ(find_route_path(set, {"S_in", "ring_SE", "E_out"}), 0);
  EXPECT_EQ(find_route_path(set, {"N_out", "ring_EN", "ring_SE", "S_in"}), -1);  // wrong order
  EXPECT_EQ(find_route_path(set, {"W_in", "W_out"}), -1);
}

// The ego is a car: of two paths along its route, a bus lane's is its path only when no lane cars
// may use follows the route.
TEST(Area, TheEgoPathIsOneCarsMayDrive) {
  road::PathSet set;
  set.paths.push_back(path("bus", {"W_in_0", ":C_0_0", "E_out_0"}));
  set.paths.back().vclasses = road::vclass_bit("bus");
  set.paths.push_back(path("cars", {"W_in_1", ":C_0_1", "E_out_0"}));
  const std::vector<std::string> route = {"W_in", "E_out"};
  EXPECT_EQ(find_route_path(set, route), 1);
  EXPECT_EQ(find_route_path(set, route, "E_out_0"), 1);  // in both: the car path
  EXPECT_EQ(find_route_path(set, route, "W_in_0"), 1);   // a car is never on the bus lane
  set.paths.pop_back();
  EXPECT_EQ(find_route_path(set, route), 0);  // a bus (or taxi) ego on its bus lane
}

TEST(Area, BundledRoundaboutEgoDrivesSouthToNorth) {
  const auto spec =
      read_scenario(std::filesystem::path(CROSSPLAN_SOURCE_DIR) / "sumo_scenarios" / "roundabout");
  const Area area = build_area(spec, ego_route_edges(spec), RunConfig{});
  ASSERT_GE(area.ego_path, 0);
  const auto& ego = area.paths.paths[static_cast<size_t>(area.ego_path)];
  EXPECT_EQ(ego.from_edge, "S_in");
  EXPECT_EQ(ego.to_edge, "N_out");
  EXPECT_TRUE(area.lanes.count(ego.lanes.front()));
}

TEST(Area, RunInIsTheTrackingRange) {
  const auto spec =
      read_scenario(std::filesystem::path(CROSSPLAN_SOURCE_DIR) / "sumo_scenarios" / "fourway");
  RunConfig config;
  const Area area = build_area(spec, ego_route_edges(spec), config);
  // 13.89 m/s roads, N Δt = 5 * 0.5 s, braking at 2 m/s²: 13.89 (2.5 + 13.89 / 2) = 131.2 m.
  EXPECT_NEAR(area.tracking_range_m, 13.89 * (2.5 + 13.89 / 2.0), 1e-6);
  for (const auto& path : area.paths.paths) {
    // The arms are 150 m (major) and 120 m (minor) from the centre: the run-in is the whole
    // entry lane where it is shorter than the range.
    EXPECT_GT(path.area_entry_m, 100.0) << path.id;
  }
  // A shorter lookahead gives a shorter range; no braking action is an error naming the key.
  config.planner.dt_s = 0.25;
  EXPECT_NEAR(tracking_range_m(road::read_net(spec.net_file), {"C"}, config),
              13.89 * (1.25 + 13.89 / 2.0), 1e-6);
  config.model.actions_mps2 = {0.0, 1.0};
  try {
    build_area(spec, ego_route_edges(spec), config);
    FAIL() << "no error";
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("model.actions_mps2"), std::string::npos) << e.what();
  }
}

TEST(Area, UnknownJunctionIsNamed) {
  auto spec =
      read_scenario(std::filesystem::path(CROSSPLAN_SOURCE_DIR) / "sumo_scenarios" / "roundabout");
  spec.junctions = {"rE", "no_such_junction"};
  try {
    build_area(spec, ego_route_edges(spec), RunConfig{});
    FAIL() << "no error";
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_junction"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace crossplan::sim
