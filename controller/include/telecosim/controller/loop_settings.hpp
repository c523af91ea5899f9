#pragma once
/// @file
/// Settings shared by every axis of a joint controller (the paper's "global
/// implementation settings": tau_f, K_aw, Delta, h, N, limits).

#include <string>
#include <string_view>

#include "telecosim/controller/fractional_operator.hpp"

namespace telecosim::controller {

/// What keeps the integral from winding up while the output is saturated.
enum class AntiWindup {
  kNone,
  /// Eq. 10: I_n <- I_n + K_aw h (u_sat - u).
  kBackCalculation,
  /// The integral is frozen while the output is saturated and the error
  /// would drive it further into saturation.
  kConditionalIntegration,
};

[[nodiscard]] std::string_view to_string(AntiWindup strategy);
/// @throws std::invalid_argument listing the valid names.
[[nodiscard]] AntiWindup parse_anti_windup(std::string_view name);

struct LoopSettings {
  /// h [s], the controller's sampling period.
  double sample_period_s = 0.01;
  /// tau_f [s] of the derivative filter, eq. 7 (alpha = tau_f / (tau_f + h)).
  /// Also the roll-off of the FOPID-P fractional derivative.
  double derivative_filter_time_constant_s = 0.02;
  /// K_aw [1/s] of the back-calculation, eq. 10.
  double anti_windup_gain_per_s = 5.0;
  AntiWindup anti_windup = AntiWindup::kBackCalculation;
  /// [u_min, u_max] of eq. 9, in drive-command units (-1..1 = full valve).
  double output_min = -1.0;
  double output_max = 1.0;
  /// Differentiate -measurement instead of the error (no kick on set-point
  /// steps). The error path is unchanged.
  bool derivative_on_measurement = false;

  // FOPID-P only.
  /// Delta [s] of the one-step prediction, eq. 13.
  double prediction_horizon_s = 0.005;
  /// Roll-off [s] of the predictive term (an unfiltered derivative otherwise).
  double prediction_filter_time_constant_s = 0.02;
  FractionalSettings fractional;

  /// @return "" if valid, else every problem, naming the setting and value.
  [[nodiscard]] std::string validate() const;

  bool operator==(const LoopSettings&) const = default;
};

}  // namespace telecosim::controller
