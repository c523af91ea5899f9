#include "telecosim/master/frequency_response.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <vector>

namespace telecosim::master {
namespace {

TEST(FrequencyResponse, RecoversAFirstOrderSystem) {
  // y' = (u - y) / tau driven by u = offset + sin(2 pi f t), simulated with the
  // exact zero-order-hold step at h = 1 ms: y[k+1] = a y[k] + (1 - a) u[k],
  // a = exp(-h / tau), y recorded before each step. Its exact response is
  // H(z) = (1 - a) z^-1 / (1 - a z^-1) at z = exp(j w h); over whole periods
  // of a sampled sine the estimate has only rounding error and a start
  // transient below a^10000 = 3e-15 (the analysis starts at 10 s).
  const double tau = 0.3;
  const double h = 1e-3;
  for (double f : {0.1, 0.5, 2.0}) {
    std::vector<double> t, u, y;
    double state = 0;
    for (int k = 0; k * h <= 30.0; ++k) {
      const double time = k * h;
      const double input = 0.4 + std::sin(2 * M_PI * f * time);
      t.push_back(time);
      u.push_back(input);
      y.push_back(state);
      state = input + (state - input) * std::exp(-h / tau);
    }
    const FrequencyPoint p = estimate_frequency_response(t, u, y, f, 10.0);
    const double a = std::exp(-h / tau);
    const std::complex<double> z_inv = std::polar(1.0, -2 * M_PI * f * h);
    const std::complex<double> H = (1 - a) * z_inv / (1.0 - a * z_inv);
    // Rounding of sums over 20 000 samples: ~1e-12 relative, 1e-11 dB and degrees.
    EXPECT_NEAR(p.gain_db, 20 * std::log10(std::abs(H)), 1e-11) << f;
    EXPECT_NEAR(p.phase_deg, std::arg(H) * 180 / M_PI, 1e-11) << f;
    // The continuous 1 / (1 + j w tau) differs by the hold's half-sample lag,
    // w h / 2 (0.36 degrees at 2 Hz): the estimator resolves it.
    const std::complex<double> continuous = 1.0 / std::complex<double>(1, 2 * M_PI * f * tau);
    EXPECT_NEAR(p.phase_deg - std::arg(continuous) * 180 / M_PI, -180 * f * h, 0.01 * 180 * f * h)
        << f;
  }
}

TEST(FrequencyResponse, NeedsAWholePeriod) {
  const std::vector<double> t{0, 1, 2}, u{0, 1, 0};
  EXPECT_THROW((void)estimate_frequency_response(t, u, u, 0.1, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace telecosim::master
