#pragma once
/// @file
/// The fractional-order PID with predictive term of the paper (FOPID-P,
/// eqs. 11-14), for one axis, with the corrections DESIGN.md section 6 asks.

#include <span>
#include <string>
#include <vector>

#include "telecosim/controller/first_order_filter.hpp"
#include "telecosim/controller/fractional_operator.hpp"
#include "telecosim/controller/loop_settings.hpp"
#include "telecosim/controller/pid.hpp"

namespace telecosim::controller {

/// Per-axis parameters (the paper's 6x6 state). Table 1 defaults; the paper
/// gives no K_pred, ours is documented in docs/controllers.md.
struct FopidGains {
  double kp = 5.98;
  double ki = 4.38;
  double kd = 0.088;
  double lambda = 1.03;  ///< integral order, any > 0
  double mu = 1.47;      ///< derivative order, any > 0
  double kpred = 0.5;    ///< K_pred of eq. 11
  /// delta of the integral path's dead zone (dead_zone() in pid.hpp); 0 = off.
  double integral_dead_band = 0;
  /// @return "" if valid, else the reason quoting the bad values.
  [[nodiscard]] std::string validate() const;
};

/// u = K_p e + K_i I^lambda e + K_d F D^mu e + K_pred F_p (e^_{n} - e_n), eq. 11,
/// where F and F_p are first-order roll-off filters (tau_f and the
/// prediction time constant), then saturation and anti-windup as the PID.
///
/// How each operator is realised (q_r is the fractional residual order):
/// - Integral: n = max(1, floor(lambda)) exact trapezoidal integrators after
///   a fractional operator of order q_r = n - lambda in (-1, 1):
///   I^1.03 = I^1 o I^0.03 (q_r = -0.03, a fractional integral) and
///   I^0.6 = I^1 o D^0.4 (q_r = +0.4). At least one exact integrator always
///   carries the integral action, so a finite memory N cannot destroy it
///   (a truncated fractional integral alone has a finite DC gain), and the
///   back-calculation acts on the last integrator's state as in eq. 10.
/// - Derivative: m = floor(mu) backward differences (e_n - e_{n-1})/h, then
///   the fractional residual of order mu - m in [0, 1), then the roll-off
///   filter of eq. 7: D^1.47 = D^0.47 o D^1. With lambda = mu = 1 and
///   K_pred = 0 this is exactly the PID of eqs. 6-10.
///   The integral path integrates dead_zone(e, delta), as the PID's.
/// - Prediction, eqs. 13-14: K_pred (e^_n - e_n) = K_pred Delta (e_n - e_{n-1}) / h,
///   a raw derivative, rolled off by F_p.
/// The first update pre-fills every memory with the first sample (no kick:
/// the differences start at 0, the integrators at 0).
///
/// Real-time safe: memory is allocated in the constructor; update() does not
/// allocate or throw. Cost per update: O(N) for the convolution methods,
/// O(1) for kOustaloup.
class FopidP {
 public:
  /// @throws std::invalid_argument with the reasons from validate().
  FopidP(const FopidGains& gains, const LoopSettings& settings);

  [[nodiscard]] double update(double error, double measurement = 0.0);
  /// After update(): the command the valve received. As Pid::track, on the
  /// last integrator's step.
  void track(double applied);
  [[nodiscard]] const ControllerTerms& terms() const { return terms_; }
  void reset();
  /// Change K_p, K_i, K_d, K_pred between samples. The orders are
  /// structural: changing lambda or mu needs a new controller.
  /// @throws std::invalid_argument if an order differs or a gain is invalid.
  void set_gains(const FopidGains& gains);
  [[nodiscard]] const FopidGains& gains() const { return gains_; }

  void save_state(std::vector<double>& out) const;
  std::size_t load_state(std::span<const double> in);

 private:
  FopidGains gains_;
  LoopSettings settings_;
  FractionalOperator integral_residual_;
  FractionalOperator derivative_residual_;
  std::vector<double> integrator_state_;  ///< x_i of each trapezoidal stage
  double integration_step_ = 0;           ///< the last stage's step in the last update
  std::vector<double> integrator_input_;  ///< previous input of each stage
  std::vector<double> difference_input_;  ///< previous input of each difference
  FirstOrderFilter derivative_filter_;
  FirstOrderFilter prediction_filter_;
  double previous_error_ = 0;
  bool started_ = false;
  ControllerTerms terms_;
};

}  // namespace telecosim::controller
