#pragma once
// The planner's view, drawn in sumo-gui through the World's drawing calls (issue 11; private to
// src/sim). A World without a GUI (embedded libsumo, headless sumo) draws nothing and this costs
// nothing. Every planning period:
//   - the ego's plan: its predicted centre along its path at each Δt of the horizon, from the
//     plan's accelerations (Controller::planned_accelerations_mps2) and the model's own dynamics,
//     as a green polyline with a disc at each predicted position (kPlanColour);
//   - per tracked vehicle, its most likely path (Belief::intention_probabilities) from where the
//     vehicle is to the path's end, coloured by that probability (intention_colour).
// The drawings are erased when the object goes (end of the control phase). With a screenshot
// directory, the view is saved there once per period as plan_NNNN.png.

#include <filesystem>
#include <string>
#include <vector>

#include "crossplan/model/intersection_model.hpp"
#include "crossplan/sim/area.hpp"
#include "crossplan/sim/controller.hpp"
#include "crossplan/sumo/world.hpp"

namespace crossplan::sim {

inline constexpr sumo::Rgba kPlanColour{0, 200, 0, 255};

// P = 1: red (255, 0, 0); P = 0: magenta (255, 0, 255); linear in between (only blue changes).
sumo::Rgba intention_colour(double probability);

// The ego's predicted arc lengths along its path after each of `accelerations_mps2` (one per
// Δt), with the model's dynamics (a vehicle braking to a stop stays there).
std::vector<double> predicted_ego_positions_m(const model::IntersectionModel& model, double ego_p_m,
                                              double ego_v_mps,
                                              const std::vector<double>& accelerations_mps2);

class PlanDrawing {
 public:
  // Shows the area in the view (when the world can draw). `world` must outlive this object.
  PlanDrawing(sumo::World& world, const Area& area, std::filesystem::path screenshot_dir);
  ~PlanDrawing();  // erases the drawings; never throws
  PlanDrawing(const PlanDrawing&) = delete;
  PlanDrawing& operator=(const PlanDrawing&) = delete;

  // Redraws the view of the decision just made. `others`: the vehicles now.
  void update(const model::IntersectionModel& model, const Controller& controller, double ego_p_m,
              double ego_v_mps, const std::vector<sumo::VehicleSnapshot>& others);

 private:
  void draw_plan(const model::IntersectionModel& model, const Controller& controller,
                 double ego_p_m, double ego_v_mps);
  void draw_intentions(const model::Belief& belief,
                       const std::vector<sumo::VehicleSnapshot>& others);

  sumo::World& world_;
  const Area& area_;
  std::filesystem::path screenshot_dir_;
  std::vector<std::string> drawn_;  // ids drawn in the last update
  int updates_ = 0;
};

}  // namespace crossplan::sim
