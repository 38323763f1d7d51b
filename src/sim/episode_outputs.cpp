#include "episode_outputs.hpp"

#include <algorithm>

namespace crossplan::sim {

void write_step_rows(TrajectoryWriter& trajectory, const road::PathSet& paths,
                     const model::Belief& belief, double time_s, const sumo::VehicleSnapshot& e,
                     const std::vector<sumo::VehicleSnapshot>& others,
                     const std::optional<Decision>& decision, std::optional<double> reward) {
  TrajectoryRow ego_row;
  ego_row.time_s = time_s;
  ego_row.id = e.id;
  ego_row.ego = true;
  ego_row.x_m = e.centre_m.x();
  ego_row.y_m = e.centre_m.y();
  ego_row.heading_rad = e.heading_rad;
  ego_row.speed_mps = e.speed_mps;
  ego_row.reward = reward;
  if (decision) {
    ego_row.action_mps2 = decision->accel_mps2;
    ego_row.plan_ms = decision->plan_ms;
    ego_row.tracked = decision->tracked;
    ego_row.shield = model::to_string(decision->shield);
  }
  trajectory.write(ego_row);
  const auto& tracked = belief.tracked_ids();
  for (const auto& v : others) {
    TrajectoryRow row;
    row.time_s = time_s;
    row.id = v.id;
    row.x_m = v.centre_m.x();
    row.y_m = v.centre_m.y();
    row.heading_rad = v.heading_rad;
    row.speed_mps = v.speed_mps;
    if (std::find(tracked.begin(), tracked.end(), v.id) != tracked.end()) {
      const auto probabilities = belief.intention_probabilities(v.id);
      for (size_t k = 0; k < probabilities.size(); ++k) {
        if (probabilities[k] > 0.0) {
          row.intentions.emplace_back(paths.paths[k].id, probabilities[k]);
        }
      }
    }
    trajectory.write(row);
  }
  trajectory.flush();
}

std::vector<sumo::VehicleSnapshot> others_of(const std::vector<sumo::VehicleSnapshot>& all,
                                             const std::string& ego) {
  std::vector<sumo::VehicleSnapshot> out;
  for (const auto& v : all) {
    if (v.id != ego) {
      out.push_back(v);
    }
  }
  return out;
}

}  // namespace crossplan::sim
