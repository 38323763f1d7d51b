#pragma once
// SUMO vehicle classes (vClass) as bit sets: which classes a lane allows (road::Lane), which may
// drive a whole path (road::RoadPath). Defined in road/net.cpp.

#include <cstdint>
#include <string>
#include <string_view>

namespace crossplan::road {

// A set of SUMO vehicle classes (vClass), one bit per class of SUMO 1.15's list (kVClassNames).
using VClasses = std::uint32_t;
// SUMO's vClass names in bit order (bit i = kVClassNames[i]).
inline constexpr const char* kVClassNames[] = {
    "private",       "emergency", "authority", "army",     "vip",      "pedestrian", "passenger",
    "hov",           "taxi",      "bus",       "coach",    "delivery", "truck",      "trailer",
    "motorcycle",    "moped",     "bicycle",   "evehicle", "tram",     "rail_urban", "rail",
    "rail_electric", "rail_fast", "ship",      "custom1",  "custom2"};
inline constexpr int kVClassCount = sizeof(kVClassNames) / sizeof(kVClassNames[0]);
inline constexpr VClasses kAllVClasses = (VClasses{1} << kVClassCount) - 1;
// The bit of one vClass name; 0 for a name not in kVClassNames (a newer SUMO's class).
constexpr VClasses vclass_bit(std::string_view name) {
  for (int i = 0; i < kVClassCount; ++i) {
    if (name == kVClassNames[i]) {
      return VClasses{1} << i;
    }
  }
  return 0;
}
inline constexpr VClasses kPassenger = vclass_bit("passenger");
// The classes whose vehicles the model's road users stand for (motor vehicles on the road): all
// but pedestrians, bicycles, rail vehicles (tram, rail*) and ships. A lane allowing none of these
// has no path (a sidewalk, a bike lane, a tram track); a bus-only lane has its own.
VClasses road_vehicle_classes();
// The road vehicle classes of a set by name, in kVClassNames order ("taxi bus"); "all" when it
// holds every one of road_vehicle_classes(), "" when none.
std::string vclass_names(VClasses classes);

}  // namespace crossplan::road
