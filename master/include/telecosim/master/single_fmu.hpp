#pragma once
/// @file
/// Runs one FMU alone with its inputs read from a CSV file: how a user tests
/// a component in isolation (`telecosim simulate`).

#include <filesystem>
#include <string>
#include <vector>

#include "telecosim/fmu_import/fmu.hpp"
#include "telecosim/master/csv_table.hpp"
#include "telecosim/master/sim_time.hpp"

namespace telecosim::master {

struct SingleFmuRun {
  std::filesystem::path fmu;
  /// A `time` column (seconds) plus one column per FMU input, named as the
  /// input; values between rows are interpolated linearly or held.
  std::filesystem::path inputs;
  bool hold = false;
  SimDuration start_time{0};
  SimDuration stop_time{0};
  SimDuration step_size{0};
  std::vector<std::string> assignments;  ///< "variable=value", set before initialisation
  std::filesystem::path output;          ///< every output, one row per step
  /// kProcess: the FMU runs in a host process (`--isolation process`).
  fmu_import::Isolation isolation = fmu_import::Isolation::kInProcess;
  double call_timeout_s = 60;
};

/// An inputs table simulate_single can use: read_csv's, with a `time`
/// column, at least one row, finite values and strictly increasing times.
/// @throws std::exception naming the file, line and column.
[[nodiscard]] CsvTable read_inputs_csv(const std::filesystem::path& file);

/// @return the number of steps run. @throws std::exception with the reason.
std::int64_t simulate_single(const SingleFmuRun& run);

}  // namespace telecosim::master
