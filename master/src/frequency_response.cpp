#include "telecosim/master/frequency_response.hpp"

#include <cmath>
#include <complex>
#include <stdexcept>

namespace telecosim::master {

FrequencyPoint estimate_frequency_response(std::span<const double> t, std::span<const double> u,
                                           std::span<const double> y, double f, double from_s) {
  if (t.size() != u.size() || t.size() != y.size() || !(f > 0)) {
    throw std::invalid_argument("frequency response needs equal-length signals and f > 0");
  }
  const double period = 1.0 / f;
  const double available = t.back() - from_s;
  const double periods = std::floor(available / period + 1e-9);
  if (periods < 1) {
    throw std::invalid_argument("less than one period of " + std::to_string(f) + " Hz after " +
                                std::to_string(from_s) + " s");
  }
  const double to_s = from_s + periods * period;
  constexpr double kTwoPi = 6.28318530717958647692;
  std::complex<double> U = 0;
  std::complex<double> Y = 0;
  double mean_u = 0, mean_y = 0, span = 0;
  // Means first, so that offsets (set-points around an operating point) do
  // not leak into the fundamental when the window is not exactly whole.
  for (std::size_t k = 1; k < t.size(); ++k) {
    if (t[k - 1] < from_s - 1e-12 || t[k] > to_s + 1e-12) continue;
    const double dt = t[k] - t[k - 1];
    mean_u += 0.5 * (u[k] + u[k - 1]) * dt;
    mean_y += 0.5 * (y[k] + y[k - 1]) * dt;
    span += dt;
  }
  mean_u /= span;
  mean_y /= span;
  for (std::size_t k = 1; k < t.size(); ++k) {
    if (t[k - 1] < from_s - 1e-12 || t[k] > to_s + 1e-12) continue;
    const double dt = t[k] - t[k - 1];
    const std::complex<double> e0 = std::polar(1.0, -kTwoPi * f * t[k - 1]);
    const std::complex<double> e1 = std::polar(1.0, -kTwoPi * f * t[k]);
    U += 0.5 * ((u[k - 1] - mean_u) * e0 + (u[k] - mean_u) * e1) * dt;
    Y += 0.5 * ((y[k - 1] - mean_y) * e0 + (y[k] - mean_y) * e1) * dt;
  }
  const std::complex<double> H = Y / U;
  return {f, 20 * std::log10(std::abs(H)), std::arg(H) * 180 / (kTwoPi / 2)};
}

}  // namespace telecosim::master
