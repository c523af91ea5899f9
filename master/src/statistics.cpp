#include "telecosim/master/statistics.hpp"

#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <vector>

namespace telecosim::master {

Summary summarise(std::span<const double> samples, double confidence) {
  if (samples.empty()) throw std::invalid_argument("summarise: no samples");
  if (!(confidence > 0 && confidence < 1)) {
    throw std::invalid_argument("summarise: confidence must be in (0, 1)");
  }
  Summary s;
  s.n = samples.size();
  for (double x : samples) {
    if (!std::isfinite(x)) throw std::invalid_argument("summarise: non-finite sample");
    s.mean += x;
  }
  s.mean /= static_cast<double>(s.n);
  if (s.n < 2) return s;
  double squares = 0;
  for (double x : samples) squares += (x - s.mean) * (x - s.mean);
  s.standard_deviation = std::sqrt(squares / static_cast<double>(s.n - 1));
  const boost::math::students_t t(static_cast<double>(s.n - 1));
  s.half_width = boost::math::quantile(t, 1 - (1 - confidence) / 2) * s.standard_deviation /
                 std::sqrt(static_cast<double>(s.n));
  return s;
}

SignedRankTest wilcoxon_signed_rank(std::span<const double> a, std::span<const double> b) {
  if (a.size() != b.size()) throw std::invalid_argument("wilcoxon: samples differ in length");
  std::vector<double> d;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!std::isfinite(a[i]) || !std::isfinite(b[i])) {
      throw std::invalid_argument("wilcoxon: non-finite sample");
    }
    if (a[i] != b[i]) d.push_back(a[i] - b[i]);
  }
  SignedRankTest r;
  r.n = d.size();
  if (r.n == 0) return r;
  // Ranks of |d| with ties sharing their mean rank.
  std::vector<std::size_t> order(r.n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](std::size_t i, std::size_t j) { return std::abs(d[i]) < std::abs(d[j]); });
  std::vector<double> rank(r.n);
  double tie_term = 0;  // sum of t^3 - t over tie groups
  for (std::size_t i = 0; i < r.n;) {
    std::size_t j = i;
    while (j + 1 < r.n && std::abs(d[order[j + 1]]) == std::abs(d[order[i]])) ++j;
    const double mean_rank = 0.5 * static_cast<double>(i + j) + 1;
    for (std::size_t k = i; k <= j; ++k) rank[order[k]] = mean_rank;
    const double t = static_cast<double>(j - i + 1);
    tie_term += t * t * t - t;
    i = j + 1;
  }
  for (std::size_t i = 0; i < r.n; ++i) {
    if (d[i] > 0) r.w_plus += rank[i];
  }
  const double n = static_cast<double>(r.n);
  const double expected = n * (n + 1) / 4;
  if (r.n <= 25 && tie_term == 0) {
    // count[w] = number of sign patterns with W+ = w (ranks 1..n).
    const std::size_t max_w = r.n * (r.n + 1) / 2;
    std::vector<double> count(max_w + 1, 0.0);
    count[0] = 1;
    for (std::size_t k = 1; k <= r.n; ++k) {
      for (std::size_t w = max_w; w >= k; --w) count[w] += count[w - k];
    }
    const double total = std::ldexp(1.0, static_cast<int>(r.n));
    // Two-sided: twice the smaller tail, at most 1 (the distribution is symmetric).
    const auto w =
        static_cast<std::size_t>(std::lround(std::min(r.w_plus, 2 * expected - r.w_plus)));
    double tail = 0;
    for (std::size_t k = 0; k <= w; ++k) tail += count[k];
    r.p_value = std::min(1.0, 2 * tail / total);
    r.exact = true;
    return r;
  }
  const double variance = n * (n + 1) * (2 * n + 1) / 24 - tie_term / 48;
  if (variance <= 0) return r;
  const double z = std::max(0.0, std::abs(r.w_plus - expected) - 0.5) / std::sqrt(variance);
  r.p_value =
      std::min(1.0, 2 * boost::math::cdf(boost::math::complement(boost::math::normal(), z)));
  return r;
}

}  // namespace telecosim::master
