// The libsumo World against SUMO itself, on small nets built by netconvert in a temp folder.
#include <gtest/gtest.h>
#include <libsumo/libsumo.h>

#include <algorithm>
#include <cmath>

#include "core/support/thrown_message.hpp"
#include "crossplan/core/error.hpp"
#include "crossplan/sumo/world.hpp"
#include "sumo/support/sumo_files.hpp"

namespace crossplan::sumo {
namespace {

using testing::TempDir;
using testing::write_file;

// The message of the core::Error thrown by f, or a marker when none is thrown.
template <class F>
std::string error_of(F&& f) {
  return test_support::thrown_message(std::forward<F>(f), "<no core::Error thrown>");
}

constexpr double kPi = 3.14159265358979323846;

// A straight diagonal edge AB (heading atan2(60, 80)) followed by a half circle BC (radius 50),
// one lane each; one vehicle "v" (4.3 m x 1.9 m, no dawdling) drives it.
std::filesystem::path write_lines_net(const TempDir& dir, const std::string& extra_vehicles = "") {
  write_file(dir / "lines.nod.xml",
             R"(<nodes><node id="A" x="0" y="0"/><node id="B" x="80" y="60"/>
                <node id="C" x="80" y="160"/></nodes>)");
  std::string arc;
  for (int k = 0; k <= 24; ++k) {
    const double a = -kPi / 2 + kPi * k / 24.0;
    arc +=
        std::to_string(80 + 50 * std::cos(a)) + "," + std::to_string(110 + 50 * std::sin(a)) + " ";
  }
  write_file(dir / "lines.edg.xml",
             "<edges><edge id=\"AB\" from=\"A\" to=\"B\" numLanes=\"1\" speed=\"20\"/>"
             "<edge id=\"BC\" from=\"B\" to=\"C\" numLanes=\"1\" speed=\"20\" shape=\"" +
                 arc + "\"/></edges>");
  testing::netconvert(dir.path(), "lines");
  write_file(dir / "lines.rou.xml",
             R"(<routes><vType id="t" length="4.3" width="1.9" sigma="0" speedDev="0"/>
                <route id="r" edges="AB BC"/>
                <vehicle id="v" type="t" route="r" depart="0" departPos="20" departSpeed="10"/>)" +
                 extra_vehicles + "</routes>");
  return testing::write_sumocfg(dir.path(), "lines");
}

// A priority cross: major road W->C->E, minor road S->C->N, one lane each way used.
std::filesystem::path write_cross_net(const TempDir& dir, const std::string& vehicles) {
  write_file(dir / "cross.nod.xml",
             R"(<nodes><node id="C" x="0" y="0" type="priority"/>
                <node id="W" x="-100" y="0"/><node id="E" x="100" y="0"/>
                <node id="S" x="0" y="-100"/><node id="N" x="0" y="100"/></nodes>)");
  write_file(dir / "cross.edg.xml",
             R"(<edges>
                <edge id="WC" from="W" to="C" priority="2" numLanes="1" speed="13.89"/>
                <edge id="CE" from="C" to="E" priority="2" numLanes="1" speed="13.89"/>
                <edge id="SC" from="S" to="C" priority="1" numLanes="1" speed="13.89"/>
                <edge id="CN" from="C" to="N" priority="1" numLanes="1" speed="13.89"/>
                </edges>)");
  testing::netconvert(dir.path(), "cross");
  write_file(dir / "cross.rou.xml",
             R"(<routes><vType id="t" length="5" width="1.8" sigma="0" speedDev="0"/>
                <route id="major" edges="WC CE"/><route id="minor" edges="SC CN"/>)" +
                 vehicles + "</routes>");
  return testing::write_sumocfg(dir.path(), "cross");
}

// Point at arc length s along a lane (SUMO lane positions are scaled to the lane's length).
core::Vec2 point_on_lane(const std::string& lane, double s) {
  const auto shape = libsumo::Lane::getShape(lane).value;
  double shape_length = 0.0;
  for (std::size_t i = 1; i < shape.size(); ++i) {
    shape_length += std::hypot(shape[i].x - shape[i - 1].x, shape[i].y - shape[i - 1].y);
  }
  double remaining = s * shape_length / libsumo::Lane::getLength(lane);
  for (std::size_t i = 1; i < shape.size(); ++i) {
    const core::Vec2 a(shape[i - 1].x, shape[i - 1].y);
    const core::Vec2 b(shape[i].x, shape[i].y);
    const double len = (b - a).norm();
    if (remaining <= len || i + 1 == shape.size()) {
      return a + (b - a) * (remaining / len);
    }
    remaining -= len;
  }
  return {shape.back().x, shape.back().y};
}

bool contains(const std::vector<std::string>& ids, const std::string& id) {
  return std::find(ids.begin(), ids.end(), id) != ids.end();
}

TEST(LibsumoWorld, SnapshotOnStraightLaneIsCentreAndLaneHeading) {
  TempDir dir("straight");
  auto world = make_libsumo_world();
  world->start({write_lines_net(dir), 0.1, 1, {}});
  EXPECT_DOUBLE_EQ(world->step_length_s(), 0.1);
  int checked = 0;
  for (int i = 0; i < 40; ++i) {
    world->step();
    const auto v = world->vehicle("v");
    ASSERT_TRUE(v.has_value());
    ASSERT_EQ(v->lane_id, "AB_0");
    const double s = libsumo::Vehicle::getLanePosition("v");
    const core::Vec2 expected_centre = point_on_lane("AB_0", s - 4.3 / 2);
    EXPECT_NEAR((v->centre_m - expected_centre).norm(), 0.0, 1e-6) << "step " << i;
    EXPECT_NEAR(v->heading_rad, std::atan2(60.0, 80.0), 1e-9);
    EXPECT_DOUBLE_EQ(v->length_m, 4.3);
    EXPECT_DOUBLE_EQ(v->width_m, 1.9);
    EXPECT_DOUBLE_EQ(v->speed_mps, libsumo::Vehicle::getSpeed("v"));
    ++checked;
  }
  EXPECT_EQ(checked, 40);
  const auto all = world->vehicles();
  ASSERT_EQ(all.size(), 1u);
  EXPECT_EQ(all[0].id, "v");
  world->close();
}

TEST(LibsumoWorld, SnapshotOnCurvedLaneIsMidpointOfFrontAndBack) {
  // SUMO's angle points from the back bumper (lane position s - L) to the front (s); the centre is
  // the middle of that chord.
  TempDir dir("curve");
  auto world = make_libsumo_world();
  world->start({write_lines_net(dir), 0.1, 1, {}});
  int checked = 0;
  for (int i = 0; i < 200 && checked < 20; ++i) {
    world->step();
    const auto v = world->vehicle("v");
    if (!v || v->lane_id != "BC_0") {
      continue;
    }
    const double s = libsumo::Vehicle::getLanePosition("v");
    if (s < 4.3 + 1.0) {
      continue;
    }
    const core::Vec2 front = point_on_lane("BC_0", s);
    const core::Vec2 back = point_on_lane("BC_0", s - 4.3);
    EXPECT_NEAR((v->centre_m - 0.5 * (front + back)).norm(), 0.0, 0.02) << "s " << s;
    EXPECT_NEAR(core::wrap_angle(v->heading_rad - core::heading_of(front - back)), 0.0, 2e-3);
    ++checked;
  }
  EXPECT_EQ(checked, 20);
}

// lane_leader is SUMO's getLeader with the bumper gap: the leader's back minus the follower's
// front along the lane (SUMO's distance excludes the follower's minGap, 2.5 m by default).
TEST(LibsumoWorld, LaneLeaderIsTheVehicleAheadWithTheBumperGap) {
  TempDir dir("lane_leader");
  auto world = make_libsumo_world();
  world->start({write_lines_net(dir, R"(<vehicle id="f" type="t" route="r" depart="0" )"
                                     R"(departPos="5" departSpeed="10"/>)"),
                0.1,
                1,
                {}});
  int checked = 0;
  for (int i = 0; i < 30; ++i) {
    world->step();
    if (!world->vehicle("v") || !world->vehicle("f")) {
      continue;
    }
    const auto leader = world->lane_leader("f", 100.0);
    ASSERT_TRUE(leader.has_value()) << "step " << i;
    EXPECT_EQ(leader->id, "v");
    const double gap =
        libsumo::Vehicle::getLanePosition("v") - 4.3 - libsumo::Vehicle::getLanePosition("f");
    EXPECT_NEAR(leader->gap_m, gap, 1e-6) << "step " << i;
    EXPECT_FALSE(world->lane_leader("v", 100.0).has_value());
    ++checked;
  }
  EXPECT_GT(checked, 20);
  EXPECT_NE(error_of([&] { world->lane_leader("nobody", 10.0); }).find("nobody"),
            std::string::npos);
  world->close();
}

TEST(LibsumoWorld, SetSpeedUnderTakeControlIsExactAndPositionUpdateIsBallistic) {
  TempDir dir("speed");
  auto world = make_libsumo_world();
  world->start({write_lines_net(dir), 0.1, 1, {}});
  world->step();
  world->take_control("v");
  EXPECT_EQ(libsumo::Vehicle::getSpeedMode("v"), 32);
  EXPECT_EQ(libsumo::Vehicle::getLaneChangeMode("v"), 0);
  // Jumps beyond the vehicle's accel (2.6) and decel (4.5) limits: SUMO checks nothing.
  for (const double target : {3.7, 12.25, 12.25, 0.4, 19.0}) {
    const auto before = world->vehicle("v");
    world->set_speed("v", target);
    world->step();
    const auto after = world->vehicle("v");
    ASSERT_TRUE(before && after);
    EXPECT_DOUBLE_EQ(after->speed_mps, target);
    EXPECT_NEAR(world->acceleration_mps2("v"), (target - before->speed_mps) / 0.1, 1e-9);
    // Ballistic: the distance of one step is the mean of the old and new speeds times dt.
    EXPECT_NEAR((after->centre_m - before->centre_m).norm(),
                0.5 * (before->speed_mps + target) * 0.1, 1e-9);
  }
}

TEST(LibsumoWorld, HandoverAndReleaseRestoreSumosDriver) {
  TempDir dir("handover");
  auto world = make_libsumo_world();
  world->start({write_lines_net(dir), 0.1, 1, {}});
  EXPECT_FALSE(world->end_time_s().has_value());  // the sumocfg has no end
  EXPECT_EQ(world->expected_vehicles(), 1);
  EXPECT_FALSE(world->vehicle("v"));
  world->step();
  EXPECT_EQ(world->departed(), std::vector<std::string>{"v"});
  const int sumo_speed_mode = libsumo::Vehicle::getSpeedMode("v");
  const int sumo_lane_mode = libsumo::Vehicle::getLaneChangeMode("v");
  world->take_control("v", World::LaneChanges::kStrategic);
  EXPECT_EQ(libsumo::Vehicle::getSpeedMode("v"), 32);
  EXPECT_EQ(libsumo::Vehicle::getLaneChangeMode("v"), 513);
  world->set_speed("v", 2.0);
  world->step();
  EXPECT_TRUE(world->departed().empty());
  // Again, with SUMO's checks (speed mode 31, its default), then without: only the modes change;
  // the modes release_control restores are still the ones from before the first call.
  world->take_control("v", World::LaneChanges::kStrategic, World::SpeedChecks::kSumo);
  EXPECT_EQ(libsumo::Vehicle::getSpeedMode("v"), 31);
  EXPECT_EQ(libsumo::Vehicle::getLaneChangeMode("v"), 513);
  world->take_control("v", World::LaneChanges::kNone, World::SpeedChecks::kNone);
  EXPECT_EQ(libsumo::Vehicle::getSpeedMode("v"), 32);
  EXPECT_EQ(libsumo::Vehicle::getLaneChangeMode("v"), 0);
  world->release_control("v");
  EXPECT_EQ(libsumo::Vehicle::getSpeedMode("v"), sumo_speed_mode);
  EXPECT_EQ(libsumo::Vehicle::getLaneChangeMode("v"), sumo_lane_mode);
  // SUMO's driver accelerates again (accel 2.6 m/s² by default) instead of holding 2 m/s.
  world->step();
  EXPECT_NEAR(world->vehicle("v")->speed_mps, 2.0 + 2.6 * 0.1, 1e-9);
  EXPECT_THROW(world->release_control("v"), core::Error);  // no longer under control
}

TEST(LibsumoWorld, DrivingDistanceAlongTheRoute) {
  TempDir dir("distance");
  auto world = make_libsumo_world();
  world->start({write_lines_net(dir), 0.1, 1, {}});
  world->step();
  const double pos = libsumo::Vehicle::getLanePosition("v");
  const double ab = libsumo::Lane::getLength("AB_0");
  const auto d = world->driving_distance_m("v", "AB", ab);
  ASSERT_TRUE(d.has_value());
  EXPECT_NEAR(*d, ab - pos, 1e-6);
  // Further on BC: the internal lane at B lies between (SUMO counts its length).
  const double internal =
      libsumo::Lane::getLength(libsumo::Lane::getLinks("AB_0")[0].approachedInternal);
  EXPECT_NEAR(*world->driving_distance_m("v", "BC", 10.0), ab - pos + internal + 10.0, 1e-6);
  EXPECT_FALSE(world->driving_distance_m("v", "AB", 0.0).has_value());  // behind it
}

TEST(LibsumoWorld, ViewKeepsOnlyVehiclesNearItsCentre) {
  TempDir dir("view");
  auto world = make_libsumo_world();
  world->start({write_lines_net(dir), 0.1, 1, {}});
  world->step();
  const auto v = world->vehicle("v");
  ASSERT_TRUE(v);
  EXPECT_EQ(world->vehicles().size(), 1u);
  world->set_view(v->centre_m + core::Vec2(3.0, 4.0), 5.0 + 1e-6);  // the centre just inside
  EXPECT_EQ(world->vehicles().size(), 1u);
  world->set_view(v->centre_m + core::Vec2(3.0, 4.0), 5.0 - 1e-6);  // just outside
  EXPECT_TRUE(world->vehicles().empty());
  EXPECT_TRUE(world->vehicle("v").has_value());  // single lookups are not restricted
}

TEST(LibsumoWorld, ForcedJunctionCrashIsReported) {
  TempDir dir("crash");
  auto world = make_libsumo_world();
  // Both 30 m into their 100 m approaches at 10 m/s, both held at 10 m/s: they meet on C.
  world->start(
      {write_cross_net(
           dir,
           R"(<vehicle id="ego" type="t" route="minor" depart="0" departPos="30" departSpeed="10"/>
                       <vehicle id="foe" type="t" route="major" depart="0" departPos="30" departSpeed="10"/>)"),
       0.1,
       1,
       {}});
  std::vector<CollisionReport> seen;
  for (int i = 0; i < 150; ++i) {
    world->step();
    for (const auto& id : {"ego", "foe"}) {
      if (world->vehicle(id)) {
        world->take_control(id);
        world->set_speed(id, 10.0);
      }
    }
    for (const auto& c : world->collisions()) {
      seen.push_back(c);
      EXPECT_NEAR(c.time_s, world->time_s(), 1e-9);
    }
  }
  ASSERT_FALSE(seen.empty());
  EXPECT_EQ(seen.front().type, "junction");
  const std::vector<std::string> pair = {seen.front().collider, seen.front().victim};
  EXPECT_TRUE(contains(pair, "ego"));
  EXPECT_TRUE(contains(pair, "foe"));
}

TEST(LibsumoWorld, YieldingSumoDriverAvoidsTheCrash) {
  // The same encounter with the minor-road vehicle on SUMO's default model: no collision. This is
  // what makes the crash above the ego's doing, not the detector's.
  TempDir dir("nocrash");
  auto world = make_libsumo_world();
  world->start(
      {write_cross_net(
           dir,
           R"(<vehicle id="ego" type="t" route="minor" depart="0" departPos="30" departSpeed="10"/>
                       <vehicle id="foe" type="t" route="major" depart="0" departPos="30" departSpeed="10"/>)"),
       0.1,
       1,
       {}});
  std::size_t collisions = 0;
  for (int i = 0; i < 300; ++i) {
    world->step();
    collisions += world->collisions().size();
  }
  EXPECT_EQ(collisions, 0u);
}

TEST(LibsumoWorld, ArrivalIsReportedOnceAndTheVehicleIsGone) {
  TempDir dir("arrive");
  auto world = make_libsumo_world();
  world->start({write_lines_net(dir), 0.1, 1, {}});
  int arrivals = 0;
  double arrival_time_s = -1.0;
  for (int i = 0; i < 400; ++i) {
    world->step();
    if (contains(world->arrived(), "v")) {
      ++arrivals;
      arrival_time_s = world->time_s();
      EXPECT_FALSE(world->vehicle("v").has_value());
    }
  }
  EXPECT_EQ(arrivals, 1);
  // About (route length - 20 m) / 20 m/s after an acceleration phase from 10 m/s.
  EXPECT_GT(arrival_time_s, 5.0);
  EXPECT_TRUE(world->teleported().empty());
  EXPECT_TRUE(world->vehicles().empty());
}

TEST(LibsumoWorld, TeleportIsReported) {
  // A route over two unconnected edges (accepted with --ignore-route-errors): at the end of the
  // first, the vehicle waits, and --time-to-teleport.disconnected sends it on after 1 s.
  TempDir dir("teleport");
  write_file(dir / "gap.nod.xml",
             R"(<nodes><node id="A" x="0" y="0"/><node id="B" x="50" y="0"/>
                <node id="C" x="100" y="0"/><node id="D" x="150" y="0"/></nodes>)");
  write_file(dir / "gap.edg.xml",
             R"(<edges><edge id="AB" from="A" to="B" numLanes="1"/>
                <edge id="CD" from="C" to="D" numLanes="1"/></edges>)");
  testing::netconvert(dir.path(), "gap");
  write_file(dir / "gap.rou.xml",
             R"(<routes><route id="r" edges="AB CD"/>
                <vehicle id="jumper" route="r" depart="0" departSpeed="5"/></routes>)");
  auto world = make_libsumo_world();
  world->start({testing::write_sumocfg(dir.path(), "gap"),
                0.1,
                1,
                {"--ignore-route-errors", "true", "--time-to-teleport.disconnected", "1"}});
  int teleports = 0;
  for (int i = 0; i < 300; ++i) {
    world->step();
    if (contains(world->teleported(), "jumper")) {
      ++teleports;
    }
  }
  EXPECT_EQ(teleports, 1);
}

TEST(LibsumoWorld, RouteEdgesAreTheRouteFiles) {
  TempDir dir("route");
  auto world = make_libsumo_world();
  world->start({write_lines_net(dir), 0.1, 1, {}});
  world->step();
  EXPECT_EQ(world->route_edges("v"), (std::vector<std::string>{"AB", "BC"}));
}

TEST(LibsumoWorld, UnknownIdsAreNamedInTheError) {
  TempDir dir("unknown");
  auto world = make_libsumo_world();
  world->start({write_lines_net(dir), 0.1, 1, {}});
  world->step();
  EXPECT_FALSE(world->vehicle("ghost").has_value());
  for (const auto& message : {error_of([&] { world->set_speed("ghost", 1.0); }),
                              error_of([&] { world->take_control("ghost"); }),
                              error_of([&] { world->route_edges("ghost"); }),
                              error_of([&] { world->acceleration_mps2("ghost"); })}) {
    EXPECT_NE(message.find("'ghost'"), std::string::npos) << message;
  }
  EXPECT_NE(error_of([&] { world->set_speed("v", -1.0); }).find("'v'"), std::string::npos);
  EXPECT_NE(error_of([&] { world->set_speed("v", std::nan("")); }).find(">= 0"), std::string::npos);
}

TEST(LibsumoWorld, LoadFailuresCarrySumosMessage) {
  TempDir dir("bad");
  write_file(
      dir / "missing_net.sumocfg",
      R"(<configuration><input><net-file value="missing.net.xml"/></input></configuration>)");
  auto world = make_libsumo_world();
  const std::string missing_net = error_of([&] {
    world->start({dir / "missing_net.sumocfg", 0.1, 0, {}});
  });
  EXPECT_NE(missing_net.find("missing_net.sumocfg"), std::string::npos) << missing_net;
  EXPECT_NE(missing_net.find("missing.net.xml' is not accessible"), std::string::npos)
      << missing_net;

  const std::string no_cfg = error_of([&] { world->start({dir / "nothing.sumocfg", 0.1, 0, {}}); });
  EXPECT_NE(no_cfg.find("Could not access configuration"), std::string::npos) << no_cfg;

  // A route through an edge the net does not have.
  write_lines_net(dir);
  write_file(dir / "lines.rou.xml",
             R"(<routes><route id="r" edges="AB nowhere"/>
                <vehicle id="v" route="r" depart="0"/></routes>)");
  const std::string bad_route = error_of([&] {
    world->start({dir / "lines.sumocfg", 0.1, 0, {}});
  });
  EXPECT_NE(bad_route.find("'nowhere'"), std::string::npos) << bad_route;

  // An option SUMO does not know, passed through extra_args.
  write_lines_net(dir);
  const std::string bad_option = error_of([&] {
    world->start({dir / "lines.sumocfg", 0.1, 0, {"--no-such-option", "1"}});
  });
  EXPECT_NE(bad_option.find("no-such-option"), std::string::npos) << bad_option;

  EXPECT_NE(error_of([&] {
              world->start({dir / "lines.sumocfg", 0.0, 0, {}});
            }).find("step"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              world->start({dir / "lines.sumocfg", 0.1, 1ULL << 40, {}});
            }).find("seed"),
            std::string::npos);

  // After all these failures, the World (and libsumo) still start fine.
  world->start({dir / "lines.sumocfg", 0.1, 0, {}});
  world->step();
  EXPECT_TRUE(world->vehicle("v").has_value());
}

TEST(LibsumoWorld, CallsWithoutARunningSimulationThrow) {
  auto world = make_libsumo_world();
  EXPECT_NE(error_of([&] { world->step(); }).find("no simulation is running"), std::string::npos);
  EXPECT_NE(error_of([&] { world->vehicles(); }).find("no simulation is running"),
            std::string::npos);
  world->close();
  world->close();
}

TEST(LibsumoWorld, RestartsAndReloadsInOneProcess) {
  TempDir lines_dir("restart_lines");
  TempDir cross_dir("restart_cross");
  const auto lines = write_lines_net(lines_dir);
  const auto cross = write_cross_net(
      cross_dir, R"(<vehicle id="a" type="t" route="major" depart="0" departSpeed="5"/>)");
  auto world = make_libsumo_world();
  for (int round = 0; round < 3; ++round) {
    world->start({lines, 0.1, 1, {}});
    EXPECT_DOUBLE_EQ(world->time_s(), 0.0);
    for (int i = 0; i < 10; ++i) {
      world->step();
    }
    EXPECT_NEAR(world->time_s(), 1.0, 1e-9);
    EXPECT_TRUE(world->vehicle("v").has_value());
    world->close();
    // A different net and step length; start() without close() restarts as well.
    world->start({cross, 0.05, 2, {}});
    world->start({cross, 0.05, 2, {}});
    for (int i = 0; i < 3; ++i) {
      world->step();
    }
    EXPECT_DOUBLE_EQ(world->step_length_s(), 0.05);
    EXPECT_NEAR(world->time_s(), 0.15, 1e-9);
    EXPECT_TRUE(world->vehicle("a").has_value());
    EXPECT_FALSE(world->vehicle("v").has_value());
  }
  // libsumo is one simulation per process: a second World cannot start while this one runs.
  auto second = make_libsumo_world();
  EXPECT_NE(error_of([&] {
              second->start({lines, 0.1, 1, {}});
            }).find("one simulation"),
            std::string::npos);
  world->close();
  second->start({lines, 0.1, 1, {}});
  second->step();
  EXPECT_TRUE(second->vehicle("v").has_value());
}

TEST(LibsumoWorld, SeedChangesSumosDrivers) {
  // Krauss dawdling (sigma 0.5) draws from SUMO's seeded RNG: same seed, same run; another seed,
  // another run.
  TempDir dir("seed");
  const auto cfg = write_lines_net(
      dir,
      R"(<vType id="sloppy" sigma="0.5"/><vehicle id="w" type="sloppy" route="r" depart="0" departPos="60" departSpeed="10"/>)");
  auto world = make_libsumo_world();
  auto run = [&](std::uint64_t seed) {
    world->start({cfg, 0.1, seed, {}});
    std::vector<double> speeds;
    for (int i = 0; i < 50; ++i) {
      world->step();
      speeds.push_back(world->vehicle("w")->speed_mps);
    }
    world->close();
    return speeds;
  };
  const auto a = run(7);
  EXPECT_EQ(a, run(7));
  EXPECT_NE(a, run(8));
}

TEST(Worlds, SnapshotsCarryTheVTypeDecelerationsAndClass) {
  // What foe_emergency_brakes compares against: the vType's decel (SUMO's default 4.5, emergency
  // 9) or the vehicle's own, read alike by the embedded and the remote World; and the vClass the
  // association's class gate reads (SUMO's default passenger).
  TempDir dir("decel");
  const auto cfg = write_lines_net(
      dir,
      R"(<vType id="soft" vClass="bus" decel="2.5" emergencyDecel="7.5"/><vehicle id="w" type="soft" route="r" depart="0" departPos="60" departSpeed="10"/>)");
  for (auto* make : {&make_libsumo_world, &make_libtraci_world}) {
    const std::unique_ptr<World> world = make();
    world->start({cfg, 0.1, 1, {}});
    world->step();
    const auto v = world->vehicle("v");
    const auto w = world->vehicle("w");
    ASSERT_TRUE(v && w);
    EXPECT_DOUBLE_EQ(v->decel_mps2, 4.5);
    EXPECT_DOUBLE_EQ(v->emergency_decel_mps2, 9.0);
    EXPECT_DOUBLE_EQ(w->decel_mps2, 2.5);
    EXPECT_DOUBLE_EQ(w->emergency_decel_mps2, 7.5);
    EXPECT_DOUBLE_EQ(world->vehicles().back().decel_mps2, 2.5);
    EXPECT_EQ(v->vclass, "passenger");
    EXPECT_EQ(w->vclass, "bus");
    EXPECT_EQ(world->vehicles().back().vclass, "bus");
    world->close();
  }
}

}  // namespace
}  // namespace crossplan::sumo
