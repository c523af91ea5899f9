#pragma once
/// @file
/// The trial engine shared by `compare --trials`, `tune` and `identify`: a
/// trial is one run of a scenario config with parameter overrides, reduced
/// to numbers where it ran. Trials run in separate FMU instances on a thread
/// pool and, under `mpirun`, spread over the ranks. Results come back in
/// trial order on every rank, so whatever consumes them (an optimiser, a
/// table) is identical for any number of threads or ranks.

#include <atomic>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "telecosim/master/config.hpp"
#include "telecosim/master/csv_table.hpp"
#include "telecosim/master/execution.hpp"

namespace telecosim::master {

struct Trial {
  std::size_t scenario = 0;            ///< index into the engine's scenarios
  std::vector<std::string> overrides;  ///< "component.variable=value", applied in order
  std::filesystem::path results_file;  ///< also write the results CSV here (empty: none)
  std::optional<double> stop_time_s;   ///< replaces the scenario's stop time
};

struct TrialOutcome {
  bool ok = false;
  std::string error;           ///< why the run (or its setup) failed
  double end_time_s = 0;       ///< how far it ran
  std::vector<double> values;  ///< the reducer's numbers (also for a failed run)
};

/// Turns one finished run into numbers, on the worker that ran it. `table`
/// holds the recorded variables up to where the run stopped; `report.ok`
/// says whether it reached the stop time.
using TrialReducer = std::function<std::vector<double>(
    std::size_t scenario, const Config& config, const CsvTable& table, const RunReport& report)>;

/// The engine's distribution on its own, for work that is not a config run
/// (identify's replays): task i runs on one of `jobs` threads of the rank
/// i mod R; outcomes come back in task order on every rank. Collective under
/// MPI: every rank must call it with the same count. A task that throws
/// gives a failed outcome with the exception's message.
[[nodiscard]] std::vector<TrialOutcome> distribute(
    std::size_t count, int jobs, const std::function<TrialOutcome(std::size_t)>& task);

class TrialEngine {
 public:
  /// `jobs` threads per process (0 = every core). Scenario configs are run
  /// without their record.file (a trial may name its own): the reducer sees
  /// the recorded variables in memory.
  TrialEngine(std::vector<Config> scenarios, TrialReducer reducer, int jobs = 0);

  /// Run every trial once; the i-th outcome is the i-th trial's. Collective
  /// under MPI: every rank must call it with the same trials.
  [[nodiscard]] std::vector<TrialOutcome> run(const std::vector<Trial>& trials);

  [[nodiscard]] const std::vector<Config>& scenarios() const { return scenarios_; }
  [[nodiscard]] int jobs() const { return jobs_; }
  /// Worker threads times ranks.
  [[nodiscard]] int workers() const;
  /// Trials run so far on all ranks.
  [[nodiscard]] std::size_t trials_run() const { return trials_run_; }

 private:
  TrialOutcome run_one(const Trial& trial);

  std::vector<Config> scenarios_;
  TrialReducer reducer_;
  int jobs_ = 1;
  std::size_t trials_run_ = 0;
  FmuLibrary fmus_;
};

}  // namespace telecosim::master
