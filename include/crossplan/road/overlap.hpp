#pragma once
// The overlap coefficient q(μ) of paper § Observation Model, used in the intention distribution
// P(i, μ) = q(μ) f1 f2 / Σ_j q(j) f1 f2.
//
// Definition (crossplan's choice; the paper gives no formula): q(μ) = 1 / n(μ), n(μ) = the number
// of paths in the set that start on the same entry lane as μ (μ itself included).
//
// Why: paths that share their start are indistinguishable where a vehicle on that lane is
// observed (same φ, ψ, so the same f1 f2); the prior should split how the traffic on that lane
// splits, and without turning counts the neutral assumption is an equal split. Normalizing per
// entry lane makes every entry lane weigh the same in total (a lane with three continuations does
// not outweigh a neighbouring lane with one when a measurement is ambiguous between the two
// lanes), and it keeps Σ over the paths of one lane = 1.

#include <vector>

#include "crossplan/road/path_set.hpp"

namespace crossplan::road {

// One q per path of `paths` (same order), from their first lanes.
std::vector<double> overlap_coefficients(const std::vector<RoadPath>& paths);

}  // namespace crossplan::road
