#include "model/support/synthetic_paths.hpp"

#include <cmath>
#include <numbers>

namespace crossplan::model::testing {

using core::Vec2;

std::vector<Vec2> straight(const Vec2& from, const Vec2& to) {
  const double length = (to - from).norm();
  const int n = std::max(1, static_cast<int>(std::ceil(length)));
  std::vector<Vec2> out;
  for (int i = 0; i <= n; ++i) {
    out.push_back(from + (to - from) * (static_cast<double>(i) / n));
  }
  return out;
}

void append_arc(std::vector<Vec2>& line, double radius_m, double angle_rad) {
  const Vec2 start = line.back();
  const Vec2 dir = (line.back() - line[line.size() - 2]).normalized();
  const double side = angle_rad > 0.0 ? 1.0 : -1.0;
  const Vec2 normal(-dir.y() * side, dir.x() * side);  // towards the centre
  const Vec2 centre = start + radius_m * normal;
  const double start_angle = std::atan2(start.y() - centre.y(), start.x() - centre.x());
  const int steps =
      std::max(2, static_cast<int>(std::ceil(std::abs(angle_rad) * 180.0 / std::numbers::pi)));
  for (int i = 1; i <= steps; ++i) {
    const double a = start_angle + angle_rad * static_cast<double>(i) / steps;
    line.push_back(centre + radius_m * Vec2(std::cos(a), std::sin(a)));
  }
}

void append_straight(std::vector<Vec2>& line, double length_m) {
  const Vec2 dir = (line.back() - line[line.size() - 2]).normalized();
  const Vec2 start = line.back();
  const int n = std::max(1, static_cast<int>(std::ceil(length_m)));
  for (int i = 1; i <= n; ++i) {
    line.push_back(start + dir * (length_m * i / n));
  }
}

namespace {

road::RoadPath make_path(const char* id, const std::vector<Vec2>& polyline) {
  road::RoadPath path{id, "", "", {}, geometry::Path(polyline), kSpeedLimit_mps, 0.0, 0.0, {}, {}};
  path.area_exit_m = path.centreline.length();
  return path;
}

}  // namespace

road::PathSet crossing_paths() {
  road::PathSet set;
  set.junctions = {"C"};
  set.paths.push_back(make_path("W>E", straight({-100.0, 0.0}, {100.0, 0.0})));
  set.paths.push_back(make_path("S>N", straight({0.0, -100.0}, {0.0, 100.0})));
  const double half = 0.5 * kLaneWidth_m;
  road::Conflict c;
  c.a = 0;
  c.b = 1;
  c.kind = road::ConflictKind::kCross;
  c.a_from_m = 100.0 - half;
  c.a_to_m = 100.0 + half;
  c.b_from_m = 100.0 - half;
  c.b_to_m = 100.0 + half;
  c.priority = road::Priority::kB;
  set.conflicts.push_back(c);
  set.overlap_coefficient = {1.0, 1.0};
  return set;
}

road::PathSet fork_paths() {
  road::PathSet set;
  set.junctions = {"F"};
  auto straight_on = straight({0.0, -100.0}, {0.0, 60.0});
  auto turn = straight({0.0, -100.0}, {0.0, -10.0});
  append_arc(turn, 15.0, -0.5 * std::numbers::pi);
  append_straight(turn, 50.0);
  set.paths.push_back(make_path("S>N", straight_on));
  set.paths.push_back(make_path("S>E", turn));
  set.paths.push_back(make_path("far", straight({-100.0, 500.0}, {100.0, 500.0})));
  road::Conflict c;
  c.a = 0;
  c.b = 1;
  c.kind = road::ConflictKind::kShare;
  c.a_from_m = 0.0;
  c.a_to_m = 90.0;
  c.b_from_m = 0.0;
  c.b_to_m = 90.0;
  set.conflicts.push_back(c);
  set.overlap_coefficient = {0.5, 0.5, 1.0};
  return set;
}

road::PathSet join_and_leave_paths() {
  road::PathSet set;
  set.junctions = {"R"};
  auto visit = straight({-60.0, -100.0}, {-60.0, -10.0});
  append_arc(visit, 10.0, -0.5 * std::numbers::pi);
  // Exactly on path 0's line (append_straight would follow the arc's last chord, 0.5° off).
  const auto along = straight({-kLeave_m + kJoin_m, 0.0}, {0.0, 0.0});
  visit.insert(visit.end(), along.begin() + 1, along.end());
  append_arc(visit, 10.0, -0.5 * std::numbers::pi);
  append_straight(visit, 50.0);
  set.paths.push_back(make_path("W>E", straight({-100.0, 0.0}, {100.0, 0.0})));
  set.paths.push_back(make_path("S>S", visit));
  set.paths.push_back(make_path("far", straight({-100.0, 500.0}, {100.0, 500.0})));
  const double joined_m = 90.0 + 5.0 * std::numbers::pi;  // path 1 at (-50, 0)
  road::Conflict c;
  c.a = 0;
  c.b = 1;
  c.kind = road::ConflictKind::kMerge;
  c.a_from_m = kJoin_m;
  c.a_to_m = kLeave_m;
  c.b_from_m = joined_m;
  c.b_to_m = joined_m + (kLeave_m - kJoin_m);
  set.conflicts.push_back(c);
  set.overlap_coefficient = {1.0, 1.0, 1.0};
  return set;
}

road::PathSet merge_paths() {
  road::PathSet set;
  set.junctions = {"M"};
  auto turn = straight({0.0, -100.0}, {0.0, -10.0});
  append_arc(turn, 10.0, -0.5 * std::numbers::pi);
  append_straight(turn, 90.0);
  set.paths.push_back(make_path("W>E", straight({-100.0, 0.0}, {100.0, 0.0})));
  set.paths.push_back(make_path("S>E", turn));
  road::Conflict c;
  c.a = 0;
  c.b = 1;
  c.kind = road::ConflictKind::kMerge;
  c.a_from_m = 108.0;
  c.a_to_m = 200.0;
  c.b_from_m = set.paths[1].centreline.length() - 92.0;
  c.b_to_m = set.paths[1].centreline.length();
  set.conflicts.push_back(c);
  set.overlap_coefficient = {1.0, 1.0};
  return set;
}

road::PathSet ring_entry_paths() {
  road::PathSet paths = merge_paths();
  paths.conflicts[0].priority = road::Priority::kA;
  paths.conflicts[0].a_from_m = kRingMerge_m;
  paths.conflicts[0].b_from_m = kEntryMerge_m;
  return paths;
}

road::PathSet ring_entry_paths_with_lanes() {
  road::PathSet paths = ring_entry_paths();
  paths.paths[0].lanes = {"W_0", ":M_0_0", "E_0"};
  paths.paths[0].lane_start_m = {0.0, 95.0, 110.0};
  paths.paths[1].lanes = {"S_0", ":M_1_0", "E_0"};
  paths.paths[1].lane_start_m = {0.0, kEntryJunction_m, 105.708};
  return paths;
}

}  // namespace crossplan::model::testing
