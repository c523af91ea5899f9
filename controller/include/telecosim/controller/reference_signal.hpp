#pragma once
/// @file
/// Analytic set-point signals for one axis (the core of reference.fmu).

#include <string>
#include <string_view>

#include "telecosim/controller/trajectory.hpp"

namespace telecosim::controller {

enum class SignalKind { kHold, kStep, kRamp, kSine, kChirp };
[[nodiscard]] std::string_view to_string(SignalKind kind);
/// @throws std::invalid_argument listing the valid names.
[[nodiscard]] SignalKind parse_signal_kind(std::string_view name);

/// One axis's signal; all times from the start of the simulation.
///   hold:  r = offset
///   step:  r = offset + amplitude for t >= start_time_s
///   ramp:  from offset to offset + amplitude, linearly over duration_s from start_time_s
///   sine:  r = offset + amplitude sin(2 pi f (t - start_time_s)) for t >= start_time_s
///   chirp: linear chirp from frequency_hz to end_frequency_hz over duration_s:
///          r = offset + amplitude sin(2 pi (f0 tau + (f1 - f0) tau^2 / (2 duration))),
///          tau = t - start_time_s in [0, duration_s]; offset outside
struct SignalSpec {
  SignalKind kind = SignalKind::kHold;
  double offset = 0;
  double amplitude = 0;
  double start_time_s = 0;
  double duration_s = 1;
  double frequency_hz = 0.1;
  double end_frequency_hz = 1;
  /// @return "" or the reason (non-finite values, duration <= 0 for ramp and
  ///         chirp, negative frequencies).
  [[nodiscard]] std::string validate() const;
};

/// r(t) and dr/dt(t), both analytic.
[[nodiscard]] Sample evaluate(const SignalSpec& spec, double t);

}  // namespace telecosim::controller
