// The libtraci World (a sumo process over TraCI), checked against the embedded libsumo World:
// the same SUMO run must give the same snapshots, events and accelerations, step by step.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>

#include "core/support/thrown_message.hpp"
#include "crossplan/core/error.hpp"
#include "crossplan/sumo/world.hpp"
#include "sumo/support/sumo_files.hpp"

namespace crossplan::sumo {
namespace {

using testing::scenario_dir;
using testing::TempDir;
using testing::write_file;

// The message of the core::Error thrown by f, or a marker when none is thrown.
template <class F>
std::string error_of(F&& f) {
  return test_support::thrown_message(std::forward<F>(f), "<no core::Error thrown>");
}

struct StepRecord {
  double time_s = 0.0;
  std::vector<VehicleSnapshot> vehicles;
  std::vector<double> accelerations;
  std::vector<std::string> collisions;  // "collider>victim:type"
  std::vector<std::string> arrived;
};

// A bundled scenario with a constant-speed ego.
std::vector<StepRecord> record(World& world, const std::string& scenario, std::uint64_t seed,
                               int steps) {
  world.start({scenario_dir(scenario) / (scenario + ".sumocfg"), 0.1, seed, {}});
  std::vector<StepRecord> records;
  bool controlled = false;
  for (int i = 0; i < steps; ++i) {
    world.step();
    if (world.vehicle("ego")) {
      if (!controlled) {
        world.take_control("ego");
        controlled = true;
      }
      world.set_speed("ego", 8.0);
    }
    StepRecord r;
    r.time_s = world.time_s();
    r.vehicles = world.vehicles();
    for (const auto& v : r.vehicles) {
      r.accelerations.push_back(world.acceleration_mps2(v.id));
    }
    for (const auto& c : world.collisions()) {
      r.collisions.push_back(c.collider + ">" + c.victim + ":" + c.type);
    }
    r.arrived = world.arrived();
    records.push_back(std::move(r));
  }
  world.close();
  return records;
}

// Compares the two Worlds on one scenario; returns the number of steps with a collision.
std::size_t expect_same_runs(const std::string& scenario, std::uint64_t seed, int steps) {
  auto embedded = make_libsumo_world();
  auto remote = make_libtraci_world();
  const auto expected = record(*embedded, scenario, seed, steps);
  const auto actual = record(*remote, scenario, seed, steps);
  EXPECT_EQ(actual.size(), expected.size());
  if (actual.size() != expected.size()) {
    return 0;
  }
  std::size_t vehicle_steps = 0;
  std::size_t collision_steps = 0;
  for (std::size_t k = 0; k < expected.size(); ++k) {
    const auto& e = expected[k];
    const auto& a = actual[k];
    EXPECT_DOUBLE_EQ(a.time_s, e.time_s);
    EXPECT_EQ(a.vehicles.size(), e.vehicles.size()) << scenario << " t " << e.time_s;
    if (a.vehicles.size() != e.vehicles.size()) {
      return 0;
    }
    for (std::size_t i = 0; i < e.vehicles.size(); ++i) {
      EXPECT_EQ(a.vehicles[i].id, e.vehicles[i].id);
      EXPECT_EQ(a.vehicles[i].lane_id, e.vehicles[i].lane_id);
      EXPECT_DOUBLE_EQ(a.vehicles[i].centre_m.x(), e.vehicles[i].centre_m.x());
      EXPECT_DOUBLE_EQ(a.vehicles[i].centre_m.y(), e.vehicles[i].centre_m.y());
      EXPECT_DOUBLE_EQ(a.vehicles[i].heading_rad, e.vehicles[i].heading_rad);
      EXPECT_DOUBLE_EQ(a.vehicles[i].speed_mps, e.vehicles[i].speed_mps);
      EXPECT_DOUBLE_EQ(a.vehicles[i].length_m, e.vehicles[i].length_m);
      EXPECT_DOUBLE_EQ(a.vehicles[i].width_m, e.vehicles[i].width_m);
      EXPECT_DOUBLE_EQ(a.accelerations[i], e.accelerations[i]);
      ++vehicle_steps;
    }
    // libtraci reports a collision once, when it starts (see world.hpp), without its type.
    std::vector<std::string> started;
    for (const auto& c : e.collisions) {
      const auto& before = k > 0 ? expected[k - 1].collisions : std::vector<std::string>{};
      if (std::find(before.begin(), before.end(), c) == before.end()) {
        started.push_back(c.substr(0, c.find(':')) + ":unknown");
      }
    }
    EXPECT_EQ(a.collisions, started) << "t " << e.time_s;
    EXPECT_EQ(a.arrived, e.arrived) << "t " << e.time_s;
    collision_steps += e.collisions.empty() ? 0 : 1;
  }
  EXPECT_GT(vehicle_steps, static_cast<std::size_t>(steps)) << scenario;
  return collision_steps;
}

TEST(LibtraciWorld, MatchesTheEmbeddedWorldStepByStep) {
  // fourway, seed 0: the constant-speed ego crashes into foe2 at 9.1 s.
  EXPECT_GT(expect_same_runs("fourway", 0, 200), 0u);
  // roundabout_random: a dozen vehicles when the ego has departed at 20 s.
  expect_same_runs("roundabout_random", 3, 300);
}

TEST(LibtraciWorld, ErrorsCarrySumosMessageAndNameIds) {
  TempDir dir("traci_bad");
  write_file(
      dir / "missing_net.sumocfg",
      R"(<configuration><input><net-file value="missing.net.xml"/></input></configuration>)");
  auto world = make_libtraci_world();
  const std::string missing_net = error_of([&] {
    world->start({dir / "missing_net.sumocfg", 0.1, 0, {}});
  });
  EXPECT_NE(missing_net.find("missing.net.xml' is not accessible"), std::string::npos)
      << missing_net;

  WorldOptions no_binary{scenario_dir("threeway") / "threeway.sumocfg", 0.1, 0, {}};
  no_binary.sumo_binary = "";
  EXPECT_NE(error_of([&] { world->start(no_binary); }).find("sumo_binary"), std::string::npos);

  world->start({scenario_dir("threeway") / "threeway.sumocfg", 0.1, 0, {}});
  world->step();
  EXPECT_FALSE(world->vehicle("ghost").has_value());
  EXPECT_NE(error_of([&] { world->set_speed("ghost", 1.0); }).find("'ghost'"), std::string::npos);
  EXPECT_NE(error_of([&] { world->route_edges("ghost"); }).find("'ghost'"), std::string::npos);
  EXPECT_EQ(world->route_edges("ego"), (std::vector<std::string>{"S_in", "E_out"}));
  world->close();
  world->close();
}

TEST(LibtraciWorld, SeveralRunInOneProcessBesideAnEmbeddedOne) {
  const auto threeway = scenario_dir("threeway") / "threeway.sumocfg";
  const auto fourway = scenario_dir("fourway") / "fourway.sumocfg";
  auto a = make_libtraci_world();
  auto b = make_libtraci_world();
  auto embedded = make_libsumo_world();
  a->start({threeway, 0.1, 0, {}});
  b->start({fourway, 0.1, 0, {}});
  embedded->start({fourway, 0.1, 0, {}});
  for (int i = 0; i < 30; ++i) {
    a->step();
    b->step();
    embedded->step();
  }
  EXPECT_TRUE(a->vehicle("foe1").has_value());
  EXPECT_FALSE(a->vehicle("foe2").has_value());  // threeway has one foe
  EXPECT_TRUE(b->vehicle("foe2").has_value());
  EXPECT_DOUBLE_EQ(b->vehicle("foe2")->centre_m.x(), embedded->vehicle("foe2")->centre_m.x());
  EXPECT_NEAR(a->time_s(), 3.0, 1e-9);
  // Restart one of them on the other scenario.
  a->close();
  a->start({fourway, 0.1, 0, {}});
  a->step();
  EXPECT_NEAR(a->time_s(), 0.1, 1e-9);
  EXPECT_TRUE(a->vehicle("foe2").has_value());
  b->step();
  EXPECT_NEAR(b->time_s(), 3.1, 1e-9);
}

}  // namespace
}  // namespace crossplan::sumo
