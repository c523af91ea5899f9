#pragma once
/// @file
/// Statistics for comparing controllers over randomised trials (pure
/// functions): the mean with its Student-t confidence interval, and the
/// Wilcoxon signed-rank test of paired samples.

#include <cstddef>
#include <span>

namespace telecosim::master {

struct Summary {
  std::size_t n = 0;
  double mean = 0;
  double standard_deviation = 0;  ///< sample (n - 1)
  /// Half-width of the two-sided confidence interval of the mean:
  /// t_{1-(1-c)/2, n-1} s / sqrt(n); 0 when n < 2.
  double half_width = 0;
};

/// @throws std::invalid_argument for no samples, a non-finite sample, or a
///         confidence level outside (0, 1).
[[nodiscard]] Summary summarise(std::span<const double> samples, double confidence = 0.95);

struct SignedRankTest {
  std::size_t n = 0;   ///< pairs with a nonzero difference (zeros are dropped)
  double w_plus = 0;   ///< sum of the ranks of positive differences a - b (ties: mean ranks)
  double p_value = 1;  ///< two-sided
  bool exact = false;  ///< exact null distribution (n <= 25, no ties) or normal approximation
};

/// Wilcoxon signed-rank test of H0 "a - b is symmetric about 0". Exact
/// p-value from the null distribution of W+ (all 2^n sign patterns counted
/// by dynamic programming) when n <= 25 and there are no tied |differences|;
/// otherwise the normal approximation with tie correction and continuity
/// correction. All differences zero: p = 1.
/// @throws std::invalid_argument if the spans differ in length or hold a
///         non-finite value.
[[nodiscard]] SignedRankTest wilcoxon_signed_rank(std::span<const double> a,
                                                  std::span<const double> b);

}  // namespace telecosim::master
