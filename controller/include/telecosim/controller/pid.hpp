#pragma once
/// @file
/// The baseline PID of the paper, eqs. 5-10, for one axis.

#include <span>
#include <string>
#include <vector>

#include "telecosim/controller/first_order_filter.hpp"
#include "telecosim/controller/loop_settings.hpp"

namespace telecosim::controller {

/// Per-axis gains (the paper's 6x3 parameter state). Table 1 defaults.
struct PidGains {
  double kp = 1.0;     ///< K_p [cmd/unit of error]
  double ki = 3.0;     ///< K_i [cmd/(unit s)]
  double kd = 0.0737;  ///< K_d [cmd s/unit]
  /// delta [unit of error] of the integrator's dead zone (dead_zone()); 0 = off.
  double integral_dead_band = 0;
  /// @return "" if valid, else the reason quoting the bad values.
  [[nodiscard]] std::string validate() const;
};

/// What the integrator integrates: the error shrunk by delta, 0 inside the
/// band |e| <= delta, e -+ delta outside it. Against stiction: an axis that
/// stops within delta of its set point is left there, its integral held,
/// instead of being pushed past the breakaway force again and again (the
/// stick-slip hunt of an integrator). Continuous in e, so the integral
/// does not jump at the band's edge; P and D still see e.
[[nodiscard]] inline double dead_zone(double error, double delta) {
  if (error > delta) return error - delta;
  if (error < -delta) return error + delta;
  return 0.0;
}

/// What one update computed; the paper logs these controller internals.
struct ControllerTerms {
  double proportional = 0;
  double integral = 0;
  double derivative = 0;
  double prediction = 0;      ///< FOPID-P only: filtered predictive term
  double prediction_raw = 0;  ///< FOPID-P only: K_pred Delta (e_n - e_{n-1}) / h
  double unsaturated = 0;     ///< u_n of eq. 8 / 14
  double output = 0;          ///< u_n^sat of eq. 9
  bool saturated = false;
};

/// Parallel PID with first-order filtered derivative (eq. 5), discretised as
///   I_n = I_{n-1} + K_i h/2 (z_n + z_{n-1}),  z = dead_zone(e, delta)   (6, trapezoidal)
///   v_n = alpha v_{n-1} + (1 - alpha)(e_n - e_{n-1}) / h,  alpha = tau_f/(tau_f + h)   (7)
///   u_n = K_p e_n + I_n + K_d v_n                           (8)
///   u_n^sat = sat(u_n; u_min, u_max)                        (9)
///   I_n <- I_n + K_aw h (u_n^sat - u_n)                     (10, back-calculation)
/// The first update starts the integral at 0 and takes e_{-1} = e_0, so
/// there is no derivative kick and I_n is the exact trapezoidal integral
/// from the first sample. delta = 0 (the default) is eq. 6 as written.
/// Options: conditional integration instead of back-calculation, derivative
/// on measurement.
///
/// Real-time safe: update() neither allocates nor throws.
class Pid {
 public:
  /// @throws std::invalid_argument with the reasons from validate().
  Pid(const PidGains& gains, const LoopSettings& settings);

  /// One sample: `error` = e_n, `measurement` = y_n (used only with
  /// derivative_on_measurement). @return u_n^sat.
  [[nodiscard]] double update(double error, double measurement = 0.0);

  /// After update(): the command the valve received, after limits this law
  /// does not see (flow sharing, the slew limit). If it differs from the
  /// output and the error pushes further past it, this sample's integration
  /// (eq. 6) is undone, whatever the anti-windup (none: nothing is undone).
  /// Why not back-calculation toward it: the cut is set by the other axes'
  /// demand, and unwinding toward it would leave the axis without its
  /// integral once the flow returns.
  void track(double applied);

  [[nodiscard]] const ControllerTerms& terms() const { return terms_; }
  /// Forget everything; the next update starts afresh.
  void reset();
  /// Change gains between samples (the integral state is kept).
  /// @throws std::invalid_argument
  void set_gains(const PidGains& gains);
  [[nodiscard]] const PidGains& gains() const { return gains_; }

  void save_state(std::vector<double>& out) const;
  std::size_t load_state(std::span<const double> in);

 private:
  PidGains gains_;
  LoopSettings settings_;
  FirstOrderFilter derivative_filter_;
  double integral_ = 0;          ///< I_n, in output units
  double integration_step_ = 0;  ///< what eq. 6 added in the last update
  double previous_error_ = 0;
  double previous_measurement_ = 0;
  bool started_ = false;
  ControllerTerms terms_;
};

}  // namespace telecosim::controller
