// IntersectionModel::ego_yield_line_m and priority_arrival_s (intersection_model.hpp): where the
// ego must yield and how soon a vehicle with priority over it arrives there, read off the
// conflict relations between the paths.
#include <algorithm>
#include <limits>

#include "crossplan/model/intersection_model.hpp"

namespace crossplan::model {

double IntersectionModel::ego_yield_line_m() const {
  double line = std::numeric_limits<double>::infinity();
  for (int path = 0; path < num_paths(); ++path) {
    if (path == ego_path_) {
      continue;
    }
    // Seen from the other path: own_priority = it has priority over the ego; other_* = the ego.
    const Relation* end = relations_end(path, ego_path_);
    for (const Relation* r = relations_begin(path, ego_path_); r != end; ++r) {
      if (r->own_priority && r->kind != road::ConflictKind::kShare) {
        line = std::min(line, r->other_from_m);
      }
    }
  }
  return line;
}

double IntersectionModel::priority_arrival_s(int path, double p_m, double half_length_m,
                                             double v_mps) const {
  constexpr double kMinSpeed_mps = 1.0;  // as relevance(): a standing vehicle still counts
  double arrival = std::numeric_limits<double>::infinity();
  if (path == ego_path_) {
    return arrival;
  }
  const double front = p_m + half_length_m;
  const double rear = p_m - half_length_m;
  const Relation* end = relations_end(path, ego_path_);
  for (const Relation* r = relations_begin(path, ego_path_); r != end; ++r) {
    if (!r->own_priority || r->kind == road::ConflictKind::kShare) {
      continue;
    }
    if (front < r->own_from_m) {
      arrival = std::min(arrival, (r->own_from_m - front) / std::max(v_mps, kMinSpeed_mps));
    } else if (r->kind == road::ConflictKind::kCross && rear <= r->own_to_m) {
      arrival = 0.0;
    }
  }
  return arrival;
}

}  // namespace crossplan::model
