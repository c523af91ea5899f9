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
  /// @return "" if valid, else the reason quoting the bad values.
  [[nodiscard]] std::string validate() const;
};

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
///   I_n = I_{n-1} + K_i h/2 (e_n + e_{n-1})               (6, trapezoidal)
///   v_n = alpha v_{n-1} + (1 - alpha)(e_n - e_{n-1}) / h,  alpha = tau_f/(tau_f + h)   (7)
///   u_n = K_p e_n + I_n + K_d v_n                           (8)
///   u_n^sat = sat(u_n; u_min, u_max)                        (9)
///   I_n <- I_n + K_aw h (u_n^sat - u_n)                     (10, back-calculation)
/// The first update starts the integral at 0 and takes e_{-1} = e_0, so
/// there is no derivative kick and I_n is the exact trapezoidal integral
/// from the first sample. Options: conditional integration instead of
/// back-calculation, derivative on measurement.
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
