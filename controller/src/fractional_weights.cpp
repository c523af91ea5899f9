#include "telecosim/controller/fractional_weights.hpp"

#include <array>
#include <cmath>

namespace telecosim::controller {
namespace {

/// Power-series coefficients of p(z)^q for a polynomial p with p(0) != 0
/// (Miller's recursion): w_0 = p_0^q,
/// w_k = 1/(k p_0) * sum_{j=1}^{min(k,deg)} ((q + 1) j - k) p_j w_{k-j}.
template <std::size_t Degree>
std::vector<double> power_series(const std::array<double, Degree + 1>& p, double q,
                                 std::size_t count, double w0) {
  std::vector<double> w(count, 0.0);
  if (count == 0) return w;
  w[0] = w0;
  for (std::size_t k = 1; k < count; ++k) {
    double sum = 0;
    for (std::size_t j = 1; j <= Degree && j <= k; ++j) {
      sum += ((q + 1) * static_cast<double>(j) - static_cast<double>(k)) * p[j] * w[k - j];
    }
    w[k] = sum / (static_cast<double>(k) * p[0]);
  }
  return w;
}

}  // namespace

std::vector<double> grunwald_letnikov_weights(double q, std::size_t count) {
  std::vector<double> c(count, 0.0);
  if (count == 0) return c;
  c[0] = 1.0;
  for (std::size_t k = 1; k < count; ++k) {
    c[k] = c[k - 1] * (1.0 - (q + 1.0) / static_cast<double>(k));
  }
  return c;
}

std::vector<double> lubich2_weights(double q, std::size_t count) {
  return power_series<2>({1.5, -2.0, 0.5}, q, count, std::pow(1.5, q));
}

std::vector<double> paper_eq12_integral_weights(double lambda, std::size_t count) {
  // binom(lambda, k) by w_k = w_{k-1} (lambda - (k - 1)) / k, as printed.
  std::vector<double> w(count, 0.0);
  if (count == 0) return w;
  w[0] = 1.0;
  for (std::size_t k = 1; k < count; ++k) {
    w[k] = w[k - 1] * (lambda - static_cast<double>(k - 1)) / static_cast<double>(k);
  }
  return w;
}

}  // namespace telecosim::controller
