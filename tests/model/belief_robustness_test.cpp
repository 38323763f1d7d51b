// The particle filter against its own model's mistakes: a driver who does not react to the ego as
// the model predicts, and a vehicle rebuilt after a collapse (Belief § Reaction to the ego,
// § Collapse).
#include <gtest/gtest.h>

#include <algorithm>
#include <numbers>
#include <string>

#include "crossplan/model/belief.hpp"
#include "model/support/measured_on_line.hpp"
#include "model/support/noise_free_config.hpp"
#include "model/support/synthetic_paths.hpp"

namespace crossplan::model {
namespace {

using testing::append_arc;
using testing::append_straight;
using testing::straight;

constexpr int kRing = 0;                // "W>E", from the west edge W through the ring junction M
constexpr int kEntry = 1;               // "S>E", from the south edge S into the ring at M (yields)
constexpr int kExit = 2;                // "W>N", from W, leaves northwards at X before M
constexpr double kSplit_m = 40.0;       // where kExit leaves kRing (junction X, x = -10)
constexpr double kRingMerge_m = 52.7;   // testing::kRingMerge_m on this shorter ring
constexpr double kRingLimit_mps = 7.0;  // its internal lanes' limit (the exit's: 10 m/s)

road::RoadPath path(const char* id, const char* from_edge, const std::vector<core::Vec2>& line,
                    std::vector<std::string> lanes, std::vector<double> lane_start_m,
                    std::vector<double> lane_speed_mps) {
  road::RoadPath p{id,
                   from_edge,
                   "",
                   std::move(lanes),
                   geometry::Path(line),
                   *std::min_element(lane_speed_mps.begin(), lane_speed_mps.end()),
                   0.0,
                   0.0,
                   std::move(lane_start_m),
                   std::move(lane_speed_mps)};
  p.area_exit_m = p.centreline.length();
  return p;
}

// A ring lane from the west (-50, 0) -> (100, 0), slower (kRingLimit_mps) from its junction X on,
// with an exit to the north at X (x = -10; a 60 m radius) and a yielding entry from the south
// merging at x = 0 as in testing::ring_entry_paths_with_lanes (junction M from 90 m on the entry).
road::PathSet ring_with_exit_and_entry() {
  road::PathSet set;
  set.junctions = {"X", "M"};
  set.paths.push_back(path("W>E", "W", straight({-50.0, 0.0}, {100.0, 0.0}),
                           {"W_0", ":X_0_0", ":M_0_0", "E_0"}, {0.0, kSplit_m, 45.0, 60.0},
                           {10.0, kRingLimit_mps, kRingLimit_mps, 10.0}));
  auto entry = straight({0.0, -100.0}, {0.0, -10.0});
  append_arc(entry, 10.0, -0.5 * std::numbers::pi);
  append_straight(entry, 90.0);
  set.paths.push_back(path("S>E", "S", entry, {"S_0", ":M_1_0", "E_0"},
                           {0.0, testing::kEntryJunction_m, 105.708}, {10.0, 7.0, 10.0}));
  auto exit = straight({-50.0, 0.0}, {-50.0 + kSplit_m, 0.0});
  append_arc(exit, 60.0, std::numbers::pi / 6.0);
  append_straight(exit, 40.0);
  set.paths.push_back(path("W>N", "W", exit, {"W_0", ":X_1_0", "N_0"},
                           {0.0, kSplit_m, kSplit_m + 5.0}, {10.0, 10.0, 10.0}));
  road::Conflict merge;
  merge.a = kRing;
  merge.b = kEntry;
  merge.kind = road::ConflictKind::kMerge;
  merge.a_from_m = kRingMerge_m;
  merge.a_to_m = set.paths[kRing].centreline.length();
  merge.b_from_m = testing::kEntryMerge_m;
  merge.b_to_m = set.paths[kEntry].centreline.length();
  merge.priority = road::Priority::kA;
  road::Conflict share;
  share.a = kRing;
  share.b = kExit;
  share.kind = road::ConflictKind::kShare;
  share.a_from_m = 0.0;
  share.a_to_m = kSplit_m;
  share.b_from_m = 0.0;
  share.b_to_m = kSplit_m;
  set.conflicts = {merge, share};
  set.overlap_coefficient = {0.5, 1.0, 0.5};
  return set;
}

VehicleMeasurement measure(const road::PathSet& paths, int on, double p, double v, const char* id,
                           core::Rng& noise) {
  return testing::noisy_measured_on_line(paths.paths[static_cast<std::size_t>(on)].centreline, id,
                                         p, v, noise);
}

ModelConfig every_vehicle_tracked() {
  ModelConfig config = testing::noise_free_config();
  config.track_by_relevance = 0;
  return config;
}

// A ring car at 10 m/s, slowing for the ring's slower lanes as the model predicts a driver
// unaware of the ego, measured on the lane its exit shares (the ego's merge 10 m ahead of it
// there), from start_m on, while before the split; the ego stands on the junction of its entry,
// just past its stop line. The model has such a car brake hard behind the ego (it follows the
// ego on the ring), the exit not: without the mixture the car that did not brake made the exit
// certain (Bologna XXI_Aprile_12_169 replay seed 10: P = 1 on the exit before the ego's merge,
// and the ego merged ahead of the car). aware: the car brakes as the model predicts instead.
double ring_odds(double p_unaware, bool aware) {
  const auto paths = ring_with_exit_and_entry();
  ModelConfig config = every_vehicle_tracked();
  config.filter_ego_unaware_p = p_unaware;
  const IntersectionModel model(paths, kEntry, config);
  Belief belief(model, 300);
  core::Rng rng(3);
  core::Rng noise(4);
  IntersectionModel::State s;  // the true car (noise-free model steps)
  s.ego_p_m = testing::kEntryJunction_m + 1.0;
  s.num_others = 1;
  OtherVehicle& car = s.others[0];
  car.path = kRing;
  car.p_m = 10.0;
  car.v_mps = 10.0;
  car.length_m = 5.0;
  car.width_m = 1.8;
  car.active = true;
  double ring = 0.0;
  while (s.others[0].p_m < kSplit_m - 5.0) {
    const OtherVehicle& now = s.others[0];
    belief.update(s.ego_p_m, 0.0, 0.0, {measure(paths, kRing, now.p_m, now.v_mps, "ring", noise)},
                  rng);
    ring = belief.intention_probabilities("ring")[kRing];
    s = aware ? model.propagate(s, 0.0, rng) : model.propagate_unaware_of_ego(s, 0.0, rng);
  }
  return ring;
}

TEST(BeliefRobustness, ACarUnawareOfTheEgoKeepsItsPath) {
  EXPECT_LT(ring_odds(0.0, false), 0.01);  // the old filter
  EXPECT_GT(ring_odds(0.5, false), 0.9);
}

// A car that reacts to the ego as the model predicts still tells its path: the mixture keeps the
// model's prediction where it explains the measurement.
TEST(BeliefRobustness, ACarThatReactsToTheEgoStillTellsItsPath) {
  EXPECT_GT(ring_odds(0.5, true), 0.9);
}

// A driver unaware of the ego (OtherVehicle::unaware_of_ego) does not follow it into the merge;
// model.others_unaware_of_ego_p sets the share of such particles at first sight.
TEST(BeliefRobustness, AnUnawareDriverIgnoresTheEgoOnItsJunction) {
  const auto paths = ring_with_exit_and_entry();
  ModelConfig config = every_vehicle_tracked();
  config.others_unaware_of_ego_p = 0.25;
  const IntersectionModel model(paths, kEntry, config);
  IntersectionModel::State s;
  s.ego_p_m = testing::kEntryJunction_m + 1.0;
  s.num_others = 1;
  s.others[0].path = kRing;
  s.others[0].p_m = 30.0;
  s.others[0].v_mps = 10.0;
  EXPECT_EQ(model.find_lead(s, 0).vehicle, IntersectionModel::kEgo);
  EXPECT_LT(model.other_mean_accel_mps2(s, 0), -4.0);
  s.others[0].unaware_of_ego = true;
  EXPECT_EQ(model.find_lead(s, 0).vehicle, IntersectionModel::kNone);
  core::Rng unused(1);
  const auto alone = model.propagate_unaware_of_ego(s, 0.0, unused);  // noise-free
  EXPECT_NEAR(model.other_mean_accel_mps2(s, 0),
              (alone.others[0].v_mps - s.others[0].v_mps) / config.dt_s, 1e-9);
  // Where the ego has priority, an unaware driver still reacts to it: the ego on the ring at the
  // merge, the car on the entry before its stop line.
  const IntersectionModel ring_ego(paths, kRing, config);
  IntersectionModel::State yielding = s;
  yielding.ego_p_m = kRingMerge_m;
  yielding.others[0].path = kEntry;
  yielding.others[0].p_m = testing::kEntryJunction_m - 10.0;
  yielding.others[0].v_mps = 5.0;
  EXPECT_EQ(ring_ego.find_lead(yielding, 0).vehicle, IntersectionModel::kEgo);
  Belief belief(model, 2000);
  core::Rng rng(9);
  core::Rng noise(10);
  belief.update(s.ego_p_m, 0.0, 0.0, {measure(paths, kRing, 30.0, 10.0, "ring", noise)}, rng);
  int unaware = 0;
  for (const auto& particle : belief.particles()) {
    unaware += particle.others[0].unaware_of_ego ? 1 : 0;
  }
  EXPECT_NEAR(unaware / 2000.0, 0.25, 0.04);  // binomial sd 0.01
}

// A car from the entry S, tracked there, jumps onto the ring lane past the merge, which paths
// from W share: rebuilt, it is still the car that came from S.
std::vector<double> odds_after_a_jump(int keep_entry, double to_x, double to_y) {
  const auto paths = ring_with_exit_and_entry();
  ModelConfig config = every_vehicle_tracked();
  config.rebuild_keeps_entry = keep_entry;
  const IntersectionModel model(paths, kExit, config);  // the ego out of the way
  Belief belief(model, 300);
  core::Rng rng(7);
  core::Rng noise(8);
  belief.update(0.0, 0.0, 0.0, {measure(paths, kEntry, 60.0, 8.0, "car", noise)}, rng);
  EXPECT_EQ(belief.intention_probabilities("car")[kEntry], 1.0);
  VehicleMeasurement z;
  z.id = "car";
  z.position_m = core::Vec2(to_x, to_y);
  z.heading = core::Vec2(1.0, 0.0);
  z.velocity_mps = 8.0 * z.heading;
  belief.update(0.0, 0.0, 0.0, {z}, rng);
  EXPECT_EQ(belief.last_update().rebuilt, 1);
  return belief.intention_probabilities("car");
}

TEST(BeliefRobustness, ARebuiltVehicleKeepsItsEntry) {
  EXPECT_GT(odds_after_a_jump(0, 40.0, 0.0)[kRing], 0.2);  // the old rule: as if first seen
  EXPECT_EQ(odds_after_a_jump(1, 40.0, 0.0)[kEntry], 1.0);
  // Where no path from its entry fits, the measurement decides.
  EXPECT_EQ(odds_after_a_jump(1, -30.0, 0.0)[kEntry], 0.0);
}

}  // namespace
}  // namespace crossplan::model
