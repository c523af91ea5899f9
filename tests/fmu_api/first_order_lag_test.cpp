// first_order_lag.fmu against the analytic solution of tau*y' + y = K*u.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "telecosim/fmu_import/instance.hpp"

namespace telecosim::fmu_import {
namespace {

constexpr double kTau = 0.5;
constexpr double kGain = 2.0;
constexpr double kY0 = 1.0;

/// y(t) for u = 0 before t = 1 s and u = 1 after, y(0) = y0.
double analytic(double t) {
  if (t <= 1.0) return kY0 * std::exp(-t / kTau);
  const double y1 = kY0 * std::exp(-1.0 / kTau);
  return kGain + (y1 - kGain) * std::exp(-(t - 1.0) / kTau);
}

std::unique_ptr<Instance> make(const std::string& name) {
  static const auto fmu = Fmu::load(TELECOSIM_FIRST_ORDER_LAG_FMU);
  auto i = std::make_unique<Instance>(fmu, name);
  i->set_real("tau_s", kTau);
  i->set_real("gain", kGain);
  i->set_real("y0", kY0);
  i->setup_experiment(0.0, 3.0);
  i->enter_initialization_mode();
  i->exit_initialization_mode();
  return i;
}

void check_step_response(double h) {
  auto i = make("lag");
  const int steps = static_cast<int>(std::lround(3.0 / h));
  EXPECT_DOUBLE_EQ(i->get_real("y"), kY0);
  for (int n = 0; n < steps; ++n) {
    const double t = n * h;
    i->set_real("u", t < 1.0 - 1e-12 ? 0.0 : 1.0);
    ASSERT_EQ(i->do_step(t, h), fmi2OK);
    const double t_end = (n + 1) * h;
    ASSERT_NEAR(i->get_real("y"), analytic(t_end), 1e-12) << "t = " << t_end << ", h = " << h;
  }
  EXPECT_EQ(i->get_integer(i->value_reference("step_count", fmi2::VariableType::kInteger)), steps);
}

TEST(FirstOrderLag, MatchesTheAnalyticStepResponse) { check_step_response(0.01); }

TEST(FirstOrderLag, IsExactForAnyStepSize) {
  check_step_response(0.25);
  check_step_response(0.001);
}

TEST(FirstOrderLag, TunableGainChangesTheTargetMidRun) {
  auto i = make("lag");
  i->set_real("u", 1.0);
  for (int n = 0; n < 400; ++n) ASSERT_EQ(i->do_step(n * 0.005, 0.005), fmi2OK);
  // From y0 towards K for 2 s = 4 time constants.
  const double y_at_2 = kGain + (kY0 - kGain) * std::exp(-2.0 / kTau);
  EXPECT_NEAR(i->get_real("y"), y_at_2, 1e-12);
  i->set_real("gain", -1.0);
  ASSERT_EQ(i->do_step(2.0, 1.0), fmi2OK);
  // Then towards -1 for one second, in one step.
  EXPECT_NEAR(i->get_real("y"), -1.0 + (y_at_2 + 1.0) * std::exp(-1.0 / kTau), 1e-12);
}

TEST(FirstOrderLag, NonPositiveTimeConstantIsClampedToItsMinimum) {
  static const auto fmu = Fmu::load(TELECOSIM_FIRST_ORDER_LAG_FMU);
  Instance i(fmu, "lag");
  i.set_real("tau_s", 0.0);
  EXPECT_THAT(i.last_problem(), ::testing::HasSubstr("variable 'tau_s': value 0 is outside"));
}

}  // namespace
}  // namespace telecosim::fmu_import
