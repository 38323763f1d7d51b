// The ring standoff (issue 8 item 8; generated roundabouts 4 net 1 seed 2, 5 net 1 seeds 1-2): the
// ego on the ring, which has priority, stood 3.2 m before the merge of an entry where a car
// waited at its stop line, and SUMO's entering cars waited for it for 100 s. Two defects of the
// model made standing look best:
// - the entering car yielded only to a priority vehicle inside the merge or within
//   priority_margin_m (3 m) of it, so the model had it drive off in front of the ego; SUMO's
//   drivers at a minor link wait for an approaching priority vehicle that would arrive before they
//   have cleared the conflict plus a time gap (jmTimegapMinor), and so does the model with
//   ModelConfig::others_yield_to_approaching = 1 (default 0 for now, see model_config.hpp);
// - driving on past the waiting car made it the ego's follower on the merged lane, and its IDM,
//   standing just behind the ego's projection, asked for the -9 m/s² floor: the courtesy cost
//   counted 4.5 m/s² beyond comfort, about 2000 per step, although a standing car cannot brake.
//   It now counts only the deceleration a vehicle can apply (down to a stop within a SUMO step).
//   This fix alone ends the 3 closed-loop standoffs (the SUMO car waiting in the belief's
//   particles that stayed is enough).
#include <gtest/gtest.h>

#include <string>

#include "crossplan/model/belief.hpp"
#include "crossplan/model/intersection_model.hpp"
#include "crossplan/pomdp/abt_solver.hpp"
#include "model/support/noise_free_config.hpp"
#include "model/support/synthetic_paths.hpp"

namespace crossplan::model {
namespace {

using testing::kEntryMerge_m;
using testing::kRingMerge_m;
using testing::ring_entry_paths;

// Noise-free, with the gap acceptance towards approaching priority vehicles.
ModelConfig quiet() {
  ModelConfig c = testing::noise_free_config();
  c.others_yield_to_approaching = 1;
  return c;
}

// The closed-loop case: the ego stands with its front 3.2 m before the merge, the entering car
// stands with its front 2.5 m before it (at its stop line).
State standoff() {
  State s;
  s.ego_p_m = kRingMerge_m - 3.2 - 2.5;
  s.ego_v_mps = 0.0;
  s.num_others = 1;
  s.others[0].path = 1;
  s.others[0].p_m = kEntryMerge_m - 2.5 - 2.5;
  s.others[0].v_mps = 0.0;
  return s;
}

// Arc length on the entry path of a point at ring_p_m on the merged lanes (the zones end together).
double on_entry_m(double ring_p_m) {
  return ring_p_m - (200.0 - 195.708);
}

TEST(RingStandoff, StandingEntryCarBehindThePassingEgoCostsNoCourtesy) {
  const auto paths = ring_entry_paths();
  ModelConfig idm_following = quiet();
  idm_following.others_follow_krauss = 0;  // the IDM asks a standing car 0.3 m behind to brake
  const IntersectionModel model(paths, 0, idm_following);
  State s = standoff();
  // On the merged lanes, the entry car's front 0.3 m behind the ego's rear.
  s.ego_p_m = kRingMerge_m + 20.0;
  s.ego_v_mps = 3.5;
  s.others[0].p_m = on_entry_m(s.ego_p_m) - 5.0 - 0.3;
  const auto lead = model.find_lead(s, 0);
  ASSERT_EQ(lead.vehicle, IntersectionModel::kEgo);
  ASSERT_FALSE(lead.yielding);
  ASSERT_NEAR(lead.gap_m, 0.3, 1e-3);
  ASSERT_LT(model.other_mean_accel_mps2(s, 0), -4.5);  // its IDM asks for hard braking ...
  core::Rng rng(3);
  const auto r = model.step(s, 3, rng);
  EXPECT_EQ(r.next_state.courtesy_excess2, 0.0);  // ... but it stands: nothing to brake
  EXPECT_EQ(r.next_state.others[0].v_mps, 0.0);
  // Rolling at 0.3 m/s (a standing car's particle, say) it can shed 3 m/s² over a SUMO step of
  // 0.1 s: within comfort. At 1 m/s the -9 m/s² count fully (SUMO would see 9 m/s² in that step).
  s.others[0].v_mps = 0.3;
  EXPECT_EQ(model.step(s, 3, rng).next_state.courtesy_excess2, 0.0);
  s.others[0].v_mps = 1.0;
  EXPECT_NEAR(model.step(s, 3, rng).next_state.courtesy_excess2, 4.5 * 4.5, 1e-9);
  // At 6 m/s, 6.9 m behind, it can brake at the full -9 m/s²: 4.5 beyond comfort, as before.
  s.others[0].p_m = on_entry_m(s.ego_p_m) - 5.0 - 6.9;
  s.others[0].v_mps = 6.0;
  ASSERT_EQ(model.find_lead(s, 0).vehicle, IntersectionModel::kEgo);
  ASSERT_EQ(model.other_mean_accel_mps2(s, 0), -9.0);
  EXPECT_NEAR(model.step(s, 3, rng).next_state.courtesy_excess2, 4.5 * 4.5, 1e-9);
}

// roundabout_random seed 1 at Δt 0.25 s: the ego stood on the ring with its front at the merge
// start of an entry where a car stood at its stop line, for 70 s. In the model the entry car,
// yielding at the merge start, rolled up to it, and once the ego's front passed the merge start
// it became the ego's follower with the ego's rear projected onto the entry lane 3 m behind its
// front: -9 m/s², about 2000 of courtesy cost at every attempt to drive on. The ego is beside it
// then, not ahead on its lane: it waits at the merge start, as SUMO's drivers stop at their stop
// line for a link leader at a negative gap (ModelConfig::others_wait_beside_merge_lead).
// With either car-following rule (SUMO's Krauss took the stop line for a lead body: -9 m/s²).
class EntryCarBeside : public ::testing::TestWithParam<int> {};

TEST_P(EntryCarBeside, WaitsAtTheMergeStartUnderEitherFollowingRule) {
  const auto paths = ring_entry_paths();
  ModelConfig config = quiet();
  config.others_follow_krauss = GetParam();
  const IntersectionModel model(paths, 0, config);
  State s = standoff();
  s.others[0].v_mps = 0.8;  // rolling towards its yield point
  s.ego_v_mps = 1.25;
  const double front_m = s.others[0].p_m + 2.5;
  const double to_merge_m = kEntryMerge_m - front_m;
  // The ego's front from 0.3 m before the merge start to 1 m past it (its rear projected behind
  // the entry car's front): a standing lead at the merge start all along, yielding, then beside.
  for (const double into_m : {-0.3, -0.1, 0.1, 0.3, 0.5, 1.0}) {
    s.ego_p_m = kRingMerge_m + into_m - 2.5;
    ASSERT_LT(on_entry_m(s.ego_p_m) - 2.5, front_m);
    const auto lead = model.find_lead(s, 0);
    ASSERT_EQ(lead.vehicle, IntersectionModel::kEgo) << into_m;
    EXPECT_NEAR(lead.gap_m, to_merge_m, 1e-9) << into_m;
    EXPECT_EQ(lead.v_mps, 0.0) << into_m;
    EXPECT_EQ(lead.yielding, into_m < 0.0) << into_m;
    EXPECT_GT(model.other_mean_accel_mps2(s, 0), -1.0) << into_m;
    core::Rng rng(3);
    EXPECT_EQ(model.step(s, 3, rng).next_state.courtesy_excess2, 0.0) << into_m;
  }
  // Once the ego's rear (projected) is ahead of the entry car's front, it follows the ego, at the
  // projected gap even where that is shorter than the way to the merge start (SUMO's followSpeed
  // behind a link leader).
  for (const double ahead_m : {0.5, 8.0}) {
    s.ego_p_m = kRingMerge_m - on_entry_m(kRingMerge_m) + front_m + ahead_m + 2.5;
    const auto lead = model.find_lead(s, 0);
    ASSERT_EQ(lead.vehicle, IntersectionModel::kEgo) << ahead_m;
    EXPECT_NEAR(lead.gap_m, ahead_m, 1e-3) << ahead_m;  // 195.708: the zone end, rounded
    EXPECT_EQ(lead.v_mps, 1.25) << ahead_m;
  }
  // The earlier rule: it follows the projection, 1.6 m behind the ego's rear, at -9 m/s².
  ModelConfig old = config;
  old.others_wait_beside_merge_lead = 0;
  const IntersectionModel old_model(paths, 0, old);
  s.ego_p_m = kRingMerge_m + 1.0 - 2.5;
  EXPECT_LT(old_model.find_lead(s, 0).gap_m, 0.0);
  EXPECT_EQ(old_model.other_mean_accel_mps2(s, 0), -9.0);
  // Not for the ego's own leader: a ring car that has merged with its front only stays at its
  // projected gap (negative here), so only the strongest brake is leader-safe. Letting the ego
  // drive up to the merge start beside a priority car had Bologna's XXI_Aprile_7_173 (seed 7,
  // interactive) turn in 4 m ahead of a car at 10 m/s: a crash.
  const IntersectionModel entry_ego(paths, 1, config);
  State e;
  e.ego_p_m = kEntryMerge_m - 2.0 - 2.5;
  e.num_others = 1;
  e.others[0].path = 0;
  e.others[0].p_m = kRingMerge_m + 1.0 - 2.5;
  e.others[0].v_mps = 3.0;
  const auto leader = entry_ego.ego_leader(e);
  ASSERT_EQ(leader.vehicle, 0);
  EXPECT_LT(leader.gap_m, 0.0);
  EXPECT_EQ(leader.v_mps, 3.0);
}

INSTANTIATE_TEST_SUITE_P(RingStandoff, EntryCarBeside, ::testing::Values(0, 1),
                         [](const ::testing::TestParamInfo<int>& info) {
                           return info.param == 1 ? std::string("Krauss") : std::string("Idm");
                         });

// With SUMO lanes (the ring's junction from 95 m, the merge from 102.7 m): a ring car beside an
// entering ego whose front is just on the junction (a link leader, others_follow_ego_on_junction;
// its rear projected onto the ring at 89.6 m) waits at its stop line, as SUMO's drivers do; once
// past the line (on the junction), at the merge start. Before, it followed the projection at a
// negative gap, -9 m/s² at any distance from the merge.
TEST(RingStandoff, RingCarBesideAnEgoOnTheJunctionWaitsAtItsStopLine) {
  const IntersectionModel model(testing::ring_entry_paths_with_lanes(), 1, quiet());
  State s;
  s.ego_p_m = testing::kEntryJunction_m + 0.3 - 2.5;
  s.ego_v_mps = 1.0;
  s.num_others = 1;
  s.others[0].path = 0;
  s.others[0].v_mps = 5.0;
  s.others[0].p_m = 95.0 - 3.0 - 2.5;  // its front 3 m before its stop line
  auto lead = model.find_lead(s, 0);
  ASSERT_EQ(lead.vehicle, IntersectionModel::kEgo);
  EXPECT_NEAR(lead.gap_m, 3.0, 1e-9);
  EXPECT_EQ(lead.v_mps, 0.0);
  // The ego 5 m onto its junction (its rear projected at 94.3 m), the ring car's front on its
  // junction at 96 m, 6.7 m before the merge.
  s.ego_p_m = testing::kEntryJunction_m + 5.0 - 2.5;
  s.others[0].p_m = 96.0 - 2.5;
  lead = model.find_lead(s, 0);
  ASSERT_EQ(lead.vehicle, IntersectionModel::kEgo);
  EXPECT_NEAR(lead.gap_m, kRingMerge_m - 96.0, 1e-9);
  EXPECT_EQ(lead.v_mps, 0.0);
  ModelConfig old = quiet();
  old.others_wait_beside_merge_lead = 0;
  EXPECT_LT(IntersectionModel(testing::ring_entry_paths_with_lanes(), 1, old).find_lead(s, 0).gap_m,
            0.0);
}

TEST(RingStandoff, EntryCarWaitsForAStandingPriorityEgoCloseToTheMerge) {
  const auto paths = ring_entry_paths();
  const IntersectionModel model(paths, 0, quiet());
  const State s = standoff();
  const auto lead = model.find_lead(s, 0);
  EXPECT_EQ(lead.vehicle, IntersectionModel::kEgo);
  EXPECT_TRUE(lead.yielding);
  EXPECT_NEAR(lead.gap_m, 2.5, 1e-9);  // its front to the merge start
  // While the ego stands there, the predicted entry car stays behind the merge start.
  core::Rng rng(3);
  State t = s;
  for (int k = 0; k < 20; ++k) {
    t = model.propagate(t, 0.0, rng);
  }
  EXPECT_LT(t.others[0].p_m + 2.5, kEntryMerge_m);
  // The old rule (others_yield_to_approaching = 0): it drives off in front of the ego.
  ModelConfig old = quiet();
  old.others_yield_to_approaching = 0;
  EXPECT_EQ(IntersectionModel(paths, 0, old).find_lead(s, 0).vehicle, IntersectionModel::kNone);
}

TEST(RingStandoff, EntryCarWaitsForAnApproachingPriorityEgoNotForAFarOne) {
  const IntersectionModel model(ring_entry_paths(), 0, quiet());
  State s = standoff();
  // At 7 m/s, 13 m before the merge: it arrives in under 2 s, before the standing entry car could
  // clear the merge (about 2.4 s) plus the 1 s gap.
  s.ego_p_m = kRingMerge_m - 13.0 - 2.5;
  s.ego_v_mps = 7.0;
  EXPECT_EQ(model.find_lead(s, 0).vehicle, IntersectionModel::kEgo);
  // 60 m before at 7 m/s (8.6 s): the entry car goes.
  s.ego_p_m = kRingMerge_m - 60.0 - 2.5;
  EXPECT_EQ(model.find_lead(s, 0).vehicle, IntersectionModel::kNone);
  // Standing 20 m before (3.9 s to arrive accelerating at others_a_max): it goes too.
  s.ego_p_m = kRingMerge_m - 20.0 - 2.5;
  s.ego_v_mps = 0.0;
  EXPECT_EQ(model.find_lead(s, 0).vehicle, IntersectionModel::kNone);
}

TEST(RingStandoff, EntryCarThatCannotStopComfortablyDoesNotWait) {
  const IntersectionModel model(ring_entry_paths(), 0, quiet());
  State s = standoff();
  s.ego_p_m = kRingMerge_m - 10.0 - 2.5;
  s.ego_v_mps = 7.0;
  // 10 m/s with its front 6 m before the merge: stopping at 4.5 m/s² takes 11.1 m.
  s.others[0].p_m = kEntryMerge_m - 6.0 - 2.5;
  s.others[0].v_mps = 10.0;
  EXPECT_EQ(model.find_lead(s, 0).vehicle, IntersectionModel::kNone);
  // 20 m before: it can, and waits.
  s.others[0].p_m = kEntryMerge_m - 20.0 - 2.5;
  EXPECT_EQ(model.find_lead(s, 0).vehicle, IntersectionModel::kEgo);
}

TEST(RingStandoff, RingCarDoesNotWaitForAnApproachingEntryCar) {
  // One-way: a vehicle on the priority path never waits for one approaching on the entry.
  const auto paths = ring_entry_paths();
  const IntersectionModel model(paths, 1, quiet());  // the ego on the entry
  State s;
  s.ego_p_m = kEntryMerge_m - 2.5 - 2.5;
  s.num_others = 1;
  s.others[0].path = 0;
  s.others[0].p_m = kRingMerge_m - 13.0 - 2.5;
  s.others[0].v_mps = 7.0;
  EXPECT_EQ(model.find_lead(s, 0).vehicle, IntersectionModel::kNone);
}

// The first action the planner takes in the standoff (Table 1 defaults, the entry car waiting for
// the ego as SUMO's does: others_yield_to_approaching), the car measured standing at its stop line.
double standoff_first_accel(std::uint64_t seed) {
  const auto paths = ring_entry_paths();
  ModelConfig config;
  config.others_yield_to_approaching = 1;
  const IntersectionModel model(paths, 0, config);
  pomdp::SolverConfig solver_config;
  solver_config.seed = seed;
  Belief belief(model, solver_config.particles);
  core::Rng rng(seed * 31 + 7);
  const State s = standoff();
  VehicleMeasurement z;
  z.id = "entry";
  const auto& line = paths.paths[1].centreline;
  z.position_m = line.position(s.others[0].p_m);
  z.heading = line.heading(s.others[0].p_m);
  z.velocity_mps = 0.0 * z.heading;
  belief.update(s.ego_p_m, 0.0, 0.0, {z}, rng);
  pomdp::AbtSolver<IntersectionModel> solver(model, solver_config);
  solver.reset(belief.particles());
  return model.action_accel_mps2(solver.plan().action);
}

TEST(RingStandoff, EgoWithPriorityDrivesOnPastAWaitingEntryCar) {
  // With the entry car waiting for it but the old courtesy cost: -2, -1 or 0 m/s² in every seed.
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    EXPECT_GT(standoff_first_accel(seed), 0.0) << "seed " << seed;
  }
}

}  // namespace
}  // namespace crossplan::model
