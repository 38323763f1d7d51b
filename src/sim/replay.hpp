#pragma once
// Replayed traffic (issue 9 § Traffic modes, the paper's protocol; private to src/sim):
//   1. record_traffic: in the unmodified scenario (SUMO's own driver drives the ego), from the
//      handover on, every SUMO step records the other vehicles in the World's view (the area and
//      its tracking range): centre, heading, speed; and which of them arrived (left the net).
//   2. ReplayWorld: the rerun with the ego planned. Before each step it makes every vehicle the
//      recording has after that step end the step exactly there, so the others ignore the ego:
//      a vehicle on its recorded pose and lane drives the step at its recorded speed (speed mode
//      32: SUMO's ballistic move along its route is then the recorded move); one off it, or one
//      the recording moves to another lane of its edge or onto the next normal edge, or into a
//      junction's internal lane that its lane's links do not lead to, is put there
//      (World::place: moveToXY keepRoute 2, the recorded lane as hint). moveToXY on every vehicle
//      every step aborts SUMO 1.15 in Bologna (an assertion in MSVehicle::getBackPositionOnLane
//      when a vehicle placed on a junction's internal lane is a leader). A recorded vehicle that
//      arrived is removed, one that left the view is given back to SUMO's driver, and so is one
//      about to run into the ego from behind, closer than it was behind the recorded ego
//      (sim/replay_release.hpp: it cannot react to the ego while replayed; SUMO's driver does,
//      from then on). Only vehicles in
//      the net are placed: in the step where the recording first has a vehicle, SUMO inserts it
//      itself, as it did then. Before the handover it only steps: both runs are the same SUMO run
//      (same seed, same calls) up to there.
// A recording is a CSV file (write_recording/read_recording), cached under a key of everything
// it depends on (recording_key).

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

#include "crossplan/core/vec2.hpp"
#include "crossplan/road/net.hpp"
#include "crossplan/sim/area.hpp"
#include "crossplan/sumo/world.hpp"

namespace crossplan::sim {

struct RecordedVehicle {
  std::string id;
  core::Vec2 centre_m = core::Vec2::Zero();  // world frame, box centre
  double heading_rad = 0.0;                  // math: CCW from +x
  double speed_mps = 0.0;
  std::string lane_id;  // SUMO's lane (may be internal)
};

// The others after one SUMO step.
struct RecordedStep {
  double time_s = 0.0;
  std::vector<RecordedVehicle> vehicles;  // in view, the ego excluded
  std::vector<std::string> arrived;       // recorded before, left the net in this step
  std::optional<RecordedVehicle> ego;     // SUMO's driver of the ego, if it is in the net
};

struct Recording {
  std::string key;                    // recording_key of its inputs
  double handover_s = 0.0;            // simulation time of the handover (steps follow it)
  std::optional<double> sumo_goal_s;  // when SUMO's driver of the ego reached the goal
  std::vector<RecordedStep> steps;    // one per SUMO step after the handover, in order

  // The step recorded for simulation time t (within half a step), or nullptr.
  const RecordedStep* at(double time_s, double step_length_s) const;
};

// Steps `world` (SUMO drives everyone, the ego too; the world stepped to the handover, its view
// set) until end_time_s or the scenario runs out of vehicles, recording each step.
// ego_at_goal(ego) is the goal test of the ego; the first time it holds gives sumo_goal_s. Throws
// Interrupted on a SIGINT/SIGTERM.
Recording record_traffic(sumo::World& world, const std::string& ego, double end_time_s,
                         const std::function<bool(const sumo::VehicleSnapshot&)>& ego_at_goal);

// A hex digest of `parts` (file contents, settings): the cache key.
std::string recording_key(const std::vector<std::string>& parts);

// Text form: '#' header lines (key, handover_s, sumo_goal_s), then one row per vehicle and step:
// time_s,id,x_m,y_m,heading_rad,speed_mps,lane,event (event "arrived": no pose; "ego": the
// ego's pose). Numbers round-trip
// exactly. write_recording writes atomically; read_recording throws core::Error naming the file
// and line when it is malformed.
void write_recording(const std::filesystem::path& path, const Recording& recording);
Recording read_recording(const std::filesystem::path& path);

// For each lane of the net, the lanes a vehicle on it drives onto without changing lanes: the via
// (internal) lane of each of its connections, or the target lane when a connection has none.
using LaneLinks = std::unordered_map<std::string, std::vector<std::string>>;
LaneLinks lane_links(const road::Net& net);

// The World seen by the rerun: `inner` with the others replayed from `recording` (see above).
// Everything but step() is inner's.
class ReplayWorld final : public sumo::World {
 public:
  // links: lane_links of the scenario's net (referenced: it must outlive the ReplayWorld).
  ReplayWorld(sumo::World& inner, const Recording& recording, std::string ego,
              const LaneLinks& links);

  void step() override;

  // Fidelity: the largest distance (m) between a replayed vehicle's centre after a step and its
  // recorded one (not counting the step of its insertion: SUMO inserts it, possibly reacting to
  // the ego, e.g. slower behind it; the next step puts it on its recorded pose); how many
  // (vehicle, step) pairs were recorded but not in the net (e.g. a flow vehicle whose insertion
  // the ego delayed); how many vehicles were replayed.
  double max_error_m() const { return max_error_m_; }
  int missing() const { return missing_; }
  int replayed_vehicles() const { return static_cast<int>(replayed_.size()); }
  // Replayed vehicles handed to SUMO's driver because they were about to run into the ego from
  // behind (sim/replay_release.hpp).
  int released() const { return static_cast<int>(released_.size()); }
  int placements() const { return placements_; }  // moveToXY calls

  void start(const sumo::WorldOptions& options) override { inner_.start(options); }
  double time_s() const override { return inner_.time_s(); }
  double step_length_s() const override { return inner_.step_length_s(); }
  std::vector<sumo::VehicleSnapshot> vehicles() const override { return inner_.vehicles(); }
  std::optional<sumo::VehicleSnapshot> vehicle(const std::string& id) const override {
    return inner_.vehicle(id);
  }
  void set_view(core::Vec2 centre_m, double radius_m) override {
    inner_.set_view(centre_m, radius_m);
  }
  std::vector<sumo::CollisionReport> collisions() const override { return inner_.collisions(); }
  std::vector<std::string> teleported() const override { return inner_.teleported(); }
  std::vector<std::string> arrived() const override { return inner_.arrived(); }
  std::vector<std::string> departed() const override { return inner_.departed(); }
  std::optional<double> end_time_s() const override { return inner_.end_time_s(); }
  int expected_vehicles() const override { return inner_.expected_vehicles(); }
  std::vector<std::string> waiting_to_depart() const override { return inner_.waiting_to_depart(); }
  std::vector<std::string> route_edges(const std::string& id) const override {
    return inner_.route_edges(id);
  }
  std::optional<double> driving_distance_m(const std::string& id, const std::string& edge,
                                           double pos_m) const override {
    return inner_.driving_distance_m(id, edge, pos_m);
  }
  void take_control(const std::string& id, LaneChanges lanes, SpeedChecks checks) override {
    inner_.take_control(id, lanes, checks);
  }
  void release_control(const std::string& id) override { inner_.release_control(id); }
  void set_speed(const std::string& id, double speed_mps) override {
    inner_.set_speed(id, speed_mps);
  }
  double acceleration_mps2(const std::string& id) const override {
    return inner_.acceleration_mps2(id);
  }
  void place(const std::string& id, core::Vec2 centre_m, double heading_rad, double speed_mps,
             const std::string& lane_id) override {
    inner_.place(id, centre_m, heading_rad, speed_mps, lane_id);
  }
  void remove(const std::string& id) override { inner_.remove(id); }
  bool can_draw() const override { return inner_.can_draw(); }
  void draw_polyline(const std::string& id, const std::vector<core::Vec2>& points_m,
                     sumo::Rgba colour, double width_m, int layer) override {
    inner_.draw_polyline(id, points_m, colour, width_m, layer);
  }
  void draw_point(const std::string& id, core::Vec2 point_m, sumo::Rgba colour, double diameter_m,
                  int layer) override {
    inner_.draw_point(id, point_m, colour, diameter_m, layer);
  }
  void erase_drawing(const std::string& id) override { inner_.erase_drawing(id); }
  void erase_drawings() override { inner_.erase_drawings(); }
  void show_area(core::Vec2 min_m, core::Vec2 max_m) override { inner_.show_area(min_m, max_m); }
  void screenshot(const std::filesystem::path& png) override { inner_.screenshot(png); }
  void close() override { inner_.close(); }

 private:
  // Puts the vehicles of `next` in place; hands back or removes those it no longer has.
  void apply(const RecordedStep& next);
  // Whether SUMO's own move of the vehicle (at the recorded speed) gives the recorded pose `next`:
  // it is on its recorded pose `was` (nullptr: not recorded before, as inserted) and lane, and
  // the recording keeps it on its lane or moves it onto an internal lane one of its lane's links
  // leads to (SUMO follows that link; a recording that also changed lanes within the step, onto
  // the neighbouring lane of a multi-lane internal edge, is not: Bologna, Costa_1_231 seed 2).
  bool on_track(const sumo::VehicleSnapshot& actual, const RecordedVehicle* was,
                const RecordedVehicle& next) const;
  // Whether SUMO's ballistic move at the recorded end speed, (v_was + v_next) / 2 × Δt, covers the
  // recorded move from `was` to `next` (within 4 mm); if not (a stop within the step), the vehicle
  // is placed. True without a recorded pose now.
  bool ballistic_move(const RecordedVehicle* was, const RecordedVehicle& next) const;
  void measure(const RecordedStep& expected);

  sumo::World& inner_;
  const Recording& recording_;
  std::string ego_;
  const LaneLinks& links_;
  std::set<std::string> placed_;    // replayed in the coming step
  std::set<std::string> replayed_;  // ever placed
  std::set<std::string> released_;  // handed to SUMO's driver (sim/replay_release.hpp)
  double max_error_m_ = 0.0;
  int missing_ = 0;
  int placements_ = 0;
};

}  // namespace crossplan::sim
