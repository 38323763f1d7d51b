// The ziggurat sampler against the normal distribution's closed forms.
#include "crossplan/model/fast_normal.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace crossplan::model {
namespace {

double normal_cdf(double x) {
  return 0.5 * std::erfc(-x / std::sqrt(2.0));
}

TEST(FastNormal, MomentsTailsAndKolmogorovSmirnov) {
  const FastNormal& normal = FastNormal::instance();
  core::Rng rng(42);
  const int n = 400000;
  std::vector<double> x(n);
  double sum = 0.0;
  double sum2 = 0.0;
  double sum4 = 0.0;
  int beyond_r = 0;
  int beyond_2 = 0;
  for (int i = 0; i < n; ++i) {
    x[static_cast<std::size_t>(i)] = normal(rng);
    const double v = x[static_cast<std::size_t>(i)];
    sum += v;
    sum2 += v * v;
    sum4 += v * v * v * v;
    beyond_r += std::abs(v) > 3.442619855899 ? 1 : 0;
    beyond_2 += std::abs(v) > 2.0 ? 1 : 0;
  }
  EXPECT_NEAR(sum / n, 0.0, 5.0 / std::sqrt(n));
  EXPECT_NEAR(sum2 / n, 1.0, 5.0 * std::sqrt(2.0 / n));
  EXPECT_NEAR(sum4 / n, 3.0, 5.0 * std::sqrt(96.0 / n));
  // P(|X| > 2) = 0.0455, P(|X| > r) = 5.76e-4: the tail and the layers both work.
  const double p2 = 2.0 * (1.0 - normal_cdf(2.0));
  EXPECT_NEAR(static_cast<double>(beyond_2) / n, p2, 5.0 * std::sqrt(p2 / n));
  const double pr = 2.0 * (1.0 - normal_cdf(3.442619855899));
  EXPECT_NEAR(static_cast<double>(beyond_r) / n, pr, 5.0 * std::sqrt(pr / n));
  // Kolmogorov–Smirnov: sup |F_n - Φ| below the 0.1% critical value 1.95 / sqrt(n).
  std::sort(x.begin(), x.end());
  double d = 0.0;
  for (int i = 0; i < n; ++i) {
    const double f = normal_cdf(x[static_cast<std::size_t>(i)]);
    d = std::max({d, std::abs(f - static_cast<double>(i) / n),
                  std::abs(f - static_cast<double>(i + 1) / n)});
  }
  EXPECT_LT(d, 1.95 / std::sqrt(static_cast<double>(n)));
}

}  // namespace
}  // namespace crossplan::model
