#pragma once
// Hand-built path sets for the model's tests (no SUMO): straight lines and circular arcs.

#include <vector>

#include "crossplan/core/vec2.hpp"
#include "crossplan/road/path_set.hpp"

namespace crossplan::model::testing {

inline constexpr double kLaneWidth_m = 3.2;
inline constexpr double kSpeedLimit_mps = 10.0;

// A polyline from `from` straight to `to`, one point per metre.
std::vector<core::Vec2> straight(const core::Vec2& from, const core::Vec2& to);
// Appends a circular arc to `line`, starting at its last point and heading (from its last two
// points), turning by angle_rad (> 0 left, < 0 right) on radius_m, one point per degree.
void append_arc(std::vector<core::Vec2>& line, double radius_m, double angle_rad);
// Appends a straight run of length_m in the current heading.
void append_straight(std::vector<core::Vec2>& line, double length_m);

// Crossing: path 0 "W>E" (-100, 0) -> (100, 0) and path 1 "S>N" (0, -100) -> (0, 100), both
// 200 m. One kCross conflict, zone [98.4, 101.6] on both (the lane widths), path 1 has priority.
// q = {1, 1}. Speed limits 10 m/s.
road::PathSet crossing_paths();

// Fork: paths 0 "S>N" and 1 "S>E" share the entry (0, -100) -> (0, -10) (90 m), then 0 goes on
// straight to (0, 60) and 1 turns right on a 15 m radius and runs east 50 m. One kShare conflict
// [0, 90] on both. Path 2 "far" is an unrelated straight road at y = 500 (the ego's, out of the
// way). q = {0.5, 0.5, 1} (road/overlap.hpp: 1 / paths per entry lane).
road::PathSet fork_paths();

// Merge: path 0 "W>E" (-100, 0) -> (100, 0); path 1 "S>E" (0, -100) -> (0, -10), right turn on
// a 10 m radius to (10, 0), then east to (100, 0). One kMerge conflict: [108, 200] on path 0,
// [103.708, 195.708] on path 1 (both end at (100, 0)).
road::PathSet merge_paths();

// merge_paths as a roundabout entry: the through road (path 0 "W>E", the ring) has priority over
// the entry (path 1 "S>E", a right turn on a 10 m radius from 90 m on), and the merge starts where
// the lanes (3.2 m wide) begin to overlap, as road::find_conflicts puts it: 0.75 rad into the
// turn, at kEntryMerge_m on path 1, beside x = 2.7 on path 0 (kRingMerge_m).
inline constexpr double kRingMerge_m = 102.7;
inline constexpr double kEntryMerge_m = 97.5;
road::PathSet ring_entry_paths();
// ring_entry_paths with SUMO lanes: the junction M begins at kEntryJunction_m on the entry (its
// stop line) and at 95 m on the ring.
inline constexpr double kEntryJunction_m = 90.0;
road::PathSet ring_entry_paths_with_lanes();

// Join and leave, as two paths on a roundabout ring: path 0 "W>E" (-100, 0) -> (100, 0) (200 m);
// path 1 "S>S" from (-60, -100) north to (-60, -10), right on a 10 m radius onto path 0's lane
// at (-50, 0), along it to (0, 0), then right on a 10 m radius and south to (10, -60): it shares
// [kJoin_m, kLeave_m] of path 0 (one kMerge conflict, no priority) and leaves it at x = 0.
// Path 2 "far" is an unrelated straight road at y = 500. q = {1, 1, 1}. Speed limits 10 m/s.
inline constexpr double kJoin_m = 50.0;
inline constexpr double kLeave_m = 100.0;
road::PathSet join_and_leave_paths();

}  // namespace crossplan::model::testing
