// road::junction_entry_m (path_set.hpp).
#include <algorithm>
#include <cstddef>
#include <string>

#include "crossplan/road/path_set.hpp"

namespace crossplan::road {

namespace {
bool internal(const std::string& lane) {
  return !lane.empty() && lane.front() == ':';
}
}  // namespace

double junction_entry_m(const RoadPath& path, double p_m) {
  const std::size_t n = std::min(path.lanes.size(), path.lane_start_m.size());
  std::size_t k = 0;  // the lane containing p_m: the last one starting at or before it
  while (k + 1 < n && path.lane_start_m[k + 1] <= p_m) {
    ++k;
  }
  if (n == 0 || !internal(path.lanes[k])) {
    return p_m;
  }
  while (k > 0 && internal(path.lanes[k - 1])) {
    --k;
  }
  return path.lane_start_m[k];
}

}  // namespace crossplan::road
