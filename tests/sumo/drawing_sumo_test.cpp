// The World's drawing calls (issue 11) without a GUI: embedded libsumo and a headless sumo over
// TraCI cannot draw, and the calls change nothing in the simulation (the GUI case is tested end to
// end in tests/app/gui_sumo_test.cpp under xvfb-run).
#include <gtest/gtest.h>

#include "crossplan/sumo/world.hpp"
#include "sumo/support/sumo_files.hpp"

namespace crossplan::sumo {
namespace {

using testing::scenario_dir;

void draw_everything(World& world) {
  world.show_area(core::Vec2(-50, -50), core::Vec2(50, 50));
  world.draw_polyline("line", {core::Vec2(0, 0), core::Vec2(10, 0)}, Rgba{0, 200, 0, 255}, 1.0,
                      100);
  world.draw_point("point", core::Vec2(5, 5), Rgba{255, 0, 0, 255}, 2.0, 100);
  world.screenshot("/nonexistent/never_written.png");
  world.erase_drawing("line");
  world.erase_drawings();
}

TEST(Drawing, WorldsWithoutAGuiCannotDrawAndIgnoreTheCalls) {
  const auto cfg = scenario_dir("threeway") / "threeway.sumocfg";
  auto embedded = make_libsumo_world();
  auto headless = make_libtraci_world();
  auto plain = make_libtraci_world();
  embedded->start({cfg, 0.1, 0, {}});
  headless->start({cfg, 0.1, 0, {}});
  plain->start({cfg, 0.1, 0, {}});
  EXPECT_FALSE(embedded->can_draw());
  EXPECT_FALSE(headless->can_draw());
  for (int i = 0; i < 20; ++i) {
    draw_everything(*embedded);
    draw_everything(*headless);
    embedded->step();
    headless->step();
    plain->step();
  }
  // The same simulation as one that was never drawn into.
  const auto drawn = headless->vehicles();
  const auto reference = plain->vehicles();
  ASSERT_EQ(drawn.size(), reference.size());
  for (std::size_t i = 0; i < drawn.size(); ++i) {
    EXPECT_EQ(drawn[i].id, reference[i].id);
    EXPECT_DOUBLE_EQ(drawn[i].centre_m.x(), reference[i].centre_m.x());
  }
  EXPECT_EQ(embedded->vehicles().size(), reference.size());
  embedded->close();
  headless->close();
  plain->close();
}

}  // namespace
}  // namespace crossplan::sumo
