#pragma once
/// @file
/// Runs a System: the FMI 2.0 call sequence, fixed-step Gauss-Seidel or
/// Jacobi stepping, events, streamed CSV results, real-time pacing.

#include <atomic>
#include <chrono>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "telecosim/master/csv_table.hpp"
#include "telecosim/master/system.hpp"

namespace telecosim::master {

/// The clock real-time pacing reads and sleeps on: steady_clock and
/// clock_nanosleep unless a test substitutes its own.
struct PacingClock {
  std::function<std::chrono::steady_clock::time_point()> now;
  /// Sleeps until the time point or less (a signal may end it early).
  std::function<void(std::chrono::steady_clock::time_point)> sleep_until;
};

struct RunOptions {
  /// Pace each step to wall-clock time divided by this factor (1 = real time).
  std::optional<double> real_time_factor;
  /// nullptr: the system's steady clock.
  const PacingClock* clock = nullptr;
  /// Polled after every step; when set, the run finishes that step,
  /// terminates the FMUs and closes the results (SIGINT/SIGTERM).
  const std::atomic<bool>* stop = nullptr;
  /// When set, the recorded variables (record.variables, decimation) also
  /// go to this table, column "time" first, as read_csv would return the
  /// file; with record.file empty, only here (trials that need no file).
  CsvTable* table = nullptr;
  /// Watches the results as they are recorded (a live view): `columns`
  /// once before the first row (names and units, "time" first), then
  /// `row` for every results row with the deadline misses so far. Called on
  /// the run's thread: they must return at once, never wait for anything.
  struct RowObserver {
    std::function<void(const std::vector<std::string>& names,
                       const std::vector<std::string>& units)>
        columns;
    std::function<void(double time_s, std::span<const double> values, long deadline_misses)> row;
  };
  const RowObserver* observer = nullptr;
  /// Called once after fmi2ExitInitializationMode (e.g. to read the values
  /// the FMUs settled on); an exception ends the run like an FMU error.
  std::function<void(System&)> after_initialisation;
};

struct RunReport {
  bool ok = true;
  std::string error;  ///< names the component, the time and the FMU's reason
  bool interrupted = false;
  std::int64_t steps = 0;
  double end_time_s = 0;
  double last_row_time_s = 0;  ///< time of the last results row (decimation leaves gaps)
  std::size_t rows = 0;
  double wall_time_s = 0;            ///< initialisation and stepping
  double initialisation_time_s = 0;  ///< of which initialisation (to the first row)
  long deadline_misses = 0;
  std::vector<std::string> warnings;  ///< fmi2Warning/discard messages, loop notes
};

/// Call sequence: fmi2SetupExperiment, parameters and start values,
/// fmi2EnterInitializationMode, connected values propagated in stepping
/// order, fmi2ExitInitializationMode, first results row, then per step:
/// event values, inputs from outputs (Gauss-Seidel: each component reads the
/// newest outputs just before it steps; Jacobi: every component reads the
/// outputs of the previous communication point), fmi2DoStep(t_n, h) with
/// t_n = start + n h counted in integer nanoseconds, results row; finally
/// fmi2Terminate. A component's fmi2Discard or fmi2Error ends the run with a
/// report naming it; the results written so far are kept.
[[nodiscard]] RunReport run(System& system, const RunOptions& options = {});

}  // namespace telecosim::master
