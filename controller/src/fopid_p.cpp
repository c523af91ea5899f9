#include "telecosim/controller/fopid_p.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace telecosim::controller {
namespace {

int integrator_count(double lambda) { return std::max(1, static_cast<int>(std::floor(lambda))); }
int difference_count(double mu) { return static_cast<int>(std::floor(mu)); }

const LoopSettings& checked(const LoopSettings& settings) {
  if (const std::string why = settings.validate(); !why.empty()) {
    throw std::invalid_argument("FOPID-P settings: " + why);
  }
  return settings;
}

const FopidGains& checked(const FopidGains& gains) {
  if (const std::string why = gains.validate(); !why.empty()) throw std::invalid_argument(why);
  return gains;
}

}  // namespace

std::string FopidGains::validate() const {
  char buffer[200];
  const bool finite = std::isfinite(kp) && std::isfinite(ki) && std::isfinite(kd) &&
                      std::isfinite(lambda) && std::isfinite(mu) && std::isfinite(kpred);
  if (!finite || kp < 0 || ki < 0 || kd < 0 || kpred < 0) {
    std::snprintf(buffer, sizeof buffer,
                  "FOPID-P gains must be finite and >= 0 (kp=%g ki=%g kd=%g kpred=%g)", kp, ki, kd,
                  kpred);
    return buffer;
  }
  if (!(integral_dead_band >= 0) || !std::isfinite(integral_dead_band)) {
    std::snprintf(buffer, sizeof buffer,
                  "FOPID-P integral_dead_band must be finite and >= 0 (got %g)",
                  integral_dead_band);
    return buffer;
  }
  if (!(lambda > 0) || !(mu > 0) || lambda > 8 || mu > 8) {
    std::snprintf(buffer, sizeof buffer, "FOPID-P orders must be in (0, 8] (lambda=%g mu=%g)",
                  lambda, mu);
    return buffer;
  }
  return {};
}

FopidP::FopidP(const FopidGains& gains, const LoopSettings& settings)
    : gains_(checked(gains)),
      settings_(checked(settings)),
      integral_residual_(integrator_count(gains.lambda) - gains.lambda, settings.sample_period_s,
                         settings.fractional),
      derivative_residual_(gains.mu - difference_count(gains.mu), settings.sample_period_s,
                           settings.fractional),
      integrator_state_(static_cast<std::size_t>(integrator_count(gains.lambda)), 0.0),
      integrator_input_(integrator_state_.size(), 0.0),
      difference_input_(static_cast<std::size_t>(difference_count(gains.mu)), 0.0),
      derivative_filter_(settings.derivative_filter_time_constant_s, settings.sample_period_s),
      prediction_filter_(settings.prediction_filter_time_constant_s, settings.sample_period_s) {}

void FopidP::set_gains(const FopidGains& gains) {
  checked(gains);
  if (gains.lambda != gains_.lambda || gains.mu != gains_.mu) {
    throw std::invalid_argument("FOPID-P orders cannot change while running (lambda " +
                                std::to_string(gains_.lambda) + ", mu " +
                                std::to_string(gains_.mu) + ")");
  }
  gains_ = gains;
}

void FopidP::reset() {
  started_ = false;
  std::fill(integrator_state_.begin(), integrator_state_.end(), 0.0);
  terms_ = {};
}

double FopidP::update(double error, double measurement) {
  const double h = settings_.sample_period_s;
  const bool first = !started_;
  started_ = true;

  // Integral path: fractional residual, then exact trapezoidal integrators.
  // The integral starts now: its residual has an empty (zero) past.
  if (first) integral_residual_.reset(0.0);
  const double last_integrator_before = first ? 0.0 : integrator_state_.back();
  double x = integral_residual_.update(dead_zone(error, gains_.integral_dead_band));
  for (std::size_t i = 0; i < integrator_state_.size(); ++i) {
    if (first) {
      integrator_state_[i] = 0;  // the integral from t_0 to t_0
    } else {
      integrator_state_[i] += 0.5 * h * (x + integrator_input_[i]);
    }
    integrator_input_[i] = x;
    x = integrator_state_[i];
  }
  integration_step_ = integrator_state_.back() - last_integrator_before;

  // Derivative path: backward differences, fractional residual, roll-off.
  double d = settings_.derivative_on_measurement ? -measurement : error;
  for (double& previous : difference_input_) {
    if (first) previous = d;
    const double slope = (d - previous) / h;
    previous = d;
    d = slope;
  }
  if (first) {
    derivative_residual_.reset(d);
    derivative_filter_.reset(0);
    prediction_filter_.reset(0);
    previous_error_ = error;
  }
  const double v = derivative_filter_.update(derivative_residual_.update(d));

  // Prediction, eqs. 13-14: e^_n - e_n = Delta (e_n - e_{n-1}) / h.
  const double prediction_raw =
      gains_.kpred * settings_.prediction_horizon_s * (error - previous_error_) / h;
  const double prediction = prediction_filter_.update(prediction_raw);

  double u = gains_.kp * error + gains_.ki * x + gains_.kd * v + prediction;  // (14)
  double u_sat = std::clamp(u, settings_.output_min, settings_.output_max);
  switch (settings_.anti_windup) {
    case AntiWindup::kBackCalculation:
      if (gains_.ki > 0) {
        integrator_state_.back() += settings_.anti_windup_gain_per_s * h * (u_sat - u) / gains_.ki;
      }
      break;
    case AntiWindup::kConditionalIntegration:
      if (u != u_sat && error * (u - u_sat) > 0) {
        // Freeze the last integrator: integrating would deepen saturation.
        integrator_state_.back() = last_integrator_before;
        integration_step_ = 0;
        u = gains_.kp * error + gains_.ki * integrator_state_.back() + gains_.kd * v + prediction;
        u_sat = std::clamp(u, settings_.output_min, settings_.output_max);
      }
      break;
    case AntiWindup::kNone:
      break;
  }
  previous_error_ = error;
  terms_ = {.proportional = gains_.kp * error,
            .integral = gains_.ki * integrator_state_.back(),
            .derivative = gains_.kd * v,
            .prediction = prediction,
            .prediction_raw = prediction_raw,
            .unsaturated = u,
            .output = u_sat,
            .saturated = u != u_sat};
  return u_sat;
}

void FopidP::track(double applied) {
  const double error = previous_error_;  // e_n of the last update
  if (settings_.anti_windup == AntiWindup::kNone || error * (terms_.output - applied) <= 0) return;
  integrator_state_.back() -= integration_step_;
  integration_step_ = 0;
  terms_.integral = gains_.ki * integrator_state_.back();
}

void FopidP::save_state(std::vector<double>& out) const {
  out.insert(out.end(), integrator_state_.begin(), integrator_state_.end());
  out.insert(out.end(), integrator_input_.begin(), integrator_input_.end());
  out.insert(out.end(), difference_input_.begin(), difference_input_.end());
  out.insert(out.end(), {derivative_filter_.output(), prediction_filter_.output(), previous_error_,
                         started_ ? 1.0 : 0.0});
  integral_residual_.save_state(out);
  derivative_residual_.save_state(out);
}

std::size_t FopidP::load_state(std::span<const double> in) {
  const std::size_t fixed =
      integrator_state_.size() + integrator_input_.size() + difference_input_.size() + 4;
  if (in.size() < fixed) throw std::invalid_argument("FOPID-P state is truncated");
  std::size_t k = 0;
  for (double& v : integrator_state_) v = in[k++];
  for (double& v : integrator_input_) v = in[k++];
  for (double& v : difference_input_) v = in[k++];
  derivative_filter_.reset(in[k++]);
  prediction_filter_.reset(in[k++]);
  previous_error_ = in[k++];
  started_ = in[k++] != 0;
  k += integral_residual_.load_state(in.subspan(k));
  k += derivative_residual_.load_state(in.subspan(k));
  return k;
}

}  // namespace telecosim::controller
