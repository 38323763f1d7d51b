// The benchmark problems behave as specified (RockSample(7,8), Tag), and a short simulated run
// of the solver on each works end to end (the return targets belong to `crossplan bench-pomdp`).
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "crossplan/pomdp/problems/rock_sample.hpp"
#include "crossplan/pomdp/problems/simulate.hpp"
#include "crossplan/pomdp/problems/tag.hpp"
#include "crossplan/pomdp/problems/tiger.hpp"

namespace crossplan::pomdp::problems {
namespace {

constexpr double kGamma = 0.95;

RockSample::State all_sampled_at(int x, int y) {
  RockSample::State s;
  s.x = static_cast<std::int8_t>(x);
  s.y = static_cast<std::int8_t>(y);
  s.sampled = 0xFF;
  return s;
}

TEST(RockSample, StartsAtTheStandardCellKnowingNothing) {
  const RockSample rs;
  core::Rng rng(1);
  const auto s = rs.sample_initial_state(rng);
  EXPECT_EQ(s.x, 0);
  EXPECT_EQ(s.y, 3);
  EXPECT_EQ(s.sampled, 0);
  for (float e : s.evidence) {
    EXPECT_EQ(e, 0.0f);
  }
  EXPECT_EQ(rs.num_actions(), 13);
  EXPECT_EQ(rs.rock_x(3), 6);
  EXPECT_EQ(rs.rock_y(3), 3);
}

TEST(RockSample, LegalActions) {
  const RockSample rs;
  RockSample::State s;  // (0, 3)
  EXPECT_FALSE(rs.is_legal(s, RockSample::kWest));
  EXPECT_TRUE(rs.is_legal(s, RockSample::kNorth));
  EXPECT_TRUE(rs.is_legal(s, RockSample::kEast));
  EXPECT_FALSE(rs.is_legal(s, RockSample::kSample));  // no rock at (0, 3)
  s.y = 1;                                            // rock 1
  EXPECT_TRUE(rs.is_legal(s, RockSample::kSample));
  s.sampled = 1 << 1;
  EXPECT_FALSE(rs.is_legal(s, RockSample::kSample));
  EXPECT_FALSE(rs.is_legal(s, RockSample::kCheck0 + 1));
  EXPECT_TRUE(rs.is_legal(s, RockSample::kCheck0 + 2));
  s.y = 6;
  EXPECT_FALSE(rs.is_legal(s, RockSample::kNorth));
}

TEST(RockSample, KnowledgePrunesActions) {
  const RockSample rs;
  const RockSample unpruned(false);
  RockSample::State s;
  s.x = 2;
  s.y = 0;                // on rock 0
  s.evidence[0] = -4.0f;  // known bad
  EXPECT_FALSE(rs.is_legal(s, RockSample::kSample));
  EXPECT_TRUE(unpruned.is_legal(s, RockSample::kSample));
  EXPECT_FALSE(rs.is_legal(s, RockSample::kCheck0 + 0));  // known: no more checks
  s.evidence[0] = 2.0f;
  EXPECT_TRUE(rs.is_legal(s, RockSample::kCheck0 + 0));
  // West of x = 2 lie rocks 1 (0,1) and 7 (1,6): known bad or sampled -> no move west.
  s.evidence[1] = -4.0f;
  s.sampled = 1 << 7;
  EXPECT_FALSE(rs.is_legal(s, RockSample::kWest));
  EXPECT_TRUE(unpruned.is_legal(s, RockSample::kWest));
  s.evidence[1] = 0.0f;
  EXPECT_TRUE(rs.is_legal(s, RockSample::kWest));
  EXPECT_TRUE(rs.is_legal(s, RockSample::kEast));  // the exit is always open
}

TEST(RockSample, SamplingAndExitRewards) {
  const RockSample rs;
  core::Rng rng(2);
  RockSample::State s;
  s.x = 2;
  s.y = 0;              // rock 0
  s.good = 0b00000001;  // rock 0 good
  const auto good = rs.step(s, RockSample::kSample, rng);
  EXPECT_EQ(good.reward, 10.0);
  EXPECT_EQ(good.next_state.good & 1, 0);  // sampled rocks turn bad
  EXPECT_EQ(good.next_state.sampled & 1, 1);
  EXPECT_FALSE(good.terminal);
  s.good = 0;
  EXPECT_EQ(rs.step(s, RockSample::kSample, rng).reward, -10.0);
  s.x = 6;
  const auto exit = rs.step(s, RockSample::kEast, rng);
  EXPECT_EQ(exit.reward, 10.0);
  EXPECT_TRUE(exit.terminal);
  s.x = 5;
  const auto move = rs.step(s, RockSample::kEast, rng);
  EXPECT_EQ(move.next_state.x, 6);
  EXPECT_EQ(move.reward, 0.0);
  EXPECT_FALSE(move.terminal);
}

TEST(RockSample, SensorAccuracyFollowsTheHalfEfficiencyDistance) {
  const RockSample rs;
  core::Rng rng(3);
  RockSample::State s;  // (0, 3); rock 3 at (6, 3): distance 6
  s.good = 1 << 3;
  constexpr int kDraws = 40000;
  int correct = 0;
  for (int i = 0; i < kDraws; ++i) {
    correct += rs.step(s, RockSample::kCheck0 + 3, rng).observation == RockSample::kGood ? 1 : 0;
  }
  const double eta = std::exp2(-6.0 / 20.0);
  EXPECT_NEAR(correct / static_cast<double>(kDraws), 0.5 * (1 + eta), 0.01);  // sd 0.0012
  const auto reading = rs.step(s, RockSample::kCheck0 + 3, rng);
  const double llr = std::log((1 + eta) / (1 - eta));
  EXPECT_NEAR(reading.next_state.evidence[3], reading.observation == RockSample::kGood ? llr : -llr,
              1e-5);
  // At distance 0 the reading is always right.
  s.x = 6;
  s.good = 0;
  for (int i = 0; i < 1000; ++i) {
    ASSERT_EQ(rs.step(s, RockSample::kCheck0 + 3, rng).observation, RockSample::kBad);
  }
}

TEST(RockSample, HeuristicIsTheGreedyPolicyReturn) {
  const RockSample rs;
  core::Rng rng(4);
  EXPECT_NEAR(rs.heuristic_value(all_sampled_at(0, 3), rng), std::pow(kGamma, 6) * 10, 1e-12);
  // At rock 3 (6, 3), the only unsampled rock, truly good.
  auto s = all_sampled_at(6, 3);
  s.sampled = static_cast<std::uint8_t>(~(1u << 3));
  s.good = 1 << 3;
  s.evidence[3] = 5.0f;  // confident: sample at once, exit next step
  EXPECT_NEAR(rs.heuristic_value(s, rng), 10 + kGamma * 10, 1e-12);
  s.evidence[3] = 0.0f;  // unsure: check (exact at distance 0), sample, exit
  EXPECT_NEAR(rs.heuristic_value(s, rng), kGamma * 10 + kGamma * kGamma * 10, 1e-12);
  s.good = 0;  // ... a bad rock is not sampled
  EXPECT_NEAR(rs.heuristic_value(s, rng), kGamma * 10, 1e-12);
  s.evidence[3] = -5.0f;  // believed bad: not visited
  EXPECT_NEAR(rs.heuristic_value(s, rng), 10, 1e-12);
}

TEST(Tag, MapHas29CellsWithTheRoomAboveColumnsFiveToSeven) {
  const Tag tag;
  int free = 0;
  for (int y = 0; y < 5; ++y) {
    for (int x = 0; x < 10; ++x) {
      free += tag.cell_at(x, y) >= 0 ? 1 : 0;
    }
  }
  EXPECT_EQ(free, Tag::kCells);
  EXPECT_GE(tag.cell_at(5, 4), 0);
  EXPECT_GE(tag.cell_at(7, 2), 0);
  EXPECT_LT(tag.cell_at(4, 2), 0);
  EXPECT_LT(tag.cell_at(8, 2), 0);
  EXPECT_LT(tag.cell_at(10, 0), 0);
}

TEST(Tag, TagRewardsAndBlockedMoves) {
  const Tag tag;
  core::Rng rng(5);
  const auto c = [&](int x, int y) { return static_cast<std::uint8_t>(tag.cell_at(x, y)); };
  const auto hit = tag.step(Tag::State{c(3, 1), c(3, 1)}, Tag::kTag, rng);
  EXPECT_EQ(hit.reward, 10.0);
  EXPECT_TRUE(hit.terminal);
  const auto miss = tag.step(Tag::State{c(3, 1), c(4, 1)}, Tag::kTag, rng);
  EXPECT_EQ(miss.reward, -10.0);
  EXPECT_FALSE(miss.terminal);
  EXPECT_EQ(miss.next_state.robot, c(3, 1));
  const auto blocked = tag.step(Tag::State{c(0, 0), c(9, 1)}, Tag::kWest, rng);
  EXPECT_EQ(blocked.reward, -1.0);
  EXPECT_EQ(blocked.next_state.robot, c(0, 0));
  EXPECT_EQ(tag.step(Tag::State{c(4, 1), c(9, 1)}, Tag::kNorth, rng).next_state.robot, c(4, 1));
  EXPECT_EQ(tag.step(Tag::State{c(5, 1), c(9, 1)}, Tag::kNorth, rng).next_state.robot, c(5, 2));
}

TEST(Tag, TagIsLegalOnlyInTheOpponentsCellAndTheStartIsApart) {
  const Tag tag;
  EXPECT_TRUE(tag.is_legal(Tag::State{3, 3}, Tag::kTag));
  EXPECT_FALSE(tag.is_legal(Tag::State{3, 4}, Tag::kTag));
  EXPECT_TRUE(tag.is_legal(Tag::State{3, 4}, Tag::kNorth));
  EXPECT_TRUE(Tag(false).is_legal(Tag::State{3, 4}, Tag::kTag));
  core::Rng rng(8);
  std::vector<int> seen(Tag::kCells, 0);
  for (int i = 0; i < 2000; ++i) {
    const auto s = tag.sample_initial_state(rng);
    ASSERT_NE(s.robot, s.opponent);
    ++seen[s.opponent];
  }
  for (int c = 0; c < Tag::kCells; ++c) {
    EXPECT_GT(seen[c], 20) << "cell " << c;  // uniform: 69 expected
  }
  const auto belief = tag.initial_belief(Tag::State{5, 9}, 500, rng);
  for (const auto& s : belief) {
    ASSERT_EQ(s.robot, 5);
    ASSERT_NE(s.opponent, 5);
  }
}

TEST(Tag, OpponentMovesAwayWithProbabilityPointEight) {
  const Tag tag;
  core::Rng rng(6);
  const auto c = [&](int x, int y) { return static_cast<std::uint8_t>(tag.cell_at(x, y)); };
  // Robot (0, 0), opponent (3, 0): east 0.4; same row: north 0.2, south blocked (stay) 0.2;
  // stay 0.2.
  std::map<int, int> count;
  constexpr int kDraws = 50000;
  for (int i = 0; i < kDraws; ++i) {
    ++count[tag.step(Tag::State{c(0, 0), c(3, 0)}, Tag::kSouth, rng).next_state.opponent];
  }
  EXPECT_EQ(count.size(), 3u);
  EXPECT_NEAR(count[c(4, 0)] / double(kDraws), 0.4, 0.01);
  EXPECT_NEAR(count[c(3, 1)] / double(kDraws), 0.2, 0.01);
  EXPECT_NEAR(count[c(3, 0)] / double(kDraws), 0.4, 0.01);
  // The observation: the robot's cell and whether the opponent is there.
  const auto seen = tag.step(Tag::State{c(2, 0), c(0, 1)}, Tag::kNorth, rng);
  EXPECT_EQ(seen.observation / 2, seen.next_state.robot);
  EXPECT_EQ(seen.observation % 2, seen.next_state.robot == seen.next_state.opponent ? 1 : 0);
}

TEST(Tag, FullyObservedValuesAreConsistent) {
  const Tag tag;
  for (int r = 0; r < Tag::kCells; ++r) {
    EXPECT_DOUBLE_EQ(tag.fully_observed_value(r, r), 10.0);
    for (int o = 0; o < Tag::kCells; ++o) {
      EXPECT_LE(tag.fully_observed_value(r, o), 10.0);
      EXPECT_GE(tag.fully_observed_value(r, o), -20.0);
    }
  }
  const int a = tag.cell_at(0, 0);
  EXPECT_GT(tag.fully_observed_value(a, tag.cell_at(1, 0)),
            tag.fully_observed_value(a, tag.cell_at(9, 0)));
}

TEST(Tag, LeafValueIsTheOpenSpacePursuitOverTheShortestPath) {
  Tag tag;
  const auto pursuit = [](int d) {
    const double reach = std::pow(kGamma, d / 0.2);
    return -(1.0 - reach) / (1.0 - kGamma) + 10.0 * reach;
  };
  core::Rng rng(1);
  for (int r = 0; r < Tag::kCells; ++r) {
    for (int o = 0; o < Tag::kCells; ++o) {
      // On the standard map the shortest path is the Manhattan distance (TAPIR's).
      const int d =
          std::abs(tag.cell_x(r) - tag.cell_x(o)) + std::abs(tag.cell_y(r) - tag.cell_y(o));
      ASSERT_EQ(tag.distance(r, o), d) << r << " " << o;
      EXPECT_NEAR(tag.heuristic_value(
                      Tag::State{static_cast<std::uint8_t>(r), static_cast<std::uint8_t>(o)}, rng),
                  pursuit(d), 1e-12);
    }
  }
  EXPECT_DOUBLE_EQ(tag.pursuit_value(3, 3), 10.0);
  // TAPIR's first Tag change blocks the corridor at x = 6: from (5, 0) to (7, 0) through the room.
  tag.apply(GridChange{true, 3, 6, 4, 6});
  const int from = tag.cell_at(5, 0);
  const int to = tag.cell_at(7, 0);
  EXPECT_EQ(tag.distance(from, to), 6);
  EXPECT_NEAR(tag.pursuit_value(from, to), pursuit(6), 1e-12);
}

// Tag with the fully observed game's V* as its leaf value (the heuristic before the pursuit).
struct TagWithFullyObservedLeaf : Tag {
  double heuristic_value(const State& s, core::Rng& /*rng*/) const {
    return fully_observed_value(s.robot, s.opponent);
  }
};

// bench-pomdp's Tag settings at 1,000 episodes per step; the mean discounted return of 40 runs.
template <class M>
double tag_return_at_1000_episodes(const M& tag) {
  SolverConfig config;
  config.episodes_per_step = 1000;
  config.mode = EpisodeMode::kNodeExpansion;
  config.horizon = 100;
  config.ucb_c = 10.0;
  config.discount = kGamma;
  config.particles = 1000;
  core::Rng world(11);
  double sum = 0.0;
  for (int run = 0; run < 40; ++run) {
    config.seed = 500 + static_cast<std::uint64_t>(run);
    sum += simulate_run(tag, config, 100, world).discounted_return;
  }
  return sum / 40.0;
}

TEST(Tag, ThePursuitLeafValueReturnsMoreThanVStarAtASmallBudget) {
  // Measured with bench-pomdp (100 runs, seed 1): -6.78 ± 0.59 against -8.73 ± 0.51.
  const double pursuit = tag_return_at_1000_episodes(Tag());
  const double fully_observed = tag_return_at_1000_episodes(TagWithFullyObservedLeaf());
  EXPECT_GT(pursuit, fully_observed + 1.0) << pursuit << " vs " << fully_observed;
}

TEST(Simulate, ShortRunsOfEveryProblemFinish) {
  SolverConfig config;
  config.episodes_per_step = 1000;
  config.mode = EpisodeMode::kNodeExpansion;
  config.horizon = 60;
  config.ucb_c = 5.0;
  config.discount = kGamma;
  config.particles = 300;
  core::Rng world(7);
  for (int run = 0; run < 2; ++run) {
    config.seed = 100 + static_cast<std::uint64_t>(run);
    const RunResult rs = simulate_run(RockSample(), config, 100, world);
    EXPECT_TRUE(rs.terminal);
    EXPECT_GT(rs.discounted_return, 0.0);  // at least the exit, minus at most one bad rock
    EXPECT_EQ(rs.plan_ms.size(), static_cast<std::size_t>(rs.steps));
    EXPECT_EQ(rs.episodes, 1000LL * rs.steps);
    const RunResult tag = simulate_run(Tag(), config, 100, world);
    EXPECT_FALSE(tag.belief_empty);
    EXPECT_LE(tag.steps, 100);
  }
  config.mode = EpisodeMode::kFullDepth;
  config.horizon = 4;
  config.ucb_c = 100.0;
  const RunResult tiger = simulate_run(Tiger(), config, 10, world);
  EXPECT_EQ(tiger.steps, 10);
  EXPECT_FALSE(tiger.belief_empty);
}

}  // namespace
}  // namespace crossplan::pomdp::problems
