#pragma once
/// @file
/// Waypoint trajectories (like trajectory_msgs/JointTrajectory): positions
/// and optional velocities per axis at a time from start, read from YAML or
/// CSV, sampled with linear or cubic interpolation.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace telecosim::controller {

struct Waypoint {
  double time_from_start_s = 0;
  std::vector<double> positions;                  ///< one per trajectory axis
  std::optional<std::vector<double>> velocities;  ///< cubic only; default 0
};

struct Trajectory {
  /// Axis names (each one of kAxes), the column order of the waypoints.
  std::vector<std::string> axes;
  std::vector<Waypoint> points;
};

enum class Interpolation { kLinear, kCubic };
[[nodiscard]] std::string_view to_string(Interpolation interpolation);
/// @throws std::invalid_argument listing the valid names.
[[nodiscard]] Interpolation parse_interpolation(std::string_view name);

/// Read a trajectory. `.yaml`/`.yml`:
///   axes: [slew, luff]
///   points:
///     - {time_from_start_s: 0, positions: [0, 0.1]}
///     - {time_from_start_s: 5, positions: [0.5, 0.3], velocities: [0, 0]}
/// `.csv`: a header `time_from_start_s,<axis>,<axis>,...` and one row per point.
/// @throws std::runtime_error naming the file and line: unknown axis,
///   duplicate axis, wrong count, non-finite value, times not strictly
///   increasing, fewer than one point.
[[nodiscard]] Trajectory load_trajectory(const std::filesystem::path& file);

/// Check a trajectory built in code. @throws std::invalid_argument
void validate(const Trajectory& trajectory);

struct Sample {
  double position = 0;
  double velocity = 0;
};

/// Position and velocity of trajectory axis `axis` at time t: held at the
/// first point before it and at the last after it; between points linear, or
/// cubic Hermite through the waypoint velocities (0 where not given).
/// @pre validate(trajectory) passed.
[[nodiscard]] Sample sample(const Trajectory& trajectory, std::size_t axis, double t,
                            Interpolation interpolation);

}  // namespace telecosim::controller
