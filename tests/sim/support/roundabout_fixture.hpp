#pragma once
// Test helpers for planner tests: the bundled roundabout's area and model, and vehicle
// measurements placed exactly on a path.

#include <cstddef>
#include <string>

#include "crossplan/model/intersection_model.hpp"
#include "crossplan/sim/area.hpp"

namespace crossplan::sim::testing {

// A vehicle measured exactly at arc length p (m) of path `index` of `paths`, moving along it at
// v (m/s): a 5 m × 1.8 m car, position and velocity in the net's frame.
model::VehicleMeasurement measured_on_path(const road::PathSet& paths, const std::string& id,
                                           std::size_t index, double p, double v);

// sumo_scenarios/roundabout's area (its scenario.ini, default RunConfig) and the intersection
// model over it with `config` (default: the default ModelConfig; the model holds its own copy of
// the paths).
struct RoundaboutFixture {
  Area area;
  model::IntersectionModel model;

  static RoundaboutFixture make(const model::ModelConfig& config = {});

  // A path other than the ego's.
  std::size_t other_path() const { return area.ego_path == 0 ? 1u : 0u; }
  model::VehicleMeasurement on_path(const std::string& id, std::size_t index, double p,
                                    double v) const {
    return measured_on_path(area.paths, id, index, p, v);
  }
};

}  // namespace crossplan::sim::testing
