#include "telecosim/controller/reference_signal.hpp"

#include <array>
#include <cmath>
#include <stdexcept>

namespace telecosim::controller {
namespace {

constexpr double kTwoPi = 6.28318530717958647692;
constexpr std::array<std::string_view, 5> kKindNames{"hold", "step", "ramp", "sine", "chirp"};

}  // namespace

std::string_view to_string(SignalKind kind) {
  return kKindNames.at(static_cast<std::size_t>(kind));
}

SignalKind parse_signal_kind(std::string_view name) {
  for (std::size_t i = 0; i < kKindNames.size(); ++i) {
    if (name == kKindNames[i]) return static_cast<SignalKind>(i);
  }
  throw std::invalid_argument("unknown signal kind '" + std::string(name) +
                              "' (valid: hold, step, ramp, sine, chirp)");
}

std::string SignalSpec::validate() const {
  for (double v : {offset, amplitude, start_time_s, duration_s, frequency_hz, end_frequency_hz}) {
    if (!std::isfinite(v)) return "signal parameters must be finite";
  }
  if ((kind == SignalKind::kRamp || kind == SignalKind::kChirp) && !(duration_s > 0)) {
    return "duration_s must be > 0 for a " + std::string(to_string(kind)) + " (got " +
           std::to_string(duration_s) + ")";
  }
  if (frequency_hz < 0 || end_frequency_hz < 0) return "frequencies must be >= 0";
  return {};
}

Sample evaluate(const SignalSpec& s, double t) {
  const double tau = t - s.start_time_s;
  switch (s.kind) {
    case SignalKind::kHold:
      return {s.offset, 0};
    case SignalKind::kStep:
      return {tau >= 0 ? s.offset + s.amplitude : s.offset, 0};
    case SignalKind::kRamp:
      if (tau <= 0) return {s.offset, 0};
      if (tau >= s.duration_s) return {s.offset + s.amplitude, 0};
      return {s.offset + s.amplitude * tau / s.duration_s, s.amplitude / s.duration_s};
    case SignalKind::kSine: {
      if (tau < 0) return {s.offset, 0};
      const double w = kTwoPi * s.frequency_hz;
      return {s.offset + s.amplitude * std::sin(w * tau), s.amplitude * w * std::cos(w * tau)};
    }
    case SignalKind::kChirp: {
      if (tau < 0 || tau > s.duration_s) return {s.offset, 0};
      const double sweep = (s.end_frequency_hz - s.frequency_hz) / s.duration_s;
      const double phase = kTwoPi * (s.frequency_hz * tau + 0.5 * sweep * tau * tau);
      const double frequency = s.frequency_hz + sweep * tau;
      return {s.offset + s.amplitude * std::sin(phase),
              s.amplitude * std::cos(phase) * kTwoPi * frequency};
    }
  }
  return {s.offset, 0};
}

}  // namespace telecosim::controller
