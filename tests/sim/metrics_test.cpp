#include "crossplan/sim/metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <thread>

namespace crossplan::sim {
namespace {

geometry::OrientedBox box_at(double x, double y, double heading_rad = 0.0) {
  return {core::Vec2(x, y), heading_rad, 4.0, 2.0};
}

TEST(Quantile, MatchesHandComputedOrderStatistics) {
  EXPECT_DOUBLE_EQ(quantile({3.0}, 0.5), 3.0);
  EXPECT_DOUBLE_EQ(quantile({4.0, 1.0, 3.0, 2.0}, 0.5), 2.5);
  // type 7: position q (n - 1) = 0.95 * 19 = 18.05 over 1..20 -> 19.05
  std::vector<double> v;
  for (int i = 20; i >= 1; --i) {
    v.push_back(i);
  }
  EXPECT_NEAR(quantile(v, 0.95), 19.05, 1e-12);
  EXPECT_DOUBLE_EQ(quantile(v, 1.0), 20.0);
  EXPECT_DOUBLE_EQ(quantile(v, 0.0), 1.0);
}

TEST(TimingStats, SummarizesSamples) {
  const TimingStats stats = timing_stats({5.0, 1.0, 3.0});
  EXPECT_DOUBLE_EQ(stats.median_ms, 3.0);
  EXPECT_DOUBLE_EQ(stats.max_ms, 5.0);
  EXPECT_DOUBLE_EQ(stats.total_ms, 9.0);
  const TimingStats empty = timing_stats({});
  EXPECT_EQ(empty.median_ms, 0.0);
  EXPECT_EQ(empty.total_ms, 0.0);
}

TEST(SafetyMetrics, MinGapIsTheBoxDistance) {
  SafetyMetrics metrics;
  EXPECT_TRUE(std::isinf(metrics.min_gap_m()));
  // Ego 4 x 2 at the origin; a parallel box 10 m ahead: gap between bumpers 10 - 4 = 6 m.
  metrics.observe(box_at(0, 0), 5.0, {{"a", box_at(10, 0), 0.0, true}});
  EXPECT_NEAR(metrics.min_gap_m(), 6.0, 1e-9);
  // Side by side 3 m apart (centre to centre): gap 3 - 2 = 1 m.
  metrics.observe(box_at(0, 0), 4.0, {{"b", box_at(0, 3), 0.0, false}});
  EXPECT_NEAR(metrics.min_gap_m(), 1.0, 1e-9);
  metrics.observe(box_at(0, 0), 6.0, {{"c", box_at(1, 0), 0.0, false}});
  EXPECT_DOUBLE_EQ(metrics.min_gap_m(), 0.0);
  EXPECT_DOUBLE_EQ(metrics.min_ego_speed_mps(), 4.0);
}

TEST(SafetyMetrics, HardBrakesCountDistinctNearbyAreaVehicles) {
  SafetyMetrics metrics;
  const auto ego = box_at(0, 0);
  metrics.observe(ego, 5.0,
                  {{"near", box_at(20, 0), -3.5, true},
                   {"far", box_at(40, 0), -6.0, true},       // beyond 30 m
                   {"outside", box_at(10, 0), -6.0, false},  // not in the area
                   {"gentle", box_at(10, 5), -2.9, true}});
  metrics.observe(ego, 5.0, {{"near", box_at(20, 0), -4.0, true}});
  EXPECT_EQ(metrics.foe_hard_brakes(), 1);
  EXPECT_EQ(metrics.hard_brakers().count("near"), 1u);
  EXPECT_DOUBLE_EQ(metrics.max_foe_decel_mps2(), 4.0);
}

TEST(SafetyMetrics, EmergencyBrakesAreBrakingBeyondTheVehiclesOwnDecel) {
  SafetyMetrics metrics;
  const auto ego = box_at(0, 0);
  metrics.observe(ego, 5.0,
                  {{"soft_car", box_at(20, 0), -3.0, true, 2.5},   // beyond its decel 2.5
                   {"at_limit", box_at(10, 0), -4.5, true, 4.5},   // exactly its decel
                   {"truck", box_at(10, 5), -5.0, true, 4.5},      // beyond 4.5
                   {"far", box_at(40, 0), -8.0, true, 4.5},        // beyond 30 m
                   {"outside", box_at(10, 0), -8.0, false, 4.5},   // not in the area
                   {"unknown", box_at(10, 0), -8.0, true, 0.0}});  // no vType decel known
  metrics.observe(ego, 5.0, {{"truck", box_at(10, 5), -6.0, true, 4.5}});
  EXPECT_EQ(metrics.foe_emergency_brakes(), 2);
  // The fixed 3 m/s² threshold: at_limit, truck and unknown (soft_car brakes at exactly 3).
  EXPECT_EQ(metrics.foe_hard_brakes(), 3);
}

TEST(SafetyMetrics, EmergencyBrakeToleranceIsSumosNumericalEps) {
  // MSVehicle::updateState: emergency braking iff -a - decel - NUMERICAL_EPS (0.001) > 0.
  SafetyMetrics metrics;
  const auto ego = box_at(0, 0);
  metrics.observe(ego, 5.0,
                  {{"within_eps", box_at(10, 0), -4.5009, true, 4.5},
                   {"beyond_eps", box_at(10, 2), -4.5011, true, 4.5},
                   {"generated_run", box_at(10, 4), -4.5048, true, 4.5}});  // SUMO counts it too
  EXPECT_EQ(metrics.foe_emergency_brakes(), 2);
  SafetyMetrics only_within;
  only_within.observe(ego, 5.0, {{"within_eps", box_at(10, 0), -4.5009, true, 4.5}});
  EXPECT_EQ(only_within.foe_emergency_brakes(), 0);
}

TEST(PeakRss, IsPositiveAndPlausible) {
  const double mb = peak_rss_mb();
  EXPECT_GT(mb, 1.0);
  EXPECT_LT(mb, 24.0 * 1024.0);
}

// The CPU time of another thread's work is not this thread's: a planning step's CPU figure does
// not grow with what other processes (or threads) do while it waits for a core.
TEST(ThreadCpu, CountsThisThreadsWorkOnly) {
  const double start = thread_cpu_ms();
  double worker_ms = 0.0;
  std::thread worker([&] {
    const double own_start = thread_cpu_ms();
    volatile double sink = 0.0;
    while (thread_cpu_ms() - own_start < 200.0) {
      for (int i = 0; i < 10000; ++i) {
        sink = sink + std::sqrt(static_cast<double>(i));
      }
    }
    worker_ms = thread_cpu_ms() - own_start;
  });
  worker.join();
  const double waited_ms = thread_cpu_ms() - start;
  EXPECT_GE(worker_ms, 200.0);
  EXPECT_LT(waited_ms, 20.0);  // joining costs (almost) no CPU

  const double busy_start = thread_cpu_ms();
  volatile double sink = 0.0;
  for (int i = 0; i < 20000000; ++i) {
    sink = sink + std::sqrt(static_cast<double>(i));
  }
  EXPECT_GT(thread_cpu_ms() - busy_start, 1.0);  // this thread's own work counts
}

}  // namespace
}  // namespace crossplan::sim
