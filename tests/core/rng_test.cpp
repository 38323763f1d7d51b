#include "crossplan/core/rng.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace crossplan::core {
namespace {

TEST(Rng, SameSeedSameSequence) {
  Rng a(42);
  Rng b(42);
  for (int i = 0; i < 1000; ++i) {
    ASSERT_EQ(a.next(), b.next());
  }
  Rng c(43);
  EXPECT_NE(Rng(42).next(), c.next());
}

TEST(Rng, UniformMomentsMatchClosedForm) {
  Rng rng(7);
  const int n = 200000;
  double sum = 0.0;
  double sum_sq = 0.0;
  for (int i = 0; i < n; ++i) {
    const double u = rng.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    sum_sq += u * u;
  }
  const double mean = sum / n;
  EXPECT_NEAR(mean, 0.5, 0.005);                             // E[U] = 1/2
  EXPECT_NEAR(sum_sq / n - mean * mean, 1.0 / 12.0, 0.002);  // Var[U] = 1/12
}

TEST(Rng, NormalMomentsMatchClosedForm) {
  Rng rng(11);
  const int n = 200000;
  double sum = 0.0;
  double sum_sq = 0.0;
  int within_one_sigma = 0;
  for (int i = 0; i < n; ++i) {
    const double x = rng.normal(3.0, 2.0);
    sum += x;
    sum_sq += x * x;
    within_one_sigma += std::abs(x - 3.0) < 2.0 ? 1 : 0;
  }
  const double mean = sum / n;
  EXPECT_NEAR(mean, 3.0, 0.02);
  EXPECT_NEAR(std::sqrt(sum_sq / n - mean * mean), 2.0, 0.02);
  EXPECT_NEAR(static_cast<double>(within_one_sigma) / n, 0.6827, 0.005);
}

TEST(Rng, BelowIsUniformOverItsRange) {
  Rng rng(3);
  std::vector<int> counts(7, 0);
  const int n = 70000;
  for (int i = 0; i < n; ++i) {
    const auto k = rng.below(7);
    ASSERT_LT(k, 7u);
    ++counts[k];
  }
  for (int c : counts) {
    EXPECT_NEAR(c, n / 7, 400);  // ~5 sigma of a binomial(70000, 1/7)
  }
}

}  // namespace
}  // namespace crossplan::core
