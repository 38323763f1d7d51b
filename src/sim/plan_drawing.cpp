#include "plan_drawing.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "crossplan/core/rng.hpp"

namespace crossplan::sim {
namespace {

constexpr int kLayer = 100;          // above the roads and vehicles of sumo-gui's default scheme
constexpr double kPlanWidthM = 1.0;  // polyline widths
constexpr double kPathWidthM = 0.8;
constexpr double kPlanPointM = 2.2;     // disc diameter at each predicted ego position
constexpr double kPointSpacingM = 1.0;  // polyline resolution along a path
constexpr double kViewMarginM = 40.0;   // the view shows the area and this much around it

// Points of `path` from arc length `from` to `to`, about every kPointSpacingM (at least 2).
std::vector<core::Vec2> path_points(const geometry::Path& path, double from, double to) {
  const int n = std::max(1, static_cast<int>(std::ceil((to - from) / kPointSpacingM)));
  std::vector<core::Vec2> points;
  points.reserve(static_cast<std::size_t>(n) + 1);
  for (int i = 0; i <= n; ++i) {
    points.push_back(path.position(from + (to - from) * i / n));
  }
  return points;
}

}  // namespace

sumo::Rgba intention_colour(double probability) {
  const double p = std::clamp(probability, 0.0, 1.0);
  return {255, 0, static_cast<unsigned char>(std::lround(255.0 * (1.0 - p))), 255};
}

std::vector<double> predicted_ego_positions_m(const model::IntersectionModel& model, double ego_p_m,
                                              double ego_v_mps,
                                              const std::vector<double>& accelerations_mps2) {
  model::State s;  // the ego alone: propagate draws no noise then
  s.ego_p_m = ego_p_m;
  s.ego_v_mps = ego_v_mps;
  core::Rng unused(0);
  std::vector<double> positions;
  for (const double a : accelerations_mps2) {
    s = model.propagate(s, a, unused);
    positions.push_back(s.ego_p_m);
  }
  return positions;
}

PlanDrawing::PlanDrawing(sumo::World& world, const Area& area, std::filesystem::path screenshot_dir)
    : world_(world), area_(area), screenshot_dir_(std::move(screenshot_dir)) {
  if (!world_.can_draw()) {
    return;
  }
  const double r = area_.radius_m + kViewMarginM;
  world_.show_area(area_.centre_m - core::Vec2(r, r), area_.centre_m + core::Vec2(r, r));
  if (!screenshot_dir_.empty()) {
    std::filesystem::create_directories(screenshot_dir_);
  }
}

PlanDrawing::~PlanDrawing() {
  try {
    for (const auto& id : drawn_) {
      world_.erase_drawing(id);
    }
  } catch (...) {  // NOLINT(bugprone-empty-catch): SUMO may be gone; nothing is left to erase
  }
}

void PlanDrawing::update(const model::IntersectionModel& model, const Controller& controller,
                         double ego_p_m, double ego_v_mps,
                         const std::vector<sumo::VehicleSnapshot>& others) {
  if (!world_.can_draw()) {
    return;
  }
  const std::vector<std::string> before = std::move(drawn_);
  drawn_.clear();
  draw_plan(model, controller, ego_p_m, ego_v_mps);
  draw_intentions(controller.belief(), others);
  for (const auto& id : before) {
    if (std::find(drawn_.begin(), drawn_.end(), id) == drawn_.end()) {
      world_.erase_drawing(id);  // a vehicle no longer tracked, a shorter plan
    }
  }
  ++updates_;
  if (!screenshot_dir_.empty()) {
    char name[32];
    std::snprintf(name, sizeof name, "plan_%04d.png", updates_);
    world_.screenshot(screenshot_dir_ / name);
  }
}

void PlanDrawing::draw_plan(const model::IntersectionModel& model, const Controller& controller,
                            double ego_p_m, double ego_v_mps) {
  const std::vector<double> p =
      predicted_ego_positions_m(model, ego_p_m, ego_v_mps, controller.planned_accelerations_mps2());
  if (p.empty()) {
    return;
  }
  const geometry::Path& path =
      area_.paths.paths.at(static_cast<std::size_t>(model.ego_path())).centreline;
  if (p.back() > ego_p_m + 0.1) {
    drawn_.push_back("crossplan.plan");
    world_.draw_polyline(drawn_.back(), path_points(path, ego_p_m, p.back()), kPlanColour,
                         kPlanWidthM, kLayer);
  }
  for (std::size_t k = 0; k < p.size(); ++k) {
    drawn_.push_back("crossplan.plan." + std::to_string(k + 1));
    world_.draw_point(drawn_.back(), path.position(p[k]), kPlanColour, kPlanPointM, kLayer + 1);
  }
}

void PlanDrawing::draw_intentions(const model::Belief& belief,
                                  const std::vector<sumo::VehicleSnapshot>& others) {
  for (const auto& id : belief.tracked_ids()) {
    const auto vehicle = std::find_if(others.begin(), others.end(),
                                      [&](const sumo::VehicleSnapshot& v) { return v.id == id; });
    if (vehicle == others.end()) {
      continue;
    }
    const std::vector<double> probability = belief.intention_probabilities(id);
    const auto best = std::max_element(probability.begin(), probability.end());
    if (best == probability.end()) {
      continue;
    }
    const geometry::Path& path =
        area_.paths.paths.at(static_cast<std::size_t>(best - probability.begin())).centreline;
    const double from = path.project(vehicle->centre_m).p_m;
    if (path.length() - from < kPointSpacingM) {
      continue;  // at its end: nothing ahead to draw
    }
    drawn_.push_back("crossplan.intention." + id);
    world_.draw_polyline(drawn_.back(), path_points(path, from, path.length()),
                         intention_colour(*best), kPathWidthM, kLayer);
  }
}

}  // namespace crossplan::sim
