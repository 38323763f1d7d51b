#include "crossplan/sim/metrics.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "crossplan/core/error.hpp"

namespace crossplan::sim {

SafetyMetrics::SafetyMetrics()
    : min_gap_m_(std::numeric_limits<double>::infinity()),
      min_ego_speed_mps_(std::numeric_limits<double>::infinity()) {}

void SafetyMetrics::observe(const geometry::OrientedBox& ego, double ego_speed_mps,
                            const std::vector<FoeSample>& others) {
  min_ego_speed_mps_ = std::min(min_ego_speed_mps_, ego_speed_mps);
  for (const auto& other : others) {
    min_gap_m_ = std::min(min_gap_m_, geometry::distance(ego, other.box));
    if (!other.in_area || (other.box.centre - ego.centre).norm() > kHardBrakeRadiusM) {
      continue;
    }
    const double decel = -other.acceleration_mps2;
    max_foe_decel_mps2_ = std::max(max_foe_decel_mps2_, decel);
    if (decel > kHardBrakeMps2) {
      hard_brakers_.insert(other.id);
    }
    // SUMO's own tolerance (kEmergencyMarginMps2): braking at decel + 0.0005 is not emergency.
    if (other.decel_mps2 > 0.0 && decel > other.decel_mps2 + kEmergencyMarginMps2) {
      emergency_brakers_.insert(other.id);
    }
  }
}

double quantile(std::vector<double> samples, double q) {
  CROSSPLAN_ASSERT(!samples.empty(), "quantile of no samples");
  CROSSPLAN_ASSERT(q >= 0.0 && q <= 1.0, "quantile outside [0, 1]");
  std::sort(samples.begin(), samples.end());
  const double position = q * static_cast<double>(samples.size() - 1);
  const auto below = static_cast<size_t>(std::floor(position));
  const size_t above = std::min(below + 1, samples.size() - 1);
  const double fraction = position - static_cast<double>(below);
  return samples[below] + fraction * (samples[above] - samples[below]);
}

TimingStats timing_stats(std::vector<double> samples_ms) {
  TimingStats stats;
  if (samples_ms.empty()) {
    return stats;
  }
  stats.median_ms = quantile(samples_ms, 0.5);
  stats.p95_ms = quantile(samples_ms, 0.95);
  stats.max_ms = *std::max_element(samples_ms.begin(), samples_ms.end());
  stats.total_ms = std::accumulate(samples_ms.begin(), samples_ms.end(), 0.0);
  return stats;
}

double thread_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) * 1e-6;
}

double peak_rss_mb() {
  rusage usage{};
  if (getrusage(RUSAGE_SELF, &usage) != 0) {
    return 0.0;
  }
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // Linux: ru_maxrss in KiB
}

}  // namespace crossplan::sim
