#include "telecosim/master/frequency_response.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <vector>

namespace telecosim::master {
namespace {

TEST(FrequencyResponse, RecoversAFirstOrderSystem) {
  // y' = (u - y) / tau driven by u = offset + sin(2 pi f t), simulated with the
  // exact zero-order-hold step at h = 1 ms; compared with 1 / (1 + j w tau).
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
    const std::complex<double> H = 1.0 / std::complex<double>(1, 2 * M_PI * f * tau);
    EXPECT_NEAR(p.gain_db, 20 * std::log10(std::abs(H)), 0.5) << f;
    EXPECT_NEAR(p.phase_deg, std::arg(H) * 180 / M_PI, 3.0) << f;
  }
}

TEST(FrequencyResponse, NeedsAWholePeriod) {
  const std::vector<double> t{0, 1, 2}, u{0, 1, 0};
  EXPECT_THROW((void)estimate_frequency_response(t, u, u, 0.1, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace telecosim::master
