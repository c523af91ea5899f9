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

/// Seconds (as written in a config) to nanoseconds, rounded to the nearest.
/// @throws std::invalid_argument for non-finite values or |s| > 9e9 s.
[[nodiscard]] inline SimDuration from_seconds(double seconds) {
  if (!std::isfinite(seconds) || std::abs(seconds) > 9e9) {
    throw std::invalid_argument("time " + std::to_string(seconds) + " s is not representable");
  }
  return SimDuration(static_cast<std::int64_t>(std::llround(seconds * 1e9)));
}

/// Nanoseconds to seconds, as passed to fmi2DoStep.
[[nodiscard]] inline double to_seconds(SimDuration t) {
  return static_cast<double>(t.count()) * 1e-9;
}

}  // namespace telecosim::master
