// Metrics against the closed forms of first- and second-order responses.
#include "telecosim/master/metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace telecosim::master {
namespace {

struct Signals {
  std::vector<double> t, r, y, u, sat;
};

Signals sampled(double step_time, double stop, double h, double (*response)(double)) {
  Signals s;
  for (int k = 0; k * h <= stop + 1e-12; ++k) {
    const double t = k * h;
    s.t.push_back(t);
    s.r.push_back(t >= step_time ? 1.0 : 0.0);
    s.y.push_back(t >= step_time ? response(t - step_time) : 0.0);
    s.u.push_back(t >= step_time ? 2.0 : 0.0);
    s.sat.push_back(t >= step_time + 1.0 ? 1.0 : 0.0);
  }
  return s;
}

constexpr double kTau = 0.4;
double first_order(double t) { return 1 - std::exp(-t / kTau); }

TEST(Metrics, FirstOrderStepResponse) {
  const Signals s = sampled(0.5, 0.5 + 12 * kTau, 1e-4, first_order);
  const Metrics m = compute_metrics({s.t, s.r, s.y, s.u, s.sat, 0.02});
  EXPECT_NEAR(*m.rise_time_s, kTau * std::log(9.0), 1e-6);
  EXPECT_NEAR(*m.settling_time_s, kTau * std::log(50.0), 1e-6);
  // int_0^inf e^{-t/tau} dt etc.; the reference's jump between two samples
  // costs up to h/2 = 5e-5 under the trapezoidal rule.
  EXPECT_NEAR(m.iae, kTau, 1e-4);
  EXPECT_NEAR(m.ise, kTau / 2, 1e-4);
  EXPECT_NEAR(m.itae, kTau * kTau, 1e-4);
  EXPECT_EQ(*m.overshoot_percent, 0.0);
  EXPECT_NEAR(m.peak_error, 1.0, 1e-12);
  EXPECT_NEAR(m.steady_state_error, 0.0, 1e-4);
  const double duration = s.t.back();
  EXPECT_NEAR(*m.control_effort, 4.0 * (duration - 0.5), 1e-3);  // u = 2 after the step
  EXPECT_NEAR(*m.total_variation, 2.0, 1e-12);
  EXPECT_NEAR(*m.saturated_fraction, (duration - 1.5) / duration, 1e-3);
  EXPECT_NEAR(*m.nmae_percent, 100 * kTau / duration, 1e-3);  // reference range 1
}

constexpr double kZeta = 0.3;
constexpr double kOmega = 5.0;
double second_order(double t) {
  const double wd = kOmega * std::sqrt(1 - kZeta * kZeta);
  return 1 - std::exp(-kZeta * kOmega * t) *
                 (std::cos(wd * t) + kZeta / std::sqrt(1 - kZeta * kZeta) * std::sin(wd * t));
}

TEST(Metrics, SecondOrderOvershoot) {
  const Signals s = sampled(0.0 + 1e-4, 8.0, 1e-4, second_order);
  const Metrics m = compute_metrics({s.t, s.r, s.y, {}, {}, 0.02});
  const double expected =
      100 * std::exp(-kZeta * 3.14159265358979323846 / std::sqrt(1 - kZeta * kZeta));
  EXPECT_NEAR(*m.overshoot_percent, expected, 1e-3);
  EXPECT_FALSE(m.control_effort.has_value());
}

TEST(Metrics, ConstantReferenceHasNoStepMetrics) {
  const std::vector<double> t{0, 1, 2}, r{1, 1, 1}, y{0.5, 0.9, 1.0};
  const Metrics m = compute_metrics({t, r, y, {}, {}, 0.02});
  EXPECT_FALSE(m.rise_time_s.has_value());
  EXPECT_FALSE(m.nrmse_percent.has_value());
  EXPECT_NEAR(m.iae, 0.5 * (0.5 + 0.1) + 0.5 * 0.1, 1e-15);
  EXPECT_THROW((void)compute_metrics({t, r, std::vector<double>{1.0}, {}, {}, 0.02}),
               std::invalid_argument);
}

}  // namespace
}  // namespace telecosim::master
