// The particle filter: first sight, posterior intention after a turn, drops, capacity, fuzz.
#include "crossplan/model/belief.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "crossplan/core/error.hpp"
#include "model/support/measured_on_line.hpp"
#include "model/support/synthetic_paths.hpp"

namespace crossplan::model {
namespace {

// A measurement of a vehicle at arc length p on `path` moving at v, with noise N(0, R).
VehicleMeasurement measure(const road::PathSet& paths, int path, double p, double v, const char* id,
                           core::Rng& noise, double sd = 0.1) {
  VehicleMeasurement z = testing::noisy_measured_on_line(
      paths.paths[static_cast<std::size_t>(path)].centreline, id, p, v, noise, sd);
  z.length_m = 4.5;
  z.width_m = 1.7;
  return z;
}

// The old tracking rule (every associated vehicle, nearest first): the filtering tests below put
// the ego where nothing conflicts with it.
ModelConfig nearest_rule() {
  ModelConfig config;
  config.track_by_relevance = 0;
  return config;
}

void expect_sane(const Belief& belief, int expected_others) {
  const auto particles = belief.particles();
  ASSERT_EQ(static_cast<int>(particles.size()), belief.num_particles());
  for (const auto& s : particles) {
    ASSERT_EQ(s.num_others, expected_others);
    ASSERT_TRUE(std::isfinite(s.ego_p_m) && std::isfinite(s.ego_v_mps));
    for (int i = 0; i < s.num_others; ++i) {
      const auto& v = s.others[static_cast<std::size_t>(i)];
      ASSERT_TRUE(std::isfinite(v.p_m) && std::isfinite(v.v_mps)) << i;
      ASSERT_GE(v.v_mps, 0.0);
      ASSERT_GE(v.path, 0);
    }
  }
  for (const auto& id : belief.tracked_ids()) {
    const auto p = belief.intention_probabilities(id);
    double sum = 0.0;
    for (double x : p) {
      ASSERT_TRUE(std::isfinite(x));
      ASSERT_GE(x, 0.0);
      sum += x;
    }
    ASSERT_NEAR(sum, 1.0, 1e-9) << id;
  }
}

TEST(Belief, FirstSightOnSharedPartFollowsQ) {
  auto paths = testing::fork_paths();
  paths.overlap_coefficient = {0.25, 0.75, 1.0};
  const IntersectionModel model(paths, 2, nearest_rule());
  Belief belief(model, 2000);
  core::Rng rng(11);
  core::Rng noise(12);
  belief.update(10.0, 5.0, 0.0, {measure(paths, 1, 30.0, 8.0, "car", noise)}, rng);
  ASSERT_EQ(belief.tracked_ids(), std::vector<std::string>{"car"});
  const auto p = belief.intention_probabilities("car");
  EXPECT_NEAR(p[0], 0.25, 0.04);  // binomial sd with 2000 particles: 0.01
  EXPECT_NEAR(p[1], 0.75, 0.04);
  EXPECT_EQ(p[2], 0.0);
  EXPECT_EQ(belief.last_update().added, 1);
  // Particles start at the measurement.
  for (const auto& s : belief.particles()) {
    EXPECT_NEAR(s.others[0].p_m, 30.0, 0.6);
    EXPECT_NEAR(s.others[0].v_mps, 8.0, 0.6);
    EXPECT_EQ(s.others[0].length_m, 4.5f);
    EXPECT_EQ(s.ego_p_m, 10.0);
  }
  EXPECT_THROW(belief.intention_probabilities("nobody"), core::Error);
}

TEST(Belief, TurnIsRecognisedWithinTwoSeconds) {
  const auto paths = testing::fork_paths();
  const IntersectionModel model(paths, 2, nearest_rule());
  const double dt = model.config().dt_s;
  const double split_m = 90.0;
  for (int turn_path = 0; turn_path < 2; ++turn_path) {
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
      Belief belief(model, 300);
      core::Rng rng(seed);
      core::Rng noise(1000 + seed);
      double p = 30.0;
      const double v = 8.0;
      double t_split = -1.0;
      double t = 0.0;
      bool recognised = false;
      while (p < split_m + 40.0) {
        belief.update(10.0, 5.0, 0.0, {measure(paths, turn_path, p, v, "car", noise)}, rng);
        const auto prob = belief.intention_probabilities("car");
        if (p < split_m - 5.0) {
          // Both branches stay possible on the shared part (prior q = 0.5 / 0.5).
          EXPECT_GT(prob[static_cast<std::size_t>(1 - turn_path)], 0.05)
              << "seed " << seed << " p " << p;
        }
        if (p >= split_m && t_split < 0.0) {
          t_split = t;
        }
        if (t_split >= 0.0 && prob[static_cast<std::size_t>(turn_path)] > 0.95) {
          recognised = true;
          EXPECT_LE(t - t_split, 2.0 + 1e-9) << "seed " << seed;
          break;
        }
        p += v * dt;
        t += dt;
      }
      EXPECT_TRUE(recognised) << "path " << turn_path << " seed " << seed;
    }
  }
}

TEST(Belief, DropsIgnoresAndKeepsTheNearest) {
  const auto paths = testing::crossing_paths();
  const IntersectionModel model(paths, 0, nearest_rule());
  Belief belief(model, 50);
  core::Rng rng(3);
  core::Rng noise(4);
  // Ego at p = 50 (x = -50). Ten vehicles on path 1 at p = 10, 25, ... and one off every path.
  std::vector<VehicleMeasurement> zs;
  const char* ids[] = {"a", "b", "c", "d", "e", "f", "g", "h", "i", "j"};
  for (int k = 0; k < 10; ++k) {
    zs.push_back(measure(paths, 1, 10.0 + 15.0 * k, 5.0, ids[k], noise));
  }
  VehicleMeasurement off;
  off.id = "off";
  off.position_m = {40.0, 40.0};
  zs.push_back(off);
  belief.update(50.0, 5.0, 0.0, zs, rng);
  EXPECT_EQ(static_cast<int>(belief.tracked_ids().size()), kMaxOthers);
  EXPECT_EQ(belief.last_update().ignored, 3);  // "off" and the two farthest from the ego
  const auto& tracked = belief.tracked_ids();
  EXPECT_EQ(std::find(tracked.begin(), tracked.end(), "off"), tracked.end());
  // Distances from (-50, 0): vehicle k at (0, -90 + 15 k); the farthest are k = 0 and k = 1.
  EXPECT_EQ(std::find(tracked.begin(), tracked.end(), "a"), tracked.end());
  EXPECT_EQ(std::find(tracked.begin(), tracked.end(), "b"), tracked.end());
  EXPECT_NE(std::find(tracked.begin(), tracked.end(), "j"), tracked.end());
  expect_sane(belief, kMaxOthers);
  // Next step only "e" is measured: the rest are dropped.
  belief.update(52.5, 5.0, 0.0, {measure(paths, 1, 10.0 + 15.0 * 4 + 2.5, 5.0, "e", noise)}, rng);
  EXPECT_EQ(belief.tracked_ids(), std::vector<std::string>{"e"});
  EXPECT_EQ(belief.last_update().dropped, kMaxOthers - 1);
  expect_sane(belief, 1);
  EXPECT_EQ(belief.observation().num_others, 1);
  EXPECT_TRUE(belief.observation().others[0].present);
  // Nothing measured: empty set of others, still n_par particles.
  belief.update(55.0, 5.0, 0.0, {}, rng);
  EXPECT_TRUE(belief.tracked_ids().empty());
  expect_sane(belief, 0);
}

// Issue 8 item 5: eight cars queued behind the ego (ego path 0 of the crossing, p = 60) and one on
// the crossing path 45 m before the conflict zone: the crossing one is tracked, the queue is not
// (the nearest-by-distance rule tracks the queue and misses it).
TEST(Belief, TracksTheConflictingCarNotTheQueueBehind) {
  const auto paths = testing::crossing_paths();
  const char* queue[] = {"q1", "q2", "q3", "q4", "q5", "q6", "q7", "q8"};
  std::vector<VehicleMeasurement> zs;
  core::Rng noise(5);
  for (int k = 0; k < 8; ++k) {
    zs.push_back(measure(paths, 0, 53.0 - 6.5 * k, 0.0, queue[k], noise));
  }
  const double zone_m = 100.0 - 0.5 * testing::kLaneWidth_m;
  zs.push_back(measure(paths, 1, zone_m - 45.0 - 2.25, 10.0, "crossing", noise));
  for (int rule = 0; rule < 2; ++rule) {
    ModelConfig config;
    config.track_by_relevance = rule;
    const IntersectionModel model(paths, 0, config);
    Belief belief(model, 50);
    core::Rng rng(6);
    belief.update(60.0, 0.0, 0.0, zs, rng);
    const auto& tracked = belief.tracked_ids();
    const bool has_crossing =
        std::find(tracked.begin(), tracked.end(), "crossing") != tracked.end();
    if (rule == 1) {
      EXPECT_TRUE(has_crossing);
      EXPECT_EQ(tracked.size(), 1u) << "the queue behind the ego is irrelevant";
    } else {
      EXPECT_FALSE(has_crossing);  // the old rule: the 8 nearest
      EXPECT_EQ(static_cast<int>(tracked.size()), kMaxOthers);
    }
  }
}

// The vehicle directly ahead of the ego is always tracked, even with kMaxOthers more relevant
// crossing vehicles; and the tracked set is stable: a newcomer only displaces a tracked vehicle
// when it is expected at the zone more than tracking_hysteresis_s sooner.
TEST(Belief, AlwaysTracksTheLeaderAndKeepsTheSetStable) {
  const auto paths = testing::crossing_paths();
  const IntersectionModel model(paths, 0, ModelConfig{});
  const double zone_m = 100.0 - 0.5 * testing::kLaneWidth_m;
  core::Rng noise(7);
  const char* ids[] = {"c0", "c1", "c2", "c3", "c4", "c5", "c6", "c7", "c8", "c9"};
  // Crossing vehicles at 10 m/s, 0.5 s apart: c0 reaches the zone in 0.5 s, c6 in 3.5 s
  // (relevance assumes they may accelerate at others_a_max_mps2 = 2.6: d = v t + 1.3 t²).
  auto crossing = [&](int k, double seconds) {
    const double d = 10.0 * seconds + 1.3 * seconds * seconds;
    return measure(paths, 1, zone_m - d - 2.25, 10.0, ids[k], noise);
  };
  std::vector<VehicleMeasurement> zs;
  for (int k = 0; k < 7; ++k) {
    zs.push_back(crossing(k, 0.5 * (k + 1)));
  }
  // Ahead of the ego (p = 60, 5 m/s) at 81 m, 16.25 m gap: the ego needs 3.25 s to close it;
  // directly ahead at 75 m.
  zs.push_back(measure(paths, 0, 81.0, 3.0, "far_ahead", noise));
  zs.push_back(measure(paths, 0, 75.0, 3.0, "leader", noise));
  Belief belief(model, 50);
  core::Rng rng(8);
  belief.update(60.0, 5.0, 0.0, zs, rng);
  auto tracked = belief.tracked_ids();
  ASSERT_EQ(static_cast<int>(tracked.size()), kMaxOthers);
  EXPECT_EQ(tracked.front(), "leader");  // directly ahead: the smallest gap
  EXPECT_NE(std::find(tracked.begin(), tracked.end(), "far_ahead"), tracked.end());
  EXPECT_EQ(std::find(tracked.begin(), tracked.end(), "c6"), tracked.end());  // 3.5 s > 3.25 s
  // A newcomer sooner than far_ahead (3.25 s), but by less than the hysteresis (1 s), does not
  // displace it ...
  zs.push_back(crossing(9, 2.5));
  belief.update(60.0, 5.0, 0.0, zs, rng);
  EXPECT_EQ(belief.tracked_ids(), tracked);
  // ... one 2.25 s sooner does.
  zs.back() = crossing(9, 1.0);
  belief.update(60.0, 5.0, 0.0, zs, rng);
  tracked = belief.tracked_ids();
  EXPECT_NE(std::find(tracked.begin(), tracked.end(), "c9"), tracked.end());
  EXPECT_EQ(std::find(tracked.begin(), tracked.end(), "far_ahead"), tracked.end());
  EXPECT_NE(std::find(tracked.begin(), tracked.end(), "leader"), tracked.end());
}

TEST(Belief, RebuildsWhenTheMeasurementJumps) {
  const auto paths = testing::crossing_paths();
  const IntersectionModel model(paths, 0, ModelConfig{});
  Belief belief(model, 100);
  core::Rng rng(8);
  core::Rng noise(9);
  belief.update(20.0, 5.0, 0.0, {measure(paths, 1, 30.0, 5.0, "x", noise)}, rng);
  belief.update(22.5, 5.0, 0.0, {measure(paths, 1, 60.0, 5.0, "x", noise)}, rng);  // teleported
  EXPECT_EQ(belief.last_update().rebuilt, 1);
  for (const auto& s : belief.particles()) {
    EXPECT_NEAR(s.others[0].p_m, 60.0, 0.6);
  }
}

TEST(Belief, FuzzNeverNaNNeverEmpty) {
  const auto paths = testing::fork_paths();
  const IntersectionModel model(paths, 0, ModelConfig{});
  const char* ids[] = {"a", "b", "c", "d", "e", "f", "g", "h", "i", "j", "k", "l"};
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    core::Rng rng(seed);
    core::Rng fuzz(seed * 7919);
    Belief belief(model, 64);
    double ego_p = 0.0;
    for (int step = 0; step < 40; ++step) {
      std::vector<VehicleMeasurement> zs;
      const int count = static_cast<int>(fuzz.below(12));
      for (int k = 0; k < count; ++k) {
        VehicleMeasurement z;
        z.id = ids[fuzz.below(12)];
        const int path = static_cast<int>(fuzz.below(2));
        const double p = fuzz.uniform(-20.0, 180.0);
        const auto& line = paths.paths[static_cast<std::size_t>(path)].centreline;
        z.position_m = line.position(p) + core::Vec2(fuzz.normal(0.0, 2.0), fuzz.normal(0.0, 2.0));
        z.velocity_mps = {fuzz.normal(0.0, 10.0), fuzz.normal(0.0, 10.0)};
        z.heading = {fuzz.normal(), fuzz.normal()};
        if (fuzz.bernoulli(0.05)) {
          z.position_m.x() = std::numeric_limits<double>::quiet_NaN();
        }
        if (fuzz.bernoulli(0.05)) {
          z.heading = core::Vec2::Zero();
          z.velocity_mps = core::Vec2::Zero();
        }
        if (fuzz.bernoulli(0.1)) {
          z.position_m = {fuzz.uniform(-300.0, 300.0), fuzz.uniform(-300.0, 300.0)};
        }
        zs.push_back(z);
      }
      ego_p += fuzz.uniform(0.0, 5.0);
      ASSERT_NO_THROW(
          belief.update(ego_p, fuzz.uniform(0.0, 10.0), -2.0 + 3.0 * fuzz.uniform(), zs, rng));
      const int tracked = static_cast<int>(belief.tracked_ids().size());
      ASSERT_LE(tracked, kMaxOthers);
      expect_sane(belief, tracked);
    }
  }
}

}  // namespace
}  // namespace crossplan::model
