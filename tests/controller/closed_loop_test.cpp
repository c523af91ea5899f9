// Both controllers around an analytic plant with a constant load: the steady
// error must go to zero (integral action), for every fractional method and a
// finite memory.
#include <gtest/gtest.h>

#include <cmath>

#include "telecosim/controller/fopid_p.hpp"
#include "telecosim/controller/pid.hpp"

namespace telecosim::controller {
namespace {

/// G(s) = 1 / (s (T s + 1)) driven by u + load, discretised exactly under
/// zero-order hold: v' = (u + d - v) / T, x' = v.
struct IntegratingLag {
  double time_constant_s = 0.2;
  double x = 0;
  double v = 0;
  void step(double u, double h) {
    const double decay = std::exp(-h / time_constant_s);
    x += u * h + (v - u) * time_constant_s * (1 - decay);
    v = u + (v - u) * decay;
  }
};

template <typename Controller>
double steady_error(Controller& c, double h, double load, double seconds) {
  IntegratingLag plant;
  const double reference = 0.5;
  double error = reference;
  const int steps = static_cast<int>(std::lround(seconds / h));
  double worst_late = 0;
  for (int n = 0; n < steps; ++n) {
    error = reference - plant.x;
    const double u = c.update(error, plant.x);
    plant.step(u + load, h);
    if (n > steps * 9 / 10) worst_late = std::max(worst_late, std::abs(error));
  }
  return worst_late;
}

TEST(ClosedLoop, PidRejectsAConstantLoad) {
  Pid pid(PidGains{}, LoopSettings{});
  EXPECT_LT(steady_error(pid, 0.01, -0.3, 200.0), 1e-9);
}

TEST(ClosedLoop, FopidPRejectsAConstantLoadWithFiniteMemory) {
  for (auto method : {FractionalMethod::kGrunwaldLetnikov, FractionalMethod::kLubich2}) {
    LoopSettings s;
    s.fractional.method = method;
    s.fractional.memory_length = 200;  // 2 s of memory in a 60 s run
    FopidP c(FopidGains{}, s);
    EXPECT_LT(steady_error(c, 0.01, -0.3, 60.0), 1e-9) << to_string(method);
  }
}

TEST(ClosedLoop, FopidPWithOustaloupConvergesAlgebraically) {
  // The Oustaloup filter remembers down to omega_b = 1e-4 rad/s: like a true
  // fractional operator, the error then decays as a power of t, not
  // exponentially. In a linear loop (no saturation) the load's error is
  // E(s) = -d / (s (1/G + C)); at low frequency 1/G ~ s and
  // C ~ K_i s^-lambda + K_p, so
  //   E(s) = -(d / K_i) s^(lambda-1) sum_k (-K_p / K_i)^k s^(k lambda),
  // and, term by term (s^a <-> t^(-a-1) / Gamma(-a)),
  //   e(t) = -(d / K_i) sum_k (-K_p / K_i)^k t^(-(k+1) lambda) / Gamma(1 - (k+1) lambda).
  // lambda = 1.03 is near an integer, where 1 / Gamma(1 - lambda) vanishes:
  // the tail is small (3e-5 at 60 s for d = 0.3) and it tests the operator's
  // order as well as its gain. (With saturation the tail keeps the power
  // law but its amplitude depends on the history.)
  LoopSettings s;
  s.fractional.method = FractionalMethod::kOustaloup;
  s.output_min = -1e9;
  s.output_max = 1e9;
  FopidP c(FopidGains{}, s);
  const FopidGains g;
  const double load = -0.3, h = 0.01;
  auto asymptote = [&](double t) {
    double sum = 0;
    for (int k = 0; k < 3; ++k) {
      const double order = (k + 1) * g.lambda;
      sum += std::pow(-g.kp / g.ki, k) * std::pow(t, -order) / std::tgamma(1 - order);
    }
    return -load / g.ki * sum;
  };
  IntegratingLag plant;
  for (int n = 0; n <= 12000; ++n) {
    const double error = 0.5 - plant.x;
    const double t = n * h;
    // At 60 s and 120 s: 1/t is inside the band where the filter matches
    // s^q to 0.1 dB (1.2 % on the tail's gain), and the terms left out
    // (k >= 3, the lag's T s^2, the derivative and prediction paths, all
    // faster than t^(-3 lambda)) are below 0.5 %: 2 %. Measured 1.0 %, 0.3 %.
    if (n == 6000 || n == 12000) {
      EXPECT_NEAR(error, asymptote(t), 0.02 * std::abs(asymptote(t))) << "t = " << t;
    }
    plant.step(c.update(error, plant.x) + load, h);
  }
}

TEST(ClosedLoop, FopidPWithAFractionalIntegralBelowOneStillRejectsTheLoad) {
  // lambda = 0.8 -> I^1 o D^0.2: the exact integrator keeps the integral action.
  LoopSettings s;
  s.fractional.memory_length = 100;
  FopidP c({.kp = 3, .ki = 2, .kd = 0.05, .lambda = 0.8, .mu = 0.9, .kpred = 0.2}, s);
  EXPECT_LT(steady_error(c, 0.01, 0.2, 120.0), 1e-5);
}

}  // namespace
}  // namespace telecosim::controller
