// Intention on a lane two paths share (issue 8 item 6): every particle keeps its μ, so a car
// braking for its turn raises P(turn) before the paths split (the paper's weighting), while
// model.mix_shared_intentions = 1 (the old rule) keeps P at the prior q until the split.
#include <gtest/gtest.h>

#include <algorithm>
#include <utility>

#include "crossplan/model/belief.hpp"
#include "crossplan/model/intersection_model.hpp"
#include "model/support/measured_on_line.hpp"
#include "model/support/synthetic_paths.hpp"

namespace crossplan::model {
namespace {

constexpr double kApproach_mps = 10.0;
constexpr double kTurn_mps = 5.0;
constexpr double kSplit_m = 90.0;  // fork_paths: the paths share [0, 90]

// fork_paths with SUMO-like lane limits: the shared approach at 10 m/s, the right turn's
// internal lane (15 m radius, 23.6 m) at 5 m/s, the straight internal lane at 10 m/s.
road::PathSet fork_with_lane_speeds() {
  road::PathSet paths = testing::fork_paths();
  road::RoadPath& straight = paths.paths[0];
  straight.lanes = {"S_in_0", ":F_0_0", "N_out_0"};
  straight.lane_start_m = {0.0, kSplit_m, kSplit_m + 10.0};
  straight.lane_speed_mps = {kApproach_mps, kApproach_mps, kApproach_mps};
  road::RoadPath& turn = paths.paths[1];
  turn.lanes = {"S_in_0", ":F_1_0", "E_out_0"};
  turn.lane_start_m = {0.0, kSplit_m, kSplit_m + 23.6};
  turn.lane_speed_mps = {kApproach_mps, kTurn_mps, kApproach_mps};
  turn.speed_limit_mps = kTurn_mps;
  return paths;
}

VehicleMeasurement measure_on(const road::PathSet& paths, int path, double p, double v,
                              core::Rng& noise) {
  return testing::noisy_measured_on_line(paths.paths[static_cast<std::size_t>(path)].centreline,
                                         "car", p, v, noise);
}

// P(turn) of a car that drives exactly as the model predicts a turning car (IDM towards the
// turn's lane limits, no noise), at the last update before the split.
double p_turn_before_split(int mix_shared_intentions, std::uint64_t seed) {
  const road::PathSet paths = fork_with_lane_speeds();
  ModelConfig config;
  config.track_by_relevance = 0;  // the ego (path 2) is far away: track by distance
  config.mix_shared_intentions = mix_shared_intentions;
  config.others_a_min_mps2 = -3.0;  // comfortable braking: the turn shows from 12.5 m before it
  const IntersectionModel model(paths, 2, config);
  const double dt = model.config().dt_s;
  Belief belief(model, 300);
  core::Rng rng(seed);
  core::Rng noise(1000 + seed);
  State truth;
  truth.num_others = 1;
  truth.others[0].path = 1;
  truth.others[0].p_m = 40.0;
  truth.others[0].v_mps = kApproach_mps;
  double p_turn = -1.0;
  while (truth.others[0].p_m < kSplit_m) {
    OtherVehicle& car = truth.others[0];
    belief.update(10.0, 0.0, 0.0, {measure_on(paths, 1, car.p_m, car.v_mps, noise)}, rng);
    p_turn = belief.intention_probabilities("car")[1];
    const double a = model.other_mean_accel_mps2(truth, 0);
    car.p_m += car.v_mps * dt + 0.5 * a * dt * dt;
    car.v_mps = std::max(0.0, car.v_mps + a * dt);
  }
  return p_turn;
}

TEST(SharedLaneIntention, BrakingForTheTurnRaisesPTurnBeforeTheSplit) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    EXPECT_GT(p_turn_before_split(0, seed), 0.9) << "seed " << seed;
  }
}

TEST(SharedLaneIntention, TheOldMixingRuleKeepsThePriorUntilTheSplit) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    EXPECT_NEAR(p_turn_before_split(1, seed), 0.5, 0.15) << "seed " << seed;
  }
}

// The lowest P(turn) over the updates on the shared entry of a car the model predicts badly (it
// brakes from 13 to 7 m/s at 2 m/s² on a 10 m/s lane, the IDM says otherwise), on a fork whose
// two paths predict the same dynamics there (equal limits): the measurements are equally likely
// under both, so only Monte Carlo noise can tell the paths apart.
// The lowest probability of either fork path over the belief's updates of a car on path 1,
// from 20 m at v0_mps until p_end_m, accelerating at accel(p, v) (m/s²) in between.
template <class Accel>
double lowest_fork_path_probability(
    const road::PathSet& paths, int tie_path_odds, std::uint64_t seed, double v0_mps,
    double p_end_m, Accel accel, double jitter_sd = ModelConfig{}.others_speed_factor_jitter_sd) {
  ModelConfig config;
  config.track_by_relevance = 0;
  config.tie_path_odds = tie_path_odds;
  config.others_speed_factor_jitter_sd = jitter_sd;
  const IntersectionModel model(paths, 2, config);
  const double dt = model.config().dt_s;
  Belief belief(model, 300);
  core::Rng rng(seed);
  core::Rng noise(1000 + seed);
  double p = 20.0;
  double v = v0_mps;
  double lowest = 1.0;
  while (p < p_end_m) {
    belief.update(10.0, 0.0, 0.0, {measure_on(paths, 1, p, v, noise)}, rng);
    const auto intention = belief.intention_probabilities("car");
    lowest = std::min({lowest, intention[0], intention[1]});
    const double a = accel(p, v);
    p += v * dt + 0.5 * a * dt * dt;
    v += a * dt;
  }
  return lowest;
}

double lowest_p_turn_of_a_mispredicted_car(std::uint64_t seed) {
  return lowest_fork_path_probability(testing::fork_paths(), 1, seed, 13.0, kSplit_m - 5.0,
                                      [](double, double v) { return v > 7.0 ? -2.0 : 0.0; });
}

// Issue 8, generated roundabout3 net 2 seed 2 (with model.tie_path_odds = 1, which restores tied
// odds before resampling): a ring car's exit path took P = 1 on the approach
// (the lanes all its paths share), the others' particles dissolved, and the ego entered ahead of
// the car, which stayed on the ring. A path the car can still take keeps its probability until
// the evidence tells the paths apart.
TEST(SharedLaneIntention, MonteCarloNoiseDoesNotDecideBetweenPathsOfEqualDynamics) {
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    EXPECT_GT(lowest_p_turn_of_a_mispredicted_car(seed), 0.2) << "seed " << seed;
  }
}

// Both paths of the fork slow down to 7.3 m/s at the split (a ring's limit) from a 13.89 m/s
// approach, but their slow lanes start 1.5 cm apart, as the splines of SUMO paths through the
// same lanes put them: the desired-speed ramps before the split differ by about 0.005 m/s.
road::PathSet fork_into_a_slow_ring() {
  road::PathSet paths = testing::fork_paths();
  constexpr double kApproach = 13.89;
  constexpr double kRing = 7.3;
  for (int k = 0; k < 2; ++k) {
    road::RoadPath& path = paths.paths[static_cast<std::size_t>(k)];
    const double start = kSplit_m + 0.015 * k;
    path.lanes = {"S_in_0", k == 0 ? ":F_0_0" : ":F_1_0", k == 0 ? "N_out_0" : "E_out_0"};
    path.lane_start_m = {0.0, start, start + 10.0};
    path.lane_speed_mps = {kApproach, kRing, kRing};
    path.speed_limit_mps = kRing;
  }
  return paths;
}

// The lowest P(turn) over the updates before the split of a car that brakes from 13.5 to
// 7.3 m/s for the slow lane both its paths enter.
double lowest_p_turn_braking_for_the_ring(
    int tie_path_odds, std::uint64_t seed,
    double jitter_sd = ModelConfig{}.others_speed_factor_jitter_sd) {
  return lowest_fork_path_probability(
      fork_into_a_slow_ring(), tie_path_odds, seed, 13.5, kSplit_m - 1.0,
      [](double p, double v) { return p > 55.0 && v > 7.3 ? -2.5 : 0.0; }, jitter_sd);
}

// Issue 8, generated roundabout3 net 2 seed 2: the ring car's three paths (exit at the ego's arm,
// stay on the ring) share its approach and enter the ring on the same lanes, yet P(exit) went
// from 0.42 to 1 in one update 45 m before the ring, where the paths' v_des ramps differed by
// 0.005 m/s (an exact comparison did not tie them); the ego entered ahead of the car, which
// stayed on the ring and braked at 9 m/s². Desired speeds that one measurement cannot tell apart
// tie the paths (Belief::tie_speed_mps). The speed-factor jitter (the default) keeps them too:
// the noise that decided came from particles whose factors all descended from a few ancestors.
TEST(SharedLaneIntention, DesiredSpeedsApartByLessThanAMeasurementCanResolveStayTied) {
  int collapsed = 0;
  int collapsed_with_jitter = 0;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    EXPECT_GT(lowest_p_turn_braking_for_the_ring(1, seed), 0.3) << "seed " << seed;
    EXPECT_GT(lowest_p_turn_braking_for_the_ring(1, seed, 0.0), 0.3) << "seed " << seed;
    collapsed += lowest_p_turn_braking_for_the_ring(0, seed, 0.0) < 0.05;
    collapsed_with_jitter += lowest_p_turn_braking_for_the_ring(0, seed, 0.05) < 0.05;
  }
  // The old rule (tie_path_odds = 0) with plain copies lets noise decide in some seeds.
  EXPECT_GT(collapsed, 0);
  EXPECT_EQ(collapsed_with_jitter, 0);
}

// A car that brakes before the split exactly as the model's turning car, then goes straight on:
// its braking made the turn near-certain (the model's evidence, right as far as it goes), but
// with model.path_floor the straight path keeps enough particles and weight to take the car
// back once it is on its lane, without rebuilding it. Returns {P(straight) at the last update,
// rebuilds after the split}.
std::pair<double, int> straight_after_braking_for_the_turn(double path_floor) {
  const road::PathSet paths = fork_with_lane_speeds();
  ModelConfig config;
  config.track_by_relevance = 0;
  config.others_a_min_mps2 = -3.0;
  config.path_floor = path_floor;
  const IntersectionModel model(paths, 2, config);
  const double dt = model.config().dt_s;
  Belief belief(model, 300);
  core::Rng rng(3);
  core::Rng noise(4);
  State truth;
  truth.num_others = 1;
  truth.others[0].path = 1;  // brakes as the turning car...
  truth.others[0].p_m = 40.0;
  truth.others[0].v_mps = kApproach_mps;
  int rebuilt = 0;
  double p_straight = 0.0;
  for (int after = 0; after < 4;) {
    OtherVehicle& car = truth.others[0];
    belief.update(10.0, 0.0, 0.0, {measure_on(paths, 0, car.p_m, car.v_mps, noise)}, rng);
    p_straight = belief.intention_probabilities("car")[0];
    if (car.p_m >= kSplit_m) {
      car.path = 0;  // ... and drives on as the model's straight car
    }
    const double a = model.other_mean_accel_mps2(truth, 0);
    car.p_m += car.v_mps * dt + 0.5 * a * dt * dt;  // (measured on the straight path throughout)
    car.v_mps = std::max(0.0, car.v_mps + a * dt);
    if (car.p_m > kSplit_m + 3.0) {
      rebuilt += belief.last_update().rebuilt;
      ++after;
    }
  }
  return {p_straight, rebuilt};
}

TEST(SharedLaneIntention, APathFloorTakesBackACarThatBrakedLikeATurn) {
  EXPECT_GT(straight_after_braking_for_the_turn(0.0).second, 0);  // dissolved: rebuilt
  const auto [p_straight, rebuilt] = straight_after_braking_for_the_turn(0.01);
  EXPECT_EQ(rebuilt, 0);
  EXPECT_GT(p_straight, 0.99);
}

}  // namespace
}  // namespace crossplan::model
