#include "sim/support/roundabout_fixture.hpp"

#include <filesystem>
#include <utility>

#include "crossplan/sim/scenario.hpp"
#include "model/support/measured_on_line.hpp"

namespace crossplan::sim::testing {

model::VehicleMeasurement measured_on_path(const road::PathSet& paths, const std::string& id,
                                           std::size_t index, double p, double v) {
  return model::testing::measured_on_line(paths.paths.at(index).centreline, id, p, v);
}

RoundaboutFixture RoundaboutFixture::make(const model::ModelConfig& config) {
  const auto spec =
      read_scenario(std::filesystem::path(CROSSPLAN_SOURCE_DIR) / "sumo_scenarios" / "roundabout");
  Area area = build_area(spec, ego_route_edges(spec), RunConfig{});
  model::IntersectionModel model(area.paths, area.ego_path, config);
  return {std::move(area), std::move(model)};
}

}  // namespace crossplan::sim::testing
