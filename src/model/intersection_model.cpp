// IntersectionModel: dynamics, lead search, crash, reward, observation (intersection_model.hpp).
#include "crossplan/model/intersection_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "crossplan/core/error.hpp"
#include "crossplan/model/fast_normal.hpp"
#include "crossplan/model/intention.hpp"
#include "crossplan/model/krauss.hpp"
#include "crossplan/model/reward.hpp"

namespace crossplan::model {
namespace {

constexpr double kTableStep_m = 0.5;      // PathTable sampling (chord error ~3 mm at r = 10 m)
constexpr double kGridMargin_m = 200.0;   // keeps grid cells of the area non-negative
constexpr std::uint32_t kCellMax = 4095;  // 12 bits per grid axis
constexpr std::uint32_t kSpeedMax = 127;  // 7 bits of speed bin
constexpr std::uint32_t kPresentBit = 1u << 31;
constexpr int kCellYShift = 12;  // key cell: present bit | speed bin | grid y cell | grid x cell
constexpr int kSpeedShift = 24;
// SUMO's default step (run.sumo_step_s), at which its drivers decide their speed.
constexpr double kSumoStep_s = 0.1;
// The interval over which the courtesy cost measures a deceleration (s): SUMO's step, over which
// the run's foe_emergency_brakes measures it.
constexpr double kBrakeInterval_s = kSumoStep_s;

// v_des along a path on the grid p = i * step (i < count), see ModelConfig: the curve speed of
// the mean |κ| over the window, capped at v_lim, then limited so that going from any point to
// any other needs at most accel (v² may change by at most 2 accel Δp).
std::vector<double> desired_speed_profile(const geometry::Path& path, double a_lat, double v_lim,
                                          double window_m, double accel, std::size_t count,
                                          double step_m) {
  constexpr double kFine_m = 0.25;
  const double length = path.length();
  const auto n = static_cast<std::size_t>(std::ceil(length / kFine_m)) + 1;
  std::vector<double> prefix(n + 1, 0.0);  // prefix sums of |κ| on the fine grid
  for (std::size_t i = 0; i < n; ++i) {
    const double p = std::min(length, static_cast<double>(i) * kFine_m);
    prefix[i + 1] = prefix[i] + std::abs(path.curvature(p));
  }
  const auto half = static_cast<std::size_t>(0.5 * window_m / kFine_m);
  std::vector<double> v(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t lo = i > half ? i - half : 0;
    const std::size_t hi = std::min(n - 1, i + half);
    const double mean_kappa = (prefix[hi + 1] - prefix[lo]) / static_cast<double>(hi - lo + 1);
    v[i] = desired_speed(mean_kappa, a_lat, v_lim);
  }
  if (accel > 0.0) {
    const double dv2 = 2.0 * accel * kFine_m;
    for (std::size_t i = 1; i < n; ++i) {
      v[i] = std::min(v[i], std::sqrt(v[i - 1] * v[i - 1] + dv2));
    }
    for (std::size_t i = n - 1; i-- > 0;) {
      v[i] = std::min(v[i], std::sqrt(v[i + 1] * v[i + 1] + dv2));
    }
  }
  std::vector<double> out(count);
  for (std::size_t i = 0; i < count; ++i) {
    const double p = std::min(length, static_cast<double>(i) * step_m);
    out[i] = v[std::min(n - 1, static_cast<std::size_t>(std::lround(p / kFine_m)))];
  }
  return out;
}

// The speed limit of the lane of `path` at arc length p_m (RoadPath::lane_speed_mps; the last
// lane starting at or before p_m).
double lane_speed_at(const road::RoadPath& path, double p_m) {
  const auto after = std::upper_bound(path.lane_start_m.begin(), path.lane_start_m.end(), p_m);
  const auto k = static_cast<std::size_t>(
      std::max<std::ptrdiff_t>(0, std::distance(path.lane_start_m.begin(), after) - 1));
  return path.lane_speed_mps[std::min(k, path.lane_speed_mps.size() - 1)];
}

// The two parts of the others' desired speed on `path`'s table grid (OthersSpeedProfile).
struct OthersSpeedParts {
  std::vector<double> lanes;  // the lanes' limits and the ramps down to them
  std::vector<double> stop;   // the minor links' stop envelopes (infinite where none holds)
};

// The limit of every p on the grid from the earliest limit ahead that it must still reach at
// brake_mps2: v[i] = min over j >= i of sqrt(v[j]² + 2 brake (j - i) step).
void ramp_down_to_limits_ahead(std::vector<double>& v, double brake_mps2, double step_m) {
  if (v.empty()) {
    return;
  }
  const double dv2 = 2.0 * brake_mps2 * step_m;
  for (std::size_t i = v.size() - 1; i-- > 0;) {
    v[i] = std::min(v[i], std::sqrt(v[i + 1] * v[i + 1] + dv2));
  }
}

// The others' desired speed on `path`'s table grid (ModelConfig::others_v_des_per_lane).
OthersSpeedParts others_speed_profile(const road::RoadPath& path, const PathTable& table,
                                      const ModelConfig& config) {
  const std::size_t n = table.samples().size();
  constexpr double kNoStop = std::numeric_limits<double>::infinity();
  const bool per_lane = config.others_desired_speed_mps == 0.0 &&
                        config.others_v_des_per_lane == 1 && !path.lane_speed_mps.empty();
  const auto check = [&](double v, const std::string& where) {
    if (!(v > 0.0) || !std::isfinite(v)) {
      throw core::Error("IntersectionModel: path " + path.id + " has speed limit " +
                        std::to_string(v) + " m/s" + where +
                        "; set model.others_desired_speed_mps or give the path a limit > 0");
    }
  };
  if (!per_lane) {
    const double v = config.others_desired_speed_mps > 0.0 ? config.others_desired_speed_mps
                                                           : path.speed_limit_mps;
    check(v, "");
    return {std::vector<double>(n, v), std::vector<double>(n, kNoStop)};
  }
  if (path.lane_speed_mps.size() != path.lane_start_m.size()) {
    throw core::Error("IntersectionModel: path " + path.id + " has " +
                      std::to_string(path.lane_speed_mps.size()) + " lane speeds for " +
                      std::to_string(path.lane_start_m.size()) + " lane starts");
  }
  for (std::size_t k = 0; k < path.lane_speed_mps.size(); ++k) {
    check(path.lane_speed_mps[k], " on lane " + (k < path.lanes.size() ? path.lanes[k] : "?"));
  }
  const double brake = std::abs(config.others_a_min_mps2);
  // With the speed cap (SUMO's speed rules) a lane's limit, and a link's, holds from where the
  // vehicle's front reaches it, as in SUMO; p is the vehicle's centre (a default-length one's).
  const double to_front_m = config.others_speed_cap == 1 ? 0.5 * config.default_length_m : 0.0;
  OthersSpeedParts out{std::vector<double>(n), std::vector<double>(n, kNoStop)};
  for (std::size_t i = 0; i < n; ++i) {
    const double p = static_cast<double>(i) * table.step_m() + to_front_m;
    out.lanes[i] = lane_speed_at(path, p);
    if (config.others_minor_link_approach == 1) {
      // Before a link that must yield, no faster than lets it stop at the link, until within
      // the link's visibility distance (SUMO's minor-link approach).
      for (const road::RoadPath::MinorLink& link : path.minor_links) {
        if (p <= link.at_m - link.visibility_m) {
          out.stop[i] = std::min(out.stop[i], std::sqrt(2.0 * brake * (link.at_m - p)));
        }
      }
    }
  }
  if (config.others_cap_as_sumo == 0) {
    // The old profile: the stop envelope a part of the lanes' limits, so the factor scales it.
    for (std::size_t i = 0; i < n; ++i) {
      out.lanes[i] = std::min(out.lanes[i], out.stop[i]);
      out.stop[i] = kNoStop;
    }
  }
  ramp_down_to_limits_ahead(out.lanes, brake, table.step_m());
  ramp_down_to_limits_ahead(out.stop, brake, table.step_m());
  return out;
}

}  // namespace

IntersectionModel::IntersectionModel(const road::PathSet& paths, int ego_path, ModelConfig config)
    : paths_(paths), ego_path_(ego_path), config_(std::move(config)) {
  validate(config_);
  const int m = num_paths();
  if (m == 0) {
    throw core::Error("IntersectionModel: the path set has no paths");
  }
  if (ego_path < 0 || ego_path >= m) {
    throw core::Error("IntersectionModel: ego path index " + std::to_string(ego_path) +
                      " is not in 0.." + std::to_string(m - 1));
  }
  if (paths_.overlap_coefficient.size() != paths_.paths.size()) {
    throw core::Error("IntersectionModel: the path set has " +
                      std::to_string(paths_.overlap_coefficient.size()) +
                      " overlap coefficients for " + std::to_string(m) + " paths");
  }
  cap_substeps_ = std::max(1, static_cast<int>(std::lround(config_.dt_s / kSumoStep_s)));
  speed_cap_ = config_.others_speed_cap == 1 && config_.others_desired_speed_mps == 0.0 &&
               config_.others_v_des_per_lane == 1;
  idm_ = IdmParameters{config_.others_a_max_mps2, config_.others_a_min_mps2, config_.tau_s,
                       config_.delta, config_.d_min_m};
  idm_inv_two_sqrt_ab_ =
      1.0 / (2.0 * std::sqrt(config_.others_a_max_mps2 * std::abs(config_.others_a_min_mps2)));

  tables_.reserve(static_cast<std::size_t>(m));
  others_v_des_.reserve(static_cast<std::size_t>(m));
  grid_x0_m_ = std::numeric_limits<double>::infinity();
  grid_y0_m_ = std::numeric_limits<double>::infinity();
  for (const auto& path : paths_.paths) {
    tables_.emplace_back(path.centreline, kTableStep_m);
    for (const auto& pose : tables_.back().samples()) {
      grid_x0_m_ = std::min(grid_x0_m_, pose.x_m);
      grid_y0_m_ = std::min(grid_y0_m_, pose.y_m);
    }
    const OthersSpeedParts v_des = others_speed_profile(path, tables_.back(), config_);
    others_v_des_.push_back({static_cast<std::uint32_t>(others_v_des_samples_.size()),
                             static_cast<std::uint32_t>(v_des.lanes.size() - 1),
                             1.0 / tables_.back().step_m()});
    for (std::size_t i = 0; i < v_des.lanes.size(); ++i) {
      others_v_des_samples_.push_back({v_des.lanes[i], v_des.stop[i]});
    }
  }
  grid_x0_m_ -= kGridMargin_m;
  grid_y0_m_ -= kGridMargin_m;

  const auto& ego = paths_.paths[static_cast<std::size_t>(ego_path_)];
  const double v_lim =
      config_.speed_limit_mps > 0.0 ? config_.speed_limit_mps : ego.speed_limit_mps;
  if (!(v_lim > 0.0) || !std::isfinite(v_lim)) {
    throw core::Error("IntersectionModel: the ego path " + ego.id + " has speed limit " +
                      std::to_string(ego.speed_limit_mps) +
                      " m/s; set model.speed_limit_mps or give the path a limit > 0");
  }
  ego_v_lim_mps_ = v_lim;
  const PathTable& ego_table = tables_[static_cast<std::size_t>(ego_path_)];
  ego_v_des_ = desired_speed_profile(ego.centreline, config_.a_lat_max_mps2, v_lim,
                                     config_.curvature_window_m, config_.v_des_accel_mps2,
                                     ego_table.samples().size(), ego_table.step_m());
  ego_goal_m_ = ego_table.length_m() - 0.5 * config_.ego_length_m;
  if (config_.goal_at_area_exit == 1) {
    ego_goal_m_ = std::min(ego_goal_m_, ego.area_exit_m + 0.5 * config_.ego_length_m);
  }
  ego_half_diagonal_m_ = 0.5 * std::hypot(config_.ego_length_m, config_.ego_width_m);
  strongest_brake_action_ =
      static_cast<int>(std::min_element(config_.actions_mps2.begin(), config_.actions_mps2.end()) -
                       config_.actions_mps2.begin());
  strongest_accel_mps2_ =
      *std::max_element(config_.actions_mps2.begin(), config_.actions_mps2.end());
  commit_zones_ =
      crossing_zones(paths_, ego_path_, config_.ego_length_m, config_.commit_stop_margin_m);
  merge_zones_ = yielding_merge_zones(paths_, ego_path_, config_.commit_stop_margin_m);

  // How far before a zone starting at from_m on `path` a priority vehicle occupies it.
  const auto priority_margin = [&](int path, double from_m) {
    double margin = config_.priority_margin_m;
    if (config_.priority_occupies_junction == 1) {
      margin = std::max(margin, from_m - road::junction_entry_m(
                                             paths_.paths[static_cast<std::size_t>(path)], from_m));
    }
    return margin;
  };
  // From where the ego on `path` counts as on a merge starting at from_m (Relation).
  const auto lead_from = [&](int path, double from_m) {
    if (config_.others_follow_ego_on_junction == 0) {
      return from_m;
    }
    return std::min(from_m,
                    road::junction_entry_m(paths_.paths[static_cast<std::size_t>(path)], from_m));
  };
  // The stop line before a zone starting at from_m on `path`: its junction's entry.
  const auto stop_line = [&](int path, double from_m) {
    return road::junction_entry_m(paths_.paths[static_cast<std::size_t>(path)], from_m);
  };
  // Where a vehicle on `path` waits for one it yields to in a zone starting at from_m.
  const auto wait_point = [&](int path, double from_m) {
    return config_.others_wait_at_stop_line == 1
               ? road::link_stop_m(paths_.paths[static_cast<std::size_t>(path)], from_m)
               : from_m;
  };
  // Conflicts as per-(own, other) relation lists.
  std::vector<std::vector<Relation>> buckets(static_cast<std::size_t>(m * m));
  for (const auto& c : paths_.conflicts) {
    if (c.a < 0 || c.a >= m || c.b < 0 || c.b >= m || c.a == c.b) {
      throw core::Error("IntersectionModel: conflict between paths " + std::to_string(c.a) +
                        " and " + std::to_string(c.b) + " does not name two paths of the set");
    }
    const double b_margin =
        c.priority == road::Priority::kB ? priority_margin(c.b, c.b_from_m) : 0.0;
    const double a_margin =
        c.priority == road::Priority::kA ? priority_margin(c.a, c.a_from_m) : 0.0;
    const bool a_first = c.priority == road::Priority::kA;
    const bool b_first = c.priority == road::Priority::kB;
    buckets[static_cast<std::size_t>(c.a * m + c.b)].push_back(
        {c.kind, c.a_from_m, c.a_to_m, c.b_from_m, c.b_to_m, b_margin, lead_from(c.b, c.b_from_m),
         a_first, b_first, stop_line(c.a, c.a_from_m), wait_point(c.a, c.a_from_m)});
    buckets[static_cast<std::size_t>(c.b * m + c.a)].push_back(
        {c.kind, c.b_from_m, c.b_to_m, c.a_from_m, c.a_to_m, a_margin, lead_from(c.a, c.a_from_m),
         b_first, a_first, stop_line(c.b, c.b_from_m), wait_point(c.b, c.b_from_m)});
  }
  relation_spans_.resize(buckets.size());
  for (std::size_t i = 0; i < buckets.size(); ++i) {
    relation_spans_[i].begin = static_cast<std::uint32_t>(relations_.size());
    relations_.insert(relations_.end(), buckets[i].begin(), buckets[i].end());
    relation_spans_[i].end = static_cast<std::uint32_t>(relations_.size());
  }

  share_partners_.resize(static_cast<std::size_t>(m));
  for (const auto& c : paths_.conflicts) {
    if (c.kind == road::ConflictKind::kShare) {
      share_partners_[static_cast<std::size_t>(c.a)].push_back(
          {c.b, c.a_from_m, c.a_to_m, c.b_from_m});
      share_partners_[static_cast<std::size_t>(c.b)].push_back(
          {c.a, c.b_from_m, c.b_to_m, c.a_from_m});
    }
  }

  inv_position_bin_ = 1.0 / config_.key_position_bin_m;
  inv_speed_bin_ = 1.0 / config_.key_speed_bin_mps;
  noise_ = MeasurementNoise::of(config_);
}

double IntersectionModel::action_accel_mps2(pomdp::Action a) const {
  CROSSPLAN_ASSERT(a >= 0 && a < num_actions(), "IntersectionModel: action out of range");
  return config_.actions_mps2[static_cast<std::size_t>(a)];
}

const IntersectionModel::Relation* IntersectionModel::relations_begin(int own, int other) const {
  return relations_.data() +
         relation_spans_[static_cast<std::size_t>(own * num_paths() + other)].begin;
}

const IntersectionModel::Relation* IntersectionModel::relations_end(int own, int other) const {
  return relations_.data() +
         relation_spans_[static_cast<std::size_t>(own * num_paths() + other)].end;
}

IntersectionModel::Lead IntersectionModel::find_lead(const Body* bodies, int count, int self,
                                                     bool following_only, bool sees_ego) const {
  const Body& me = bodies[self];
  const double front_m = me.p_m + me.half_length_m;
  Lead best;
  const auto consider = [&](double gap_m, double v_mps, int who, bool yielding = false,
                            bool stop_point = false) {
    if (gap_m < best.gap_m) {
      best.gap_m = gap_m;
      best.v_mps = v_mps;
      best.vehicle = who;
      best.yielding = yielding;
      best.stop_point = yielding || stop_point;
    }
  };
  const bool ignore_ego_in_crossings = config_.priority_ignores_ego == 1;
  // Others only: the ego's leader (following_only) beside it stays at its projected gap.
  const bool wait_beside = !following_only && config_.others_wait_beside_merge_lead == 1;
  const bool yield_to_approaching = !following_only && config_.others_yield_to_approaching == 1;
  // A priority vehicle approaching the zone of r, not yet within its margin, that `me` waits for.
  // The gap to where `me` waits for a vehicle it yields to in the zone of r: its wait point
  // (Relation::own_wait_m) while its front is not past it, else the zone start.
  const auto yield_gap = [&](const Relation& r) {
    return (front_m <= r.own_wait_m ? r.own_wait_m : r.own_from_m) - front_m;
  };
  const auto approaching_first = [&](const Body& o, const Relation& r) {
    return yield_to_approaching && r.other_priority && front_m < r.own_from_m &&
           o.p_m + o.half_length_m < r.other_from_m - r.other_margin_m &&
           waits_for_approaching(me, o, r);
  };
  for (int j = 0; j < count; ++j) {
    const Body& o = bodies[j];
    if (j == self || o.path < 0) {
      continue;
    }
    const int who = j == count - 1 ? kEgo : j;
    if (o.path == me.path) {
      if (o.p_m > me.p_m) {
        consider(o.p_m - me.p_m - me.half_length_m - o.half_length_m, o.v_mps, who);
      }
      continue;
    }
    const Relation* end = relations_end(me.path, o.path);
    for (const Relation* r = relations_begin(me.path, o.path); r != end; ++r) {
      switch (r->kind) {
        case road::ConflictKind::kShare: {
          if (o.p_m >= r->other_from_m && o.p_m <= r->other_to_m) {
            const double projected = r->own_from_m + (o.p_m - r->other_from_m);
            if (projected > me.p_m) {
              consider(projected - me.p_m - me.half_length_m - o.half_length_m, o.v_mps, who);
            }
          }
          break;
        }
        case road::ConflictKind::kMerge: {
          if (who == kEgo && !sees_ego && r->own_priority) {
            break;  // a priority driver that ignores the yielding ego
          }
          bool ahead = false;
          const double on_from_m =
              who == kEgo && r->own_priority ? r->ego_lead_from_m : r->other_from_m;
          if (o.p_m + o.half_length_m >= on_from_m && o.p_m - o.half_length_m <= r->other_to_m) {
            const double projected = r->own_to_m - (r->other_to_m - o.p_m);
            if (projected > me.p_m) {
              ahead = true;
              const double rear_m = projected - o.half_length_m;
              if (wait_beside && rear_m < front_m && front_m < r->own_from_m) {
                // beside it, not behind it: the lanes are apart before the merge start; it
                // stops at its stop line, or at the merge start once past that line
                consider((front_m <= r->own_stop_m ? r->own_stop_m : r->own_from_m) - front_m, 0.0,
                         who, false, true);
              } else {
                consider(rear_m - front_m, o.v_mps, who);
              }
            }
          }
          // A priority vehicle at (or within the margin before) the merge, not ahead of i: i
          // waits at the zone start.
          if (!following_only && r->other_margin_m > 0.0 && !ahead && front_m < r->own_from_m &&
              o.p_m + o.half_length_m >= r->other_from_m - r->other_margin_m &&
              o.p_m - o.half_length_m <= r->other_to_m) {
            consider(yield_gap(*r), 0.0, who, true);
          } else if (approaching_first(o, *r)) {
            consider(yield_gap(*r), 0.0, who, true);
          }
          break;
        }
        case road::ConflictKind::kCross: {
          if (following_only || (who == kEgo && r->own_priority && ignore_ego_in_crossings) ||
              (who == kEgo && !sees_ego && r->own_priority)) {
            break;  // right of way: it does not yield to the ego (nor see it when unaware)
          }
          if (front_m < r->own_from_m &&
              o.p_m + o.half_length_m >= r->other_from_m - r->other_margin_m &&
              o.p_m - o.half_length_m <= r->other_to_m) {
            consider(yield_gap(*r), 0.0, who, true);
          } else if (approaching_first(o, *r)) {
            consider(yield_gap(*r), 0.0, who, true);
          }
          break;
        }
      }
    }
  }
  return best;
}

bool IntersectionModel::waits_for_approaching(const Body& me, const Body& o,
                                              const Relation& r) const {
  const double to_zone_m = r.own_from_m - (me.p_m + me.half_length_m);
  if (me.v_mps * me.v_mps > 2.0 * std::abs(config_.others_a_min_mps2) * to_zone_m) {
    return false;  // it cannot stop before the zone comfortably any more: it goes
  }
  const double a = config_.others_a_max_mps2;
  const double arrival_s =
      time_to_cover_s(r.other_from_m - (o.p_m + o.half_length_m), o.v_mps, a,
                      std::max(o.v_mps, others_v_des(o.path, o.p_m, o.speed_factor)));
  // Cleared: its rear past the crossing, or past the merge start (then it leads on the lane).
  const double clear_to_m = r.kind == road::ConflictKind::kCross ? r.own_to_m : r.own_from_m;
  const double clear_s =
      time_to_cover_s(clear_to_m - (me.p_m - me.half_length_m), me.v_mps, a,
                      std::max(me.v_mps, others_v_des(me.path, me.p_m, me.speed_factor)));
  return arrival_s < clear_s + config_.others_yield_gap_s;
}

namespace {

// Bodies of a state for the lead search: others[0..n) then the ego; inactive ones get path -1.
template <class Body>
int fill_bodies(const State& s, int ego_path, double ego_length_m, Body* bodies) {
  const int n = s.num_others;
  for (int i = 0; i < n; ++i) {
    const OtherVehicle& v = s.others[static_cast<std::size_t>(i)];
    bodies[i] = Body{v.p_m, v.v_mps, 0.5 * static_cast<double>(v.length_m), v.active ? v.path : -1,
                     static_cast<double>(v.speed_factor)};
  }
  bodies[n] = Body{s.ego_p_m, s.ego_v_mps, 0.5 * ego_length_m, ego_path, 1.0};
  return n + 1;
}

}  // namespace

IntersectionModel::Lead IntersectionModel::find_lead(const State& s, int other) const {
  CROSSPLAN_ASSERT(other >= 0 && other < s.num_others, "find_lead: no such vehicle");
  Body bodies[kMaxOthers + 1];
  const int count = fill_bodies(s, ego_path_, config_.ego_length_m, bodies);
  return find_lead(bodies, count, other, false,
                   !s.others[static_cast<std::size_t>(other)].unaware_of_ego);
}

IntersectionModel::Lead IntersectionModel::ego_leader(const State& s) const {
  Body bodies[kMaxOthers + 1];
  const int count = fill_bodies(s, ego_path_, config_.ego_length_m, bodies);
  return find_lead(bodies, count, count - 1, true);
}

bool IntersectionModel::can_stop_behind(double gap_m, double leader_v_mps, double ego_v_mps,
                                        double accel_mps2) const {
  const double ego_brake = -config_.actions_mps2[static_cast<std::size_t>(strongest_brake_action_)];
  return can_stop_behind(gap_m, leader_v_mps, ego_v_mps, accel_mps2, ego_brake);
}

bool IntersectionModel::can_stop_behind(double gap_m, double leader_v_mps, double ego_v_mps,
                                        double accel_mps2, double ego_brake) const {
  double ego_p = 0.0;
  double ego_v = ego_v_mps;
  integrate(ego_p, ego_v, accel_mps2);
  const double leader_brake = std::abs(config_.others_a_min_mps2);
  double leader_p = 0.0;
  double leader_v = leader_v_mps;
  integrate(leader_p, leader_v, -leader_brake);
  if (!(ego_brake > 0.0)) {
    return false;  // an action set without braking cannot stop behind anything
  }
  const double gap_after = gap_m + leader_p - ego_p;
  return gap_after - ego_v * ego_v / (2.0 * ego_brake) +
             leader_v * leader_v / (2.0 * leader_brake) >=
         config_.leader_min_gap_m;
}

bool IntersectionModel::leader_allows(const State& s, pomdp::Action a, const Lead& lead) const {
  return config_.leader_safety == 0 || a == strongest_brake_action_ || lead.vehicle == kNone ||
         can_stop_behind(lead.gap_m, lead.v_mps, s.ego_v_mps, action_accel_mps2(a));
}

bool IntersectionModel::is_legal(const State& s, pomdp::Action a) const {
  const bool commitment = (config_.commit_to_crossings == 1 && !commit_zones_.empty()) ||
                          (config_.commit_to_merges == 1 && !merge_zones_.empty());
  if ((config_.leader_safety == 0 || s.num_others == 0) && !commitment) {
    return true;
  }
  const Lead lead = s.num_others == 0 ? Lead{} : ego_leader(s);
  if (!leader_allows(s, a, lead)) {
    return false;
  }
  if (commitment_allows(s, a, lead)) {
    return true;
  }
  // Leader safety first: without an action that satisfies both, the leader-safe ones are legal.
  for (pomdp::Action b = 0; b < num_actions(); ++b) {
    if (leader_allows(s, b, lead) && commitment_allows(s, b, lead)) {
      return false;
    }
  }
  return true;
}

double IntersectionModel::other_mean_accel_mps2(const State& s, int other) const {
  const Lead lead = find_lead(s, other);
  const OtherVehicle& v = s.others[static_cast<std::size_t>(other)];
  const double factor = static_cast<double>(v.speed_factor);
  const double a = following_accel(v.v_mps, others_v_des(v.path, v.p_m, factor), lead, v);
  return others_accel(v.path, v.p_m, v.v_mps, factor, a);
}

double IntersectionModel::following_accel(double v_mps, double v_des_mps, const Lead& lead,
                                          const OtherVehicle& v) const {
  const IdmParameters idm = idm_of(v);
  if (config_.others_follow_krauss == 0 || lead.gap_m == kNoLead) {
    return config_.others_a_max_mps2 *
           idm_rho(v_mps, v_des_mps, lead.gap_m, lead.v_mps, idm, idm_inv_two_sqrt_ab_);
  }
  const double free_road = config_.others_a_max_mps2 *
                           idm_rho(v_mps, v_des_mps, kNoLead, 0.0, idm, idm_inv_two_sqrt_ab_);
  // A lead vehicle is followed at SUMO's minGap after the driver's headway; a point it waits at
  // is a stop point d_min_m before the zone (SUMO's stopSpeed: no headway).
  const bool stop_point = lead.stop_point;
  const double gap_m = lead.gap_m - (stop_point ? config_.d_min_m : config_.others_min_gap_m);
  const double follow =
      krauss_accel_mps2(gap_m, v_mps, lead.v_mps, std::abs(config_.others_a_min_mps2),
                        stop_point ? 0.0 : idm.tau_s, config_.dt_s);
  return std::min(free_road, follow);
}

double IntersectionModel::others_accel(int path, double p_m, double v_mps, double speed_factor,
                                       double accel_mps2) const {
  const double floor = -config_.others_emergency_decel_mps2;
  const double idm = std::max(accel_mps2, floor);
  if (!speed_cap_) {
    return idm;
  }
  // SUMO's drivers never exceed the speed from which they can still reach the limit of a
  // slower lane ahead at its start with their decel, nor a minor link's stop envelope before its
  // visibility point (others_v_des): the acceleration that puts v at the cap's speed one step
  // on.
  const double dt = config_.dt_s;
  if (config_.others_cap_as_sumo == 0) {
    // The cap where the vehicle will be one step on (one fixed-point pass).
    const double v_cap = others_v_des(path, p_m + v_mps * dt, speed_factor);
    const double v_next =
        others_v_des(path, p_m + 0.5 * (v_mps + std::min(v_mps, v_cap)) * dt, speed_factor);
    return std::min(idm, std::max((v_next - v_mps) / dt, floor));
  }
  // Followed over SUMO's steps within the step, each at most the desired speed one SUMO step on
  // and at most a_max faster than the last, so that a limit the vehicle passes within the step
  // still holds up to where it ends: a car braking for its minor link keeps braking to the
  // visibility point and only then speeds up (town-116: a cap read only one whole step on, past
  // that point, let every path but the U-turn's predict no braking there).
  const double h = dt / static_cast<double>(cap_substeps_);
  const double a_max = config_.others_a_max_mps2;
  double p = p_m;
  double v = v_mps;
  for (int k = 0; k < cap_substeps_; ++k) {
    const double v1 = std::min(v + a_max * h, others_v_des(path, p + v * h, speed_factor));
    p += 0.5 * (v + v1) * h;
    v = v1;
  }
  return std::min(idm, std::max((v - v_mps) / dt, floor));
}

void IntersectionModel::integrate(double& p_m, double& v_mps, double accel_mps2) const {
  const double dt = config_.dt_s;
  const double v1 = v_mps + accel_mps2 * dt;
  if (v1 >= 0.0) {
    p_m += v_mps * dt + 0.5 * accel_mps2 * dt * dt;
    v_mps = v1;
  } else {
    // Stops within the step (accel < 0 here): travels v² / (2 |a|), then stands.
    p_m += v_mps * v_mps / (-2.0 * accel_mps2);
    v_mps = 0.0;
  }
}

State IntersectionModel::propagate(const State& s, double ego_accel_mps2, core::Rng& rng) const {
  return propagate(s, ego_accel_mps2, rng, true);
}

State IntersectionModel::propagate_unaware_of_ego(const State& s, double ego_accel_mps2,
                                                  core::Rng& rng) const {
  return propagate(s, ego_accel_mps2, rng, false);
}

State IntersectionModel::propagate(const State& s, double ego_accel_mps2, core::Rng& rng,
                                   bool ego_seen) const {
  const FastNormal& gauss = FastNormal::instance();
  Body bodies[kMaxOthers + 1];
  const int count = fill_bodies(s, ego_path_, config_.ego_length_m, bodies);
  if (!ego_seen) {
    bodies[count - 1].path = -1;  // skipped by find_lead like an inactive vehicle
  }
  double accel[kMaxOthers];
  double courtesy = 0.0;
  const int n = s.num_others;
  for (int i = 0; i < n; ++i) {
    if (bodies[i].path < 0) {
      accel[i] = 0.0;
      continue;
    }
    const Lead lead =
        find_lead(bodies, count, i, false, !s.others[static_cast<std::size_t>(i)].unaware_of_ego);
    const double a = following_accel(
        bodies[i].v_mps, others_v_des(bodies[i].path, bodies[i].p_m, bodies[i].speed_factor), lead,
        s.others[static_cast<std::size_t>(i)]);
    accel[i] =
        others_accel(bodies[i].path, bodies[i].p_m, bodies[i].v_mps, bodies[i].speed_factor, a);
    if (lead.vehicle == kEgo && !lead.yielding) {
      // The deceleration it can apply: a standing car's IDM may ask for -9 m/s² behind an ego
      // passing close ahead, but it only stays where it is (an entry car waiting at a merge).
      // Measured as SUMO measures a braking (foe_emergency_brakes): over one SUMO step of
      // kBrakeInterval_s, so a car at 3 m/s braking at -9 m/s² counts fully.
      const double decel =
          std::min(-accel[i], bodies[i].v_mps / std::min(config_.dt_s, kBrakeInterval_s));
      const float own = s.others[static_cast<std::size_t>(i)].decel_mps2;
      const double comfort = std::max(
          0.0, (own > 0.0f ? static_cast<double>(own) : -config_.others_a_min_mps2) -  // |a_min|
                   config_.courtesy_margin_mps2);
      const double excess = decel - comfort;
      if (excess > 0.0) {
        courtesy += excess * excess;
      }
    }
    if (config_.sigma_omega_mps2 > 0.0) {
      accel[i] += config_.sigma_omega_mps2 * gauss(rng);
    }
  }
  State next = s;
  next.courtesy_excess2 = courtesy;
  integrate(next.ego_p_m, next.ego_v_mps, ego_accel_mps2);
  const bool process_noise = config_.q_position_m2 > 0.0 || config_.q_speed_m2ps2 > 0.0;
  for (int i = 0; i < n; ++i) {
    OtherVehicle& v = next.others[static_cast<std::size_t>(i)];
    if (!v.active) {
      continue;
    }
    integrate(v.p_m, v.v_mps, accel[i]);
    if (process_noise) {
      v.p_m += std::sqrt(config_.q_position_m2) * gauss(rng);
      v.v_mps = std::max(0.0, v.v_mps + std::sqrt(config_.q_speed_m2ps2) * gauss(rng));
    }
    if (v.p_m > tables_[static_cast<std::size_t>(v.path)].length_m()) {
      v.active = false;
    }
  }
  return next;
}

bool IntersectionModel::boxes_overlap(const PathPose& a, double a_len, double a_wid,
                                      const PathPose& b, double b_len, double b_wid) const {
  const geometry::OrientedBox box_a{{a.x_m, a.y_m}, std::atan2(a.hy, a.hx), a_len, a_wid};
  const geometry::OrientedBox box_b{{b.x_m, b.y_m}, std::atan2(b.hy, b.hx), b_len, b_wid};
  return geometry::overlaps(box_a, box_b);
}

// Crash check at the state a fraction of the way from s to next (arc lengths interpolated
// linearly; fraction 1 is next itself).
bool IntersectionModel::crashed_at(const State& s, double fraction, const State& next) const {
  const auto lerp = [fraction](double a, double b) { return a + fraction * (b - a); };
  const PathPose ego = body_pose(ego_path_, lerp(s.ego_p_m, next.ego_p_m), config_.ego_length_m);
  for (int i = 0; i < next.num_others; ++i) {
    const OtherVehicle& v0 = s.others[static_cast<std::size_t>(i)];
    const OtherVehicle& v1 = next.others[static_cast<std::size_t>(i)];
    if (!v1.active && !(fraction < 1.0 && v0.active)) {
      continue;
    }
    const double len = static_cast<double>(v1.length_m);
    const PathPose other = body_pose(v1.path, lerp(v0.p_m, v1.p_m), len);
    const double wid = static_cast<double>(v1.width_m);
    const double reach = ego_half_diagonal_m_ + 0.5 * std::sqrt(len * len + wid * wid);
    const double dx = ego.x_m - other.x_m;
    const double dy = ego.y_m - other.y_m;
    if (dx * dx + dy * dy > reach * reach) {
      continue;
    }
    if (boxes_overlap(ego, config_.ego_length_m, config_.ego_width_m, other, len, wid)) {
      return true;
    }
  }
  return false;
}

bool IntersectionModel::crashed(const State& s) const {
  return crashed_at(s, 1.0, s);
}

double IntersectionModel::v_des(double ego_p_m) const {
  const PathTable& t = tables_[static_cast<std::size_t>(ego_path_)];
  if (ego_p_m < 0.0 && config_.v_des_accel_mps2 > 0.0) {
    // Upstream of the path (a handover farther out than its run-in): the road there is not in
    // the path set, so no curvature limit, only the ramp down to the path's start at
    // v_des_accel (its v_des, a curve's, held all the way there made the ego crawl 100 m at
    // 2.5 m/s before Bologna's junction 48).
    const double v0 = ego_v_des_.front();
    return std::min(ego_v_lim_mps_, std::sqrt(v0 * v0 - 2.0 * config_.v_des_accel_mps2 * ego_p_m));
  }
  const double s = std::clamp(ego_p_m, 0.0, t.length_m()) / t.step_m();
  auto i = static_cast<std::size_t>(s);
  if (i + 1 >= ego_v_des_.size()) {
    i = ego_v_des_.size() - 2;
  }
  const double f = std::min(1.0, s - static_cast<double>(i));
  return ego_v_des_[i] + f * (ego_v_des_[i + 1] - ego_v_des_[i]);
}

double IntersectionModel::reward(const State& next, double accel_mps2) const {
  return velocity_reward(next) + acceleration_reward(accel_mps2) -
         config_.r_courtesy * next.courtesy_excess2 + (next.crashed ? -config_.r_crash : 0.0);
}

double IntersectionModel::velocity_reward(const State& s) const {
  return model::velocity_reward(v_des(s.ego_p_m), s.ego_v_mps, config_.r_vel);
}

double IntersectionModel::acceleration_reward(double accel_mps2) const {
  return model::acceleration_reward(accel_mps2, config_.r_acc);
}

double IntersectionModel::crash_reward(const State& s) const {
  return crashed(s) ? -config_.r_crash : 0.0;
}

geometry::OrientedBox IntersectionModel::ego_box(const State& s) const {
  const PathPose pose = body_pose(ego_path_, s.ego_p_m, config_.ego_length_m);
  return {{pose.x_m, pose.y_m},
          std::atan2(pose.hy, pose.hx),
          config_.ego_length_m,
          config_.ego_width_m};
}

geometry::OrientedBox IntersectionModel::other_box(const OtherVehicle& v) const {
  const PathPose pose = body_pose(v.path, v.p_m, static_cast<double>(v.length_m));
  return {{pose.x_m, pose.y_m},
          std::atan2(pose.hy, pose.hx),
          static_cast<double>(v.length_m),
          static_cast<double>(v.width_m)};
}

pomdp::StepResult<State, Observation> IntersectionModel::step(const State& s, pomdp::Action a,
                                                              core::Rng& rng) const {
  const double accel = action_accel_mps2(a);
  pomdp::StepResult<State, Observation> result;
  result.next_state = propagate(s, accel, rng);
  State& next = result.next_state;
  const int checks = config_.crash_checks_per_step;
  for (int k = 1; k <= checks && !next.crashed; ++k) {
    next.crashed = crashed_at(s, static_cast<double>(k) / checks, next);
  }
  result.reward = reward(next, accel);
  result.terminal = next.crashed || at_goal(next);
  result.observation = observe(next, rng);
  return result;
}

double IntersectionModel::heuristic_value(const State& s, core::Rng& rng) const {
  const double accel = config_.lookahead_accel_mps2;
  const int checks = config_.crash_checks_per_step;
  double total = 0.0;
  State current = s;
  for (int step = 0; step < config_.lookahead_steps; ++step) {
    State next = propagate(current, accel, rng);
    for (int k = 1; k <= checks && !next.crashed; ++k) {
      next.crashed = crashed_at(current, static_cast<double>(k) / checks, next);
    }
    total += reward(next, accel);
    if (next.crashed || at_goal(next)) {
      break;
    }
    current = next;
  }
  return total;
}

State IntersectionModel::sample_initial_state(core::Rng& /*rng*/) const {
  return initial_state_;
}

Kinematics IntersectionModel::kinematics(const OtherVehicle& v) const {
  const PathPose pose = body_pose(v.path, v.p_m, static_cast<double>(v.length_m));
  Kinematics k;
  k.position_m = {pose.x_m, pose.y_m};
  k.heading = {pose.hx, pose.hy};
  k.velocity_mps = v.v_mps * k.heading;
  return k;
}

namespace {

VehicleObservation to_observation(const Kinematics& k) {
  return {static_cast<float>(k.position_m.x()),
          static_cast<float>(k.position_m.y()),
          static_cast<float>(k.velocity_mps.x()),
          static_cast<float>(k.velocity_mps.y()),
          static_cast<float>(k.heading.x()),
          static_cast<float>(k.heading.y()),
          true};
}

}  // namespace

VehicleObservation IntersectionModel::expected_observation(const OtherVehicle& v) const {
  return v.active ? to_observation(kinematics(v)) : VehicleObservation{};
}

Observation IntersectionModel::observe(const State& s, core::Rng& rng) const {
  const FastNormal& gauss = FastNormal::instance();
  Observation o;
  o.num_others = s.num_others;
  for (int i = 0; i < s.num_others; ++i) {
    const OtherVehicle& v = s.others[static_cast<std::size_t>(i)];
    if (v.active) {
      o.others[static_cast<std::size_t>(i)] =
          to_observation(measure(kinematics(v), noise_, [&] { return gauss(rng); }));
    }
  }
  return o;
}

ObservationKey IntersectionModel::observation_key(const Observation& o) const {
  ObservationKey key;
  key.num_others = o.num_others;
  for (int i = 0; i < o.num_others; ++i) {
    const VehicleObservation& z = o.others[static_cast<std::size_t>(i)];
    if (!z.present) {
      continue;
    }
    const auto cell = [](double value, std::uint32_t max) {
      const double c = std::floor(value);
      return c <= 0.0 ? 0u : (c >= max ? max : static_cast<std::uint32_t>(c));
    };
    const std::uint32_t cx = cell((z.x_m - grid_x0_m_) * inv_position_bin_, kCellMax);
    const std::uint32_t cy = cell((z.y_m - grid_y0_m_) * inv_position_bin_, kCellMax);
    const double speed = std::sqrt(static_cast<double>(z.vx_mps) * z.vx_mps +
                                   static_cast<double>(z.vy_mps) * z.vy_mps);
    const std::uint32_t cs = cell(speed * inv_speed_bin_, kSpeedMax);
    key.cells[static_cast<std::size_t>(i)] =
        kPresentBit | (cs << kSpeedShift) | (cy << kCellYShift) | cx;
  }
  return key;
}

double IntersectionModel::key_distance(const ObservationKey& a, const ObservationKey& b) const {
  if (a.num_others != b.num_others) {
    return std::numeric_limits<double>::infinity();
  }
  std::uint32_t largest = 0;
  for (std::size_t i = 0; i < static_cast<std::size_t>(a.num_others); ++i) {
    const std::uint32_t ca = a.cells[i];
    const std::uint32_t cb = b.cells[i];
    if (ca == cb) {
      continue;
    }
    if ((ca & kPresentBit) == 0 || (cb & kPresentBit) == 0) {
      return std::numeric_limits<double>::infinity();
    }
    const auto apart = [&](int shift, std::uint32_t mask) {
      const std::uint32_t x = (ca >> shift) & mask;
      const std::uint32_t y = (cb >> shift) & mask;
      return x > y ? x - y : y - x;
    };
    largest = std::max(
        {largest, apart(0, kCellMax), apart(kCellYShift, kCellMax), apart(kSpeedShift, kSpeedMax)});
  }
  return static_cast<double>(largest);
}

double IntersectionModel::mahalanobis2(const VehicleMeasurement& z, const OtherVehicle& v) const {
  return model::mahalanobis2({z.position_m, z.velocity_mps, z.heading}, kinematics(v), config_);
}

int IntersectionModel::indistinguishable_paths(int path, double p_m, int* paths, double* p_on_m,
                                               int capacity) const {
  if (capacity < 1) {
    return 0;
  }
  int count = 0;
  paths[count] = path;
  p_on_m[count] = p_m;
  ++count;
  for (const SharePartner& s : share_partners_[static_cast<std::size_t>(path)]) {
    if (count >= capacity) {
      break;
    }
    if (p_m >= s.own_from_m && p_m <= s.own_to_m) {
      paths[count] = s.path;
      p_on_m[count] = s.other_from_m + (p_m - s.own_from_m);
      ++count;
    }
  }
  return count;
}

}  // namespace crossplan::model
