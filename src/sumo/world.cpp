#include "crossplan/sumo/world.hpp"

namespace crossplan::sumo {

World::~World() = default;

}  // namespace crossplan::sumo
