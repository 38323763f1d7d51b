// The safety shield (model/shield.hpp): the leader and the yield rule.
#include "crossplan/model/shield.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "crossplan/core/error.hpp"

namespace crossplan::model {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kMinFoeSpeed_mps = 1.0;  // a standing foe still leaves (as relevance())
constexpr double kLookAhead_s = 30.0;     // the ego's interval beyond this counts as never
constexpr double kStep_s = 0.05;          // time step of the ego's interval
// A possible leader drives along the ego's lane where it is projected: its heading within this
// of the ego path's there (cos 45°). A car standing at its own stop line whose path merges into
// the ego's, e.g. a U-turn, is projected ahead but is across the ego's lane, not on it.
constexpr double kMinAlignment = 0.7071;
// A measured vehicle is on a lane while it is within the bodies' half widths of its centreline,
// plus this many standard deviations of the position noise (model.r_position_m2).
constexpr double kLateralNoiseSigmas = 3.0;

// p and v after t at accel a (>= 0 up to v_max, or braking down to a stop).
void advance(double& p_m, double& v_mps, double accel_mps2, double t_s) {
  const double v1 = v_mps + accel_mps2 * t_s;
  if (v1 >= 0.0) {
    p_m += v_mps * t_s + 0.5 * accel_mps2 * t_s * t_s;
    v_mps = v1;
  } else {
    p_m += v_mps * v_mps / (-2.0 * accel_mps2);
    v_mps = 0.0;
  }
}

// Time to cover d_m from v_mps accelerating at a_mps2 up to v_max_mps (then constant).
double time_to_cover(double d_m, double v_mps, double a_mps2, double v_max_mps) {
  if (d_m <= 0.0) {
    return 0.0;
  }
  const double v_top = std::max(v_max_mps, v_mps);
  if (a_mps2 <= 0.0 || v_mps >= v_top) {
    return v_top > 0.0 ? d_m / v_top : kInf;
  }
  const double t_up = (v_top - v_mps) / a_mps2;
  const double d_up = v_mps * t_up + 0.5 * a_mps2 * t_up * t_up;
  if (d_up >= d_m) {
    return (-v_mps + std::sqrt(v_mps * v_mps + 2.0 * a_mps2 * d_m)) / a_mps2;
  }
  return t_up + (d_m - d_up) / v_top;
}

}  // namespace

const char* to_string(ShieldRule rule) {
  switch (rule) {
    case ShieldRule::kLeader:
      return "leader";
    case ShieldRule::kYield:
      return "yield";
    case ShieldRule::kNone:
      break;
  }
  return "";
}

Shield::Shield(const IntersectionModel& model, ShieldSettings settings)
    : model_(model), settings_(settings) {
  if (!(settings_.ego_decel_mps2 > 0.0)) {
    throw core::Error("shield: the ego's decel must be > 0 m/s² (got " +
                      std::to_string(settings_.ego_decel_mps2) + ")");
  }
  if (!(settings_.margin_s >= 0.0)) {
    throw core::Error("planner.shield_margin_s: must be >= 0 s");
  }
  if (!(settings_.probability > 0.0 && settings_.probability <= 1.0)) {
    throw core::Error("shield: probability must be in (0, 1]");
  }
  for (const auto& z : model_.commit_zones()) {
    if (!z.foes.empty()) {
      zones_.push_back(z);
    }
  }
  zones_.insert(zones_.end(), model_.merge_zones().begin(), model_.merge_zones().end());
  std::sort(zones_.begin(), zones_.end(),
            [](const auto& a, const auto& b) { return a.from_m < b.from_m; });
}

std::vector<Shield::Leader> Shield::possible_leaders(
    double ego_p_m, double ego_v_mps, const std::vector<State>& particles,
    const std::vector<VehicleMeasurement>& measurements) const {
  std::vector<Leader> leaders;
  const ModelConfig& c = model_.config();
  const auto& paths = model_.path_set().paths;
  const geometry::Path& ego_line = paths[static_cast<std::size_t>(model_.ego_path())].centreline;
  // Is a vehicle of half length half_m, heading `heading`, gap_m ahead of the ego along its lane?
  const auto along = [&](const core::Vec2& heading, double gap_m, double half_m) {
    const double at = ego_p_m + 0.5 * c.ego_length_m + gap_m + half_m;
    return heading.dot(ego_line.heading(at)) >= kMinAlignment;
  };
  for (const State& s : particles) {
    const IntersectionModel::Lead lead = model_.ego_leader(s);
    if (lead.vehicle < 0) {
      continue;
    }
    const OtherVehicle& o = s.others[static_cast<std::size_t>(lead.vehicle)];
    const core::Vec2 heading = paths[static_cast<std::size_t>(o.path)].centreline.heading(o.p_m);
    if (along(heading, lead.gap_m, 0.5 * static_cast<double>(o.length_m))) {
      leaders.push_back({lead.gap_m, lead.v_mps});
    }
  }
  // Every path a measurement may be on, whatever the belief makes of it.
  State s;
  s.ego_p_m = ego_p_m;
  s.ego_v_mps = ego_v_mps;
  s.num_others = 1;
  for (const VehicleMeasurement& z : measurements) {
    const IntersectionModel::Association a = model_.associate(z);
    OtherVehicle& o = s.others[0];
    o.v_mps = z.velocity_mps.norm();
    o.length_m = static_cast<float>(z.length_m > 0.0 ? z.length_m : c.default_length_m);
    o.width_m = static_cast<float>(z.width_m > 0.0 ? z.width_m : c.default_width_m);
    // On a path's lane only when its body would overlap the ego's there: a car standing in the
    // next lane (3.2 m off, within the association's 3.5 m) is beside the ego, not ahead of it.
    const double beside_m =
        0.5 * (c.ego_width_m + o.width_m) + kLateralNoiseSigmas * std::sqrt(c.r_position_m2);
    for (std::size_t path = 0; path < a.intention.size(); ++path) {
      if (a.intention[path] <= 0.0 || a.distance_m[path] > beside_m) {
        continue;
      }
      o.path = static_cast<std::int32_t>(path);
      o.p_m = a.p_m[path];
      const IntersectionModel::Lead lead = model_.ego_leader(s);
      if (lead.vehicle == 0 && along(z.heading.normalized(), lead.gap_m, 0.5 * o.length_m)) {
        leaders.push_back({lead.gap_m, lead.v_mps});
      }
    }
  }
  return leaders;
}

bool Shield::safe_behind(const Leader& leader, double ego_v_mps, double accel_mps2) const {
  return model_.can_stop_behind(leader.gap_m, leader.v_mps, ego_v_mps, accel_mps2,
                                settings_.ego_decel_mps2);
}

double Shield::leader_cap_mps2(double ego_p_m, double ego_v_mps, double planned_mps2,
                               const std::vector<State>& particles,
                               const std::vector<VehicleMeasurement>& measurements) const {
  // No braking beyond the vType decel, nor beyond what stops the ego within the period (it cannot
  // roll backwards: a standing ego with a leader too close is held, not braked).
  const double floor = std::min(
      planned_mps2, std::max(-settings_.ego_decel_mps2, -ego_v_mps / model_.config().dt_s));
  double cap = planned_mps2;
  for (const Leader& leader : possible_leaders(ego_p_m, ego_v_mps, particles, measurements)) {
    if (cap <= floor || safe_behind(leader, ego_v_mps, cap)) {
      continue;
    }
    // safe_behind is monotone in the acceleration: bisect between the floor and the cap.
    double lo = floor;
    double hi = cap;
    if (!safe_behind(leader, ego_v_mps, lo)) {
      cap = floor;
      continue;
    }
    for (int i = 0; i < 40; ++i) {
      const double mid = 0.5 * (lo + hi);
      (safe_behind(leader, ego_v_mps, mid) ? lo : hi) = mid;
    }
    cap = lo;
  }
  return cap;
}

const IntersectionModel::Zone* Shield::next_zone(double front_m) const {
  for (const auto& z : zones_) {
    if (z.from_m > front_m) {
      return &z;
    }
  }
  return nullptr;
}

void Shield::ego_interval(double ego_p_m, double ego_v_mps, double planned_mps2,
                          const IntersectionModel::Zone& zone, double& in_s, double& out_s) const {
  const ModelConfig& c = model_.config();
  const double half = 0.5 * c.ego_length_m;
  const double a_up =
      std::max(0.0, *std::max_element(c.actions_mps2.begin(), c.actions_mps2.end()));
  in_s = kInf;
  out_s = kInf;
  double p = ego_p_m;
  double v = ego_v_mps;
  for (double t = 0.0; t < kLookAhead_s; t += kStep_s) {
    if (in_s == kInf && p + half >= zone.from_m) {
      in_s = t;
    }
    if (p - half >= zone.to_m) {
      out_s = t;
      return;
    }
    if (t < c.dt_s) {
      advance(p, v, planned_mps2, kStep_s);
    } else {
      const double v_des = model_.v_des(p);
      const double a = v < v_des ? std::min(a_up, (v_des - v) / kStep_s) : 0.0;
      advance(p, v, a, kStep_s);
    }
  }
}

bool Shield::foe_conflicts(const OtherVehicle& o, const IntersectionModel::Zone::Foe& foe,
                           double in_s, double out_s) const {
  const double half = 0.5 * static_cast<double>(o.length_m);
  const double front = o.p_m + half;
  const double rear = o.p_m - half;
  if (rear > foe.to_m) {
    return false;  // it has passed
  }
  const ModelConfig& c = model_.config();
  const double arrive_s = time_to_cover(foe.from_m - front, o.v_mps, c.others_a_max_mps2,
                                        model_.others_v_des(o.path, o.p_m));
  const double leave_s = (foe.to_m - rear) / std::max(o.v_mps, kMinFoeSpeed_mps);
  return arrive_s - settings_.margin_s < out_s && leave_s + settings_.margin_s > in_s;
}

bool Shield::zone_conflicted(const IntersectionModel::Zone& zone,
                             const std::vector<State>& particles, double in_s, double out_s) const {
  if (particles.empty()) {
    return false;
  }
  const double needed = settings_.probability * static_cast<double>(particles.size());
  for (int k = 0; k < particles.front().num_others; ++k) {
    int conflicting = 0;
    for (const State& s : particles) {
      const OtherVehicle& o = s.others[static_cast<std::size_t>(k)];
      if (!o.active) {
        continue;
      }
      for (const auto& foe : zone.foes) {
        if (foe.path == o.path && foe_conflicts(o, foe, in_s, out_s)) {
          ++conflicting;
          break;
        }
      }
    }
    if (conflicting >= needed) {
      return true;
    }
  }
  return false;
}

double Shield::yield_accel_mps2(double ego_p_m, double ego_v_mps, double planned_mps2,
                                const std::vector<State>& particles) const {
  const double front = ego_p_m + 0.5 * model_.config().ego_length_m;
  const IntersectionModel::Zone* zone = next_zone(front);
  if (zone == nullptr) {
    return planned_mps2;
  }
  const double b = settings_.ego_decel_mps2;
  const double room_m = zone->from_m - front;
  if (ego_v_mps * ego_v_mps / (2.0 * b) > room_m) {
    return planned_mps2;  // past the point of no return: committed
  }
  double p = front;
  double v = ego_v_mps;
  advance(p, v, planned_mps2, model_.config().dt_s);
  if (p + v * v / (2.0 * b) <= zone->from_m) {
    return planned_mps2;  // the planner keeps its freedom: it can still stop after this period
  }
  double in_s = 0.0;
  double out_s = 0.0;
  ego_interval(ego_p_m, ego_v_mps, planned_mps2, *zone, in_s, out_s);
  if (!zone_conflicted(*zone, particles, in_s, out_s)) {
    return planned_mps2;
  }
  const double needed = room_m > 0.0 ? ego_v_mps * ego_v_mps / (2.0 * room_m) : b;
  return std::min(planned_mps2, -std::min(needed, b));
}

ShieldAction Shield::to_action(double accel_mps2, double planned_mps2, int planned_action) const {
  ShieldAction out;
  if (accel_mps2 >= planned_mps2) {
    out.accel_mps2 = planned_mps2;
    out.action = planned_action;
    return out;
  }
  // The highest action at most accel_mps2, if there is one; else accel_mps2 itself.
  const auto& actions = model_.config().actions_mps2;
  out.accel_mps2 = accel_mps2;
  double best = -kInf;
  for (std::size_t k = 0; k < actions.size(); ++k) {
    if (actions[k] <= accel_mps2 && actions[k] > best) {
      best = actions[k];
      out.action = static_cast<int>(k);
    }
  }
  if (out.action >= 0) {
    out.accel_mps2 = best;
  }
  return out;
}

ShieldAction Shield::supervise(double ego_p_m, double ego_v_mps, double planned_mps2,
                               int planned_action, const std::vector<State>& particles,
                               const std::vector<VehicleMeasurement>& measurements) const {
  const double leader = leader_cap_mps2(ego_p_m, ego_v_mps, planned_mps2, particles, measurements);
  const double yield = yield_accel_mps2(ego_p_m, ego_v_mps, planned_mps2, particles);
  ShieldAction out = to_action(std::min(leader, yield), planned_mps2, planned_action);
  if (out.accel_mps2 < planned_mps2) {
    out.rule = leader <= yield ? ShieldRule::kLeader : ShieldRule::kYield;
  }
  return out;
}

}  // namespace crossplan::model
