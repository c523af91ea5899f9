#pragma once
/// @file
/// RAII instance of an imported FMI 2.0 Co-Simulation FMU.

#include <cstddef>
#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "telecosim/fmu_import/fmu.hpp"

namespace telecosim::fmu_import {

/// One message the FMU passed to the logger callback.
struct LogRecord {
  fmi2Status status = fmi2OK;
  std::string category;
  std::string message;
};

struct InstanceOptions {
  /// fmi2Instantiate's loggingOn: enables the FMU's debug categories.
  bool logging_on = false;
  /// Called for every message, in addition to keeping the last ones.
  std::function<void(const LogRecord&)> on_log;
  /// Under Isolation::kProcess: the longest one call may take before its host
  /// process is killed and the call fails (fmi2Fatal, naming the function).
  double call_timeout_s = 60;
  /// FMI 3.0: instantiate with eventModeUsed, so that the master drives the
  /// FMU's bus terminals in Event Mode (the calls below). Without it an FMU
  /// whose clocks all belong to FMI-LS-BUS terminals runs with them idle,
  /// and one with other clocks is refused.
  bool event_mode_used = false;
};

class Instance;

/// A saved FMU state (fmi2FMUstate), freed with its instance's FMU.
/// Move-only; valid while the Instance that made it lives.
class FmuState {
 public:
  FmuState() = default;
  FmuState(FmuState&& other) noexcept;
  FmuState& operator=(FmuState&& other) noexcept;
  FmuState(const FmuState&) = delete;
  FmuState& operator=(const FmuState&) = delete;
  ~FmuState();

  [[nodiscard]] bool empty() const { return state_ == nullptr; }

 private:
  friend class Instance;
  const Instance* owner_ = nullptr;
  fmi2FMUstate state_ = nullptr;
};

/// One fmi2Component. The constructor instantiates, the destructor calls
/// fmi2Terminate (if the instance is stepping) and fmi2FreeInstance, in that
/// order, even after errors. Not copyable or movable: the FMU's logger
/// callback holds its address.
///
/// Calls returning fmi2Error/fmi2Fatal throw FmiCallError carrying the
/// function, the instance name and the FMU's last logged error; fmi2Warning
/// is accepted (its message is in log()).
class Instance {
 public:
  /// fmi2Instantiate with the FMU's GUID and resource location.
  /// @throws FmuError with the FMU's logged reason if it returns NULL.
  Instance(std::shared_ptr<const Fmu> fmu, std::string instance_name, InstanceOptions options = {});
  Instance(const Instance&) = delete;
  Instance& operator=(const Instance&) = delete;
  ~Instance();

  [[nodiscard]] const Fmu& fmu() const { return *fmu_; }
  [[nodiscard]] const ModelDescription& description() const { return fmu_->description(); }
  [[nodiscard]] const std::string& name() const { return name_; }
  /// The raw handle, for callers that drive the C API themselves.
  [[nodiscard]] fmi2Component component() const { return component_; }

  void setup_experiment(double start_time_s, std::optional<double> stop_time_s = {},
                        std::optional<double> tolerance = {});
  void enter_initialization_mode();
  void exit_initialization_mode();
  /// fmi2DoStep. @return fmi2OK, fmi2Warning or fmi2Discard. @throws FmiCallError
  fmi2Status do_step(double current_time_s, double step_size_s);
  void terminate();
  void reset();

  void get_reals(std::span<const fmi2ValueReference> vr, std::span<fmi2Real> values) const;
  void set_reals(std::span<const fmi2ValueReference> vr, std::span<const fmi2Real> values);
  void get_integers(std::span<const fmi2ValueReference> vr, std::span<fmi2Integer> values) const;
  void set_integers(std::span<const fmi2ValueReference> vr, std::span<const fmi2Integer> values);
  void get_booleans(std::span<const fmi2ValueReference> vr, std::span<fmi2Boolean> values) const;
  void set_booleans(std::span<const fmi2ValueReference> vr, std::span<const fmi2Boolean> values);

  [[nodiscard]] double get_real(fmi2ValueReference vr) const;
  void set_real(fmi2ValueReference vr, double value);
  [[nodiscard]] int get_integer(fmi2ValueReference vr) const;
  void set_integer(fmi2ValueReference vr, int value);
  [[nodiscard]] bool get_boolean(fmi2ValueReference vr) const;
  void set_boolean(fmi2ValueReference vr, bool value);
  [[nodiscard]] std::string get_string(fmi2ValueReference vr) const;
  void set_string(fmi2ValueReference vr, const std::string& value);

  /// Value reference of the variable `name`, checking its type.
  /// @throws FmuError naming the variable and the FMU if absent or of another type.
  [[nodiscard]] fmi2ValueReference value_reference(std::string_view name, VariableType type) const;
  [[nodiscard]] double get_real(std::string_view name) const;
  void set_real(std::string_view name, double value);

  /// fmi2GetFMUstate / fmi2SetFMUstate. @throws FmuError if not supported.
  [[nodiscard]] FmuState get_state() const;
  void set_state(const FmuState& state);
  /// Serialise a state to bytes / make a state from such bytes.
  [[nodiscard]] std::vector<fmi2Byte> serialize(const FmuState& state) const;
  [[nodiscard]] FmuState deserialize(std::span<const fmi2Byte> bytes) const;

  /// fmi2GetRealStatus(fmi2LastSuccessfulTime), after a discarded step.
  [[nodiscard]] double last_successful_time() const;

  // FMI 3.0 Event Mode, with InstanceOptions::event_mode_used (else these
  // throw FmuError): the calls of FMI-LS-BUS direct communication.
  /// Whether the last do_step returned eventHandlingNeeded.
  [[nodiscard]] bool event_handling_needed() const;
  void enter_event_mode();
  void enter_step_mode();
  /// fmi3UpdateDiscreteStates. @return discreteStatesNeedUpdate.
  bool update_discrete_states();
  /// fmi3GetClock of one output clock (reading lowers it).
  [[nodiscard]] bool get_clock(std::uint32_t vr);
  /// fmi3SetClock of one input clock.
  void set_clock(std::uint32_t vr, bool active);
  /// fmi3GetBinary of one variable, copied.
  [[nodiscard]] std::vector<std::uint8_t> get_binary(std::uint32_t vr) const;
  void set_binary(std::uint32_t vr, std::span<const std::uint8_t> value);

  /// The last messages logged (at most kLogCapacity).
  [[nodiscard]] const std::deque<LogRecord>& log() const { return log_; }
  /// The last message with status >= fmi2Warning, or "".
  [[nodiscard]] std::string last_problem() const;
  static constexpr std::size_t kLogCapacity = 256;

 private:
  static void logger_callback(fmi2ComponentEnvironment env, fmi2String instance_name,
                              fmi2Status status, fmi2String category, fmi2String message, ...);
  /// Throw FmiCallError for fmi2Error/fmi2Fatal (and fmi2Discard unless
  /// allowed); remembers that the instance may no longer be terminated.
  fmi2Status check(fmi2Status status, const char* function, bool discard_allowed = false) const;
  void record(LogRecord record) const;
  /// The FMI 3.0 instance, for the Event Mode calls. @throws FmuError otherwise.
  [[nodiscard]] void* event_mode_instance(const char* function) const;

  std::shared_ptr<const Fmu> fmu_;
  std::string name_;
  InstanceOptions options_;
  std::string resource_uri_;
  fmi2CallbackFunctions callbacks_;
  fmi2Component component_ = nullptr;
  mutable std::deque<LogRecord> log_;
  mutable bool failed_ = false;  ///< an fmi2Error/fmi2Fatal was returned
  bool stepping_ = false;        ///< between exit-initialisation and terminate
  friend class FmuState;
};

}  // namespace telecosim::fmu_import
