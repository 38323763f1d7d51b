#pragma once
// What a run writes while and after it runs (formats: run_output.hpp; private to src/sim).

#include <optional>
#include <vector>

#include "crossplan/model/belief.hpp"
#include "crossplan/road/path_set.hpp"
#include "crossplan/sim/controller.hpp"
#include "crossplan/sim/run_output.hpp"
#include "crossplan/sumo/world.hpp"

namespace crossplan::sim {

// The rows of one planning step: the ego (with the decision and reward, if any) and the other
// vehicles given (those in the World's view), with the belief's intentions of the tracked ones;
// flushed.
void write_step_rows(TrajectoryWriter& trajectory, const road::PathSet& paths,
                     const model::Belief& belief, double time_s, const sumo::VehicleSnapshot& ego,
                     const std::vector<sumo::VehicleSnapshot>& others,
                     const std::optional<Decision>& decision, std::optional<double> reward);

// Every vehicle but the ego.
std::vector<sumo::VehicleSnapshot> others_of(const std::vector<sumo::VehicleSnapshot>& all,
                                             const std::string& ego);

}  // namespace crossplan::sim
