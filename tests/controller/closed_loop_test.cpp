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
  // exponentially. It still goes to zero.
  LoopSettings s;
  s.fractional.method = FractionalMethod::kOustaloup;
  FopidP early(FopidGains{}, s);
  FopidP late(FopidGains{}, s);
  const double e60 = steady_error(early, 0.01, -0.3, 60.0);
  const double e600 = steady_error(late, 0.01, -0.3, 600.0);
  EXPECT_LT(e600, 2e-5);
  EXPECT_LT(e600, e60 / 5);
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
