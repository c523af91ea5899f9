#include "telecosim/controller/loop_settings.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace telecosim::controller {
namespace {

constexpr std::array<std::string_view, 3> kAntiWindupNames{"none", "back_calculation",
                                                           "conditional_integration"};

std::string number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", v);
  return buffer;
}

}  // namespace

std::string_view to_string(AntiWindup strategy) {
  return kAntiWindupNames.at(static_cast<std::size_t>(strategy));
}

AntiWindup parse_anti_windup(std::string_view name) {
  for (std::size_t i = 0; i < kAntiWindupNames.size(); ++i) {
    if (name == kAntiWindupNames[i]) return static_cast<AntiWindup>(i);
  }
  throw std::invalid_argument("unknown anti-windup strategy '" + std::string(name) +
                              "' (valid: none, back_calculation, conditional_integration)");
}

std::string LoopSettings::validate() const {
  std::string problems;
  auto bad = [&](const std::string& what) { problems += (problems.empty() ? "" : "; ") + what; };
  if (!(sample_period_s > 0) || !std::isfinite(sample_period_s)) {
    bad("sample_period_s must be > 0 (got " + number(sample_period_s) + ")");
  }
  if (!(derivative_filter_time_constant_s >= 0) ||
      !std::isfinite(derivative_filter_time_constant_s)) {
    bad("derivative_filter_time_constant_s must be >= 0 (got " +
        number(derivative_filter_time_constant_s) + ")");
  }
  if (!(anti_windup_gain_per_s >= 0) || !std::isfinite(anti_windup_gain_per_s)) {
    bad("anti_windup_gain_per_s must be >= 0 (got " + number(anti_windup_gain_per_s) + ")");
  }
  if (!(output_min < output_max)) {
    bad("output_min " + number(output_min) + " must be < output_max " + number(output_max));
  }
  if (!(prediction_horizon_s >= 0) || !std::isfinite(prediction_horizon_s)) {
    bad("prediction_horizon_s must be >= 0 (got " + number(prediction_horizon_s) + ")");
  }
  if (!(prediction_filter_time_constant_s >= 0) ||
      !std::isfinite(prediction_filter_time_constant_s)) {
    bad("prediction_filter_time_constant_s must be >= 0 (got " +
        number(prediction_filter_time_constant_s) + ")");
  }
  if (fractional.memory_length == 0) bad("memory_length N must be >= 1 (got 0)");
  if (fractional.method == FractionalMethod::kOustaloup) {
    const OustaloupBand& b = fractional.oustaloup;
    if (!(b.low_rad_s > 0) || (b.high_rad_s != 0 && !(b.high_rad_s > b.low_rad_s))) {
      bad("Oustaloup band [" + number(b.low_rad_s) + ", " + number(b.high_rad_s) +
          "] rad/s must satisfy 0 < low < high");
    }
    if (b.order < 1) bad("Oustaloup order must be >= 1 (got " + std::to_string(b.order) + ")");
  }
  return problems;
}

}  // namespace telecosim::controller
