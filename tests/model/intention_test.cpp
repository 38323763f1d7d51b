#include "crossplan/model/intention.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "crossplan/model/intersection_model.hpp"
#include "model/support/synthetic_paths.hpp"

namespace crossplan::model {
namespace {

TEST(Intention, FeaturesHandValues) {
  EXPECT_DOUBLE_EQ(distance_feature(0.0), std::numbers::e);
  EXPECT_NEAR(distance_feature(2.0), std::exp(-0.05 * 16.0 + 1.0), 1e-15);
  EXPECT_NEAR(distance_feature(-1.0), std::exp(0.95), 1e-15);
  EXPECT_DOUBLE_EQ(heading_feature(1.0), 1.0);
  EXPECT_NEAR(heading_feature(0.0), std::exp(-3.0), 1e-15);
  EXPECT_NEAR(heading_feature(-1.0), std::exp(-6.0), 1e-15);
}

TEST(Intention, DistributionHandValues) {
  const std::vector<double> d = {0.0, 1.0, 2.0};
  const std::vector<double> a = {1.0, 0.5, 1.0};
  const std::vector<double> q = {0.5, 0.25, 1.0};
  const auto p = intention_distribution(d, a, q);
  const double w0 = 0.5 * std::exp(1.0) * 1.0;
  const double w1 = 0.25 * std::exp(-0.05 + 1.0) * std::exp(-1.5);
  const double w2 = 1.0 * std::exp(-0.8 + 1.0) * 1.0;
  const double sum = w0 + w1 + w2;
  ASSERT_EQ(p.size(), 3u);
  EXPECT_NEAR(p[0], w0 / sum, 1e-14);
  EXPECT_NEAR(p[1], w1 / sum, 1e-14);
  EXPECT_NEAR(p[2], w2 / sum, 1e-14);
}

TEST(Intention, ExactWhereEveryFeatureUnderflows) {
  // exp(-0.05 * 20^4) underflows to 0; the log-space ratio is still exact.
  const std::vector<double> d = {20.0, 20.5};
  const std::vector<double> a = {1.0, 1.0};
  const std::vector<double> q = {1.0, 1.0};
  const auto p = intention_distribution(d, a, q);
  const double log_ratio = -0.05 * (std::pow(20.5, 4) - std::pow(20.0, 4));
  EXPECT_NEAR(p[1] / p[0], std::exp(log_ratio), 1e-300);
  EXPECT_NEAR(p[0] + p[1], 1.0, 1e-15);
  const auto zero = intention_distribution(d, a, std::vector<double>{0.0, 0.0});
  EXPECT_EQ(zero, (std::vector<double>{0.0, 0.0}));
}

TEST(Intention, SharedPartSplitsByQ) {
  auto paths = testing::fork_paths();
  paths.overlap_coefficient = {0.3, 0.7, 1.0};
  const IntersectionModel model(paths, 2, ModelConfig{});
  VehicleMeasurement z;
  z.position_m = {0.2, -50.0};
  z.heading = {0.0, 1.0};
  z.velocity_mps = {0.0, 8.0};
  const auto p = model.intention_distribution(z);
  ASSERT_EQ(p.size(), 3u);
  EXPECT_NEAR(p[0], 0.3, 1e-9);
  EXPECT_NEAR(p[1], 0.7, 1e-9);
  EXPECT_LT(p[2], 1e-12);
  // Off every path: nothing.
  z.position_m = {50.0, -50.0};
  EXPECT_EQ(model.intention_distribution(z), (std::vector<double>{0.0, 0.0, 0.0}));
}

}  // namespace
}  // namespace crossplan::model
