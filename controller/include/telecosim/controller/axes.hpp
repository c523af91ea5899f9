#pragma once
/// @file
/// The joint-space axes shared by the twin, the hardware component and the
/// controllers (DESIGN.md section 4), and how a position error is formed on
/// each kind of axis.

#include <array>
#include <cmath>
#include <optional>
#include <string_view>

namespace telecosim::controller {

enum class AxisKind {
  kRevolute,   ///< angle [rad]; errors by the shortest angular distance
  kPrismatic,  ///< length [m]; errors by direct difference
};

struct AxisInfo {
  std::string_view name;
  AxisKind kind;
  std::string_view unit;
};

/// The seven axes in their fixed order (the order of every per-axis array).
inline constexpr std::array<AxisInfo, 7> kAxes{{
    {"slew", AxisKind::kRevolute, "rad"},
    {"luff", AxisKind::kRevolute, "rad"},
    {"extension", AxisKind::kPrismatic, "m"},
    {"fork", AxisKind::kRevolute, "rad"},
    {"basket", AxisKind::kRevolute, "rad"},
    {"crane", AxisKind::kRevolute, "rad"},
    {"winch", AxisKind::kPrismatic, "m"},
}};
inline constexpr std::size_t kAxisCount = kAxes.size();

/// Index of an axis by name, or nullopt.
[[nodiscard]] inline std::optional<std::size_t> axis_index(std::string_view name) {
  for (std::size_t i = 0; i < kAxisCount; ++i) {
    if (kAxes[i].name == name) return i;
  }
  return std::nullopt;
}

/// `angle_rad` wrapped to (-pi, pi].
[[nodiscard]] inline double shortest_angle(double angle_rad) {
  constexpr double kPi = 3.14159265358979323846;
  double wrapped = std::remainder(angle_rad, 2 * kPi);  // in [-pi, pi]
  if (wrapped <= -kPi) wrapped += 2 * kPi;
  return wrapped;
}

/// e = reference - measured: shortest angle on revolute axes (ref 179 deg,
/// q -179 deg gives +2 deg), plain difference on prismatic ones.
[[nodiscard]] inline double axis_error(AxisKind kind, double reference, double measured) {
  return kind == AxisKind::kRevolute ? shortest_angle(reference - measured) : reference - measured;
}

}  // namespace telecosim::controller
