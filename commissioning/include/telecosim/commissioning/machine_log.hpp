#pragma once
/// @file
/// A machine log for `telecosim identify`: the commands sent and the
/// positions measured, as `telehandler_can.fmu` records them (or any CSV
/// mapped onto the axis contract by a column map), checked row by row.

#include <array>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "telecosim/controller/axes.hpp"

namespace telecosim::commissioning {

/// Where a contract variable is in a log: value = scale * raw + offset.
struct ColumnMapping {
  std::string column;  ///< header name (without " [unit]")
  double scale = 1;
  double offset = 0;
  std::string unit;  ///< the column's unit as the map states it (checked against the header)
};

/// Contract variable ("time", "cmd.slew", "q.luff", "tau_ext.winch",
/// "payload_mass_kg") -> its column. Variables not in the map are found by
/// name: a column called exactly so or ending in ".<name>" ("plant.q.luff").
struct ColumnMap {
  std::filesystem::path file;  ///< for messages (empty: no map)
  std::map<std::string, ColumnMapping> columns;
};

/// Read a column map (docs/identification.md):
///   time: {column: t_ms, scale: 0.001, unit: ms}
///   q.luff: {column: boom_angle, scale: 0.0174533, unit: deg}
/// @throws std::runtime_error naming the file and line.
[[nodiscard]] ColumnMap load_column_map(const std::filesystem::path& file);

struct MachineLog {
  std::filesystem::path file;
  double step_s = 0;  ///< uniform sampling step
  std::vector<double> time_s;
  std::vector<std::size_t> lines;  ///< the file's line of each row
  /// Per axis (controller::kAxes order); an empty vector: not in the log.
  /// The command of row k is held from t_k to t_k+1 (the master records the
  /// command a controller sends at t_k; so does a machine logger).
  std::array<std::vector<double>, controller::kAxisCount> cmd;
  std::array<std::vector<double>, controller::kAxisCount> q;        ///< measured positions
  std::array<std::vector<double>, controller::kAxisCount> tau_ext;  ///< empty: none
  std::vector<double> payload_mass_kg;                              ///< empty: none

  [[nodiscard]] std::size_t rows() const { return time_s.size(); }
  [[nodiscard]] double duration_s() const { return time_s.back() - time_s.front(); }
};

/// Read and check a log. Errors name the file, line and column: a missing
/// time column, a position logged without its command, a column matched
/// twice, a unit that disagrees with the contract's (or with the map), a
/// non-numeric, NaN or infinite cell, time not increasing or not sampled
/// uniformly (1e-6 relative), fewer than two rows, and a log shorter than
/// `minimum_duration_s` (the excitation it should hold).
/// @throws std::runtime_error
[[nodiscard]] MachineLog read_machine_log(const std::filesystem::path& file,
                                          const ColumnMap& map = {},
                                          std::optional<double> minimum_duration_s = {});

}  // namespace telecosim::commissioning
