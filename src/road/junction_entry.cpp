// road::junction_entry_m and road::link_stop_m (path_set.hpp).
#include <algorithm>
#include <cstddef>
#include <string>

#include "crossplan/road/path_set.hpp"

namespace crossplan::road {

namespace {
bool internal(const std::string& lane) {
  return !lane.empty() && lane.front() == ':';
}

// The index of the lane containing p_m (the last one starting at or before it); 0 without lanes.
std::size_t lane_at(const RoadPath& path, double p_m) {
  const std::size_t n = std::min(path.lanes.size(), path.lane_start_m.size());
  std::size_t k = 0;
  while (k + 1 < n && path.lane_start_m[k + 1] <= p_m) {
    ++k;
  }
  return k;
}
}  // namespace

double link_stop_m(const RoadPath& path, double p_m) {
  if (std::min(path.lanes.size(), path.lane_start_m.size()) == 0) {
    return p_m;
  }
  const std::size_t k = lane_at(path, p_m);
  return internal(path.lanes[k]) ? path.lane_start_m[k] : p_m;
}

double junction_entry_m(const RoadPath& path, double p_m) {
  const std::size_t n = std::min(path.lanes.size(), path.lane_start_m.size());
  std::size_t k = lane_at(path, p_m);
  if (n == 0 || !internal(path.lanes[k])) {
    return p_m;
  }
  while (k > 0 && internal(path.lanes[k - 1])) {
    --k;
  }
  return path.lane_start_m[k];
}

}  // namespace crossplan::road
