#pragma once
/// @file
/// Base class of a telecosim FMU component. A component declares its variable
/// table (ModelInfo), derives from Slave, overrides a few Do... hooks and
/// defines the two entry points at the bottom of this file. The framework
/// (src/fmu/fmi2_functions.cpp) implements every fmi2 function once for all
/// components: state machine, value-reference and type checks, logging,
/// exception containment, FMU state capture and serialisation.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "fmi2/fmi2FunctionTypes.h"
#include "telecosim/fmu/model_info.hpp"
#include "telecosim/fmu/state_stream.hpp"

namespace telecosim::fmu {

/// Values of every variable of one instance, one vector per base type, in the
/// order of ModelInfo::slot_of. Booleans are stored as fmi2Boolean.
struct ValueStore {
  std::vector<double> reals;
  std::vector<int> integers;
  std::vector<int> booleans;
  std::vector<std::string> strings;

  /// Every variable at its start value (0, false or "" without one).
  [[nodiscard]] static ValueStore at_start(const ModelInfo& info);
};

/// What fmi2Instantiate knows about the new instance.
struct SlaveContext {
  const ModelInfo& info;
  std::string instance_name;
  /// Decoded fmuResourceLocation; empty if the importer passed none.
  std::filesystem::path resource_directory;
};

/// Receives the log messages of a component (implemented by the framework).
class LogSink {
 public:
  virtual ~LogSink() = default;
  virtual void log(fmi2Status status, std::string_view category, std::string_view message) = 0;
};

/// Outcome of one DoStep.
struct StepResult {
  fmi2Status status = fmi2OK;  ///< fmi2OK, fmi2Warning or fmi2Discard
  double reached_time_s = 0;   ///< for a discard: the last time computed correctly
  bool terminate_requested = false;
  std::string message;

  [[nodiscard]] static StepResult ok() { return {}; }
  /// The step was computed only up to `reached_time_s` (FMI 2.0 fmi2Discard).
  [[nodiscard]] static StepResult discard(double reached_time_s, std::string reason,
                                          bool terminate_requested = false) {
    return {fmi2Discard, reached_time_s, terminate_requested, std::move(reason)};
  }
};

/// Setup of the experiment as passed to fmi2SetupExperiment.
struct ExperimentSetup {
  double start_time_s = 0;
  std::optional<double> stop_time_s;
  std::optional<double> tolerance;
};

/// One instance of a component. Not copyable or movable: the C API hands out
/// its address. Hooks may throw; the framework turns any exception into
/// fmi2Error with the exception's text logged under logStatusError.
class Slave {
 public:
  Slave(const Slave&) = delete;
  Slave& operator=(const Slave&) = delete;
  virtual ~Slave() = default;

  [[nodiscard]] const ModelInfo& info() const { return info_; }
  [[nodiscard]] const std::string& instance_name() const { return instance_name_; }
  [[nodiscard]] const std::filesystem::path& resource_directory() const {
    return resource_directory_;
  }

 protected:
  explicit Slave(const SlaveContext& context);

  /// fmi2SetupExperiment. Default: nothing.
  virtual void DoSetupExperiment(const ExperimentSetup& setup);
  /// fmi2EnterInitializationMode: parameters are now final. Default: nothing.
  virtual void DoEnterInitializationMode();
  /// fmi2ExitInitializationMode: compute the initial outputs. Default: nothing.
  virtual void DoExitInitializationMode();
  /// fmi2DoStep: advance from `current_time_s` by `step_size_s` (> 0),
  /// reading inputs and writing outputs through the accessors below.
  virtual StepResult DoStep(double current_time_s, double step_size_s) = 0;
  /// fmi2Terminate. Default: nothing.
  virtual void DoTerminate();
  /// fmi2Reset, after the framework put every variable back to its start.
  /// Must return the component's own state to that of a new instance.
  virtual void DoReset() = 0;
  /// Write the internal state that is not in the variable values (used by
  /// fmi2GetFMUstate and serialisation; called only if the capability is on).
  virtual void DoSaveState(StateWriter& writer) const;
  /// Read back what DoSaveState wrote. The variable values are already
  /// restored when this is called (parameters included).
  virtual void DoLoadState(StateReader& reader);

  /// FMI 3.0 with a bus terminal, in fmi3UpdateDiscreteStates: the LS-BUS
  /// operations the importer delivered in Rx_Data with Rx_Clock active
  /// (docs/fmi-variables.md, "Bus terminal"). Default: ignore them.
  virtual void DoBusReceive(std::span<const std::uint8_t> operations);

  /// Queue LS-BUS operations for Tx_Data; the framework raises Tx_Clock and,
  /// after a step, eventHandlingNeeded. Kept until the importer reads
  /// Tx_Clock: nothing is dropped while it is not connected.
  void bus_send(std::span<const std::uint8_t> operations) {
    bus_tx_.insert(bus_tx_.end(), operations.begin(), operations.end());
  }
  /// Whether the importer runs Event Mode, so that the terminal's data move
  /// (FMI 3.0 eventModeUsed); false in the FMI 2.0 build.
  [[nodiscard]] bool bus_connected() const { return bus_connected_; }

  /// Variable values by value reference.
  /// @throws std::out_of_range if the table has no such variable of the type
  ///         (a component programming error, never an importer input).
  [[nodiscard]] double& real(fmi2ValueReference vr) {
    return values_.reals[slot(VariableType::kReal, vr)];
  }
  [[nodiscard]] int& integer(fmi2ValueReference vr) {
    return values_.integers[slot(VariableType::kInteger, vr)];
  }
  [[nodiscard]] bool boolean(fmi2ValueReference vr) const {
    return values_.booleans[slot(VariableType::kBoolean, vr)] != 0;
  }
  void set_boolean(fmi2ValueReference vr, bool value) {
    values_.booleans[slot(VariableType::kBoolean, vr)] = value ? 1 : 0;
  }
  [[nodiscard]] std::string& string(fmi2ValueReference vr) {
    return values_.strings[slot(VariableType::kString, vr)];
  }

  /// The file the String parameter `vr` names or, when it is empty, the
  /// packaged `resources/<fallback>`.
  /// @throws std::runtime_error naming the parameter if it is empty and the
  ///         importer gave no resource location.
  [[nodiscard]] std::filesystem::path file_or_resource(fmi2ValueReference vr,
                                                       const char* fallback) const;

  /// Log through the importer's logger. Messages with status >= fmi2Warning
  /// always pass; fmi2OK messages only when `category` is enabled.
  void log(fmi2Status status, std::string_view category, std::string_view message) const;

 private:
  friend class SlaveHost;
  [[nodiscard]] std::uint32_t slot(VariableType type, fmi2ValueReference vr) const;

  const ModelInfo& info_;
  std::string instance_name_;
  std::filesystem::path resource_directory_;
  ValueStore values_;
  LogSink* log_sink_ = nullptr;
  std::vector<std::uint8_t> bus_tx_;  ///< operations not yet collected
  bool bus_connected_ = false;
};

/// The component's variable table. Each FMU defines this once.
[[nodiscard]] const ModelInfo& model_info();

/// A new instance of the component. Each FMU defines this once.
/// @throws anything: fmi2Instantiate then logs the reason and returns NULL.
[[nodiscard]] std::unique_ptr<Slave> create_slave(const SlaveContext& context);

}  // namespace telecosim::fmu
