#pragma once
/// @file
/// The int8 drive vector of the machine's gateway: the one quantisation of a
/// drive command, shared by the twin and the hardware component so that both
/// paths see the same resolution (DESIGN.md section 4). C++17-compatible (the
/// twin's Simbody translation units include it).

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace telecosim::contract {

/// A command in [-1, 1] is sent as round(127 c) clamped to [-127, 127];
/// -128 is reserved ("not sent"). Non-finite commands are sent as 0.
[[nodiscard]] inline std::int8_t quantise_drive(double command) {
  if (!std::isfinite(command)) return 0;
  return static_cast<std::int8_t>(std::clamp(std::lround(127.0 * command), -127L, 127L));
}

/// The fraction of full valve opening a drive value stands for.
[[nodiscard]] inline double drive_fraction(std::int8_t drive) { return drive / 127.0; }

}  // namespace telecosim::contract
