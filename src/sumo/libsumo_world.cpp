// The embedded World: libsumo in this process (DESIGN.md § SUMO facts; SUMO notes §1, §3, §4).
#include <libsumo/libsumo.h>

#include "api_world.hpp"

namespace crossplan::sumo {
namespace {

struct LibsumoApi {
  using Simulation = libsumo::Simulation;
  using Vehicle = libsumo::Vehicle;
  using Junction = libsumo::Junction;
  using Polygon = libsumo::Polygon;
  using POI = libsumo::POI;
  using GUI = libsumo::GUI;
  static constexpr bool kRemote = false;
  static constexpr const char* kName = "libsumo";
};

}  // namespace

std::unique_ptr<World> make_libsumo_world() {
  return std::make_unique<detail::ApiWorld<LibsumoApi>>();
}

}  // namespace crossplan::sumo
