// f1, f2 and P(i, μ) of paper § Observation Model.
#include "crossplan/model/intention.hpp"

#include <cmath>
#include <limits>

#include "crossplan/core/error.hpp"

namespace crossplan::model {
namespace {

double log_distance_feature(double d) {
  const double d2 = d * d;
  return -0.05 * d2 * d2 + 1.0;
}

double log_heading_feature(double alpha) {
  return 3.0 * (alpha - 1.0);
}

}  // namespace

double distance_feature(double distance_m) {
  return std::exp(log_distance_feature(distance_m));
}

double heading_feature(double alpha) {
  return std::exp(log_heading_feature(alpha));
}

std::vector<double> intention_distribution(std::span<const double> distance_m,
                                           std::span<const double> alpha,
                                           std::span<const double> overlap_coefficient) {
  CROSSPLAN_ASSERT(distance_m.size() == alpha.size() && alpha.size() == overlap_coefficient.size(),
                   "intention_distribution: spans of different sizes");
  const std::size_t m = distance_m.size();
  std::vector<double> out(m, 0.0);
  double best = -std::numeric_limits<double>::infinity();
  for (std::size_t j = 0; j < m; ++j) {
    out[j] = overlap_coefficient[j] > 0.0
                 ? std::log(overlap_coefficient[j]) + log_distance_feature(distance_m[j]) +
                       log_heading_feature(alpha[j])
                 : -std::numeric_limits<double>::infinity();
    best = std::max(best, out[j]);
  }
  if (!std::isfinite(best)) {
    std::fill(out.begin(), out.end(), 0.0);
    return out;
  }
  double sum = 0.0;
  for (double& w : out) {
    w = std::exp(w - best);
    sum += w;
  }
  for (double& w : out) {
    w /= sum;
  }
  return out;
}

}  // namespace crossplan::model
