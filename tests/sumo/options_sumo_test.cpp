// crossplan's own SUMO options, observed in SUMO's behaviour: collisions are physical contact only
// (--collision.mingap-factor 0), colliders keep driving (--collision.action warn), and nobody is
// teleported for waiting (--time-to-teleport -1).
#include <gtest/gtest.h>

#include "crossplan/sumo/world.hpp"
#include "sumo/support/sumo_files.hpp"

namespace crossplan::sumo {
namespace {

using testing::TempDir;
using testing::write_file;

// A straight 600 m road east; "lead" departs 100 m ahead of "follow".
std::filesystem::path write_road(const TempDir& dir) {
  write_file(dir / "road.nod.xml",
             R"(<nodes><node id="A" x="0" y="0"/><node id="B" x="600" y="0"/></nodes>)");
  write_file(dir / "road.edg.xml",
             R"(<edges><edge id="AB" from="A" to="B" numLanes="1" speed="15"/></edges>)");
  testing::netconvert(dir.path(), "road");
  write_file(dir / "road.rou.xml",
             R"(<routes><vType id="t" length="5" width="1.8" minGap="2.5" sigma="0"/>
                <route id="r" edges="AB"/>
                <vehicle id="follow" type="t" route="r" depart="0" departPos="20" departSpeed="0"/>
                <vehicle id="lead" type="t" route="r" depart="0" departPos="120" departSpeed="0"/>
                </routes>)");
  return testing::write_sumocfg(dir.path(), "road");
}

// Gap between the follower's front bumper and the leader's rear bumper (m).
double bumper_gap_m(const World& world) {
  const auto lead = world.vehicle("lead");
  const auto follow = world.vehicle("follow");
  return (lead->centre_m.x() - 0.5 * lead->length_m) -
         (follow->centre_m.x() + 0.5 * follow->length_m);
}

TEST(SumoOptions, CollisionMeansContactAndTheVehiclesKeepDriving) {
  TempDir dir("contact");
  auto world = make_libsumo_world();
  world->start({write_road(dir), 0.1, 1, {}});
  world->step();
  world->take_control("lead");
  world->take_control("follow");
  world->set_speed("lead", 0.0);
  // Creep up to 1 m behind the leader (below its minGap of 2.5 m): no collision yet.
  world->set_speed("follow", 10.0);
  while (bumper_gap_m(*world) > 1.0 + 10.0 * 0.1) {
    world->step();
    EXPECT_TRUE(world->collisions().empty()) << "gap " << bumper_gap_m(*world);
  }
  world->set_speed("follow", 0.5);
  int steps_with_collision = 0;
  double first_contact_gap_m = 1.0;
  for (int i = 0; i < 60; ++i) {
    world->step();
    if (!world->collisions().empty()) {
      if (steps_with_collision == 0) {
        first_contact_gap_m = bumper_gap_m(*world);
        const CollisionReport c = world->collisions().front();
        EXPECT_EQ(c.collider, "follow");
        EXPECT_EQ(c.victim, "lead");
        EXPECT_EQ(c.type, "collision");
      }
      ++steps_with_collision;
    }
  }
  EXPECT_LE(first_contact_gap_m, 0.0) << "a collision was registered before contact";
  EXPECT_GT(steps_with_collision, 10) << "warn: reported every step while overlapping";
  EXPECT_TRUE(world->vehicle("follow").has_value());  // not removed or teleported
  EXPECT_TRUE(world->teleported().empty());
}

TEST(SumoOptions, WaitingVehiclesAreNeverTeleported) {
  // SUMO's default would teleport the follower after 300 s behind a stopped leader.
  TempDir dir("wait");
  auto world = make_libsumo_world();
  world->start({write_road(dir), 0.1, 1, {}});
  world->step();
  world->take_control("lead");
  world->set_speed("lead", 0.0);
  int teleports = 0;
  for (int i = 0; i < 4000; ++i) {
    world->step();
    teleports += static_cast<int>(world->teleported().size());
  }
  EXPECT_EQ(teleports, 0);
  EXPECT_NEAR(world->vehicle("follow")->speed_mps, 0.0, 1e-9);  // it really waited
  EXPECT_GT(world->time_s(), 400.0);
}

}  // namespace
}  // namespace crossplan::sumo
