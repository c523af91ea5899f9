#pragma once
/// @file
/// Simulation time as integer nanoseconds: time advances by counting steps,
/// never by summing floating-point increments.

#include <chrono>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace telecosim::master {

using SimDuration = std::chrono::duration<std::int64_t, std::nano>;

/// Largest |time| [s]: the difference of any two stays inside 64-bit
/// nanoseconds (2^63 ns = 9.2e9 s).
inline constexpr double kMaxTimeSeconds = 4e9;

/// Seconds (as written in a config) to nanoseconds, rounded to the nearest.
/// @throws std::invalid_argument for non-finite values or |s| > 4e9 s.
[[nodiscard]] inline SimDuration from_seconds(double seconds) {
  if (!std::isfinite(seconds) || std::abs(seconds) > kMaxTimeSeconds) {
    throw std::invalid_argument("time " + std::to_string(seconds) +
                                " s is not representable (at most 4e9 s in 1 ns steps)");
  }
  return SimDuration(static_cast<std::int64_t>(std::llround(seconds * 1e9)));
}

/// Nanoseconds to seconds, as passed to fmi2DoStep.
[[nodiscard]] inline double to_seconds(SimDuration t) {
  return static_cast<double>(t.count()) * 1e-9;
}

}  // namespace telecosim::master
