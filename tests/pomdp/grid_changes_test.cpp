// TAPIR's change files (issue 12): parsing (the shipped RockSample(7,8) and Tag schedules, and
// clear errors), obstacles in RockSample and Tag, and simulated runs with every change handling.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "core/support/thrown_message.hpp"
#include "crossplan/core/error.hpp"
#include "crossplan/pomdp/problems/grid_changes.hpp"
#include "crossplan/pomdp/problems/rock_sample.hpp"
#include "crossplan/pomdp/problems/simulate.hpp"
#include "crossplan/pomdp/problems/tag.hpp"

namespace crossplan::pomdp::problems {
namespace {

ChangeSchedule read(const std::string& file) {
  const std::string path = std::string(CROSSPLAN_SOURCE_DIR) + "/tests/pomdp/data/" + file;
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << path;
  return parse_changes(in, path);
}

std::string thrown(const std::string& text) {
  std::istringstream in(text);
  return test_support::thrown_message([&] { parse_changes(in, "f.txt"); });
}

TEST(GridChanges, ParsesTapirsRockSampleSchedule) {
  const ChangeSchedule s = read("rocksample-7-8-changes.txt");
  ASSERT_EQ(s.size(), 5u);
  ASSERT_EQ(s.at(5).size(), 1u);
  const GridChange& c = s.at(5)[0];
  EXPECT_TRUE(c.add);
  EXPECT_EQ(c.row0, 1);
  EXPECT_EQ(c.column0, 1);
  EXPECT_EQ(c.row1, 1);
  EXPECT_EQ(c.column1, 3);
  ASSERT_EQ(s.at(18).size(), 2u);
  EXPECT_FALSE(s.at(18)[0].add);
  EXPECT_EQ(s.at(18)[1].row0, 2);
  EXPECT_EQ(s.at(18)[1].column0, 6);
  EXPECT_TRUE(s.count(3) && s.count(9) && s.count(12));
}

TEST(GridChanges, ParsesTapirsTagSchedule) {
  const ChangeSchedule s = read("tag-changes.txt");
  ASSERT_EQ(s.size(), 4u);
  EXPECT_TRUE(s.at(3)[0].add);
  EXPECT_FALSE(s.at(5)[0].add);
  ASSERT_EQ(s.at(10).size(), 2u);
  EXPECT_EQ(s.at(10)[1].row1, 2);
  EXPECT_EQ(s.at(10)[1].column1, 9);
}

TEST(GridChanges, BadFilesNameTheLine) {
  EXPECT_EQ(thrown("t 3 : 1\nAdd Obstacles: (0, 4) (0, 4)\n\n"), "");
  EXPECT_NE(thrown("t 3 : 2\nAdd Obstacles: (0, 4) (0, 4)\n").find("missing"), std::string::npos);
  EXPECT_NE(thrown("t 3 : 1\nMove Obstacles: (0, 4) (0, 4)\n").find("f.txt:2"), std::string::npos);
  EXPECT_NE(thrown("t 3 : 1\nAdd Obstacles: (0, 4) (0, 4) x\n").find("unexpected 'x'"),
            std::string::npos);
  EXPECT_NE(thrown("t 3 : 1\nAdd Obstacles: (2, 4) (1, 4)\n").find("second corner"),
            std::string::npos);
  EXPECT_NE(thrown("t 5 : 1\nAdd Obstacles: (0, 4) (0, 4)\nt 5 : 1\n").find("steps must increase"),
            std::string::npos);
  EXPECT_NE(thrown("t -1 : 1\n").find("f.txt:1"), std::string::npos);
  EXPECT_NE(thrown("t 3 : 0\n").find("at least one"), std::string::npos);
}

TEST(GridChanges, RockSampleObstaclesBlockMoves) {
  RockSample rs;
  core::Rng rng(1);
  RockSample::State s;  // (0, 3)
  EXPECT_EQ(rs.step(s, RockSample::kNorth, rng).next_state.y, 4);
  const GridChange wall{true, 0, 4, 0, 4};  // (row, column) = (x, y) = (0, 4)
  EXPECT_EQ(rs.affected(wall, s), StateChange::kTransition);
  RockSample::State far;
  far.x = 5;
  EXPECT_EQ(rs.affected(wall, far), StateChange::kUnchanged);
  rs.apply(wall);
  EXPECT_TRUE(rs.is_obstacle(0, 4));
  EXPECT_EQ(rs.step(s, RockSample::kNorth, rng).next_state.y, 3);  // stays
  EXPECT_EQ(rs.step(s, RockSample::kEast, rng).next_state.x, 1);
  rs.apply(GridChange{false, 0, 4, 0, 4});
  EXPECT_EQ(rs.step(s, RockSample::kNorth, rng).next_state.y, 4);
  EXPECT_THROW(rs.apply(GridChange{true, 0, 0, 7, 0}), core::Error);
}

TEST(GridChanges, TagMapChangesMovesAndValues) {
  Tag tag;
  core::Rng rng(2);
  const auto c = [&](int x, int y) { return static_cast<std::uint8_t>(tag.cell_at(x, y)); };
  const Tag::State s{c(5, 0), c(0, 1)};
  EXPECT_EQ(tag.step(s, Tag::kEast, rng).next_state.robot, c(6, 0));
  const GridChange wall{true, 3, 6, 4, 6};  // TAPIR rows 3-4 = y 1, 0; column 6 = x 6
  EXPECT_EQ(tag.affected(wall, s), StateChange::kTransition);
  EXPECT_EQ(tag.affected(wall, Tag::State{c(0, 0), c(2, 1)}), StateChange::kUnchanged);
  const std::uint8_t east_of_wall = c(6, 0);
  tag.apply(wall);
  EXPECT_LT(tag.cell_at(6, 0), 0);
  EXPECT_LT(tag.cell_at(6, 1), 0);
  EXPECT_EQ(tag.step(s, Tag::kEast, rng).next_state.robot, c(5, 0));  // blocked
  // An agent inside a new obstacle may leave it.
  EXPECT_EQ(tag.step(Tag::State{east_of_wall, c(0, 1)}, Tag::kWest, rng).next_state.robot, c(5, 0));
  // The far side is reachable only around... nowhere: the corridor is cut, V* drops.
  Tag open;
  EXPECT_LT(tag.fully_observed_value(c(0, 0), c(9, 0)),
            open.fully_observed_value(open.cell_at(0, 0), open.cell_at(9, 0)));
  // Removing walls frees cells of the grid (TAPIR row 0 = y 4).
  EXPECT_LT(tag.cell_at(0, 4), 0);
  tag.apply(GridChange{false, 0, 0, 2, 0});
  EXPECT_GE(tag.cell_at(0, 4), 0);
  EXPECT_GE(tag.cell_at(0, 2), 0);
  EXPECT_EQ(tag.step(Tag::State{c(0, 1), c(9, 0)}, Tag::kNorth, rng).next_state.robot,
            tag.cell_at(0, 2));
  EXPECT_THROW(tag.apply(GridChange{true, 0, 0, 5, 0}), core::Error);
}

TEST(GridChanges, RunsWithEveryChangeHandlingFinish) {
  SolverConfig config;
  config.episodes_per_step = 500;
  config.mode = EpisodeMode::kNodeExpansion;
  config.horizon = 60;
  config.ucb_c = 5.0;
  config.discount = 0.95;
  config.particles = 300;
  const ChangeSchedule rs_changes = read("rocksample-7-8-changes.txt");
  const ChangeSchedule tag_changes = read("tag-changes.txt");
  for (ChangeHandling h :
       {ChangeHandling::kRevise, ChangeHandling::kRebuild, ChangeHandling::kIgnore}) {
    core::Rng world(3);
    config.seed = 4;
    const RunResult rs = simulate_run_with_changes(RockSample(), rs_changes, h, config, 60, world);
    EXPECT_TRUE(rs.terminal) << to_string(h);
    const RunResult tag = simulate_run_with_changes(Tag(), tag_changes, h, config, 30, world);
    // (With kIgnore the robot's observed cell can contradict the unchanged model: the belief may
    // run empty, which ends the run.)
    EXPECT_TRUE(h == ChangeHandling::kIgnore || !tag.belief_empty) << to_string(h);
    if (h == ChangeHandling::kRevise && tag.steps > 3) {
      EXPECT_GT(tag.episodes_revised, 0) << "tag";
    } else {
      EXPECT_EQ(tag.episodes_revised, 0);
    }
  }
}

}  // namespace
}  // namespace crossplan::pomdp::problems
