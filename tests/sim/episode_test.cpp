// The episode runner's loop logic against a scripted World (no SUMO): when control starts, how
// the ego's speed is commanded, and how goal, crash (ours and SUMO's), ego_lost and timeout are
// decided and reported.
#include "crossplan/sim/episode.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "crossplan/sim/area.hpp"
#include "sim/support/run_binary.hpp"

namespace crossplan::sim {
namespace {

constexpr double kStep = 0.1;

// The ego drives along its path at the commanded speed (ballistic update, like SUMO with
// --step-method.ballistic); other vehicles stand still; events happen at scripted times.
class ScriptedWorld : public sumo::World {
 public:
  ScriptedWorld(const road::RoadPath& ego_path, double ego_p0_m, double ego_depart_s)
      : path_(ego_path), p_(ego_p0_m), depart_s_(ego_depart_s) {}

  std::vector<sumo::VehicleSnapshot> standing;      // other vehicles
  std::optional<sumo::LaneLeader> ego_lane_leader;  // what SUMO's getLeader says of the ego
  std::optional<double> sumo_collision_at_s;
  std::optional<double> teleport_at_s;
  std::vector<double> commanded;  // every set_speed value
  int take_control_calls = 0;
  double driver_accel_mps2 = 0.0;  // SUMO's driver of the ego while crossplan does not control it

  void start(const sumo::WorldOptions& options) override {
    EXPECT_DOUBLE_EQ(options.step_length_s, kStep);
    t_ = 0.0;
    steps_ = 0;
  }
  void step() override {
    ++steps_;
    t_ = steps_ * kStep;
    if (present_) {
      if (!controlled_) {
        v_cmd_ = std::max(0.0, v_cmd_ + driver_accel_mps2 * kStep);  // SUMO's own driver
      }
      p_ += 0.5 * (v_ + v_cmd_) * kStep;
      v_ = v_cmd_;
    } else if (t_ >= depart_s_ - 1e-9) {
      present_ = true;
      v_ = v_cmd_ = v0;
    }
    if (teleport_at_s_now()) {
      present_ = false;
    }
  }
  double time_s() const override { return t_; }
  double step_length_s() const override { return kStep; }
  std::vector<sumo::VehicleSnapshot> vehicles() const override {
    std::vector<sumo::VehicleSnapshot> all = standing;
    if (present_) {
      all.push_back(ego());
    }
    return all;
  }
  std::optional<sumo::VehicleSnapshot> vehicle(const std::string& id) const override {
    for (const auto& v : vehicles()) {
      if (v.id == id) {
        return v;
      }
    }
    return std::nullopt;
  }
  std::vector<sumo::CollisionReport> collisions() const override {
    if (sumo_collision_at_s && std::abs(t_ - *sumo_collision_at_s) < 1e-9) {
      return {{"ego", "foe", "junction", t_}};
    }
    return {};
  }
  std::vector<std::string> teleported() const override {
    return teleport_at_s_now() ? std::vector<std::string>{"ego"} : std::vector<std::string>{};
  }
  std::vector<std::string> arrived() const override { return {}; }
  std::vector<std::string> departed() const override { return {}; }
  void set_view(core::Vec2, double) override {}
  std::optional<double> end_time_s() const override { return std::nullopt; }
  int expected_vehicles() const override { return 1; }
  std::vector<std::string> waiting_to_depart() const override { return {}; }
  std::vector<std::string> route_edges(const std::string&) const override {
    return {"S_in", "ring_SE", "ring_EN", "N_out"};  // the bundled roundabout's ego route
  }
  // The entry lane ends at the path's area_entry_m.
  std::optional<double> driving_distance_m(const std::string& id, const std::string& edge,
                                           double) const override {
    EXPECT_EQ(id, "ego");
    EXPECT_EQ(edge, path_.from_edge);
    const double d = path_.area_entry_m - (p_ + 2.5);
    return d >= 0.0 ? std::optional<double>(d) : std::nullopt;
  }
  void take_control(const std::string& id, LaneChanges, SpeedChecks) override {
    EXPECT_EQ(id, "ego");
    EXPECT_TRUE(present_);
    controlled_ = true;
    ++take_control_calls;
  }
  void release_control(const std::string& id) override {
    EXPECT_EQ(id, "ego");
    EXPECT_TRUE(controlled_);
    released = true;
  }
  bool released = false;
  double v0 = 8.0;  // the ego's speed at departure
  void set_speed(const std::string& id, double speed_mps) override {
    EXPECT_EQ(id, "ego");
    EXPECT_TRUE(controlled_);
    EXPECT_GE(speed_mps, 0.0);
    v_cmd_ = speed_mps;
    commanded.push_back(speed_mps);
  }
  double acceleration_mps2(const std::string&) const override { return 0.0; }
  std::optional<sumo::LaneLeader> lane_leader(const std::string& id, double) const override {
    return id == "ego" ? ego_lane_leader : std::nullopt;
  }
  void place(const std::string&, core::Vec2, double, double, const std::string&) override {}
  void remove(const std::string&) override {}
  void close() override { closed = true; }

  bool closed = false;

 private:
  bool teleport_at_s_now() const { return teleport_at_s && std::abs(t_ - *teleport_at_s) < 1e-9; }
  sumo::VehicleSnapshot ego() const {
    sumo::VehicleSnapshot ego;
    ego.id = "ego";
    ego.centre_m = path_.centreline.position(p_);
    ego.heading_rad = path_.centreline.heading_rad(p_);
    ego.speed_mps = v_;
    ego.length_m = 5.0;
    ego.width_m = 1.8;
    ego.lane_id = path_.lanes.front();
    return ego;
  }

  const road::RoadPath& path_;
  double p_;
  double depart_s_;
  double t_ = 0.0;
  int steps_ = 0;
  bool present_ = false;
  bool controlled_ = false;
  double v_ = 8.0;
  double v_cmd_ = 8.0;
};

struct EpisodeSetup {
  ScenarioSpec spec;
  Area area;
  RunConfig config;
  RunOptions options;

  explicit EpisodeSetup(const std::string& name,
                        std::vector<std::pair<std::string, std::string>> sets = {
                            {"planner.kind", "constant"}}) {
    spec = read_scenario(testing::scenario_dir("roundabout"));
    config = make_run_config(spec, sets);
    area = build_area(spec, ego_route_edges(spec), config);
    options.seed = 4;
    options.out_dir = testing::fresh_dir("episode_" + name);
  }
  const road::RoadPath& ego_path() const {
    return area.paths.paths.at(static_cast<size_t>(area.ego_path));
  }
};

TEST(Episode, ConstantEgoReachesTheGoalWhenExpected) {
  EpisodeSetup s("goal");
  ScriptedWorld world(s.ego_path(), 10.0, 0.3);
  const RunSummary summary = run_episode(s.spec, s.config, s.options, world);
  EXPECT_TRUE(world.closed);
  EXPECT_GE(world.take_control_calls, 1);
  EXPECT_TRUE(world.released);  // SUMO's driver takes the ego back after the goal
  EXPECT_EQ(summary.outcome, Outcome::kGoal);
  EXPECT_TRUE(summary.reached_goal);
  EXPECT_FALSE(summary.crashed);
  // Control starts at 0.3 s; the box has left the area when p - 2.5 >= area_exit_m, p = 10 + 0.8 n.
  const double n = std::ceil((s.ego_path().area_exit_m + 2.5 - 10.0) / (8.0 * kStep) - 1e-9);
  ASSERT_TRUE(summary.time_to_goal_s.has_value());
  EXPECT_NEAR(*summary.time_to_goal_s, n * kStep, 1e-9);
  EXPECT_EQ(summary.planning_steps, static_cast<int>(std::ceil(n / 5.0)));
  for (double v : world.commanded) {
    EXPECT_DOUBLE_EQ(v, 8.0);
  }
  EXPECT_DOUBLE_EQ(summary.min_ego_speed_mps, 8.0);
  EXPECT_FALSE(summary.min_gap_m.has_value());  // nobody else
  const auto j = testing::read_json(s.options.out_dir / "summary.json");
  EXPECT_EQ(j["outcome"], "goal");
  EXPECT_EQ(testing::read_json(s.options.out_dir / "status.json")["status"], "done");
}

// planner.kind = sumo: the ego is never taken from SUMO's driver (no take_control, no set_speed,
// no release); the run measures it: its goal time, and in trajectory.csv the acceleration SUMO's
// driver applied (here a constant 0.5 m/s²).
TEST(Episode, SumoKindLeavesTheEgoToSumosDriver) {
  EpisodeSetup s("sumo_kind", {{"planner.kind", "sumo"}});
  ScriptedWorld world(s.ego_path(), 10.0, 0.3);
  world.driver_accel_mps2 = 0.5;
  const RunSummary summary = run_episode(s.spec, s.config, s.options, world);
  EXPECT_EQ(world.take_control_calls, 0);
  EXPECT_TRUE(world.commanded.empty());
  EXPECT_FALSE(world.released);
  EXPECT_EQ(summary.outcome, Outcome::kGoal);
  // Steps after the departure at 0.3 s: v = 8 + 0.05 k, p = 10 + sum of (v_k + v_k+1) / 2 * 0.1.
  double p = 10.0;
  double v = 8.0;
  int k = 0;
  while (p - 2.5 < s.ego_path().area_exit_m) {
    p += 0.5 * (v + (v + 0.05)) * kStep;
    v += 0.05;
    ++k;
  }
  ASSERT_TRUE(summary.time_to_goal_s.has_value());
  EXPECT_NEAR(*summary.time_to_goal_s, k * kStep, 1e-9);
  int periods = 0;
  for (const auto& row : testing::read_csv(s.options.out_dir / "trajectory.csv")) {
    if (row.at("role") == "ego" && !row.at("action_mps2").empty()) {
      EXPECT_NEAR(std::stod(row.at("action_mps2")), 0.5, 1e-9) << row.at("time_s");
      ++periods;
    }
  }
  EXPECT_EQ(periods, summary.planning_steps);
  EXPECT_GT(periods, 3);
}

TEST(Episode, PlannerAccelerationIsIntegratedEverySumoStep) {
  // The ego starts at 0 m/s; every ABT action is integrated over the 5 SUMO steps of Δt.
  EpisodeSetup s("integrate", {{"planner.episodes", "50"}, {"planner.particles", "20"}});
  s.spec.end_s = 2.9;  // from the departure at 0.1 s
  ScriptedWorld world(s.ego_path(), 10.0, 0.1);
  world.v0 = 0.0;
  const RunSummary summary = run_episode(s.spec, s.config, s.options, world);
  EXPECT_EQ(summary.outcome, Outcome::kTimeout);
  const auto rows = testing::read_csv(s.options.out_dir / "trajectory.csv");
  std::vector<double> actions;
  for (const auto& row : rows) {
    if (row.at("role") == "ego" && !row.at("action_mps2").empty()) {
      actions.push_back(std::stod(row.at("action_mps2")));
    }
  }
  ASSERT_EQ(actions.size(), world.commanded.size() / 5 + (world.commanded.size() % 5 ? 1 : 0));
  double v = 0.0;
  for (size_t i = 0; i < world.commanded.size(); ++i) {
    v = std::max(0.0, v + actions[i / 5] * kStep);
    EXPECT_NEAR(world.commanded[i], v, 1e-12) << i;
  }
}

TEST(Episode, OurBoxCheckFindsACrash) {
  EpisodeSetup s("crash");
  ScriptedWorld world(s.ego_path(), 10.0, 0.1);
  const double p_foe = 40.0;
  sumo::VehicleSnapshot foe;
  foe.id = "foe";
  foe.centre_m = s.ego_path().centreline.position(p_foe);
  foe.heading_rad = s.ego_path().centreline.heading_rad(p_foe);
  foe.length_m = 5.0;
  foe.width_m = 1.8;
  foe.lane_id = s.ego_path().lanes.front();
  world.standing.push_back(foe);
  const RunSummary summary = run_episode(s.spec, s.config, s.options, world);
  EXPECT_EQ(summary.outcome, Outcome::kCrash);
  EXPECT_TRUE(summary.crashed);
  EXPECT_EQ(summary.sumo_collisions, 0);
  ASSERT_TRUE(summary.min_gap_m.has_value());
  EXPECT_DOUBLE_EQ(*summary.min_gap_m, 0.0);
  EXPECT_FALSE(summary.reached_goal);
  // The boxes touch once the centres are 5 m apart: p = 35 at 10 + 0.8 n, n = 32 steps.
  const auto rows = testing::read_csv(s.options.out_dir / "trajectory.csv");
  double reward_sum = 0.0;
  for (const auto& row : rows) {
    if (row.at("role") == "ego" && !row.at("reward").empty()) {
      reward_sum += std::stod(row.at("reward"));
    }
  }
  EXPECT_LE(reward_sum, -s.config.model.r_crash);  // the crash is in the last period's reward
  EXPECT_NEAR(summary.normalized_reward, 0.5 * reward_sum, 1e-9);
}

// A box overlap with the vehicle the ego follows on its lanes while SUMO has the two apart along
// them (a rigid box in a tight turn) is counted, not a crash; with SUMO's gap below 0 it is one.
TEST(Episode, BoxOverlapWithALaneLeaderSumoHasApartIsNotACrash) {
  for (const double sumo_gap_m : {0.4, -0.1}) {
    EpisodeSetup s(sumo_gap_m > 0.0 ? "lane_apart" : "lane_overlap");
    ScriptedWorld world(s.ego_path(), 10.0, 0.1);
    sumo::VehicleSnapshot foe;
    foe.id = "foe";
    foe.centre_m = s.ego_path().centreline.position(40.0);
    foe.heading_rad = s.ego_path().centreline.heading_rad(40.0);
    foe.length_m = 5.0;
    foe.width_m = 1.8;
    foe.lane_id = s.ego_path().lanes.front();
    world.standing.push_back(foe);
    world.ego_lane_leader = sumo::LaneLeader{"foe", sumo_gap_m};
    const RunSummary summary = run_episode(s.spec, s.config, s.options, world);
    if (sumo_gap_m > 0.0) {
      EXPECT_NE(summary.outcome, Outcome::kCrash);
      EXPECT_FALSE(summary.crashed);
      EXPECT_GT(summary.lane_box_overlaps, 0);
      EXPECT_EQ(testing::read_json(s.options.out_dir / "summary.json")["lane_box_overlaps"],
                summary.lane_box_overlaps);
    } else {
      EXPECT_EQ(summary.outcome, Outcome::kCrash);
      EXPECT_TRUE(summary.crashed);
      EXPECT_EQ(summary.lane_box_overlaps, 0);
    }
  }
}

TEST(Episode, SumoCollisionIsReportedApart) {
  EpisodeSetup s("sumo_collision");
  ScriptedWorld world(s.ego_path(), 10.0, 0.1);
  world.sumo_collision_at_s = 2.0;
  const RunSummary summary = run_episode(s.spec, s.config, s.options, world);
  EXPECT_EQ(summary.outcome, Outcome::kCrash);
  EXPECT_FALSE(summary.crashed);
  EXPECT_EQ(summary.sumo_collisions, 1);
}

TEST(Episode, TeleportedEgoIsLost) {
  EpisodeSetup s("teleport");
  ScriptedWorld world(s.ego_path(), 10.0, 0.1);
  world.teleport_at_s = 1.5;
  const RunSummary summary = run_episode(s.spec, s.config, s.options, world);
  EXPECT_EQ(summary.outcome, Outcome::kEgoLost);
  EXPECT_FALSE(summary.reached_goal);
}

TEST(Episode, EndTimeIsATimeout) {
  EpisodeSetup s("timeout");
  s.spec.end_s = 3.9;  // from the departure at 0.1 s
  ScriptedWorld world(s.ego_path(), 10.0, 0.1);
  const RunSummary summary = run_episode(s.spec, s.config, s.options, world);
  EXPECT_EQ(summary.outcome, Outcome::kTimeout);
  EXPECT_EQ(summary.planning_steps, 8);  // 0.1 .. 3.6 s, the last period ends at 4.0 s
  EXPECT_GT(summary.realtime_factor, 0.0);
}

}  // namespace
}  // namespace crossplan::sim
