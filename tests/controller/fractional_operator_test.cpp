// Fractional operators against analytic Riemann-Liouville results, their
// convergence order, and their frequency response.
#include "telecosim/controller/fractional_operator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <functional>

#include "telecosim/controller/fractional_weights.hpp"

namespace telecosim::controller {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// Apply the operator of order q to f sampled on [0, 1] with step h (zero
/// history before t = 0, full memory) and return the value at t = 1.
double apply_at_one(double q, double h, FractionalMethod method,
                    const std::function<double(double)>& f) {
  const auto n = static_cast<std::size_t>(std::lround(1.0 / h));
  FractionalSettings settings{.method = method, .memory_length = n + 1};
  FractionalOperator op(q, h, settings);
  op.reset(0.0);
  double y = 0;
  for (std::size_t k = 0; k <= n; ++k) y = op.update(f(static_cast<double>(k) * h));
  return y;
}

struct Case {
  const char* name;
  double q;
  double power;  // f = t^power
  std::function<double(double)> f;
  double exact;  // (D^q f)(1)
};

std::vector<Case> cases() {
  return {
      {"I^0.5 of 1", -0.5, 0, [](double) { return 1.0; }, 1.0 / std::tgamma(1.5)},
      {"I^0.3 of 1", -0.3, 0, [](double) { return 1.0; }, 1.0 / std::tgamma(1.3)},
      {"D^0.47 of t", 0.47, 1, [](double t) { return t; }, 1.0 / std::tgamma(2 - 0.47)},
      {"D^0.5 of t^2", 0.5, 2, [](double t) { return t * t; }, 2.0 / std::tgamma(3 - 0.5)},
      {"D^1.47 of t^2", 1.47, 2, [](double t) { return t * t; }, 2.0 / std::tgamma(3 - 1.47)},
      {"I^0.6 of t^2", -0.6, 2, [](double t) { return t * t; }, 2.0 / std::tgamma(3 + 0.6)},
  };
}

TEST(FractionalOperator, GrunwaldLetnikovMatchesAnalyticResults) {
  // GL is first order with a known leading error at t = 1: for t^p (p >= 1,
  // smooth from zero) -(q h / 2) D^(q+1) t^p = -(q h / 2) Gamma(p+1) /
  // Gamma(p-q); for the constant 1, sampled from t = 0 where the zero
  // history jumps to it, the weights' partial sum gives h^a Gamma(n+a+1) /
  // (Gamma(a+1) n!) for I^a: an error a (a+1) h / (2 Gamma(a+1)). What is
  // left is the next order, h relative to that: 1 % of it at h = 1e-3.
  const double h = 1e-3;
  for (const Case& c : cases()) {
    const double p = c.power;
    const double a = -c.q;
    const double leading = p == 0 ? a * (a + 1) * h / (2 * std::tgamma(a + 1))
                                  : -c.q * h / 2 * std::tgamma(p + 1) / std::tgamma(p - c.q);
    const double error = apply_at_one(c.q, h, FractionalMethod::kGrunwaldLetnikov, c.f) - c.exact;
    EXPECT_NEAR(error, leading, 0.01 * std::abs(leading)) << c.name;
  }
}

double observed_order(double q, FractionalMethod method, const std::function<double(double)>& f,
                      double exact) {
  const double e1 = std::abs(apply_at_one(q, 1.0 / 200, method, f) - exact);
  const double e2 = std::abs(apply_at_one(q, 1.0 / 400, method, f) - exact);
  return std::log2(e1 / e2);
}

TEST(FractionalOperator, GrunwaldLetnikovConvergesWithOrderOne) {
  for (const Case& c : cases()) {
    EXPECT_NEAR(observed_order(c.q, FractionalMethod::kGrunwaldLetnikov, c.f, c.exact), 1.0, 0.1)
        << c.name;
  }
}

TEST(FractionalOperator, Lubich2ConvergesWithOrderTwoOnSmoothSignals) {
  // Second order needs f and f' to vanish at 0 (no start-up correction):
  // t^2 qualifies.
  for (const Case& c : cases()) {
    if (std::string(c.name).find("t^2") == std::string::npos) continue;
    EXPECT_NEAR(observed_order(c.q, FractionalMethod::kLubich2, c.f, c.exact), 2.0, 0.15) << c.name;
  }
}

TEST(FractionalOperator, OrderZeroIsTheIdentity) {
  FractionalOperator op(0.0, 0.01, {});
  for (double x : {1.0, -2.5, 3.25}) EXPECT_EQ(op.update(x), x);
}

TEST(FractionalOperator, PrefillMakesAConstantPastInvisibleToIntegerDifferences) {
  FractionalOperator d1(1.0, 0.001, {.memory_length = 10});
  d1.reset(5.0);
  EXPECT_EQ(d1.update(5.0), 0.0);  // no kick: (5 - 5) / h
  EXPECT_DOUBLE_EQ(d1.update(6.0), 1000.0);
}

TEST(ConvolutionOperator, FrequencyResponseIsTheTruncatedGeneratingFunction) {
  const double q = 0.47;
  const double h = 1e-3;
  const std::size_t n = 10000;
  ConvolutionOperator op(q, h, n, ConvolutionOperator::Weights::kGrunwaldLetnikov);
  // For 0 < q < 1, c_k < 0 for k >= 1 and sum c_k = 0, so the truncation
  // error at |z| = 1 is bounded by h^-q sum_{k>N} |c_k| = h^-q sum_{k<=N} c_k.
  double bound = 0;
  for (double c : grunwald_letnikov_weights(q, n + 1)) bound += c;
  bound *= std::pow(h, -q);
  for (double omega : {0.1, 1.0, 10.0, 300.0}) {
    const std::complex<double> exact =
        std::pow((1.0 - std::polar(1.0, -omega * h)) / h, q);  // ((1 - e^{-jwh})/h)^q
    EXPECT_LE(std::abs(op.frequency_response(omega) - exact), bound * (1 + 1e-9)) << omega;
  }
}

TEST(ConvolutionOperator, SteadyStateSinusoidMatchesItsFrequencyResponse) {
  // After N samples the output is exactly Re(H e^{j w t}) (finite memory).
  const double q = -0.4;
  const double h = 0.01;
  const std::size_t n = 300;
  ConvolutionOperator op(q, h, n, ConvolutionOperator::Weights::kLubich2);
  op.reset(0.0);
  const double omega = 7.0;
  const std::complex<double> response = op.frequency_response(omega);
  for (std::size_t k = 0; k < 2 * n; ++k) {
    const double t = static_cast<double>(k) * h;
    const double y = op.update(std::cos(omega * t));
    if (k > n) {
      EXPECT_NEAR(y, std::real(response * std::polar(1.0, omega * t)), 1e-12) << k;
    }
  }
}

TEST(ConvolutionOperator, RejectsBadArguments) {
  EXPECT_THROW(ConvolutionOperator(0.5, 0.0, 10, ConvolutionOperator::Weights::kLubich2),
               std::invalid_argument);
  EXPECT_THROW(ConvolutionOperator(0.5, 0.01, 0, ConvolutionOperator::Weights::kLubich2),
               std::invalid_argument);
  EXPECT_THROW(ConvolutionOperator(NAN, 0.01, 5, ConvolutionOperator::Weights::kLubich2),
               std::invalid_argument);
  EXPECT_THROW((void)parse_fractional_method("fancy"), std::invalid_argument);
  EXPECT_EQ(parse_fractional_method("oustaloup"), FractionalMethod::kOustaloup);
}

TEST(OustaloupFilter, MeetsItsStatedAccuracyOnItsBand) {
  // docs/controllers.md: defaults at h = 1 ms, 0.01-300 rad/s.
  const double h = 1e-3;
  for (double q : {-0.9, -0.5, -0.03, 0.03, 0.47, 0.5, 0.9}) {
    OustaloupFilter filter(q, h, {});
    double worst_db = 0;
    double worst_deg = 0;
    for (int i = 0; i <= 400; ++i) {
      const double omega = 0.01 * std::pow(300 / 0.01, i / 400.0);
      const std::complex<double> ratio =
          filter.frequency_response(omega) / std::pow(std::complex<double>(0, omega), q);
      worst_db = std::max(worst_db, std::abs(20 * std::log10(std::abs(ratio))));
      worst_deg = std::max(worst_deg, std::abs(std::arg(ratio)) * 180 / kPi);
    }
    // The sections' staircase departs from the straight q-slope in
    // proportion to q (each section's zero and pole sit q of a spacing
    // apart): docs/controllers.md's 0.059 dB / 0.52 deg at 0.9, 0.033 / 0.30
    // at 0.5, 0.002 / 0.02 at 0.03. Bounds per unit of order: 0.1 dB, 1 deg.
    EXPECT_LT(worst_db, 0.1 * std::abs(q)) << "q = " << q;
    EXPECT_LT(worst_deg, 1.0 * std::abs(q)) << "q = " << q;
  }
}

TEST(OustaloupFilter, UpdateRealisesItsFrequencyResponse) {
  // The time-domain recursion against the analytic response of its sections,
  // on a band whose slowest pole is fast enough for the transient to die.
  OustaloupFilter filter(0.47, 1e-3, {.low_rad_s = 10, .high_rad_s = 3000, .order = 3});
  filter.reset(0);
  const double omega = 100;
  const std::complex<double> response = filter.frequency_response(omega);
  for (int k = 0; k < 20000; ++k) {
    const double t = k * 1e-3;
    const double y = filter.update(std::cos(omega * t));
    if (k > 15000) {
      EXPECT_NEAR(y, std::real(response * std::polar(1.0, omega * t)), 1e-9) << k;
    }
  }
}

TEST(OustaloupFilter, ResetGivesTheSteadyStateOfAConstant) {
  OustaloupFilter filter(-0.5, 1e-3, {});
  filter.reset(2.0);
  const double dc = std::real(filter.frequency_response(0.0)) * 2.0;
  EXPECT_NEAR(filter.update(2.0), dc, 1e-9 * std::abs(dc));
  EXPECT_NEAR(filter.update(2.0), dc, 1e-9 * std::abs(dc));
}

TEST(OustaloupFilter, RejectsOrdersOutsideTheOpenUnitInterval) {
  EXPECT_THROW(OustaloupFilter(1.0, 1e-3, {}), std::invalid_argument);
  EXPECT_THROW(OustaloupFilter(0.5, 1e-3, {.low_rad_s = 10, .high_rad_s = 1}),
               std::invalid_argument);
  EXPECT_THROW(OustaloupFilter(0.5, 1e-3, {.order = 0}), std::invalid_argument);
}

}  // namespace
}  // namespace telecosim::controller
