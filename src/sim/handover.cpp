#include "handover.hpp"

#include <algorithm>

#include "crossplan/core/error.hpp"
#include "crossplan/core/text.hpp"
#include "crossplan/sim/interrupt.hpp"
#include "ego_progress.hpp"

namespace crossplan::sim {

sumo::VehicleSnapshot wait_for_departure(sumo::World& world, const std::string& ego,
                                         const std::string& context) {
  const std::optional<double> end_s = world.end_time_s();
  for (;;) {
    if (const int signal = pending_interrupt()) {
      throw Interrupted(signal);
    }
    if (auto vehicle = world.vehicle(ego)) {
      return *vehicle;
    }
    const bool past_end = end_s && world.time_s() >= *end_s - 1e-9;
    if (past_end || world.expected_vehicles() == 0) {
      // SUMO's insertion queue holds vehicles whose departure time has come but which it could
      // not place.
      const std::vector<std::string> waiting = world.waiting_to_depart();
      const bool queued = std::find(waiting.begin(), waiting.end(), ego) != waiting.end();
      throw EgoNeverDeparted(
          context + ": ego '" + ego + "' never departed: the scenario ends at " +
              core::format_double(world.time_s()) + " s (" +
              (past_end ? "its end time" : "no vehicle left to depart") + ")" +
              (queued ? "; its departure time had come but SUMO could not insert it (it is still "
                        "in SUMO's insertion queue): check its departPos, departLane and "
                        "departSpeed against its first lane's length, speed limit and traffic"
                      : ""),
          queued);
    }
    world.step();
  }
}

Approach drive_to_handover(sumo::World& world, const Area& area, const std::string& ego,
                           double handover_m, double end_time_s) {
  for (;;) {
    if (const int signal = pending_interrupt()) {
      throw Interrupted(signal);
    }
    const auto d = distance_to_entry_m(world, area, area.ego_path, ego);
    if (!d || *d <= handover_m) {
      return Approach::kHandover;
    }
    if (world.time_s() >= end_time_s - 1e-9) {
      return Approach::kTimeout;
    }
    world.step();
    const auto teleported = world.teleported();
    if (!world.vehicle(ego) ||
        std::find(teleported.begin(), teleported.end(), ego) != teleported.end()) {
      return Approach::kGone;
    }
  }
}

}  // namespace crossplan::sim
