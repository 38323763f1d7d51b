// IDM closed forms and the lead search through the path set.
#include "crossplan/model/idm.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "crossplan/model/intersection_model.hpp"
#include "model/support/noise_free_config.hpp"
#include "model/support/synthetic_paths.hpp"

namespace crossplan::model {
namespace {

const IdmParameters kIdm{2.6, -4.5, 2.0, 4.0, 1.0};

TEST(Idm, FreeRoadTerm) {
  EXPECT_DOUBLE_EQ(idm_rho(5.0, 10.0, kNoLead, 0.0, kIdm), 1.0 - std::pow(0.5, 4));
  EXPECT_DOUBLE_EQ(idm_rho(0.0, 10.0, kNoLead, 0.0, kIdm), 1.0);
  EXPECT_DOUBLE_EQ(idm_rho(10.0, 10.0, kNoLead, 0.0, kIdm), 0.0);
  IdmParameters cubic = kIdm;
  cubic.delta = 3.0;
  EXPECT_NEAR(idm_rho(12.0, 10.0, kNoLead, 0.0, cubic), 1.0 - 1.2 * 1.2 * 1.2, 1e-12);
}

TEST(Idm, InteractionTerm) {
  // d* = 1 + 10 * 2 + 10 (10 - 5) / (2 sqrt(2.6 * 4.5))
  const double d_star = 1.0 + 20.0 + 50.0 / (2.0 * std::sqrt(2.6 * 4.5));
  EXPECT_NEAR(idm_desired_gap(10.0, 5.0, kIdm), d_star, 1e-12);
  EXPECT_NEAR(idm_rho(10.0, 15.0, 30.0, 5.0, kIdm),
              1.0 - std::pow(10.0 / 15.0, 4) - std::pow(d_star / 30.0, 2), 1e-12);
  // Standing vehicle, standing lead: only d_min remains.
  EXPECT_NEAR(idm_rho(0.0, 10.0, 4.0, 0.0, kIdm), 1.0 - 1.0 / 16.0, 1e-12);
  // A fast-receding lead: the paper's d* would be < d_min; Treiber's max keeps d_min.
  EXPECT_NEAR(idm_desired_gap(2.0, 30.0, kIdm), 1.0, 1e-12);
  // Bumpers touching: evaluated at the minimal gap.
  EXPECT_NEAR(idm_rho(0.0, 10.0, -1.0, 0.0, kIdm), 1.0 - std::pow(1.0 / kMinGap_m, 2), 1e-9);
}

OtherVehicle other(int path, double p, double v) {
  OtherVehicle o;
  o.path = path;
  o.p_m = p;
  o.v_mps = v;
  return o;
}

TEST(LeadSearch, SamePathAndFreeRoad) {
  const IntersectionModel model(testing::crossing_paths(), 0, testing::idm_noise_free_config());
  State s;
  s.ego_p_m = 10.0;  // far from the crossing
  s.num_others = 2;
  s.others[0] = other(1, 20.0, 8.0);
  s.others[1] = other(1, 50.0, 6.0);
  const auto lead = model.find_lead(s, 0);
  EXPECT_EQ(lead.vehicle, 1);
  EXPECT_NEAR(lead.gap_m, 50.0 - 20.0 - 5.0, 1e-12);
  EXPECT_EQ(lead.v_mps, 6.0);
  EXPECT_EQ(model.find_lead(s, 1).vehicle, IntersectionModel::kNone);
  const IdmParameters idm{2.6, -4.5, 2.0, 4.0, 1.0};
  EXPECT_NEAR(model.other_mean_accel_mps2(s, 0), 2.6 * idm_rho(8.0, 10.0, 25.0, 6.0, idm), 1e-12);
  EXPECT_NEAR(model.other_mean_accel_mps2(s, 1), 2.6 * (1.0 - std::pow(0.6, 4)), 1e-12);
}

TEST(LeadSearch, EgoIsNoLeadBeforeItEntersTheZone) {
  // The occupancy rule itself, seen from a vehicle with priority over the ego: under the old
  // rule (priority_ignores_ego = 0; right_of_way_test.cpp has the default) it yields to an ego
  // inside the zone.
  ModelConfig config = testing::noise_free_config();
  config.priority_ignores_ego = 0;
  const IntersectionModel model(testing::crossing_paths(), 0, config);
  State s;
  s.num_others = 1;
  s.others[0] = other(1, 80.0, 10.0);
  // Ego box [p - 2.5, p + 2.5] vs zone [98.4, 101.6] on its path.
  s.ego_p_m = 95.8;  // front at 98.3: outside
  EXPECT_EQ(model.find_lead(s, 0).vehicle, IntersectionModel::kNone);
  s.ego_p_m = 96.0;  // front at 98.5: inside
  const auto lead = model.find_lead(s, 0);
  EXPECT_EQ(lead.vehicle, IntersectionModel::kEgo);
  EXPECT_NEAR(lead.gap_m, 98.4 - 82.5, 1e-12);
  EXPECT_EQ(lead.v_mps, 0.0);
  // Once the other's front is inside the zone it no longer yields.
  s.others[0].p_m = 96.5;
  EXPECT_EQ(model.find_lead(s, 0).vehicle, IntersectionModel::kNone);
  // An ego that has left the zone is no lead.
  s.others[0].p_m = 80.0;
  s.ego_p_m = 104.2;
  EXPECT_EQ(model.find_lead(s, 0).vehicle, IntersectionModel::kNone);
}

TEST(LeadSearch, PriorityVehicleJustBeforeTheZoneIsWaitedFor) {
  // The ego drives path 1, which has priority over path 0 at the crossing (zone [98.4, 101.6]).
  State s;
  s.ego_p_m = 94.4;  // front at 96.9: 1.5 m before the zone, standing
  s.num_others = 1;
  s.others[0] = other(0, 80.0, 5.0);  // on the yielding path, front at 82.5
  // The margin alone, without the gap acceptance towards an approaching priority vehicle
  // (ring_standoff_test.cpp), which would also wait for this standing ego.
  ModelConfig margin_only = testing::noise_free_config();
  margin_only.others_yield_to_approaching = 0;
  const IntersectionModel with_margin(testing::crossing_paths(), 1, margin_only);
  const auto lead = with_margin.find_lead(s, 0);
  EXPECT_EQ(lead.vehicle, IntersectionModel::kEgo);
  EXPECT_NEAR(lead.gap_m, 98.4 - 82.5, 1e-12);
  EXPECT_EQ(lead.v_mps, 0.0);
  s.ego_p_m = 92.8;  // front 3.1 m before the zone: beyond the 3 m margin
  EXPECT_EQ(with_margin.find_lead(s, 0).vehicle, IntersectionModel::kNone);
  // Margin 0: the DESIGN's pure occupancy rule.
  ModelConfig pure = margin_only;
  pure.priority_margin_m = 0.0;
  const IntersectionModel occupancy(testing::crossing_paths(), 1, pure);
  s.ego_p_m = 94.4;
  EXPECT_EQ(occupancy.find_lead(s, 0).vehicle, IntersectionModel::kNone);
  // Without priority (the ego on path 0, the other on priority path 1) there is no margin.
  const IntersectionModel no_priority(testing::crossing_paths(), 0, testing::noise_free_config());
  s.others[0] = other(1, 80.0, 5.0);
  EXPECT_EQ(no_priority.find_lead(s, 0).vehicle, IntersectionModel::kNone);
}

TEST(LeadSearch, SharedPartProjects) {
  const IntersectionModel model(testing::fork_paths(), 2, testing::noise_free_config());
  State s;
  s.num_others = 2;
  s.others[0] = other(0, 40.0, 8.0);
  s.others[1] = other(1, 60.0, 7.0);  // on the shared part, ahead
  auto lead = model.find_lead(s, 0);
  EXPECT_EQ(lead.vehicle, 1);
  EXPECT_NEAR(lead.gap_m, 15.0, 1e-12);
  EXPECT_EQ(lead.v_mps, 7.0);
  // After it has turned off, it is no lead any more.
  s.others[1].p_m = 100.0;
  EXPECT_EQ(model.find_lead(s, 0).vehicle, IntersectionModel::kNone);
}

TEST(LeadSearch, MergeProjectsFromTheEnd) {
  const auto paths = testing::merge_paths();
  const IntersectionModel model(paths, 0, testing::noise_free_config());
  const double length1 = paths.paths[1].centreline.length();
  State s;
  s.ego_p_m = 0.0;
  s.num_others = 2;
  s.others[0] = other(0, 100.0, 8.0);           // on W>E, before the merge
  s.others[1] = other(1, length1 - 80.0, 5.0);  // on S>E, 80 m before the common end
  const auto lead = model.find_lead(s, 0);
  EXPECT_EQ(lead.vehicle, 1);
  EXPECT_NEAR(lead.gap_m, (200.0 - 80.0) - 100.0 - 5.0, 1e-9);
  // Not yet in the merge zone: no lead.
  s.others[1].p_m = length1 - 100.0;
  EXPECT_EQ(model.find_lead(s, 0).vehicle, IntersectionModel::kNone);
}

TEST(Dynamics, PointMassAndStopping) {
  ModelConfig c = testing::noise_free_config();
  const IntersectionModel model(testing::crossing_paths(), 0, c);
  core::Rng rng(1);
  State s;
  s.ego_p_m = 10.0;
  s.ego_v_mps = 4.0;
  s.num_others = 1;
  s.others[0] = other(1, 20.0, 10.0);  // at v_des, free road: u = 0
  const State n = model.propagate(s, 1.0, rng);
  EXPECT_NEAR(n.ego_p_m, 10.0 + 4.0 * 0.5 + 0.5 * 1.0 * 0.25, 1e-12);
  EXPECT_NEAR(n.ego_v_mps, 4.5, 1e-12);
  EXPECT_NEAR(n.others[0].p_m, 25.0, 1e-12);
  EXPECT_NEAR(n.others[0].v_mps, 10.0, 1e-12);
  // Braking at -2 from 0.5 m/s: stops after 0.0625 m, never rolls back.
  s.ego_v_mps = 0.5;
  const State stop = model.propagate(s, -2.0, rng);
  EXPECT_NEAR(stop.ego_p_m, 10.0 + 0.25 / 4.0, 1e-12);
  EXPECT_EQ(stop.ego_v_mps, 0.0);
  const State still = model.propagate(stop, -2.0, rng);
  EXPECT_EQ(still.ego_p_m, stop.ego_p_m);
  // A vehicle past the end of its path leaves.
  s.others[0].p_m = 199.0;
  EXPECT_FALSE(model.propagate(s, 0.0, rng).others[0].active);
}

TEST(Dynamics, IdmNoiseHasSigmaOmega) {
  const IntersectionModel model(testing::crossing_paths(), 0, ModelConfig{});
  core::Rng rng(7);
  State s;
  s.num_others = 1;
  s.others[0] = other(1, 20.0, 10.0);  // mean acceleration 0
  double sum = 0.0;
  double sum_sq = 0.0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double u = (model.propagate(s, 0.0, rng).others[0].v_mps - 10.0) / 0.5;
    sum += u;
    sum_sq += u * u;
  }
  // v clamped at 0 never triggers from 10 m/s; mean 0, std 1 within sampling error.
  EXPECT_NEAR(sum / n, 0.0, 0.03);
  EXPECT_NEAR(std::sqrt(sum_sq / n), 1.0, 0.03);
}

}  // namespace
}  // namespace crossplan::model
