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

#include "crossplan/sim/area.hpp"
#include "crossplan/sumo/world.hpp"

namespace crossplan::sim {

// Steps until the ego is in the net and returns it. Throws core::Error when the scenario ends
// first (its end time, or no vehicle left to depart), saying when; `context` names the scenario.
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
