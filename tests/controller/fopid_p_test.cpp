#include "telecosim/controller/fopid_p.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace telecosim::controller {
namespace {

TEST(FopidP, IntegerOrdersWithoutPredictionReproduceThePid) {
  // With and without the integrator's dead zone (delta 0.2 of e's 0.4 spread).
  for (const double delta : {0.0, 0.2}) {
    for (AntiWindup strategy :
         {AntiWindup::kBackCalculation, AntiWindup::kConditionalIntegration, AntiWindup::kNone}) {
      LoopSettings s;
      s.anti_windup = strategy;
      s.output_min = -0.5;
      s.output_max = 0.5;
      Pid pid({.kp = 1.3, .ki = 2.1, .kd = 0.2, .integral_dead_band = delta}, s);
      FopidP fopid({.kp = 1.3,
                    .ki = 2.1,
                    .kd = 0.2,
                    .lambda = 1,
                    .mu = 1,
                    .kpred = 0,
                    .integral_dead_band = delta},
                   s);
      std::mt19937 rng(3);
      std::normal_distribution<double> e(0, 0.4);
      for (int n = 0; n < 3000; ++n) {
        const double x = e(rng);
        ASSERT_NEAR(fopid.update(x), pid.update(x), 1e-12) << n << " " << to_string(strategy);
        // A downstream cut on every third sample: the same freeze.
        const double cut = n % 3 == 0 ? 0.3 : 1.0;
        pid.track(cut * pid.terms().output);
        fopid.track(cut * fopid.terms().output);
        ASSERT_NEAR(fopid.terms().integral, pid.terms().integral, 1e-12) << n;
      }
    }
  }
}

TEST(FopidP, PredictiveTermIsKpredDeltaTimesTheBackwardDifference) {
  LoopSettings s;
  s.prediction_horizon_s = 0.004;
  FopidP c({.kp = 0, .ki = 0, .kd = 0, .lambda = 1, .mu = 1, .kpred = 2.5}, s);
  double previous = 0.2;
  (void)c.update(previous);
  for (double e : {0.25, 0.1, -0.3, -0.3, 0.05}) {
    (void)c.update(e);
    EXPECT_DOUBLE_EQ(c.terms().prediction_raw, 2.5 * 0.004 * (e - previous) / 0.01);
    previous = e;
  }
  // Filtered by the first-order roll-off with alpha = tau / (tau + h).
  FopidP step({.kp = 0, .ki = 0, .kd = 0, .lambda = 1, .mu = 1, .kpred = 1}, s);
  (void)step.update(0);
  (void)step.update(1);
  const double alpha = 0.02 / (0.02 + 0.01);
  EXPECT_NEAR(step.terms().prediction, (1 - alpha) * 0.004 / 0.01, 1e-15);
}

TEST(FopidP, FirstSampleDoesNotKick) {
  // At 1 kHz the unprepared D^1.47 of the first sample is K_d h^-1.47 e_0 ~ 2e3 e_0.
  LoopSettings s{.sample_period_s = 0.001};
  s.output_min = -1e9;
  s.output_max = 1e9;
  FopidP c(FopidGains{}, s);
  EXPECT_DOUBLE_EQ(c.update(0.2), 5.98 * 0.2);
  for (double mu : {0.5, 0.9}) {
    FopidP d({.kp = 0, .ki = 0, .kd = 1, .lambda = 1.03, .mu = mu, .kpred = 0}, s);
    // The memory is filled with the first sample, so only the truncated
    // tail of the GL sum of a constant remains: h^-mu e_0 sum_{k<=N} w_k,
    // and sum_{k<=N} (-1)^k C(mu, k) = Gamma(N+1-mu) / (Gamma(N+1)
    // Gamma(1-mu)) (a binomial identity), through the roll-off (1 - alpha).
    const double h = s.sample_period_s, n = static_cast<double>(s.fractional.memory_length);
    const double alpha =
        s.derivative_filter_time_constant_s / (s.derivative_filter_time_constant_s + h);
    const double tail =
        std::exp(std::lgamma(n + 1 - mu) - std::lgamma(n + 1) - std::lgamma(1 - mu));
    const double expected = (1 - alpha) * std::pow(h, -mu) * 0.2 * tail;
    EXPECT_NEAR(d.update(0.2), expected, 1e-9 * expected) << mu;
  }
}

TEST(FopidP, OutputStaysWithinLimitsAndBackCalculationSettles) {
  LoopSettings s;
  FopidP c(FopidGains{}, s);
  // Errors of both signs, inside and far outside what saturates the output.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> e(-2, 2);
  int inside = 0;
  for (int n = 0; n < 20000; ++n) {
    const double u = c.update(e(rng) * (n % 1000 < 500 ? 1.0 : 0.01));
    ASSERT_LE(u, 1.0);
    ASSERT_GE(u, -1.0);
    ASSERT_EQ(c.terms().saturated, std::abs(c.terms().unsaturated) > 1.0);
    inside += std::abs(u) < 1.0 ? 1 : 0;
  }
  EXPECT_GT(inside, 1000);  // the limits were not the only values seen
  // With lambda = 1 the fixed point of eq. 10 holds: u = u_max + K_i e / K_aw.
  FopidP integer({.kp = 5.98, .ki = 4.38, .kd = 0.088, .lambda = 1, .mu = 1.47, .kpred = 0.5}, s);
  for (int n = 0; n < 20000; ++n) (void)integer.update(1.0);
  EXPECT_NEAR(integer.terms().unsaturated, 1.0 + 4.38 / 5.0, 1e-6);
}

TEST(FopidP, OrdersAboveOneAndBelowOneAreAccepted) {
  LoopSettings s;
  for (auto method : {FractionalMethod::kGrunwaldLetnikov, FractionalMethod::kLubich2,
                      FractionalMethod::kOustaloup}) {
    s.fractional.method = method;
    for (double lambda : {0.6, 1.0, 1.03, 2.5}) {
      for (double mu : {0.4, 1.0, 1.47, 2.2}) {
        FopidP c({.kp = 1, .ki = 1, .kd = 0.01, .lambda = lambda, .mu = mu, .kpred = 0}, s);
        for (int n = 0; n < 100; ++n) ASSERT_TRUE(std::isfinite(c.update(std::sin(0.1 * n))));
      }
    }
  }
}

TEST(FopidP, BadParametersAreRejected) {
  EXPECT_THROW(FopidP({.lambda = 0}, LoopSettings{}), std::invalid_argument);
  EXPECT_THROW(FopidP({.mu = -1}, LoopSettings{}), std::invalid_argument);
  EXPECT_THAT(FopidGains{.integral_dead_band = -1}.validate(),
              ::testing::HasSubstr("integral_dead_band must be finite and >= 0 (got -1)"));
  LoopSettings s;
  s.fractional.memory_length = 0;
  try {
    FopidP c(FopidGains{}, s);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("memory_length N must be >= 1"));
  }
  FopidP c(FopidGains{}, LoopSettings{});
  EXPECT_THROW(c.set_gains({.lambda = 0.9}), std::invalid_argument);
}

TEST(FopidP, StateRoundTripReplays) {
  for (auto method : {FractionalMethod::kGrunwaldLetnikov, FractionalMethod::kOustaloup}) {
    LoopSettings s;
    s.fractional.method = method;
    s.fractional.memory_length = 64;
    FopidP a(FopidGains{}, s);
    for (int n = 0; n < 100; ++n) (void)a.update(0.3 * std::sin(n * 0.05));
    std::vector<double> state;
    a.save_state(state);
    FopidP b(FopidGains{}, s);
    EXPECT_EQ(b.load_state(state), state.size());
    for (int n = 100; n < 200; ++n) {
      ASSERT_EQ(a.update(0.3 * std::sin(n * 0.05)), b.update(0.3 * std::sin(n * 0.05)));
    }
  }
}

}  // namespace
}  // namespace telecosim::controller
