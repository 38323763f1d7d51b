#pragma once
// Where the ego is on its path through the area (private to src/sim; the episode runner's
// phases share it).

#include <optional>
#include <string>

#include "crossplan/sim/area.hpp"
#include "crossplan/sumo/world.hpp"

namespace crossplan::sim {

// How far (m) the ego's front bumper is from the area's entry (the end of its path's entry lane)
// along its route; nullopt once that place is behind it.
std::optional<double> distance_to_entry_m(const sumo::World& world, const Area& area, int path,
                                          const std::string& ego);

class EgoProgress {
 public:
  // path: index into area.paths.paths. (The goal test is the model's: IntersectionModel::at_goal.)
  // from_front: model::ModelConfig::sumo_bodies (the ego half its length behind its front's
  // projection; else its centre's projection).
  EgoProgress(const Area& area, int path, bool from_front);

  // Arc length of the ego's centre along its path. Before the area's entry: the path's entry arc
  // length minus the remaining route distance to the entry (negative upstream of the path's
  // start, where SUMO's driver may have brought it from far away). Inside: the projection onto
  // the centreline, extrapolated along the end tangent past the end; with from_front that of the
  // front, half its length back (the front is on the lane; the centre of a box in a curve is
  // not: model::PathTable::body_pose).
  double progress_m(const sumo::World& world, const sumo::VehicleSnapshot& ego) const;

  // Whether the ego is inside the area (on one of its path's lanes after the entry lane): from
  // then on its path is fixed.
  bool entered(const sumo::VehicleSnapshot& ego) const;

  int path() const { return path_; }

 private:
  const Area& area_;
  int path_;
  bool from_front_;
};

}  // namespace crossplan::sim
