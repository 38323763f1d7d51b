#pragma once
// The intention distribution P(i, μ) over the paths a newly observed vehicle may follow (paper
// § Observation Model): f1 from the distance to the path, f2 from the heading agreement, q the
// path set's overlap coefficient.

#include <span>
#include <vector>

namespace crossplan::model {

// f1(D) = exp(-0.05 D⁴ + 1), D = distance (m) to the path's closest point. f1(0) = e.
double distance_feature(double distance_m);
// f2(α) = exp(3 (α - 1)), α = dot(measured unit heading, path unit heading there). f2(1) = 1.
double heading_feature(double alpha);

// P(i, μ) = q(μ) f1(D_μ) f2(α_μ) / Σ_j q(j) f1(D_j) f2(α_j), one entry per path (spans of equal
// size). Evaluated in log space, so it is exact even where every f1 underflows. If every
// q(μ) f1 f2 is zero (all q zero) the result is all zeros.
std::vector<double> intention_distribution(std::span<const double> distance_m,
                                           std::span<const double> alpha,
                                           std::span<const double> overlap_coefficient);

}  // namespace crossplan::model
