#pragma once
// The phases of a run around crossplan's control (issue 9 § Handover; private to src/sim):
//   1. wait_for_departure: SUMO runs the scenario until the ego enters the net.
//   2. drive_to_handover: SUMO's own driver (all its safety checks) drives the ego until its
//      front bumper is within handover_m of the area's entry along its route; crossplan does no
//      per-step work meanwhile (fast-forward).
//   3. (control_phase.hpp) crossplan drives it through the area.
//   4. release: SUMO's driver takes it back (World::release_control).

#include <optional>
#include <string>

#include "crossplan/core/error.hpp"
#include "crossplan/sim/area.hpp"
#include "crossplan/sumo/world.hpp"

namespace crossplan::sim {

// The ego never entered the net: the message says when the scenario ended and whether SUMO held
// the ego in its insertion queue (it could not place it: departPos, departLane, departSpeed or
// a blocked or too short first lane). The episode adds what SUMO's log says about the ego.
class EgoNeverDeparted : public core::Error {
 public:
  EgoNeverDeparted(const std::string& message, bool in_insertion_queue)
      : core::Error(message), in_insertion_queue_(in_insertion_queue) {}
  // SUMO had the ego but could not insert it; else the id may be wrong (or SUMO dropped it).
  bool in_insertion_queue() const { return in_insertion_queue_; }

 private:
  bool in_insertion_queue_;
};

// The hint for an ego that never departed and about which SUMO said nothing.
inline constexpr const char* kEgoIdHint =
    "; is the id right? (vehicles of a <flow id=\"f\"> are f.0, f.1, ...)";

// Steps until the ego is in the net and returns it. Throws EgoNeverDeparted when the scenario
// ends first (its end time, or no vehicle left to depart); `context` names the scenario.
// Both phases throw Interrupted on a SIGINT/SIGTERM (the run has not started: interrupt.hpp).
sumo::VehicleSnapshot wait_for_departure(sumo::World& world, const std::string& ego,
                                         const std::string& context);

enum class Approach {
  kHandover,  // the ego is within handover_m (or already past the entry)
  kGone,      // it left the net (or teleported) on the way
  kTimeout,   // the run's end time came first
};

// SUMO drives the ego until the handover distance. end_time_s: simulation time limit of the run.
Approach drive_to_handover(sumo::World& world, const Area& area, const std::string& ego,
                           double handover_m, double end_time_s);

}  // namespace crossplan::sim
