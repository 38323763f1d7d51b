// IntersectionModel's commitment at crossings and gap acceptance (intersection_model.hpp
// § Commitment).
#include <algorithm>
#include <cmath>

#include "crossplan/model/intersection_model.hpp"

namespace crossplan::model {

namespace {

// A kMerge of the ego's path where the other path has priority: where it starts on the ego's path
// and on the foe's.
struct YieldingMerge {
  double ego_from_m = 0.0;
  int foe = -1;
  double foe_from_m = 0.0;
};

std::vector<YieldingMerge> yielding_merges(const road::PathSet& paths, int ego_path) {
  std::vector<YieldingMerge> merges;
  for (const auto& c : paths.conflicts) {
    if (c.kind != road::ConflictKind::kMerge || (c.a != ego_path && c.b != ego_path)) {
      continue;
    }
    const bool ego_is_a = c.a == ego_path;
    if (c.priority != (ego_is_a ? road::Priority::kB : road::Priority::kA)) {
      continue;  // the ego's path has priority there, or neither has
    }
    merges.push_back(ego_is_a ? YieldingMerge{c.a_from_m, c.b, c.b_from_m}
                              : YieldingMerge{c.b_from_m, c.a, c.a_from_m});
  }
  return merges;
}

}  // namespace

std::vector<IntersectionModel::Zone> IntersectionModel::crossing_zones(const road::PathSet& paths,
                                                                       int ego_path,
                                                                       double ego_length_m,
                                                                       double stop_margin_m) {
  std::vector<Zone> zones;
  const auto ego = static_cast<std::size_t>(ego_path);
  for (const auto& c : paths.conflicts) {
    if (c.kind != road::ConflictKind::kCross || (c.a != ego_path && c.b != ego_path)) {
      continue;
    }
    const bool ego_is_a = c.a == ego_path;
    Zone z = ego_is_a ? Zone{c.a_from_m, c.a_to_m, {}} : Zone{c.b_from_m, c.b_to_m, {}};
    // SUMO's drivers treat a vehicle whose front is on the junction as one on it: the zone starts
    // where the ego enters the junction the crossing lies in, not where the lanes overlap.
    z.from_m =
        std::min(z.from_m, road::junction_entry_m(paths.paths[ego], z.from_m)) - stop_margin_m;
    if (c.priority == (ego_is_a ? road::Priority::kB : road::Priority::kA)) {
      z.foes.push_back(ego_is_a ? Zone::Foe{c.b, c.b_from_m, c.b_to_m}
                                : Zone::Foe{c.a, c.a_from_m, c.a_to_m});
    }
    zones.push_back(std::move(z));
  }
  std::sort(zones.begin(), zones.end(),
            [](const Zone& x, const Zone& y) { return x.from_m < y.from_m; });
  std::vector<Zone> merged;
  for (Zone& z : zones) {
    // The ego cannot stand between two zones closer than its length without being in one.
    if (!merged.empty() && z.from_m < merged.back().to_m + ego_length_m) {
      merged.back().to_m = std::max(merged.back().to_m, z.to_m);
      merged.back().foes.insert(merged.back().foes.end(), z.foes.begin(), z.foes.end());
    } else {
      merged.push_back(std::move(z));
    }
  }
  add_merging_foes(paths, ego_path, ego_length_m, merged);
  return merged;
}

void IntersectionModel::add_merging_foes(const road::PathSet& paths, int ego_path,
                                         double ego_length_m, std::vector<Zone>& zones) {
  for (const YieldingMerge& m : yielding_merges(paths, ego_path)) {
    for (Zone& z : zones) {
      // A merge the ego reaches before it could stand clear of the crossing: committing to the
      // crossing commits it to the merge too. The foe has passed once its rear is past the merge
      // start (ahead of the ego on the common lane: a leader).
      if (m.ego_from_m >= z.from_m && m.ego_from_m < z.to_m + ego_length_m) {
        z.foes.push_back(Zone::Foe{m.foe, m.foe_from_m, m.foe_from_m});
        break;
      }
    }
  }
}

std::vector<IntersectionModel::Zone> IntersectionModel::yielding_merge_zones(
    const road::PathSet& paths, int ego_path, double stop_margin_m) {
  std::vector<Zone> zones;
  const auto& ego = paths.paths[static_cast<std::size_t>(ego_path)];
  for (const YieldingMerge& m : yielding_merges(paths, ego_path)) {
    const double merge_m = m.ego_from_m;
    const Zone::Foe foe{m.foe, m.foe_from_m, m.foe_from_m};
    const auto same = std::find_if(zones.begin(), zones.end(), [&](const Zone& z) {
      return std::abs(z.to_m - merge_m) < 1e-6;
    });
    if (same != zones.end()) {
      same->foes.push_back(foe);
      continue;
    }
    const double from = std::min(merge_m, road::junction_entry_m(ego, merge_m)) - stop_margin_m;
    zones.push_back(Zone{from, merge_m, {foe}});
  }
  // A merge behind a crossing of the same junction is the crossing's (commit_to_crossings:
  // add_merging_foes); the ego reaches its zone only past the crossing.
  const std::vector<Zone> crossings = crossing_zones(paths, ego_path, 0.0, stop_margin_m);
  std::erase_if(zones, [&](const Zone& z) {
    return std::any_of(crossings.begin(), crossings.end(), [&](const Zone& c) {
      return c.from_m < z.to_m && z.from_m < c.to_m + 1e-6;
    });
  });
  std::sort(zones.begin(), zones.end(),
            [](const Zone& x, const Zone& y) { return x.to_m < y.to_m; });
  return zones;
}

bool IntersectionModel::gap_accepted(const State& s, const Zone& zone, double ego_p_m,
                                     double ego_v_mps) const {
  if (zone.foes.empty()) {
    return true;
  }
  // When the ego's rear leaves the zone: accelerating at a_max from (p, v) up to v_lim.
  const double a = std::max(strongest_accel_mps2_, 1e-3);
  const double v_top = std::max(ego_v_mps, ego_v_lim_mps_);
  const double clear_s =
      time_to_cover_s(zone.to_m + 0.5 * config_.ego_length_m - ego_p_m, ego_v_mps, a, v_top);
  // The foes' times are counted from s, the ego's from one step later.
  const double needed_s = config_.dt_s + clear_s + config_.commit_gap_s;
  for (int i = 0; i < s.num_others; ++i) {
    const OtherVehicle& o = s.others[static_cast<std::size_t>(i)];
    if (!o.active) {
      continue;
    }
    for (const Zone::Foe& f : zone.foes) {
      if (f.path != o.path) {
        continue;
      }
      const double half = 0.5 * static_cast<double>(o.length_m);
      if (o.p_m - half >= f.to_m) {
        continue;  // passed
      }
      const double to_zone_m = f.from_m - (o.p_m + half);
      if (to_zone_m / std::max(o.v_mps, 0.1) < needed_s) {
        return false;
      }
    }
  }
  return true;
}

bool IntersectionModel::merge_gap_accepted(const State& s, const Zone& zone, double ego_p_m,
                                           double ego_v_mps) const {
  // When the ego's front reaches the merge, and how fast it is then: accelerating at a_max from
  // (p, v) up to v_lim, one step after s.
  const double a = std::max(strongest_accel_mps2_, 1e-3);
  const double v_top = std::max(ego_v_mps, ego_v_lim_mps_);
  const double to_merge_m = std::max(0.0, zone.to_m - (ego_p_m + 0.5 * config_.ego_length_m));
  const double t_s = config_.dt_s + time_to_cover_s(to_merge_m, ego_v_mps, a, v_top);
  const double v_merge = std::min(v_top, std::sqrt(ego_v_mps * ego_v_mps + 2.0 * a * to_merge_m));
  const double brake = std::abs(config_.others_a_min_mps2);
  for (int i = 0; i < s.num_others; ++i) {
    const OtherVehicle& o = s.others[static_cast<std::size_t>(i)];
    if (!o.active) {
      continue;
    }
    for (const Zone::Foe& f : zone.foes) {
      const double half = 0.5 * static_cast<double>(o.length_m);
      if (f.path != o.path || o.p_m - half >= f.from_m) {
        continue;  // another path, or past the merge: ahead of the ego
      }
      // Its front's distance to the merge when the ego's front is there (at its speed now), less
      // the ego's length and d_min: the room it has to slow to the ego's speed comfortably.
      const double room_m =
          f.from_m - (o.p_m + half) - o.v_mps * t_s - config_.ego_length_m - config_.d_min_m;
      const double needed_m = std::max(0.0, o.v_mps * o.v_mps - v_merge * v_merge) / (2.0 * brake);
      if (room_m < needed_m) {
        return false;
      }
    }
  }
  return true;
}

bool IntersectionModel::commitment_allows(const State& s, pomdp::Action a, const Lead& lead) const {
  return crossings_allow(s, a, lead) && merges_allow(s, a);
}

bool IntersectionModel::merges_allow(const State& s, pomdp::Action a) const {
  const double brake = -config_.actions_mps2[static_cast<std::size_t>(strongest_brake_action_)];
  if (config_.commit_to_merges == 0 || !(brake > 0.0)) {
    return true;
  }
  double p = s.ego_p_m;
  double v = s.ego_v_mps;
  integrate(p, v, action_accel_mps2(a));
  const double front_now = s.ego_p_m + 0.5 * config_.ego_length_m;
  const double front = p + 0.5 * config_.ego_length_m;
  constexpr double kEps = 1e-9;
  const double required_v =
      std::min(config_.commit_min_speed_mps, s.ego_v_mps + strongest_accel_mps2_ * config_.dt_s);
  for (const Zone& z : merge_zones_) {
    const bool could_stop_before =
        front_now + s.ego_v_mps * s.ego_v_mps / (2.0 * brake) <= z.from_m + kEps;
    const bool can_stop_before = front + v * v / (2.0 * brake) <= z.from_m + kEps;
    if (could_stop_before && !can_stop_before && !merge_gap_accepted(s, z, p, v)) {
      return false;  // it would commit to the merge in a gap too short
    }
    // Committed and not at the merge yet: it goes on at commit_min_speed_mps or more (or
    // accelerates as hard as it can towards it), as the gap assumed; creeping in at 0.5 m/s
    // let a ring car close up (generated roundabout5 net 2 seed 2: it braked at 9 m/s²).
    if (!can_stop_before && front_now < z.to_m && v < required_v - kEps) {
      return false;
    }
  }
  return true;
}

bool IntersectionModel::crossings_allow(const State& s, pomdp::Action a, const Lead& lead) const {
  const double brake = -config_.actions_mps2[static_cast<std::size_t>(strongest_brake_action_)];
  if (config_.commit_to_crossings == 0 || !(brake > 0.0)) {
    return true;
  }
  double p = s.ego_p_m;
  double v = s.ego_v_mps;
  integrate(p, v, action_accel_mps2(a));
  const double half = 0.5 * config_.ego_length_m;
  const double stop_m = v * v / (2.0 * brake);
  const double stop_now_m = s.ego_v_mps * s.ego_v_mps / (2.0 * brake);
  const double required_v =
      std::min(config_.commit_min_speed_mps, s.ego_v_mps + strongest_accel_mps2_ * config_.dt_s);
  constexpr double kEps = 1e-9;
  for (const Zone& z : commit_zones_) {
    if (p - half >= z.to_m || p + half + stop_m <= z.from_m + kEps) {
      continue;  // cleared, or can still stop before it
    }
    if (v < required_v - kEps) {
      return false;  // it would stop or creep inside
    }
    if (lead.vehicle != kNone) {
      // Where the leader's rear stands at the latest, braking comfortably from now.
      const double leader_brake = std::abs(config_.others_a_min_mps2);
      const double leader_rear_stop =
          s.ego_p_m + half + lead.gap_m + lead.v_mps * lead.v_mps / (2.0 * leader_brake);
      if (leader_rear_stop - config_.leader_min_gap_m < z.to_m + config_.ego_length_m) {
        return false;  // no room to leave the zone behind it
      }
    }
    const bool could_stop_before = s.ego_p_m + half + stop_now_m <= z.from_m + kEps;
    if (could_stop_before && !gap_accepted(s, z, p, v)) {
      return false;  // it would commit into a gap too short
    }
  }
  return true;
}

}  // namespace crossplan::model
