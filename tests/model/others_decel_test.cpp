// The others' comfortable deceleration in the courtesy cost: each driver's own (SUMO's vType
// decel, read through the World) with model.others_decel_from_sumo = 1 (default), where known.
// roundabout_random's cars have decel 2.5 m/s²: the model took their braking at 2.5-4.5 m/s² for
// the ego as comfortable (Table 1's |a_min| = 4.5), and at Δt 1 s, seed 1, the ego entered ahead
// of a ring car that braked at 2.7 m/s², SUMO's emergency braking for it.
#include <gtest/gtest.h>

#include "crossplan/model/belief.hpp"
#include "crossplan/model/intersection_model.hpp"
#include "model/support/noise_free_config.hpp"
#include "model/support/synthetic_paths.hpp"

namespace crossplan::model {
namespace {

using testing::kEntryMerge_m;
using testing::kRingMerge_m;

// The entry car 6.9 m behind the ring ego on the merged lanes at 6 m/s, the ego at 3.5 m/s: its
// IDM brakes at the -9 m/s² floor.
State closing_follower(float decel_mps2) {
  State s;
  s.ego_p_m = kRingMerge_m + 20.0;
  s.ego_v_mps = 3.5;
  s.num_others = 1;
  s.others[0].path = 1;
  s.others[0].p_m = s.ego_p_m - (200.0 - 195.708) - 5.0 - 6.9;
  s.others[0].v_mps = 6.0;
  s.others[0].decel_mps2 = decel_mps2;
  return s;
}

// The courtesy cost, (m/s²)², of one step of the closing follower of vType decel `decel_mps2`.
double courtesy_excess2(const IntersectionModel& model, float decel_mps2, core::Rng& rng) {
  return model.step(closing_follower(decel_mps2), 3, rng).next_state.courtesy_excess2;
}

TEST(OthersDecel, CourtesyCountsTheBrakingBeyondTheDriversOwnDecel) {
  const IntersectionModel model(testing::ring_entry_paths(), 0, testing::idm_noise_free_config());
  ASSERT_EQ(model.other_mean_accel_mps2(closing_follower(0.0f), 0), -9.0);
  core::Rng rng(1);
  // Unknown: |others_a_min| = 4.5 is its comfort, 4.5 m/s² beyond it.
  EXPECT_NEAR(courtesy_excess2(model, 0.0f, rng), 4.5 * 4.5, 1e-9);
  // A driver with decel 2.5 m/s²: 6.5 beyond it.
  EXPECT_NEAR(courtesy_excess2(model, 2.5f, rng), 6.5 * 6.5, 1e-9);
}

// model.courtesy_margin_mps2: the cost counts from that much below the driver's decel (clamped at
// 0), so a brake predicted just below decel, which SUMO's Krauss driver may take just beyond it,
// costs too; 0 (default) counts from decel itself.
TEST(OthersDecel, CourtesyMarginCountsFromBelowTheDecel) {
  ModelConfig config = testing::idm_noise_free_config();
  config.courtesy_margin_mps2 = 2.0;
  const IntersectionModel model(testing::ring_entry_paths(), 0, config);
  ASSERT_EQ(model.other_mean_accel_mps2(closing_follower(8.0f), 0), -9.0);
  core::Rng rng(1);
  // decel 8: 1 beyond it, 3 beyond decel - margin.
  EXPECT_NEAR(courtesy_excess2(model, 8.0f, rng), 3.0 * 3.0, 1e-9);
  // Unknown decel: from |others_a_min| - margin = 2.5.
  EXPECT_NEAR(courtesy_excess2(model, 0.0f, rng), 6.5 * 6.5, 1e-9);
  // A margin beyond the decel counts from 0.
  config.courtesy_margin_mps2 = 5.0;
  const IntersectionModel wide(testing::ring_entry_paths(), 0, config);
  EXPECT_NEAR(courtesy_excess2(wide, 2.5f, rng), 9.0 * 9.0, 1e-9);
  // The default rule: from decel.
  config.courtesy_margin_mps2 = 0.0;
  const IntersectionModel plain(testing::ring_entry_paths(), 0, config);
  EXPECT_NEAR(courtesy_excess2(plain, 8.0f, rng), 1.0, 1e-9);
}

// Feeds the filter an entry car of decel 2.5 m/s²; checks that every particle carries `expected`.
void expect_carried_decel(int others_decel_from_sumo, float expected) {
  ModelConfig config = testing::noise_free_config();
  config.others_decel_from_sumo = others_decel_from_sumo;
  const auto paths = testing::ring_entry_paths();
  const IntersectionModel model(paths, 0, config);
  Belief belief(model, 50);
  core::Rng rng(5);
  for (int k = 0; k < 3; ++k) {  // initialised, then updated
    const double p = kEntryMerge_m - 30.0 + 3.0 * config.dt_s * k;
    VehicleMeasurement z;
    z.id = "entry";
    z.position_m = paths.paths[1].centreline.position(p);
    z.heading = paths.paths[1].centreline.heading(p);
    z.velocity_mps = 3.0 * z.heading;
    z.decel_mps2 = 2.5;
    belief.update(10.0, 0.0, 0.0, {z}, rng);
    ASSERT_EQ(belief.tracked_ids().size(), 1u);
    for (const State& s : belief.particles()) {
      ASSERT_EQ(s.others[0].decel_mps2, expected) << "update " << k;
    }
  }
}

// The measured decel with the rule, 0 (unknown: |others_a_min|) without it.
TEST(OthersDecel, TheFilterCarriesTheMeasuredDecel) {
  expect_carried_decel(1, 2.5f);
  expect_carried_decel(0, 0.0f);
}

}  // namespace
}  // namespace crossplan::model
