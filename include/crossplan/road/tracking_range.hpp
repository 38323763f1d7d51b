#pragma once
// How far upstream of an area other vehicles must be seen (issue 8 item 4).
//
// A vehicle approaching at v_f reaches a conflict zone D / v_f after it is D upstream of it. The
// ego, approaching at up to v_e, must start braking (at b) v_e / b before it would stand at the
// zone's edge, and the planner only reacts to what its lookahead T (N Δt) shows: it must track
// the vehicle T + v_e / b before the vehicle arrives, i.e. when the vehicle is
//   R = v_f (T + v_e / b)
// upstream. R is measured from the area's entry, which lies before every conflict zone, so a
// run-in of R (where the lanes are that long) tracks every vehicle at or below v_f in time.

#include <string>
#include <vector>

#include "crossplan/road/net.hpp"

namespace crossplan::road {

// R above (m). approach_speed_mps is used as both v_f and v_e (the area's highest limit); all
// arguments > 0 (finite) else core::Error naming the argument.
double tracking_range_m(double approach_speed_mps, double ego_decel_mps2, double lookahead_s);

// The highest speed limit (m/s) of the passenger lanes that enter the area (normal edges from
// outside to one of `junctions`) or lie inside it. core::Error for an unknown junction or an area
// no passenger lane enters.
double area_speed_limit_mps(const Net& net, const std::vector<std::string>& junctions);

}  // namespace crossplan::road
