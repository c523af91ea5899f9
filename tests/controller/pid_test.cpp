// The PID of eqs. 6-10 against hand-computed sequences and the fixed points
// the equations imply.
#include "telecosim/controller/pid.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>
#include <random>

namespace telecosim::controller {
namespace {

LoopSettings wide(double h = 0.01) {
  return {.sample_period_s = h, .output_min = -1e9, .output_max = 1e9};
}

TEST(Pid, TrapezoidalIntegralIsExactOnARamp) {
  Pid pid({.kp = 0, .ki = 2.0, .kd = 0}, wide());
  const double a = 0.7;
  for (int n = 0; n <= 500; ++n) {
    const double t = n * 0.01;
    const double u = pid.update(a * t);
    ASSERT_NEAR(u, 2.0 * a * t * t / 2, 1e-12) << n;  // K_i * integral of a t
  }
}

TEST(Pid, DeadZoneIntegratesTheErrorBeyondTheBand) {
  // e = a t crosses delta = a t_k at the sample t_k = 1 s: the integrand
  // max(a t - delta, 0) is linear on each side, so the trapezoid is exact:
  // I = K_i a (t - t_k)^2 / 2 after t_k, 0 before. P still sees all of e.
  const double a = 0.7, delta = 0.7, ki = 2.0, kp = 0.5;
  for (const double sign : {1.0, -1.0}) {
    Pid pid({.kp = kp, .ki = ki, .kd = 0, .integral_dead_band = delta}, wide());
    for (int n = 0; n <= 300; ++n) {
      const double t = n * 0.01;
      const double beyond = std::max(t - 1.0, 0.0);
      ASSERT_NEAR(pid.update(sign * a * t), sign * (kp * a * t + ki * a * beyond * beyond / 2),
                  1e-12)
          << n;
    }
  }
  EXPECT_EQ(dead_zone(0.3, 0.5), 0.0);
  EXPECT_EQ(dead_zone(-0.5, 0.5), 0.0);
  EXPECT_EQ(dead_zone(-0.75, 0.5), -0.25);
  EXPECT_EQ(dead_zone(0.75, 0.0), 0.75);
}

/// A mass on a valve-driven actuator with stiction above Coulomb friction,
/// under the PID (derivative on measurement) holding x = 0.1: a stick-slip
/// hunt. Returns the largest speed and the position range over the last
/// 10 s of 60 s, and the final error.
struct Hunt {
  double largest_speed;
  double position_range;
  double final_error;
};
Hunt hunt(double dead_band) {
  const double h = 0.01, dt = h / 10, mass_kg = 1, force_per_command_N = 10;
  const double stiction_N = 3, coulomb_N = 1, viscous_Ns_m = 2, target_m = 0.1;
  LoopSettings s;
  s.derivative_on_measurement = true;
  Pid pid({.kp = 3, .ki = 6, .kd = 0.5, .integral_dead_band = dead_band}, s);
  double x = 0, v = 0, fastest = 0, lowest = 1e9, highest = -1e9;
  for (int n = 0; n < 6000; ++n) {
    const double force = force_per_command_N * pid.update(target_m - x, x);
    for (int k = 0; k < 10; ++k) {
      if (v == 0 && std::abs(force) <= stiction_N) continue;  // stuck
      const double direction = v != 0 ? std::copysign(1.0, v) : std::copysign(1.0, force);
      double next = v + (force - coulomb_N * direction - viscous_Ns_m * v) / mass_kg * dt;
      if (v != 0 && next * v < 0) next = 0;  // friction stops it: stuck again
      x += 0.5 * (v + next) * dt;
      v = next;
    }
    if (n >= 5000) {
      fastest = std::max(fastest, std::abs(v));
      lowest = std::min(lowest, x);
      highest = std::max(highest, x);
    }
  }
  return {fastest, highest - lowest, target_m - x};
}

TEST(Pid, DeadZoneStopsTheStickSlipHuntOfTheIntegral) {
  // Without it the integral pushes the stuck axis past the breakaway force,
  // it slips past the set point, sticks, and so on for ever.
  const Hunt plain = hunt(0);
  EXPECT_GT(plain.largest_speed, 0.05);
  EXPECT_GT(plain.position_range, 0.05);
  // With a band wider than a slip the axis comes to rest, and at rest the
  // integral is constant only where the integrand is 0: |e| <= delta.
  const double delta = 0.05;
  const Hunt banded = hunt(delta);
  EXPECT_EQ(banded.largest_speed, 0.0);
  EXPECT_EQ(banded.position_range, 0.0);
  EXPECT_LE(std::abs(banded.final_error), delta);
}

TEST(Pid, FilteredDerivativeOfARampIsSampleExact) {
  const double h = 0.01;
  LoopSettings s = wide(h);
  s.derivative_filter_time_constant_s = 0.05;
  const double alpha = 0.05 / (0.05 + h);
  Pid pid({.kp = 0, .ki = 0, .kd = 1.5}, s);
  const double a = -2.0;
  for (int n = 0; n <= 300; ++n) {
    const double u = pid.update(a * n * h);
    ASSERT_NEAR(u, 1.5 * a * (1 - std::pow(alpha, n)), 1e-12) << n;
  }
}

TEST(Pid, OutputNeverLeavesItsLimits) {
  LoopSettings s;
  s.output_min = -0.4;
  s.output_max = 0.9;
  Pid pid({.kp = 3, .ki = 10, .kd = 0.5}, s);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> e(-5, 5);
  for (int n = 0; n < 10000; ++n) {
    const double u = pid.update(e(rng));
    ASSERT_GE(u, -0.4);
    ASSERT_LE(u, 0.9);
    // The output is eq. 8's sum clamped (eq. 9), saturated exactly when the
    // sum lies outside the limits.
    const ControllerTerms& t = pid.terms();
    ASSERT_EQ(u, std::clamp(t.unsaturated, -0.4, 0.9));
    ASSERT_EQ(t.saturated, t.unsaturated < -0.4 || t.unsaturated > 0.9);
  }
}

TEST(Pid, BackCalculationSettlesWhereEq10Says) {
  // Constant e with the output saturated: I_n stops moving when
  // K_i h e + K_aw h (u_max - u) = 0, i.e. u = u_max + K_i e / K_aw.
  LoopSettings s;  // limits +-1, K_aw = 5 1/s
  Pid pid({.kp = 1, .ki = 3, .kd = 0}, s);
  for (int n = 0; n < 5000; ++n) (void)pid.update(1.0);
  EXPECT_NEAR(pid.terms().unsaturated, 1.0 + 3.0 * 1.0 / 5.0, 1e-9);
  EXPECT_EQ(pid.terms().output, 1.0);
  // Without anti-windup the integral just keeps growing: 3 * 50 s.
  s.anti_windup = AntiWindup::kNone;
  Pid windup({.kp = 1, .ki = 3, .kd = 0}, s);
  for (int n = 0; n <= 5000; ++n) (void)windup.update(1.0);
  EXPECT_NEAR(windup.terms().integral, 3.0 * 50.0, 1e-9);
}

TEST(Pid, WithoutIntegralActionBackCalculationLeavesNoBias) {
  // K_i = 0: after a saturated stretch the command is K_p e again, exactly
  // (eq. 10 alone would have integrated the excess into a lasting bias).
  LoopSettings s;  // limits +-1, back-calculation
  Pid pid({.kp = 4, .ki = 0, .kd = 0}, s);
  for (int n = 0; n < 100; ++n) EXPECT_EQ(pid.update(0.5), 1.0);  // asks for 2
  EXPECT_EQ(pid.update(0.1), 4 * 0.1);
  EXPECT_EQ(pid.terms().integral, 0.0);
}

TEST(Pid, ConditionalIntegrationFreezesWhileSaturated) {
  LoopSettings s;
  s.anti_windup = AntiWindup::kConditionalIntegration;
  // K_p e alone saturates: the integral never starts.
  Pid saturated({.kp = 2, .ki = 2, .kd = 0}, s);
  for (int n = 0; n < 200; ++n) {
    EXPECT_EQ(saturated.update(1.0), 1.0);
    ASSERT_EQ(saturated.terms().integral, 0.0) << n;
  }
  // Integration resumes as soon as the output leaves saturation.
  for (int n = 0; n < 5; ++n) (void)saturated.update(-0.2);
  EXPECT_FALSE(saturated.terms().saturated);
  EXPECT_LT(saturated.terms().integral, 0.0);
  // K_p e = 0.5: the integral climbs to the limit and stops there, where
  // plain integration would reach K_i t = 4.
  Pid edge({.kp = 0.5, .ki = 2, .kd = 0}, s);
  for (int n = 0; n <= 200; ++n) (void)edge.update(1.0);
  EXPECT_LE(edge.terms().integral, 0.5 + 1e-12);
  EXPECT_GT(edge.terms().integral, 0.5 - 2 * 0.01);
}

TEST(Pid, ACommandCutDownstreamFreezesTheIntegral) {
  for (AntiWindup strategy : {AntiWindup::kBackCalculation, AntiWindup::kConditionalIntegration}) {
    LoopSettings s;
    s.anti_windup = strategy;
    Pid pid({.kp = 0.1, .ki = 2, .kd = 0}, s);
    (void)pid.update(0.5);  // the integral starts at 0
    // Cut to 0.02 of the 0.05 asked for (e > 0): the integral stays at 0.
    for (int n = 0; n < 100; ++n) {
      (void)pid.update(0.5);
      pid.track(0.02);
      ASSERT_EQ(pid.terms().integral, 0.0) << n << " " << to_string(strategy);
    }
    // Given what it asks: eq. 6 again, K_i h e = 0.01 per sample.
    (void)pid.update(0.5);
    pid.track(pid.terms().output);
    EXPECT_NEAR(pid.terms().integral, 0.01, 1e-15);
    // A command cut the error pulls away from (e < 0, the valve got more
    // than asked) does not freeze: integrating closes the gap.
    (void)pid.update(-0.5);  // trapezoid of 0.5 and -0.5: no step
    pid.track(pid.terms().output);
    (void)pid.update(-0.5);
    pid.track(pid.terms().output - 0.1);
    EXPECT_NEAR(pid.terms().integral, 0.01 - 0.01, 1e-15);
  }
  // Without anti-windup nothing is undone.
  LoopSettings none;
  none.anti_windup = AntiWindup::kNone;
  Pid pid({.kp = 0.1, .ki = 2, .kd = 0}, none);
  for (int n = 0; n <= 10; ++n) {
    (void)pid.update(0.5);
    pid.track(0);
  }
  EXPECT_NEAR(pid.terms().integral, 10 * 0.01, 1e-14);
}

TEST(Pid, DerivativeOnMeasurementIgnoresSetPointSteps) {
  LoopSettings s = wide();
  s.derivative_on_measurement = true;
  Pid pid({.kp = 0, .ki = 0, .kd = 1}, s);
  (void)pid.update(0.0, 0.0);
  EXPECT_EQ(pid.update(1.0, 0.0), 0.0);  // reference step, measurement still
  s.derivative_on_measurement = false;
  Pid kick({.kp = 0, .ki = 0, .kd = 1}, s);
  (void)kick.update(0.0);
  // Eq. 7 on the error's unit step: (1 - alpha) / h, alpha = tau_f / (tau_f + h).
  const double alpha = s.derivative_filter_time_constant_s /
                       (s.derivative_filter_time_constant_s + s.sample_period_s);
  EXPECT_NEAR(kick.update(1.0), (1 - alpha) / s.sample_period_s, 1e-12);
}

TEST(Pid, FirstSampleHasNoKickAndNoIntegral) {
  Pid pid({.kp = 2, .ki = 5, .kd = 3}, wide(0.001));
  EXPECT_EQ(pid.update(0.3), 2 * 0.3);
}

TEST(Pid, BadSettingsAreRejectedWithReasons) {
  LoopSettings s;
  s.derivative_filter_time_constant_s = -1;
  s.output_min = 2;
  try {
    Pid pid({}, s);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(),
                ::testing::HasSubstr("derivative_filter_time_constant_s must be >= 0 (got -1)"));
    EXPECT_THAT(e.what(), ::testing::HasSubstr("output_min 2 must be < output_max 1"));
  }
  EXPECT_THROW(Pid({.kp = -1}, LoopSettings{}), std::invalid_argument);
  EXPECT_THAT(PidGains{.integral_dead_band = -0.1}.validate(),
              ::testing::HasSubstr("integral_dead_band must be finite and >= 0 (got -0.1)"));
  EXPECT_FALSE(PidGains{.integral_dead_band = NAN}.validate().empty());
  EXPECT_THROW((void)parse_anti_windup("clamp"), std::invalid_argument);
  EXPECT_EQ(parse_anti_windup("conditional_integration"), AntiWindup::kConditionalIntegration);
}

TEST(Pid, StateRoundTripReplays) {
  Pid a({.kp = 1, .ki = 3, .kd = 0.0737}, LoopSettings{});
  for (int n = 0; n < 50; ++n) (void)a.update(std::sin(n * 0.1));
  std::vector<double> state;
  a.save_state(state);
  Pid b({.kp = 1, .ki = 3, .kd = 0.0737}, LoopSettings{});
  EXPECT_EQ(b.load_state(state), state.size());
  for (int n = 50; n < 100; ++n)
    ASSERT_EQ(a.update(std::sin(n * 0.1)), b.update(std::sin(n * 0.1)));
}

}  // namespace
}  // namespace telecosim::controller
