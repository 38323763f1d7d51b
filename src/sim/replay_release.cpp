// When replayed traffic hands a vehicle back to SUMO's driver (replay_release.hpp).
#include "crossplan/sim/replay_release.hpp"

#include <algorithm>
#include <cmath>

#include "crossplan/core/vec2.hpp"

namespace crossplan::sim {

std::optional<double> rear_margin_m(const sumo::VehicleSnapshot& follower,
                                    const sumo::VehicleSnapshot& leader) {
  constexpr double kHeadway_s = 0.5;          // half SUMO's default tau
  constexpr double kMinGap_m = 1.0;           // below SUMO's default minGap (2.5 m)
  constexpr double kSameDirection = 0.7;      // cos of the largest heading difference (about 45°)
  constexpr double kDefaultDecel_mps2 = 4.5;  // SUMO's default vType decel
  const core::Vec2 h = core::unit_from_heading(leader.heading_rad);
  const core::Vec2 d = leader.centre_m - follower.centre_m;  // from the follower to the leader
  const double along = d.dot(h);
  const double lateral = std::abs(d.x() * h.y() - d.y() * h.x());
  if (along <= 0.0 || lateral >= 0.5 * (leader.width_m + follower.width_m) ||
      core::unit_from_heading(follower.heading_rad).dot(h) < kSameDirection) {
    return std::nullopt;
  }
  const double gap_m = along - 0.5 * (leader.length_m + follower.length_m);
  const double v = follower.speed_mps;
  const double decel = follower.decel_mps2 > 0.0 ? follower.decel_mps2 : kDefaultDecel_mps2;
  const double braking_m =
      std::max(0.0, (v * v - leader.speed_mps * leader.speed_mps) / (2.0 * decel));
  return gap_m - (braking_m + kHeadway_s * v + kMinGap_m);
}

bool must_release(const sumo::VehicleSnapshot& follower_next, const sumo::VehicleSnapshot& ego,
                  const std::optional<sumo::VehicleSnapshot>& recorded_ego) {
  constexpr double kTolerance_m = 0.01;
  const auto margin = rear_margin_m(follower_next, ego);
  if (!margin || *margin >= 0.0) {
    return false;
  }
  if (!recorded_ego) {
    return true;
  }
  const auto recorded = rear_margin_m(follower_next, *recorded_ego);
  return !recorded || *margin < *recorded - kTolerance_m;
}

}  // namespace crossplan::sim
