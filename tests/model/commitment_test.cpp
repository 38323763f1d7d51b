// Commitment at crossings (issue 8 item 8; intersection_model.hpp § Commitment): the ego decides
// before a crossing zone whether it goes or stays out, and never stops (or creeps) inside one.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "crossplan/model/belief.hpp"
#include "crossplan/pomdp/abt_solver.hpp"
#include "model/support/synthetic_paths.hpp"

namespace crossplan::model {
namespace {

ModelConfig quiet(int commit = 1) {
  ModelConfig c;
  c.sigma_omega_mps2 = 0.0;
  c.commit_to_crossings = commit;
  c.commit_stop_margin_m = 0.0;  // the closed forms below; ZonesStartAtTheJunctionEntry: 1 m
  return c;
}

// Actions of the default set: 0 = -2, 1 = -1, 2 = 0, 3 = +1 m/s².
std::vector<bool> legal_actions(const IntersectionModel& model, const State& s) {
  std::vector<bool> out;
  for (int a = 0; a < model.num_actions(); ++a) {
    out.push_back(model.is_legal(s, a));
  }
  return out;
}

State ego_at(double p_m, double v_mps) {
  State s;
  s.ego_p_m = p_m;
  s.ego_v_mps = v_mps;
  return s;
}

TEST(Commitment, CrossingZonesOfTheEgoPath) {
  const IntersectionModel model(testing::crossing_paths(), 0, quiet());
  ASSERT_EQ(model.commit_zones().size(), 1u);
  EXPECT_NEAR(model.commit_zones()[0].from_m, 98.4, 1e-6);
  EXPECT_NEAR(model.commit_zones()[0].to_m, 101.6, 1e-6);
  // A fork has no crossing.
  EXPECT_TRUE(IntersectionModel(testing::fork_paths(), 0, quiet()).commit_zones().empty());
}

// crossing_paths() with SUMO lane ids: the ego's path enters junction C at 92 m on internal
// lane :C_0_0 (then :C_0_1 from 96 m), 6.4 m before the lanes overlap (98.4 m).
road::PathSet crossing_paths_with_lanes() {
  road::PathSet paths = testing::crossing_paths();
  road::RoadPath& ego = paths.paths[0];
  ego.lanes = {"W_0", ":C_0_0", ":C_0_1", "E_0"};
  ego.lane_start_m = {0.0, 92.0, 96.0, 108.0};
  return paths;
}

TEST(Commitment, ZonesStartAtTheJunctionEntry) {
  const IntersectionModel model(crossing_paths_with_lanes(), 0, quiet());
  ASSERT_EQ(model.commit_zones().size(), 1u);
  EXPECT_NEAR(model.commit_zones()[0].from_m, 92.0, 1e-9);
  EXPECT_NEAR(model.commit_zones()[0].to_m, 101.6, 1e-9);
  // The closed form of LegalActionsMatchTheClosedForm, 6.4 m earlier: creeping at 1.5 m/s with
  // the front 0.9 m before the junction, holding the speed would end with the front on it.
  EXPECT_EQ(legal_actions(model, ego_at(95.0 - 6.4, 1.5)),
            (std::vector<bool>{true, true, false, true}));
  // Standing with the front 1 m into the junction (before the lanes overlap): only going on.
  EXPECT_EQ(legal_actions(model, ego_at(92.0 + 1.0 - 2.5, 0.0)),
            (std::vector<bool>{false, false, false, true}));
  // Gap acceptance: after +1 (p' = 89.475 m, v' = 2 m/s) the ego's rear leaves the zone after
  // sqrt(4 + 2 * 14.625) - 2 = 3.766 s; with the step and the 1 s gap a priority car at 10 m/s
  // must be 52.66 m or more before its interval of the crossing (from 98.4 m).
  State s = ego_at(95.0 - 6.4, 1.5);
  s.num_others = 1;
  s.others[0].path = 1;
  s.others[0].v_mps = 10.0;
  s.others[0].p_m = 98.4 - 52.6 - 2.5;
  EXPECT_EQ(legal_actions(model, s), (std::vector<bool>{true, true, false, false}));
  s.others[0].p_m = 98.4 - 52.7 - 2.5;
  EXPECT_EQ(legal_actions(model, s), (std::vector<bool>{true, true, false, true}));
  // With commit_stop_margin_m the zone begins that much earlier.
  ModelConfig margin = quiet();
  margin.commit_stop_margin_m = 1.0;
  EXPECT_NEAR(IntersectionModel(crossing_paths_with_lanes(), 0, margin).commit_zones()[0].from_m,
              91.0, 1e-9);
}

TEST(Commitment, LegalActionsMatchTheClosedForm) {
  const auto paths = testing::crossing_paths();
  const IntersectionModel model(paths, 0, quiet());
  // Front at 97.5 m, 1.5 m/s, Δt 0.5 s, braking 2 m/s²; the zone starts at 98.4 m.
  //  -2: front 98.0, v 0.5, stops 0.0625 further: outside.  -1: front 98.125, v 1, +0.25: outside.
  //   0: front 98.25, v 1.5, +0.5625 -> cannot stop before; 1.5 < min(2, 1.5 + 0.5): creeps in.
  //  +1: front 98.375, v 2: goes.
  const State creeping = ego_at(95.0, 1.5);
  EXPECT_EQ(legal_actions(model, creeping), (std::vector<bool>{true, true, false, true}));
  // Standing inside the zone: only the strongest acceleration.
  EXPECT_EQ(legal_actions(model, ego_at(100.0, 0.0)),
            (std::vector<bool>{false, false, false, true}));
  // Fast through it: braking to 7 m/s is still driving on.
  EXPECT_EQ(legal_actions(model, ego_at(97.0, 8.0)), (std::vector<bool>{true, true, true, true}));
  // Cleared (rear past 101.6): anything.
  EXPECT_EQ(legal_actions(model, ego_at(104.2, 0.0)), (std::vector<bool>{true, true, true, true}));
  // The paper's action set.
  const IntersectionModel paper(paths, 0, quiet(0));
  EXPECT_EQ(legal_actions(paper, creeping), (std::vector<bool>{true, true, true, true}));
  EXPECT_EQ(legal_actions(paper, ego_at(100.0, 0.0)), (std::vector<bool>{true, true, true, true}));
}

TEST(Commitment, DoesNotEnterAZoneItCannotLeave) {
  const IntersectionModel model(testing::crossing_paths(), 0, quiet());
  // A car stands on the ego's lane right after the zone (rear at 103 m): the ego leaving the zone
  // needs its front at 101.6 + 5 + 2 (leader_min_gap_m) = 108.6 m.
  State s = ego_at(95.0, 1.5);
  s.num_others = 1;
  s.others[0].path = 0;
  s.others[0].p_m = 105.5;
  s.others[0].v_mps = 0.0;
  EXPECT_EQ(legal_actions(model, s), (std::vector<bool>{true, true, false, false}));
  // The same car 6 m further on leaves room (rear at 109 m).
  s.others[0].p_m = 111.5;
  EXPECT_EQ(legal_actions(model, s), (std::vector<bool>{true, true, false, true}));
  // Already inside, the car in front stopped: leader safety (brake) wins.
  State inside = ego_at(100.0, 1.0);
  inside.num_others = 1;
  inside.others[0] = s.others[0];
  inside.others[0].p_m = 105.5;
  EXPECT_EQ(legal_actions(model, inside), (std::vector<bool>{true, false, false, false}));
}

TEST(Commitment, CommitsOnlyIntoAGapSumosDriversWouldAccept) {
  const IntersectionModel model(testing::crossing_paths(), 0, quiet());
  // +1 from front 97.5 m at 1.5 m/s commits (see above); from p' = 95.875 m, v' = 2 m/s at
  // 1 m/s² its rear leaves the zone (101.6 + 2.5 - 95.875 = 8.225 m) after
  // sqrt(4 + 16.45) - 2 = 2.522 s. With the step (0.5 s) and the 1 s gap, a priority car at
  // 10 m/s must be 40.22 m or more before its interval of the crossing (from 98.4 m).
  State s = ego_at(95.0, 1.5);
  s.num_others = 1;
  s.others[0].path = 1;
  s.others[0].v_mps = 10.0;
  const auto car_front_before_zone = [&](double d_m) {
    s.others[0].p_m = 98.4 - d_m - 2.5;
    return legal_actions(model, s);
  };
  EXPECT_EQ(car_front_before_zone(40.0), (std::vector<bool>{true, true, false, false}));
  EXPECT_EQ(car_front_before_zone(40.5), (std::vector<bool>{true, true, false, true}));
  // Passed (rear past 101.6 m): no constraint; a standing car 5 m out neither (SUMO: no
  // arrival while it stands).
  s.others[0].p_m = 104.2;
  EXPECT_EQ(legal_actions(model, s), (std::vector<bool>{true, true, false, true}));
  s.others[0].p_m = 98.4 - 5.0 - 2.5;
  s.others[0].v_mps = 0.0;
  EXPECT_EQ(legal_actions(model, s), (std::vector<bool>{true, true, false, true}));
  // The ego's path has priority (the car on path 0 yields): no gap needed.
  const IntersectionModel priority_ego(testing::crossing_paths(), 1, quiet());
  State t = ego_at(95.0, 1.5);
  t.num_others = 1;
  t.others[0].path = 0;
  t.others[0].p_m = 98.4 - 20.0 - 2.5;
  t.others[0].v_mps = 10.0;
  EXPECT_TRUE(priority_ego.is_legal(t, 3));
}

// crossing_paths() where the ego's path 0 has priority at the crossing, plus path 2 "N>E" that
// turns left from the north arm into the ego's exit lane with priority over it (a kMerge beginning
// at 102.4 m on the ego's path, 0.8 m after the crossing zone; at 99.54 m on path 2). The
// generated four-way net 1, seed 1: the ego's left turn crosses one direction of the major road
// and merges with the other, whose priority car braked at 9 m/s² when the ego went.
road::PathSet crossing_then_merge_paths() {
  road::PathSet paths = testing::crossing_paths();
  paths.conflicts[0].priority = road::Priority::kA;
  auto turn = testing::straight({2.0, 100.0}, {2.0, 2.0});
  testing::append_arc(turn, 2.0, 0.5 * std::numbers::pi);
  testing::append_straight(turn, 96.0);
  road::RoadPath foe = paths.paths[1];
  foe.id = "N>E";
  foe.centreline = geometry::Path(turn);
  foe.area_exit_m = foe.centreline.length();
  paths.paths.push_back(foe);
  road::Conflict m;
  m.a = 0;
  m.b = 2;
  m.kind = road::ConflictKind::kMerge;
  m.a_from_m = 102.4;
  m.a_to_m = 200.0;
  m.b_to_m = paths.paths[2].centreline.length();
  m.b_from_m = m.b_to_m - (m.a_to_m - m.a_from_m);
  m.priority = road::Priority::kB;
  paths.conflicts.push_back(m);
  paths.overlap_coefficient = {1.0, 1.0, 1.0};
  return paths;
}

TEST(Commitment, GapAcceptanceCountsPriorityVehiclesMergingAfterTheCrossing) {
  const road::PathSet paths = crossing_then_merge_paths();
  const IntersectionModel model(paths, 0, quiet());
  ASSERT_EQ(model.commit_zones().size(), 1u);
  ASSERT_EQ(model.commit_zones()[0].foes.size(), 1u);
  EXPECT_EQ(model.commit_zones()[0].foes[0].path, 2);
  const double merge_m = paths.conflicts[1].b_from_m;
  // As in CommitsOnlyIntoAGapSumosDriversWouldAccept: +1 from front 97.5 m at 1.5 m/s commits and
  // needs 0.5 + 2.522 + 1 s, so the merging car at 10 m/s must be 40.22 m or more before its
  // merge start.
  State s = ego_at(95.0, 1.5);
  s.num_others = 1;
  s.others[0].path = 2;
  s.others[0].v_mps = 10.0;
  s.others[0].p_m = merge_m - 30.0 - 2.5;
  EXPECT_EQ(legal_actions(model, s), (std::vector<bool>{true, true, false, false}));
  s.others[0].p_m = merge_m - 40.5 - 2.5;
  EXPECT_EQ(legal_actions(model, s), (std::vector<bool>{true, true, false, true}));
  // Its rear past the merge start, 60 m ahead: passed (a leader far ahead).
  s.others[0].p_m = merge_m + 60.0;
  EXPECT_EQ(legal_actions(model, s), (std::vector<bool>{true, true, false, true}));
  // A merge 20 m after the zone is not part of it.
  road::PathSet far = paths;
  far.conflicts[1].a_from_m = 121.6;
  EXPECT_TRUE(IntersectionModel(far, 0, quiet()).commit_zones()[0].foes.empty());
}

// The creeping standoff of the issue: the ego creeps at `ego_v` towards the stop line of a
// crossing (front 1.5 m before the zone), a priority car (it does not yield to the ego) comes at
// 10 m/s, `car_gap_m` before the zone. The world is the model itself (the car its noise-free
// IDM); the ego plans every step from the belief of the measured car, for 20 s. Returns true when
// the run ended well: no crash and the ego never stood (v < 0.1 m/s) with its box in the zone.
bool standoff_ends_outside_the_zone(int commit, double ego_v, double car_gap_m,
                                    std::uint64_t seed) {
  const auto paths = testing::crossing_paths();
  ModelConfig config = quiet(commit);
  const IntersectionModel model(paths, 0, config);
  ModelConfig world_config = config;
  world_config.priority_ignores_ego = 0;  // SUMO's drivers brake for a car inside the junction
  world_config.others_desired_speed_mps = 13.0;  // and drive faster than the limit (speedFactor)
  const IntersectionModel world(paths, 0, world_config);
  pomdp::SolverConfig solver_config;
  solver_config.seed = seed;
  solver_config.episodes_per_step = 500;
  Belief belief(model, solver_config.particles);
  core::Rng rng(seed * 31 + 7);
  const double zone_from = 98.4;
  const double zone_to = 101.6;
  State truth = ego_at(zone_from - 1.5 - 2.5, ego_v);
  truth.num_others = 1;
  truth.others[0].path = 1;
  truth.others[0].p_m = zone_from - car_gap_m - 2.5;
  truth.others[0].v_mps = 13.0;
  const auto& line = paths.paths[1].centreline;
  double applied = 0.0;
  for (int k = 0; k < 40 && !model.at_goal(truth); ++k) {
    std::vector<VehicleMeasurement> z;
    const OtherVehicle& car = truth.others[0];
    if (car.active) {
      VehicleMeasurement m;
      m.id = "priority";
      m.position_m = line.position(car.p_m);
      m.heading = line.heading(car.p_m);
      m.velocity_mps = car.v_mps * m.heading;
      z.push_back(m);
    }
    belief.update(truth.ego_p_m, truth.ego_v_mps, applied, z, rng);
    pomdp::AbtSolver<IntersectionModel> solver(model, solver_config);
    solver.reset(belief.particles());
    const pomdp::Action a = solver.plan().action;
    applied = model.action_accel_mps2(a);
    const auto r = world.step(truth, a, rng);
    truth = r.next_state;
    if (truth.crashed) {
      return false;
    }
    const double front = truth.ego_p_m + 2.5;
    const double rear = truth.ego_p_m - 2.5;
    if (truth.ego_v_mps < 0.1 && front > zone_from && rear < zone_to) {
      return false;
    }
  }
  return true;
}

struct Standoff {
  double ego_v;
  double car_gap_m;
};
constexpr Standoff kStandoffs[] = {{1.0, 15.0}, {1.5, 20.0}, {2.0, 25.0}, {1.5, 12.0}};

TEST(Commitment, CreepingStandoffNeverEndsInsideTheZone) {
  for (const Standoff& st : kStandoffs) {
    for (std::uint64_t seed = 1; seed <= 2; ++seed) {
      EXPECT_TRUE(standoff_ends_outside_the_zone(1, st.ego_v, st.car_gap_m, seed))
          << "ego " << st.ego_v << " m/s, car " << st.car_gap_m << " m out, seed " << seed;
    }
  }
}

}  // namespace
}  // namespace crossplan::model
