#include "telecosim/commissioning/sampling.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

namespace telecosim::commissioning {
namespace {

TEST(Sampling, IndependentPointsAreTheUniformDrawsOfEachTrialsOwnStream) {
  // A second implementation: trial k's stream seeded {seed, k}, each value
  // drawn by std::uniform_real_distribution on its range.
  const auto points = unit_samples(Sampling::kIndependent, 7, 5, 3);
  ASSERT_EQ(points.size(), 5u);
  for (unsigned k = 0; k < 5; ++k) {
    std::seed_seq seq{7u, k};
    std::mt19937_64 rng(seq);
    for (std::size_t d = 0; d < 3; ++d) {
      const double low = -0.5 + static_cast<double>(d), high = 2.0 + static_cast<double>(d);
      EXPECT_EQ(on_range(points[k][d], low, high),
                std::uniform_real_distribution<double>(low, high)(rng));
    }
  }
  // More trials leave the first ones as they were.
  const auto more = unit_samples(Sampling::kIndependent, 7, 9, 3);
  EXPECT_TRUE(std::equal(points.begin(), points.end(), more.begin()));
}

TEST(Sampling, ALatinHypercubePutsOneTrialInEachStratumOfEveryDimension) {
  for (const int K : {1, 2, 6, 13}) {
    const auto points = unit_samples(Sampling::kLatinHypercube, 3, K, 4);
    ASSERT_EQ(points.size(), static_cast<std::size_t>(K));
    for (std::size_t d = 0; d < 4; ++d) {
      std::vector<int> strata;
      double sum = 0;
      for (const auto& p : points) {
        ASSERT_GE(p[d], 0.0);
        ASSERT_LT(p[d], 1.0);
        strata.push_back(static_cast<int>(std::floor(p[d] * K)));
        sum += p[d];
      }
      std::sort(strata.begin(), strata.end());
      std::vector<int> every(static_cast<std::size_t>(K));
      std::iota(every.begin(), every.end(), 0);
      EXPECT_EQ(strata, every) << "K = " << K << ", dimension " << d;
      // Hence the mean: (sum of strata + sum of offsets in [0, 1)) / K^2.
      EXPECT_GE(sum / K, (K - 1) / (2.0 * K));
      EXPECT_LT(sum / K, (K + 1) / (2.0 * K));
    }
  }
}

TEST(Sampling, ALatinHypercubeIsTheSeedsAndPermutesEachDimensionApart) {
  const auto a = unit_samples(Sampling::kLatinHypercube, 5, 8, 3);
  EXPECT_EQ(a, unit_samples(Sampling::kLatinHypercube, 5, 8, 3));
  EXPECT_NE(a, unit_samples(Sampling::kLatinHypercube, 6, 8, 3));
  // Each trial keeps its own draw as its place inside the stratum.
  const auto independent = unit_samples(Sampling::kIndependent, 5, 8, 3);
  int same_order = 0;
  for (std::size_t k = 0; k < 8; ++k) {
    for (std::size_t d = 0; d < 3; ++d) {
      const double stratum = std::floor(a[k][d] * 8);
      EXPECT_NEAR(a[k][d] * 8 - stratum, independent[k][d], 1e-12);
    }
    same_order += std::floor(a[k][0] * 8) == std::floor(a[k][1] * 8);
  }
  EXPECT_LT(same_order, 8);  // the dimensions' strata are not paired up
}

}  // namespace
}  // namespace telecosim::commissioning
