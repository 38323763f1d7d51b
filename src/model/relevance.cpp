// IntersectionModel::relevance (intersection_model.hpp): how soon another vehicle matters to the
// ego, read off the conflict relations between its path and the ego's.
#include <algorithm>
#include <cmath>
#include <limits>

#include "crossplan/model/intersection_model.hpp"

namespace crossplan::model {

IntersectionModel::Relevance IntersectionModel::relevance(int path, double p_m,
                                                          double half_length_m, double v_mps,
                                                          double ego_p_m, double ego_v_mps) const {
  constexpr double kMinSpeed_mps = 1.0;
  const double inf = std::numeric_limits<double>::infinity();
  const double ego_half = 0.5 * config_.ego_length_m;
  const double ego_front = ego_p_m + ego_half;
  const double ego_rear = ego_p_m - ego_half;
  const double front = p_m + half_length_m;
  const double rear = p_m - half_length_m;
  // Time to cover d from v accelerating at a_max (no speed cap): stable for standing vehicles,
  // which a plain d / v would rank as if they never came.
  const double a = config_.others_a_max_mps2;
  const auto time_to = [&](double d) {
    return d <= 0.0 ? 0.0 : (std::sqrt(v_mps * v_mps + 2.0 * a * d) - v_mps) / a;
  };
  Relevance out;
  out.time_s = inf;
  // Ahead of the ego on its lanes, at ego arc length `projected` (the vehicle's centre).
  const auto ahead_at = [&](double projected) {
    if (projected > ego_p_m) {
      const double gap = projected - half_length_m - ego_front;
      out.gap_m = std::min(out.gap_m, gap);
      out.time_s = std::min(out.time_s, std::max(0.0, gap) / std::max(ego_v_mps, kMinSpeed_mps));
    }
  };
  if (path == ego_path_) {
    ahead_at(p_m);
    return out;
  }
  const Relation* end = relations_end(path, ego_path_);
  for (const Relation* r = relations_begin(path, ego_path_); r != end; ++r) {
    switch (r->kind) {
      case road::ConflictKind::kShare:
        if (p_m >= r->own_from_m && p_m <= r->own_to_m) {
          ahead_at(r->other_from_m + (p_m - r->own_from_m));
        }
        break;
      case road::ConflictKind::kMerge:
        if (rear > r->own_to_m) {
          // Past the zone: it has left the lanes it shares there with the ego's path (on a
          // ring a path can share lanes with the ego's twice; the other zone's lanes may be
          // ahead of the ego, but the vehicle is no longer on them).
        } else if (front >= r->own_from_m) {
          const double projected = r->other_to_m - (r->own_to_m - p_m);
          if (std::abs(projected - ego_p_m) < half_length_m + ego_half) {
            out.time_s = 0.0;  // alongside the ego in the merge: it matters now
          }
          ahead_at(projected);
        } else if (ego_rear <= r->other_from_m) {
          out.time_s = std::min(out.time_s, time_to(r->own_from_m - front));
        }
        break;
      case road::ConflictKind::kCross:
        if (rear <= r->own_to_m && ego_rear <= r->other_to_m) {
          out.time_s = std::min(out.time_s, time_to(r->own_from_m - front));
        }
        break;
    }
  }
  return out;
}

}  // namespace crossplan::model
