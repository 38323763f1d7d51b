// The remote World: a SUMO binary (sumo or sumo-gui) driven over TraCI through libtraci (DESIGN.md
// § Modules; SUMO notes §1a, §1c, §1e). libtraci.h defines LIBTRACI and includes the libsumo
// headers, which then declare namespace libtraci.
#include <libsumo/libtraci.h>

#include "api_world.hpp"

namespace crossplan::sumo {
namespace {

struct LibtraciApi {
  using Simulation = libtraci::Simulation;
  using Vehicle = libtraci::Vehicle;
  using Junction = libtraci::Junction;
  using Polygon = libtraci::Polygon;
  using POI = libtraci::POI;
  using GUI = libtraci::GUI;
  static constexpr bool kRemote = true;
  static constexpr const char* kName = "libtraci";
};

}  // namespace

std::unique_ptr<World> make_libtraci_world() {
  return std::make_unique<detail::ApiWorld<LibtraciApi>>();
}

}  // namespace crossplan::sumo
