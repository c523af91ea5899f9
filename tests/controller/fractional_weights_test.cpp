#include "telecosim/controller/fractional_weights.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>

namespace telecosim::controller {
namespace {

std::vector<double> convolve(const std::vector<double>& a, const std::vector<double>& b) {
  std::vector<double> c(a.size(), 0.0);
  for (std::size_t n = 0; n < a.size(); ++n) {
    for (std::size_t k = 0; k <= n; ++k) c[n] += a[k] * b[n - k];
  }
  return c;
}

TEST(GrunwaldLetnikovWeights, IntegerOrdersAreFiniteDifferences) {
  EXPECT_EQ(grunwald_letnikov_weights(1, 5), (std::vector<double>{1, -1, 0, 0, 0}));
  EXPECT_EQ(grunwald_letnikov_weights(2, 5), (std::vector<double>{1, -2, 1, 0, 0}));
  EXPECT_EQ(grunwald_letnikov_weights(0, 3), (std::vector<double>{1, 0, 0}));
  // Order -1 is the running sum: every weight is 1.
  for (double w : grunwald_letnikov_weights(-1, 100)) EXPECT_EQ(w, 1.0);
}

TEST(GrunwaldLetnikovWeights, OrdersAddUnderConvolution) {
  // (1 - z)^1 (1 - z)^0.47 = (1 - z)^1.47
  const auto c = convolve(grunwald_letnikov_weights(1, 200), grunwald_letnikov_weights(0.47, 200));
  const auto direct = grunwald_letnikov_weights(1.47, 200);
  for (std::size_t k = 0; k < c.size(); ++k) EXPECT_NEAR(c[k], direct[k], 1e-14) << k;
  const auto i =
      convolve(grunwald_letnikov_weights(-0.3, 200), grunwald_letnikov_weights(0.3, 200));
  EXPECT_NEAR(i[0], 1, 1e-15);
  for (std::size_t k = 1; k < i.size(); ++k) EXPECT_NEAR(i[k], 0, 1e-14) << k;
}

TEST(GrunwaldLetnikovWeights, GeneratingFunctionIsOneMinusZToTheQ) {
  const double q = 0.47;
  const auto c = grunwald_letnikov_weights(q, 4000);
  for (double angle : {0.1, 1.0, 2.5}) {
    const std::complex<double> z = std::polar(0.99, angle);  // |z| < 1: tail ~ 0.99^4000
    std::complex<double> sum = 0;
    std::complex<double> zk = 1;
    for (double w : c) {
      sum += w * zk;
      zk *= z;
    }
    EXPECT_LT(std::abs(sum - std::pow(1.0 - z, q)), 1e-12);
  }
}

TEST(Lubich2Weights, AreThePowersOfTheBdf2Polynomial) {
  const auto w1 = lubich2_weights(1, 5);
  EXPECT_DOUBLE_EQ(w1[0], 1.5);
  EXPECT_DOUBLE_EQ(w1[1], -2);
  EXPECT_DOUBLE_EQ(w1[2], 0.5);
  EXPECT_DOUBLE_EQ(w1[3], 0);
  // Order -1 inverts the polynomial: (w * p) = delta.
  const auto inv =
      convolve(lubich2_weights(-1, 50),
               {1.5, -2, 0.5, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
                0,   0,  0,   0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0});
  EXPECT_NEAR(inv[0], 1, 1e-15);
  for (std::size_t k = 1; k < inv.size(); ++k) EXPECT_NEAR(inv[k], 0, 1e-13) << k;
  // Half orders compose: w(0.5) * w(0.5) = w(1).
  const auto half = convolve(lubich2_weights(0.5, 30), lubich2_weights(0.5, 30));
  const auto one = lubich2_weights(1, 30);
  for (std::size_t k = 0; k < 30; ++k) EXPECT_NEAR(half[k], one[k], 1e-13) << k;
}

TEST(PaperEq12, IntegralWeightsIntegrateNothing) {
  // On e = 1 the paper's I^lambda sum tends to 2^lambda h^lambda, not
  // t^lambda / Gamma(1 + lambda): it vanishes as h -> 0.
  const double lambda = 0.5;
  for (double h : {1e-2, 1e-3}) {
    const std::size_t n = static_cast<std::size_t>(std::lround(1.0 / h));  // t = 1 s
    double paper = 0;
    for (double w : paper_eq12_integral_weights(lambda, n + 1)) paper += w;
    paper *= std::pow(h, lambda);
    EXPECT_NEAR(paper, std::pow(2.0, lambda) * std::pow(h, lambda), 1e-3);
    double correct = 0;
    for (double w : grunwald_letnikov_weights(-lambda, n + 1)) correct += w;
    correct *= std::pow(h, lambda);
    EXPECT_NEAR(correct, 1.0 / std::tgamma(1 + lambda), 2 * h);
    EXPECT_LT(paper, 0.2 * correct);
  }
}

}  // namespace
}  // namespace telecosim::controller
