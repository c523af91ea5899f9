#include "telecosim/master/statistics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace telecosim::master {
namespace {

TEST(Summary, MeanAndStudentTHalfWidthByHand) {
  const std::vector<double> x{1, 2, 3, 4, 5};
  const Summary s = summarise(x);
  EXPECT_DOUBLE_EQ(s.mean, 3.0);
  EXPECT_NEAR(s.standard_deviation, std::sqrt(2.5), 1e-12);
  // t_{0.975, 4} = 2.7764451 (tables); 2.7764451 * sqrt(2.5) / sqrt(5).
  EXPECT_NEAR(s.half_width, 2.7764451 * std::sqrt(2.5) / std::sqrt(5.0), 1e-6);
  EXPECT_EQ(summarise(std::vector<double>{7}).half_width, 0.0);
  EXPECT_THROW((void)summarise(std::vector<double>{}), std::invalid_argument);
  EXPECT_THROW((void)summarise(std::vector<double>{1, NAN}), std::invalid_argument);
}

/// Two-sided exact p by enumerating every sign pattern (the definition).
double brute_force_p(const std::vector<double>& d) {
  const std::size_t n = d.size();
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return std::abs(d[a]) < std::abs(d[b]); });
  std::vector<double> rank(n);
  for (std::size_t i = 0; i < n; ++i) rank[order[i]] = static_cast<double>(i + 1);
  double w = 0;
  for (std::size_t i = 0; i < n; ++i) w += d[i] > 0 ? rank[i] : 0;
  const double mean = static_cast<double>(n * (n + 1)) / 4;
  int extreme = 0;
  for (unsigned mask = 0; mask < (1u << n); ++mask) {
    double wm = 0;
    for (std::size_t i = 0; i < n; ++i) wm += (mask >> i & 1u) ? rank[i] : 0;
    if (std::abs(wm - mean) >= std::abs(w - mean) - 1e-9) ++extreme;
  }
  return static_cast<double>(extreme) / static_cast<double>(1u << n);
}

TEST(SignedRank, ExactPEqualsTheEnumerationOfEverySignPattern) {
  const std::vector<double> a{1.83, 0.50, 1.62, 2.48, 1.68, 1.88, 1.55, 3.06, 1.30, 2.01, 0.72};
  const std::vector<double> b{0.878, 0.647, 0.598, 2.05, 1.06, 1.29, 1.06, 3.14, 1.29, 1.70, 0.96};
  std::vector<double> d;
  for (std::size_t i = 0; i < a.size(); ++i) d.push_back(a[i] - b[i]);
  const SignedRankTest t = wilcoxon_signed_rank(a, b);
  EXPECT_TRUE(t.exact);
  EXPECT_EQ(t.n, 11u);
  EXPECT_NEAR(t.p_value, brute_force_p(d), 1e-12);
  // Every difference positive, n = 10: p = 2 / 2^10.
  std::vector<double> up(10), zero(10, 0.0);
  for (std::size_t i = 0; i < 10; ++i) up[i] = 1.0 + static_cast<double>(i);
  EXPECT_NEAR(wilcoxon_signed_rank(up, zero).p_value, 2.0 / 1024, 1e-15);
  EXPECT_EQ(wilcoxon_signed_rank(up, up).p_value, 1.0);
}

TEST(SignedRank, TiesUseTheNormalApproximationWithTieCorrection) {
  // d = 1, 1, 2, 2, -3, 4, 5, 6: ranks 1.5 1.5 3.5 3.5 5 6 7 8, W+ = 31,
  // E = 18, Var = 8*9*17/24 - (6 + 6)/48 = 50.75, z = (13 - 0.5)/sqrt(50.75).
  const std::vector<double> a{1, 1, 2, 2, -3, 4, 5, 6}, b(8, 0.0);
  const SignedRankTest t = wilcoxon_signed_rank(a, b);
  EXPECT_FALSE(t.exact);
  EXPECT_DOUBLE_EQ(t.w_plus, 31.0);
  const double z = 12.5 / std::sqrt(50.75);
  EXPECT_NEAR(t.p_value, std::erfc(z / std::sqrt(2.0)), 1e-12);
  EXPECT_THROW((void)wilcoxon_signed_rank(a, std::vector<double>{1}), std::invalid_argument);
}

}  // namespace
}  // namespace telecosim::master
