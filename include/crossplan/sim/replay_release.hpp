#pragma once
// When replayed traffic hands a vehicle back to SUMO's driver (issue 9 § Traffic modes; the
// replay itself is private to src/sim, replay.hpp): a replayed vehicle cannot react to the ego,
// so one whose recorded move would run into the ego from behind is released — but only when the
// ego, not the recording, made that move unsafe. A recording is SUMO's own run, in which the
// vehicle followed SUMO's driver of the ego safely; where the planned ego is at least as far
// ahead (and as fast) as the recorded one, the recorded move stays as safe as it was, and
// releasing it would make the rerun differ from the recording for no reason (Bologna,
// XXI_Aprile_12_169 seed 1 with planner.kind=sumo: 1 released although the ego drove as
// recorded).

#include <optional>

#include "crossplan/sumo/world.hpp"

namespace crossplan::sim {

// The room (m) that `follower` leaves behind `leader` beyond what its driver needs to stay behind
// it: the bumper-to-bumper gap along the leader's heading, minus the braking distance from the
// follower's speed down to the leader's at the follower's decel (4.5 m/s² if unknown), minus
// 0.5 s at its speed (half SUMO's default tau), minus 1 m (below SUMO's default minGap).
// nullopt when the follower is not behind the leader in its lane: not behind it, laterally
// beyond their half widths, or heading more than about 45° away from it.
std::optional<double> rear_margin_m(const sumo::VehicleSnapshot& follower,
                                    const sumo::VehicleSnapshot& leader);

// Whether a replayed vehicle whose recorded pose after the step is `follower_next` (its size and
// decel its own) must be released: its margin behind the ego now is negative, and smaller by more
// than 1 cm than its margin behind the recorded ego (the ego's recorded pose at the same time),
// if the recording has the ego then.
bool must_release(const sumo::VehicleSnapshot& follower_next, const sumo::VehicleSnapshot& ego,
                  const std::optional<sumo::VehicleSnapshot>& recorded_ego);

}  // namespace crossplan::sim
