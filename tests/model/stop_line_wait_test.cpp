// Where the others wait for a vehicle they yield to (ModelConfig::others_wait_at_stop_line): at
// their link's stop point, the start of the internal lane the conflict begins in, as SUMO's
// drivers wait at a closed link, not at the zone start metres inside the junction. Generated
// fourway net 2 seed 2: a left-turning car stood at its stop line all run while the model rolled
// it 9 m into the junction and then had it follow the passing ego at -9 m/s².
#include <gtest/gtest.h>

#include "crossplan/model/intersection_model.hpp"
#include "model/support/noise_free_config.hpp"
#include "model/support/synthetic_paths.hpp"

namespace crossplan::model {
namespace {

using testing::kEntryJunction_m;
using testing::kEntryMerge_m;
using testing::ring_entry_paths_with_lanes;

// The ego on the ring (path 0) standing with its front on the merge; an entry car (path 1)
// standing with its front `front_before_line_m` before its stop line.
State entry_car_waiting_for_the_ring_ego(double front_before_line_m) {
  State s;
  s.ego_p_m = 100.0 - 2.5;  // its front on the ring's junction, 2.7 m before the merge
  s.ego_v_mps = 0.0;
  s.num_others = 1;
  s.others[0].path = 1;
  s.others[0].p_m = kEntryJunction_m - front_before_line_m - 2.5;
  s.others[0].v_mps = 0.0;
  return s;
}

ModelConfig wait_at_stop_line(int on) {
  ModelConfig config = testing::noise_free_config();
  config.others_wait_at_stop_line = on;
  return config;
}

TEST(StopLineWait, LinkStopIsTheStartOfTheInternalLaneOfTheZone) {
  const auto paths = ring_entry_paths_with_lanes();
  const auto& entry = paths.paths[1];
  EXPECT_DOUBLE_EQ(road::link_stop_m(entry, kEntryMerge_m), kEntryJunction_m);
  EXPECT_DOUBLE_EQ(road::link_stop_m(entry, 50.0), 50.0);  // on the approach lane: itself
}

TEST(StopLineWait, YieldingCarWaitsAtItsStopLineNotAtTheZoneStart) {
  const auto paths = ring_entry_paths_with_lanes();
  const State s = entry_car_waiting_for_the_ring_ego(0.2);

  const IntersectionModel model(paths, 0, wait_at_stop_line(1));
  const auto lead = model.find_lead(s, 0);
  EXPECT_EQ(lead.vehicle, IntersectionModel::kEgo);
  EXPECT_TRUE(lead.yielding);
  EXPECT_NEAR(lead.gap_m, 0.2, 1e-9);                 // its front to its stop line
  EXPECT_LE(model.other_mean_accel_mps2(s, 0), 0.0);  // it stays there

  // The earlier rule: it rolls to the merge start, 7.7 m on, inside the junction.
  const IntersectionModel old(paths, 0, wait_at_stop_line(0));
  EXPECT_NEAR(old.find_lead(s, 0).gap_m, kEntryMerge_m - kEntryJunction_m + 0.2, 1e-9);
  EXPECT_GT(old.other_mean_accel_mps2(s, 0), 0.5);
}

// A car whose front is already past its stop line waits at the zone start, as before.
TEST(StopLineWait, CarPastItsStopLineWaitsAtTheZoneStart) {
  const auto paths = ring_entry_paths_with_lanes();
  const State s = entry_car_waiting_for_the_ring_ego(-1.0);
  const IntersectionModel model(paths, 0, wait_at_stop_line(1));
  const auto lead = model.find_lead(s, 0);
  EXPECT_TRUE(lead.yielding);
  EXPECT_NEAR(lead.gap_m, kEntryMerge_m - kEntryJunction_m - 1.0, 1e-9);
}

}  // namespace
}  // namespace crossplan::model
