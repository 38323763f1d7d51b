#pragma once
// GoogleTest checks of a built path set, shared by the road tests.

#include "crossplan/road/build.hpp"

namespace crossplan::road::testing {

constexpr double kLengthTolerance = 2.5e-3;

// SUMO's lane length attribute is its shape's length (true in netconvert-made nets).
void expect_lengths_are_shape_lengths(const Net& net);

// Every path against the net: connected lanes, lengths (relative error < length_tolerance),
// lane bookkeeping, speed limit, conflict intervals inside the paths.
void expect_well_formed(const Net& net, const PathSet& set, const BuildOptions& options = {},
                        double length_tolerance = kLengthTolerance);

// In a single-lane roundabout every merge is an entry joining the ring: the ring has priority.
void expect_entries_yield_to_ring(const PathSet& set);

}  // namespace crossplan::road::testing
