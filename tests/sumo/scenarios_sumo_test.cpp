// The bundled scenarios, checked with SUMO itself: they load, the ego departs at its speed, the
// foes exist, the nets have the right-of-way structure the scenario needs, and the traffic is
// timed so that a constant-speed ego gets into conflict while SUMO's own (yielding) driver does
// not.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <pugixml.hpp>
#include <set>

#include "crossplan/sumo/world.hpp"
#include "sumo/support/sumo_files.hpp"

namespace crossplan::sumo {
namespace {

using testing::read_scenario_keys;
using testing::scenario_dir;

constexpr double kHardBrakeMps2 = 3.0;  // issue 5's foe_hard_brakes threshold
constexpr double kNearEgoM = 30.0;

enum class EgoDriver { kConstantSpeed, kSumo };

// What happened in one run of a scenario.
struct Episode {
  double ego_first_time_s = -1.0;  // first step the ego existed
  double ego_first_speed_mps = -1.0;
  std::string ego_first_lane;
  std::vector<std::string> ego_route;
  std::set<std::string> others_at_ego_departure;
  bool ego_collision = false;
  double max_foe_decel_near_ego_mps2 = 0.0;
  double ego_min_speed_mps = 1e9;
  bool ego_arrived = false;
  std::map<std::string, double> first_time_on;  // vehicle -> first time on a watched lane prefix
  std::map<std::string, std::string> last_lane;
  std::set<std::string> departed;
};

bool starts_with(const std::string& s, const std::string& prefix) {
  return s.compare(0, prefix.size(), prefix) == 0;
}

Episode run_episode(const testing::ScenarioKeys& keys, std::uint64_t seed, EgoDriver driver,
                    const std::string& watched_lane_prefix, double until_s) {
  auto world = make_libsumo_world();
  world->start({keys.sumocfg, 0.1, seed, {}});
  Episode e;
  bool controlled = false;
  while (world->time_s() < until_s - 1e-9) {
    world->step();
    const auto ego = world->vehicle(keys.ego);
    if (ego && e.ego_first_time_s < 0.0) {
      e.ego_first_time_s = world->time_s();
      e.ego_first_speed_mps = ego->speed_mps;
      e.ego_first_lane = ego->lane_id;
      e.ego_route = world->route_edges(keys.ego);
      for (const auto& v : world->vehicles()) {
        if (v.id != keys.ego) {
          e.others_at_ego_departure.insert(v.id);
        }
      }
    }
    if (ego && driver == EgoDriver::kConstantSpeed) {
      if (!controlled) {
        world->take_control(keys.ego);
        controlled = true;
      }
      world->set_speed(keys.ego, keys.ego_speed_mps);
    }
    for (const auto& c : world->collisions()) {
      e.ego_collision = e.ego_collision || c.collider == keys.ego || c.victim == keys.ego;
    }
    for (const auto& id : world->arrived()) {
      e.ego_arrived = e.ego_arrived || id == keys.ego;
    }
    for (const auto& v : world->vehicles()) {
      e.departed.insert(v.id);
      e.last_lane[v.id] = v.lane_id;
      if (starts_with(v.lane_id, watched_lane_prefix) && e.first_time_on.count(v.id) == 0) {
        e.first_time_on[v.id] = world->time_s();
      }
      if (v.id == keys.ego) {
        e.ego_min_speed_mps = std::min(e.ego_min_speed_mps, v.speed_mps);
      } else if (ego && (v.centre_m - ego->centre_m).norm() < kNearEgoM) {
        e.max_foe_decel_near_ego_mps2 =
            std::max(e.max_foe_decel_near_ego_mps2, -world->acceleration_mps2(v.id));
      }
    }
  }
  world->close();
  return e;
}

bool conflict(const Episode& e) {
  return e.ego_collision || e.max_foe_decel_near_ego_mps2 > kHardBrakeMps2;
}

pugi::xml_document load_net(const std::filesystem::path& sumocfg) {
  pugi::xml_document cfg;
  EXPECT_TRUE(cfg.load_file(sumocfg.c_str()));
  const std::string net = cfg.select_node("//net-file").node().attribute("value").value();
  pugi::xml_document doc;
  EXPECT_TRUE(doc.load_file((sumocfg.parent_path() / net).c_str())) << net;
  return doc;
}

std::string connection_state(const pugi::xml_document& net, const std::string& from,
                             const std::string& to) {
  for (const auto& c : net.child("net").children("connection")) {
    if (from == c.attribute("from").value() && to == c.attribute("to").value()) {
      return c.attribute("state").value();
    }
  }
  return "<none>";
}

// Every bundled scenario: the ini is complete, SUMO loads it, the ego departs at its speed on
// its route, other vehicles exist, the junctions are in the net.
class BundledScenario : public ::testing::TestWithParam<const char*> {};

TEST_P(BundledScenario, LoadsAndTheEgoDepartsAtItsSpeed) {
  const auto keys = read_scenario_keys(scenario_dir(GetParam()));
  ASSERT_TRUE(std::filesystem::exists(keys.sumocfg)) << keys.sumocfg;
  EXPECT_EQ(keys.ego, "ego");
  EXPECT_DOUBLE_EQ(keys.ego_speed_mps, 8.0);
  EXPECT_GT(keys.end_s, 30.0);
  ASSERT_FALSE(keys.junctions.empty());

  const auto net = load_net(keys.sumocfg);
  for (const auto& j : keys.junctions) {
    const auto node = net.select_node(("/net/junction[@id='" + j + "']").c_str()).node();
    ASSERT_TRUE(node) << "junction " << j << " not in the net";
    EXPECT_STREQ(node.attribute("type").value(), "priority") << j;  // unsignalized
  }

  const Episode e = run_episode(keys, 1, EgoDriver::kSumo, ":", 25.0);
  ASSERT_GT(e.ego_first_time_s, 0.0) << "the ego never departed";
  EXPECT_DOUBLE_EQ(e.ego_first_speed_mps, keys.ego_speed_mps);
  ASSERT_FALSE(e.ego_route.empty());
  EXPECT_EQ(e.ego_first_lane, e.ego_route.front() + "_0");
  EXPECT_FALSE(e.others_at_ego_departure.empty()) << "no foes when the ego departs";
}

INSTANTIATE_TEST_SUITE_P(Sumo, BundledScenario,
                         ::testing::Values("roundabout", "threeway", "fourway",
                                           "roundabout_random"));

TEST(RoundaboutScenarios, NetsDeclareTheRingAndEntriesYield) {
  for (const char* name : {"roundabout", "roundabout_random"}) {
    const auto keys = read_scenario_keys(scenario_dir(name));
    const auto net = load_net(keys.sumocfg);
    const auto ring = net.child("net").child("roundabout");
    ASSERT_TRUE(ring) << name << ": no <roundabout> in the net";
    std::set<std::string> ring_nodes;
    std::string nodes = ring.attribute("nodes").value();
    for (std::size_t pos = 0; pos < nodes.size();) {
      const auto space = nodes.find(' ', pos);
      ring_nodes.insert(nodes.substr(pos, space == std::string::npos ? space : space - pos));
      pos = space == std::string::npos ? nodes.size() : space + 1;
    }
    EXPECT_EQ(ring_nodes, std::set<std::string>(keys.junctions.begin(), keys.junctions.end()))
        << name << ": the scenario's junctions are the ring's nodes";
    for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
             {"S_in", "ring_SE"}, {"W_in", "ring_WS"}, {"N_in", "ring_NW"}, {"E_in", "ring_EN"}}) {
      EXPECT_EQ(connection_state(net, from, to), "m") << name << " " << from;
    }
    for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
             {"ring_WS", "ring_SE"}, {"ring_SE", "ring_EN"}, {"ring_WS", "S_out"}}) {
      EXPECT_EQ(connection_state(net, from, to), "M") << name << " " << from;
    }
  }
}

TEST(RoundaboutScenario, ConstantSpeedEgoCutsOffTheRingTrafficAndSumosDriverYields) {
  const auto keys = read_scenario_keys(scenario_dir("roundabout"));
  int conflicts = 0;
  for (std::uint64_t seed = 0; seed < 5; ++seed) {
    const Episode blind = run_episode(keys, seed, EgoDriver::kConstantSpeed, ":rS", 30.0);
    conflicts += conflict(blind) ? 1 : 0;
    ASSERT_TRUE(blind.first_time_on.count("foe1") && blind.first_time_on.count("foe2"));

    // SUMO's own driver waits for both ring vehicles, then goes.
    const Episode yielding = run_episode(keys, seed, EgoDriver::kSumo, ":rS", 40.0);
    EXPECT_FALSE(yielding.ego_collision) << "seed " << seed;
    EXPECT_LT(yielding.ego_min_speed_mps, 1.0) << "seed " << seed;
    EXPECT_GT(yielding.first_time_on.at("ego"), yielding.first_time_on.at("foe2"))
        << "seed " << seed;
    EXPECT_TRUE(yielding.ego_arrived) << "seed " << seed;
  }
  EXPECT_GE(conflicts, 4) << "a constant-speed ego should crash or force a hard brake";
}

TEST(ThreewayScenario, PriorityFoeArrivesWithTheEgoAndTurnsAway) {
  const auto keys = read_scenario_keys(scenario_dir("threeway"));
  const auto net = load_net(keys.sumocfg);
  EXPECT_EQ(connection_state(net, "S_in", "E_out"), "m");  // the ego yields
  EXPECT_EQ(connection_state(net, "W_in", "E_out"), "M");  // ... to straight traffic from the west
  EXPECT_EQ(connection_state(net, "W_in", "S_out"), "M");  // the foe's other path: turn away
  for (std::uint64_t seed = 0; seed < 5; ++seed) {
    const Episode e = run_episode(keys, seed, EgoDriver::kConstantSpeed, ":C", 30.0);
    ASSERT_TRUE(e.first_time_on.count("foe1") && e.first_time_on.count("ego")) << "seed " << seed;
    EXPECT_NEAR(e.first_time_on.at("foe1"), e.first_time_on.at("ego"), 1.5) << "seed " << seed;
    EXPECT_EQ(e.last_lane.at("foe1"), "S_out_0") << "seed " << seed;
    EXPECT_FALSE(e.ego_collision) << "seed " << seed;
    EXPECT_TRUE(e.ego_arrived) << "seed " << seed;
  }
}

TEST(FourwayScenario, CrossingTrafficMeetsAConstantSpeedEgo) {
  const auto keys = read_scenario_keys(scenario_dir("fourway"));
  const auto net = load_net(keys.sumocfg);
  EXPECT_EQ(connection_state(net, "S_in", "N_out"), "m");
  EXPECT_EQ(connection_state(net, "W_in", "E_out"), "M");
  EXPECT_EQ(connection_state(net, "E_in", "W_out"), "M");
  int conflicts = 0;
  for (std::uint64_t seed = 0; seed < 5; ++seed) {
    conflicts += conflict(run_episode(keys, seed, EgoDriver::kConstantSpeed, ":C", 20.0)) ? 1 : 0;
    const Episode yielding = run_episode(keys, seed, EgoDriver::kSumo, ":C", 40.0);
    EXPECT_FALSE(yielding.ego_collision) << "seed " << seed;
    EXPECT_TRUE(yielding.ego_arrived) << "seed " << seed;
  }
  EXPECT_GE(conflicts, 4);
}

TEST(RoundaboutRandomScenario, SeedsDrawDifferentTrafficAndTheEgoMeetsSomeOfIt) {
  const auto keys = read_scenario_keys(scenario_dir("roundabout_random"));
  std::set<std::set<std::string>> traffic;
  int seeds_with_ring_traffic_at_the_entry = 0;
  for (std::uint64_t seed = 0; seed < 6; ++seed) {
    const Episode e = run_episode(keys, seed, EgoDriver::kConstantSpeed, ":rS_", 32.0);
    EXPECT_NEAR(e.ego_first_time_s, 20.1, 1e-9) << "seed " << seed;
    EXPECT_DOUBLE_EQ(e.ego_first_speed_mps, 8.0);
    EXPECT_GE(e.others_at_ego_departure.size(), 3u) << "seed " << seed;
    traffic.insert(e.departed);
    // Ring traffic through the ego's entry while the constant-speed ego is there (about 27 s).
    for (const auto& [id, t] : e.first_time_on) {
      if (id != keys.ego && t > 24.0 && t < 30.0) {
        ++seeds_with_ring_traffic_at_the_entry;
        break;
      }
    }
  }
  EXPECT_EQ(traffic.size(), 6u) << "every seed should give different traffic";
  EXPECT_GE(seeds_with_ring_traffic_at_the_entry, 5);
}

}  // namespace
}  // namespace crossplan::sumo
