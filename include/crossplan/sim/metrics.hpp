#pragma once
// What a closed-loop run measures (issue 5 § Command): safety figures updated every SUMO step,
// planning-time statistics, and the process's peak memory.

#include <set>
#include <string>
#include <vector>

#include "crossplan/geometry/oriented_box.hpp"

namespace crossplan::sim {

// Another vehicle as the safety metrics see it after one SUMO step.
struct FoeSample {
  std::string id;
  geometry::OrientedBox box;
  double acceleration_mps2 = 0.0;  // SUMO's, last step (negative = braking)
  bool in_area = false;            // on a lane of the intersection's path set
  double decel_mps2 = 0.0;         // its vType decel (> 0; 0 = unknown, never an emergency)
};

// Foe hard brake: a vehicle in the area decelerating harder than kHardBrakeMps2 while the ego's
// centre is within kHardBrakeRadiusM of its centre.
inline constexpr double kHardBrakeMps2 = 3.0;
inline constexpr double kHardBrakeRadiusM = 30.0;
// Foe emergency brake, SUMO's definition (MSVehicle::updateState, 1.15): a vehicle brakes
// beyond its wished maximum when -acceleration > decel + NUMERICAL_EPS, NUMERICAL_EPS = 0.001
// (m/s² here; SUMO prints its "performs emergency braking" warning only when the excess reaches
// --emergencydecel.warning-threshold (default 1) of the room up to emergencyDecel).
inline constexpr double kEmergencyMarginMps2 = 0.001;

class SafetyMetrics {
 public:
  SafetyMetrics();

  // One SUMO step: the ego's box and speed, and every other vehicle in the net.
  void observe(const geometry::OrientedBox& ego, double ego_speed_mps,
               const std::vector<FoeSample>& others);

  // Smallest box distance (m) between the ego and any other vehicle; +inf before any vehicle.
  double min_gap_m() const { return min_gap_m_; }
  // Number of distinct vehicles that braked hard near the ego.
  int foe_hard_brakes() const { return static_cast<int>(hard_brakers_.size()); }
  const std::set<std::string>& hard_brakers() const { return hard_brakers_; }
  // Number of distinct vehicles that braked harder than their own vType decel (SUMO's emergency
  // braking) in the area within kHardBrakeRadiusM of the ego.
  int foe_emergency_brakes() const { return static_cast<int>(emergency_brakers_.size()); }
  // Largest deceleration (m/s², >= 0) of an area vehicle within the radius of the ego.
  double max_foe_decel_mps2() const { return max_foe_decel_mps2_; }
  // Lowest ego speed seen; +inf before the first step.
  double min_ego_speed_mps() const { return min_ego_speed_mps_; }

 private:
  double min_gap_m_;
  double max_foe_decel_mps2_ = 0.0;
  double min_ego_speed_mps_;
  std::set<std::string> hard_brakers_;
  std::set<std::string> emergency_brakers_;
};

// Order statistics of planning times (ms). Empty input gives 0 for every figure.
struct TimingStats {
  double median_ms = 0.0;
  double p95_ms = 0.0;
  double max_ms = 0.0;
  double total_ms = 0.0;
};
TimingStats timing_stats(std::vector<double> samples_ms);

// q-quantile (q in [0, 1]) with linear interpolation between order statistics (type 7).
// samples must not be empty.
double quantile(std::vector<double> samples, double q);

// CPU time this thread has used so far (ms, CLOCK_THREAD_CPUTIME_ID). Differences of it time a
// computation without the waits for other processes that wall time has on a shared machine.
double thread_cpu_ms();

// Peak resident set size of this process so far (MiB), from getrusage.
double peak_rss_mb();

}  // namespace crossplan::sim
