#pragma once
/// @file
/// `telecosim identify`: the twin's parameters from machine logs. Each log's
/// commands are replayed open loop through telehandler_twin.fmu from the
/// logged initial state; Ceres minimises the mismatch of the replayed
/// positions with the logged ones (per axis by default), after a seeded
/// pre-search of the bounds box, with the replays of each finite-difference
/// Jacobian spread over the trial engine's threads and ranks. Standard
/// errors and correlations come from the Jacobian at the optimum; a
/// parameter the logs do not determine keeps its prior (docs/identification.md).

#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "telecosim/commissioning/machine_log.hpp"
#include "telecosim/commissioning/twin_parameter_file.hpp"
#include "telecosim/fmu_import/fmu.hpp"

namespace telecosim::commissioning {

using AxisSeries = std::array<std::vector<double>, controller::kAxisCount>;

/// The twin's answer to a log's commands, at the log's rows.
struct Replay {
  AxisSeries q;          ///< joint-space positions (the model's, unquantised)
  AxisSeries q_encoder;  ///< the FMU's q.<axis> outputs (encoder readings)
};

/// Replay `log` through `twin` (telehandler_twin.fmu) loading
/// `parameter_file`: initial.<axis> is the mean logged position before the
/// axis is first commanded; cmd.*, tau_ext.* and payload_mass_kg follow the
/// log (row k held from t_k to t_k+1). Runs up to `rows` rows (0 = all).
/// @throws std::runtime_error with the twin's message if it rejects the
///         parameters or discards a step.
[[nodiscard]] Replay replay_log(const std::shared_ptr<const fmu_import::Fmu>& twin,
                                const MachineLog& log, const std::filesystem::path& parameter_file,
                                std::size_t rows = 0);

/// Axes a log excites: commanded beyond 5 % at some row, with the position logged.
[[nodiscard]] std::vector<std::size_t> excited_axes(const MachineLog& log);

/// sqrt(mean((q_sim - q_log)^2)) / (max q_log - min q_log) on one axis
/// (shortest angle on revolute axes).
[[nodiscard]] double nrmse(const MachineLog& log, std::size_t axis,
                           const std::vector<double>& simulated);

struct IdentificationOptions {
  std::filesystem::path twin_fmu;  ///< telehandler_twin.fmu
  int jobs = 0;                    ///< threads per process (0 = every core)
  /// One problem for every parameter over every excited axis; default: one
  /// per axis (its parameters against its own positions; the circuit's
  /// parameters, if any, last against all).
  bool joint = false;
  int presearch = 32;       ///< seeded samples of the box (with the prior) before the local fits
  int starts = 2;           ///< local fits from the best samples
  int max_iterations = 30;  ///< Ceres iterations per local fit
  /// Sweeps over the per-axis groups: the second refits each axis with the
  /// others at their identified values (the axes couple through the twin).
  int sweeps = 2;
  double step = 3e-2;  ///< finite-difference step in ln(parameter): a secant over friction's kinks
  /// Half-width in ln(parameter) of the central secant the standard errors
  /// come from (wider than `step`: the valley, not a kink).
  double covariance_step = 0.1;
  double max_relative_error =
      0.05;                 ///< 1-sigma relative standard error to call a parameter identified
  double robust_scale = 0;  ///< Huber threshold on error / range; 0 = plain least squares
  /// The cost compares the replay's drift over this horizon, e(t) - e(t - W),
  /// instead of its absolute error: replayed open loop, an integrating
  /// actuator keeps every offset for good, and where the offset comes from
  /// a stick-slip sequence it jumps with the friction's last digits
  /// (docs/identification.md). 0 = absolute positions.
  double horizon_s = 1.0;
  std::uint64_t seed = 1;
  std::function<void(const std::string&)> progress;  ///< one line per stage (may be empty)
};

struct ParameterEstimate {
  FreeParameter parameter;
  double value = 0;           ///< the result: the fit if identified, else the prior
  double fitted = 0;          ///< the fit's value, identified or not
  double relative_error = 0;  ///< 1-sigma standard error of ln(value) (about relative)
  bool identified = false;
  std::string note;  ///< why it is not identified, or at a bound
};

struct AxisFit {
  std::filesystem::path log;
  std::size_t axis = 0;
  bool held_out = false;
  double nrmse_before = 0;  ///< the prior twin
  double nrmse_after = 0;   ///< the identified twin
};

struct IdentificationResult {
  std::vector<ParameterEstimate> parameters;
  /// Correlation of the fitted parameters (a group's block; 0 across groups).
  std::vector<std::vector<double>> correlation;
  std::vector<AxisFit> fits;
  std::vector<double> values;  ///< the result per parameter (ParameterEstimate::value)
  std::size_t replays = 0;
  double wall_s = 0;
};

class Identifier {
 public:
  /// @throws std::invalid_argument if no log excites any free parameter's axis.
  Identifier(TwinParameterFile base, std::vector<FreeParameter> parameters,
             std::vector<MachineLog> fitting, std::vector<MachineLog> held_out,
             IdentificationOptions options);
  ~Identifier();
  Identifier(const Identifier&) = delete;
  Identifier& operator=(const Identifier&) = delete;

  [[nodiscard]] IdentificationResult run();

  [[nodiscard]] const TwinParameterFile& base() const { return base_; }
  [[nodiscard]] const std::vector<FreeParameter>& parameters() const { return parameters_; }
  [[nodiscard]] const std::vector<MachineLog>& fitting() const { return fitting_; }
  [[nodiscard]] const std::vector<MachineLog>& held_out() const { return held_out_; }

  /// Replay a log with these values of the free parameters.
  [[nodiscard]] Replay replay(const MachineLog& log, const std::vector<double>& values) const;

  /// Replays run so far.
  [[nodiscard]] std::size_t replays() const { return replays_; }

  struct Group;  // the parameters fitted together and the residuals they see

 private:
  /// Residuals of each (values, log) pair of `group`, replays spread over the engine.
  std::vector<std::optional<std::vector<double>>> residuals(
      const Group& group, const std::vector<std::vector<double>>& values);
  friend class ReplayCost;

  TwinParameterFile base_;
  std::vector<FreeParameter> parameters_;
  std::vector<MachineLog> fitting_;
  std::vector<MachineLog> held_out_;
  IdentificationOptions options_;
  std::shared_ptr<const fmu_import::Fmu> twin_;
  std::filesystem::path scratch_;
  std::size_t replays_ = 0;
};

/// The identification report (Markdown): NRMSE per log and axis before and
/// after, on the fitting and held-out logs, and the parameter table.
[[nodiscard]] std::string identification_report(const Identifier& identifier,
                                                const IdentificationResult& result,
                                                const std::string& command);

}  // namespace telecosim::commissioning
