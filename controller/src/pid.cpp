#include "telecosim/controller/pid.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace telecosim::controller {

std::string PidGains::validate() const {
  char buffer[160];
  if (!std::isfinite(kp) || !std::isfinite(ki) || !std::isfinite(kd) || kp < 0 || ki < 0 ||
      kd < 0) {
    std::snprintf(buffer, sizeof buffer, "PID gains must be finite and >= 0 (kp=%g ki=%g kd=%g)",
                  kp, ki, kd);
    return buffer;
  }
  if (!(integral_dead_band >= 0) || !std::isfinite(integral_dead_band)) {
    std::snprintf(buffer, sizeof buffer, "PID integral_dead_band must be finite and >= 0 (got %g)",
                  integral_dead_band);
    return buffer;
  }
  return {};
}

Pid::Pid(const PidGains& gains, const LoopSettings& settings) : settings_(settings) {
  if (const std::string why = settings.validate(); !why.empty()) {
    throw std::invalid_argument("PID settings: " + why);
  }
  set_gains(gains);
  derivative_filter_ =
      FirstOrderFilter(settings.derivative_filter_time_constant_s, settings.sample_period_s);
}

void Pid::set_gains(const PidGains& gains) {
  if (const std::string why = gains.validate(); !why.empty()) throw std::invalid_argument(why);
  gains_ = gains;
}

void Pid::reset() {
  started_ = false;
  integral_ = 0;
  derivative_filter_.reset(0);
  terms_ = {};
}

double Pid::update(double error, double measurement) {
  const double h = settings_.sample_period_s;
  const double integral_before = integral_;
  integration_step_ = 0;
  if (started_) {
    const double delta = gains_.integral_dead_band;
    integration_step_ =
        gains_.ki * 0.5 * h * (dead_zone(error, delta) + dead_zone(previous_error_, delta));
    integral_ += integration_step_;  // (6)
  } else {
    // First sample: the integral from t_0 to t_0 is 0 and e_{-1} = e_0.
    started_ = true;
    previous_error_ = error;
    previous_measurement_ = measurement;
    derivative_filter_.reset(0);
  }
  const double slope = settings_.derivative_on_measurement
                           ? -(measurement - previous_measurement_) / h
                           : (error - previous_error_) / h;
  const double v = derivative_filter_.update(slope);                         // (7)
  double u = gains_.kp * error + integral_ + gains_.kd * v;                  // (8)
  double u_sat = std::clamp(u, settings_.output_min, settings_.output_max);  // (9)
  switch (settings_.anti_windup) {
    case AntiWindup::kBackCalculation:
      // Without integral action there is nothing to unwind: eq. 10 alone
      // would integrate the excess into a bias that K_i e never removes.
      if (gains_.ki > 0) integral_ += settings_.anti_windup_gain_per_s * h * (u_sat - u);  // (10)
      break;
    case AntiWindup::kConditionalIntegration:
      if (u != u_sat && error * (u - u_sat) > 0) {
        integral_ = integral_before;  // freeze: integrating would deepen saturation
        integration_step_ = 0;
        u = gains_.kp * error + integral_ + gains_.kd * v;
        u_sat = std::clamp(u, settings_.output_min, settings_.output_max);
      }
      break;
    case AntiWindup::kNone:
      break;
  }
  previous_error_ = error;
  previous_measurement_ = measurement;
  terms_ = {.proportional = gains_.kp * error,
            .integral = integral_,
            .derivative = gains_.kd * v,
            .unsaturated = u,
            .output = u_sat,
            .saturated = u != u_sat};
  return u_sat;
}

void Pid::track(double applied) {
  const double error = previous_error_;  // e_n of the last update
  if (settings_.anti_windup == AntiWindup::kNone || error * (terms_.output - applied) <= 0) return;
  integral_ -= integration_step_;
  integration_step_ = 0;
  terms_.integral = integral_;
}

void Pid::save_state(std::vector<double>& out) const {
  out.insert(out.end(), {integral_, previous_error_, previous_measurement_,
                         derivative_filter_.output(), started_ ? 1.0 : 0.0});
}

std::size_t Pid::load_state(std::span<const double> in) {
  if (in.size() < 5) throw std::invalid_argument("PID state is truncated");
  integral_ = in[0];
  previous_error_ = in[1];
  previous_measurement_ = in[2];
  derivative_filter_.reset(in[3]);
  started_ = in[4] != 0;
  return 5;
}

}  // namespace telecosim::controller
