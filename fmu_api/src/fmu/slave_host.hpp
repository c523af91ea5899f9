#pragma once
/// @file
/// What the FMI 2.0 and FMI 3.0 C APIs do alike around one Slave: the log
/// categories, typed access to the variable values with the bad-value rules,
/// the step bookkeeping and the FMU state bytes. Each API file adds its own
/// state machine, value-reference scheme and C signatures on top
/// (fmi2_functions.cpp, fmi3_functions.cpp). Internal to the framework.
///
/// Bad values (docs/architecture.md, "Bad values"): a non-finite Real is
/// rejected (error, value not stored); a Real or Integer outside [min, max]
/// is clamped to the range with a warning naming the variable and both
/// values.

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "telecosim/fmu/slave.hpp"

namespace telecosim::fmu {

/// How an API spells its FMU state (FMI 2.0 `FMUstate`, FMI 3.0 `FMUState`).
struct StateWords {
  const char* state;        ///< "FMUstate"
  const char* get_and_set;  ///< "canGetAndSetFMUstate"
  const char* serialize;    ///< "canSerializeFMUstate"
};

/// The states in which the standard lets fmiXSet change a variable (FMI 2.0
/// section 4.2.4, FMI 3.0 "what may be set when", the same rule for a CS FMU
/// without Event Mode).
struct Settable {
  bool instantiated = false;
  bool initialization = false;
  bool stepping = false;
};
[[nodiscard]] Settable settable(const Variable& v);

class SlaveHost : public LogSink {
 public:
  /// @param logging_on the instantiation's loggingOn: every category on or off.
  SlaveHost(std::string name, bool logging_on, StateWords words);
  ~SlaveHost() override;
  SlaveHost(const SlaveHost&) = delete;
  SlaveHost& operator=(const SlaveHost&) = delete;

  void attach(std::unique_ptr<Slave> slave);

  [[nodiscard]] const ModelInfo& info() const { return slave_->info(); }
  [[nodiscard]] const std::string& name() const { return name_; }

  /// LogSink: filters fmi2OK messages by category, then emit()s.
  void log(fmi2Status status, std::string_view category, std::string_view message) override;
  void log_error(const char* function, const std::string& message);
  [[nodiscard]] bool calls_logged() const { return log_calls_; }

  /// fmiXSetDebugLogging: n == 0 switches every category.
  fmi2Status set_debug_logging(const char* function, bool on, std::size_t n,
                               const char* const categories[]);

  // Values by variable index (into info().variables()).
  [[nodiscard]] double& real_at(std::size_t index) {
    return slave_->values_.reals[info().slot_of(static_cast<std::int32_t>(index))];
  }
  [[nodiscard]] int& integer_at(std::size_t index) {
    return slave_->values_.integers[info().slot_of(static_cast<std::int32_t>(index))];
  }
  [[nodiscard]] int& boolean_at(std::size_t index) {
    return slave_->values_.booleans[info().slot_of(static_cast<std::int32_t>(index))];
  }
  [[nodiscard]] std::string& string_at(std::size_t index) {
    return slave_->values_.strings[info().slot_of(static_cast<std::int32_t>(index))];
  }
  /// Store a Real: non-finite is rejected (fmi2Error), out of range clamped (fmi2Warning).
  fmi2Status store_real(const char* function, std::size_t index, double value);
  /// Store an Integer, clamped to its range (fmi2Warning).
  fmi2Status store_integer(const char* function, std::size_t index, double value);

  /// Log "variable 'x' (causality, variability) cannot be set in state s".
  fmi2Status not_settable(const char* function, std::size_t index, const char* state);
  fmi2Status not_supported(const char* function, const char* capability);

  // Experiment and stepping.
  /// The experiment of fmi2SetupExperiment / fmi3EnterInitializationMode:
  /// finite times, stop not before start (else logged, fmi2Error).
  fmi2Status setup(const char* function, bool tolerance_defined, double tolerance,
                   double start_time, bool stop_time_defined, double stop_time);
  void enter_initialization() { slave_->DoEnterInitializationMode(); }
  void exit_initialization() { slave_->DoExitInitializationMode(); }
  void terminate() { slave_->DoTerminate(); }
  /// Every variable back to its start, the component to a new instance's state.
  void reset();
  /// Check the communication point and step (finite, h > 0, t = the time
  /// reached, not past stopTime), run DoStep, keep the times. Logs and
  /// returns fmi2Error for a bad call; the discard's message is logged.
  fmi2Status step(const char* function, double t, double h);
  [[nodiscard]] double time() const { return time_s_; }
  [[nodiscard]] double last_successful_time() const { return last_successful_time_s_; }
  [[nodiscard]] bool terminate_requested() const { return terminate_requested_; }

  // The bus terminal (FMI 3.0): the slave's queue of operations to send.
  void connect_bus() { slave_->bus_connected_ = true; }
  [[nodiscard]] std::vector<std::uint8_t>& bus_tx() { return slave_->bus_tx_; }
  void bus_receive(std::span<const std::uint8_t> operations) { slave_->DoBusReceive(operations); }

  // FMU state: the variable values, the times, the API's machine state and
  // the component's own bytes, checked against the model's token on load.
  [[nodiscard]] bool can_get_and_set_state() const {
    return info().definition().capabilities.can_get_and_set_fmu_state;
  }
  [[nodiscard]] bool can_serialize_state() const {
    return info().definition().capabilities.can_serialize_fmu_state;
  }
  // The FMU-state functions of both APIs: a state is a heap object holding
  // the bytes; `function` names the caller in messages; machine states are
  // the API's state bits, at most `highest_state`.
  fmi2Status get_state(const char* function, void** state, unsigned machine_state);
  /// On success *machine_state is the state the bytes record.
  fmi2Status set_state(const char* function, void* state, unsigned highest_state,
                       unsigned* machine_state);
  fmi2Status free_state(const char* function, void** state);
  fmi2Status serialized_size(const char* function, void* state, std::size_t* size);
  fmi2Status serialize(const char* function, void* state, void* out, std::size_t size);
  fmi2Status deserialize(const char* function, const void* in, std::size_t size, void** state,
                         unsigned highest_state);

 protected:
  /// Hand a message that passed the filter to the importer's logger.
  virtual void emit(fmi2Status status, const std::string& category, const std::string& message) = 0;

 private:
  struct ParsedState;
  struct SavedState;
  [[nodiscard]] std::vector<std::byte> capture(unsigned machine_state) const;
  /// @throws std::runtime_error naming what does not match this model.
  void parse(const std::vector<std::byte>& bytes, unsigned highest_state, ParsedState* out) const;
  /// @return the machine state the bytes record. @throws like parse().
  unsigned restore(const std::vector<std::byte>& bytes, unsigned highest_state);
  const SavedState* checked_state(const char* function, const void* state);
  fmi2Status clamp(const char* function, const Variable& v, double& value);
  void set_all_categories(bool on);

  std::string name_;
  StateWords words_;
  std::array<bool, 7> enabled_{};
  bool log_calls_ = false;  ///< enabled_ of logCalls, read on every call
  std::unique_ptr<Slave> slave_;
  ExperimentSetup setup_;
  double time_s_ = 0;
  double last_successful_time_s_ = 0;
  bool terminate_requested_ = false;
};

/// '%' doubled, for loggers that format printf-style (FMI 2.0).
[[nodiscard]] std::string escape_percent(std::string_view message);

}  // namespace telecosim::fmu
