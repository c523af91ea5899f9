/// @file
/// The FMI 3.0 Co-Simulation C API, written once for every telecosim
/// component next to the FMI 2.0 one (fmi2_functions.cpp): the same Slave,
/// the same variable table, the same bad-value rules (slave_host.hpp).
/// Compiled into each component's FMI 3.0 binary (telecosim_fmi3_abi).
///
/// How the FMI 2.0 table maps (docs/fmi-variables.md, "FMI 3.0"):
/// - Value references: FMI 3.0 has one namespace for all variables, FMI 2.0
///   one per type. Value reference 0 is the independent variable `time`;
///   the variable at position i of the table (0-based) has i + 1.
/// - Real -> Float64, Integer -> Int32, Boolean -> Boolean, String ->
///   String; every variable is a scalar. A getter or setter of any other
///   type finds no variable.
/// - Event Mode and clocks exist only for a component's FMI-LS-BUS bus
///   terminal (ModelDefinition::bus_terminal): Binary Rx_Data / Tx_Data and
///   triggered clocks Rx_Clock / Tx_Clock after the table's variables. With
///   eventModeUsed, initialisation ends in Event Mode; Tx_Clock is raised when
///   the component queued operations (after a step: eventHandlingNeeded) and
///   falls when read; fmi3UpdateDiscreteStates hands the Rx_Data of an
///   active Rx_Clock to the component (docs/fmi-variables.md, "Bus terminal").
/// - No early return, intermediate update, structural parameters or
///   derivatives: the functions exist (every binary FMU exports the common
///   API) and refuse with a logged reason.
///
/// State machine (FMI 3.0 section 4.2): as data, a mask of allowed states
/// per function; an illegal call logs the function and the state and
/// returns fmi3Error. fmi3Error moves the instance to Terminated (where
/// getters, FMU state, reset and free remain), fmi3Fatal to a state where
/// only fmi3FreeInstance is accepted. A step the component discards (it
/// computed only part of it) returns fmi3Discard with lastSuccessfulTime;
/// the instance then refuses further steps (state kStepDiscarded) until an
/// FMU state is restored or it is reset.

#include <algorithm>
#include <cmath>
#include <exception>
#include <string>
#include <utility>

#include "fmi3/fmi3Functions.h"
#include "slave_host.hpp"
#include "telecosim/fmu/model_description_writer.hpp"
#include "telecosim/fmu/slave.hpp"

namespace telecosim::fmu {

class Fmi3Instance;

namespace {

enum State : unsigned {
  kInstantiated = 1u << 0,
  kInitializationMode = 1u << 1,
  kStepMode = 1u << 2,
  /// Step Mode after a step the component discarded: no more steps.
  kStepDiscarded = 1u << 3,
  kTerminated = 1u << 4,
  kFatal = 1u << 5,
  /// Only with a bus terminal and eventModeUsed; such a component saves no
  /// FMU state, so this bit never has to be restored.
  kEventMode = 1u << 6,
};

const char* state_name(State s) {
  switch (s) {
    case kInstantiated:
      return "Instantiated";
    case kInitializationMode:
      return "Initialization Mode";
    case kStepMode:
      return "Step Mode";
    case kStepDiscarded:
      return "Step Mode after a discarded step (restore an FMU state or reset)";
    case kTerminated:
      return "Terminated";
    case kFatal:
      return "fatal";
    case kEventMode:
      return "Event Mode";
  }
  return "?";
}

constexpr unsigned kAnyButFatal =
    kInstantiated | kInitializationMode | kStepMode | kStepDiscarded | kTerminated | kEventMode;
constexpr unsigned kMaskEnterInitialization = kInstantiated;
constexpr unsigned kMaskExitInitialization = kInitializationMode;
constexpr unsigned kMaskTerminate = kStepMode | kStepDiscarded | kEventMode;
constexpr unsigned kMaskGet =
    kInstantiated | kInitializationMode | kStepMode | kStepDiscarded | kTerminated | kEventMode;
constexpr unsigned kMaskSet = kInstantiated | kInitializationMode | kStepMode | kEventMode;
constexpr unsigned kMaskDoStep = kStepMode;
constexpr unsigned kMaskDerivatives =
    kInitializationMode | kStepMode | kStepDiscarded | kTerminated;
constexpr unsigned kMaskOutputDerivatives = kStepMode | kStepDiscarded | kTerminated;
constexpr unsigned kMaskNever = 0;  ///< functions of capabilities no component has

constexpr std::uint32_t kInstanceMagic = 0x54435333;  // "TCS3"

struct InstanceHandle {
  std::uint32_t magic;
  Fmi3Instance* instance;
};

/// The FMI 3.0 element name of a table type.
const char* fmi3_type(VariableType type) {
  switch (type) {
    case VariableType::kReal:
      return "Float64";
    case VariableType::kInteger:
      return "Int32";
    case VariableType::kBoolean:
      return "Boolean";
    case VariableType::kString:
      return "String";
  }
  return "?";
}

/// What a getter or setter of each FMI 3.0 type addresses.
enum class Access { kFloat64, kInt32, kBoolean, kString, kOther };

}  // namespace

class Fmi3Instance final : public SlaveHost {
 public:
  Fmi3Instance(std::string name, fmi3InstanceEnvironment environment, fmi3LogMessageCallback logger,
               bool logging_on)
      : SlaveHost(std::move(name), logging_on,
                  {"FMUState", "canGetAndSetFMUState", "canSerializeFMUState"}),
        logger_(logger),
        environment_(environment) {}

  void attach_slave(std::unique_ptr<Slave> slave) {
    attach(std::move(slave));
    for (const Variable& v : info().variables()) settable_in_.push_back(settable_states(v));
  }

  [[nodiscard]] InstanceHandle* handle() { return &handle_; }
  void invalidate() { handle_.magic = 0; }

  /// Run `body` if the state allows `function`: fmi3Error -> Terminated,
  /// fmi3Fatal -> fatal (FMI 3.0 section 2.3.1).
  template <typename Body>
  fmi3Status guarded(const char* function, unsigned allowed, Body&& body) {
    if ((state_ & allowed) == 0) {
      log_error(function, std::string("illegal call in state ") + state_name(state_));
      return fail(fmi3Error);
    }
    if (calls_logged()) log(fmi2OK, "logCalls", function);
    try {
      const auto status = static_cast<fmi3Status>(body());
      return status >= fmi3Error ? fail(status) : status;
    } catch (const std::exception& e) {
      log_error(function, e.what());
    } catch (...) {
      log_error(function, "unknown exception");
    }
    return fail(fmi3Error);
  }

  fmi2Status enter_initialization_mode(bool tolerance_defined, double tolerance, double start_time,
                                       bool stop_time_defined, double stop_time) {
    const fmi2Status status = setup("fmi3EnterInitializationMode", tolerance_defined, tolerance,
                                    start_time, stop_time_defined, stop_time);
    if (status != fmi2OK) return status;
    enter_initialization();
    state_ = kInitializationMode;
    return fmi2OK;
  }

  /// eventModeUsed: initialisation then ends in Event Mode and the bus
  /// terminal carries data.
  void use_event_mode() {
    event_mode_used_ = true;
    connect_bus();
  }

  fmi2Status exit_initialization_mode() {
    run_sending([&] { exit_initialization(); });
    state_ = event_mode_used_ ? kEventMode : kStepMode;
    return fmi2OK;
  }

  fmi2Status enter_event_mode() {
    if (!event_mode_used_) {
      log_error("fmi3EnterEventMode", "the instance was created with eventModeUsed = false");
      return fmi2Error;
    }
    state_ = kEventMode;
    return fmi2OK;
  }

  fmi2Status enter_step_mode() {
    state_ = kStepMode;
    return fmi2OK;
  }

  /// The component takes in what Rx_Clock delivered; nothing else is
  /// discrete here, so one call settles the instant for this FMU.
  fmi2Status update_discrete_states(fmi3Boolean* need_update, fmi3Boolean* terminate_simulation,
                                    fmi3Boolean* nominals_changed, fmi3Boolean* values_changed,
                                    fmi3Boolean* next_time_defined, fmi3Float64* next_time) {
    if (rx_clock_) {
      rx_clock_ = false;
      std::vector<std::uint8_t> received;
      received.swap(rx_);
      run_sending([&] { bus_receive(received); });
    }
    auto put = [](fmi3Boolean* out, bool value) {
      if (out != nullptr) *out = value;
    };
    put(need_update, false);
    put(terminate_simulation, terminate_requested());
    put(nominals_changed, false);
    put(values_changed, false);
    put(next_time_defined, false);
    if (next_time != nullptr) *next_time = 0;
    return fmi2OK;
  }

  fmi2Status terminate_instance() {
    terminate();
    state_ = kTerminated;
    return fmi2OK;
  }

  fmi2Status reset_instance() {
    reset();
    clear_bus();
    state_ = kInstantiated;
    return fmi2OK;
  }

  /// The bus member behind an FMI 3.0 value reference, if it is one.
  [[nodiscard]] std::optional<BusMember> bus_member(fmi3ValueReference vr) const {
    if (!info().definition().bus_terminal) return std::nullopt;
    const std::size_t n = info().variables().size();
    for (BusMember m :
         {BusMember::kRxData, BusMember::kRxClock, BusMember::kTxData, BusMember::kTxClock}) {
      if (vr == fmi3_bus_value_reference(n, m)) return m;
    }
    return std::nullopt;
  }

  [[nodiscard]] std::string bus_name(BusMember m) const {
    static constexpr const char* kMember[] = {".Rx_Data", ".Rx_Clock", ".Tx_Data", ".Tx_Clock"};
    return info().definition().bus_terminal->name + kMember[static_cast<std::size_t>(m)];
  }

  bool check_binary_counts(const char* function, const void* vr, std::size_t nvr, const void* sizes,
                           const void* values, std::size_t n_values) {
    if (!check_counts(function, vr, nvr, values, n_values)) return false;
    if (nvr > 0 && sizes == nullptr) {
      log_error(function, "valueSizes is NULL");
      return false;
    }
    return true;
  }

  fmi2Status get_binary(const fmi3ValueReference vr[], std::size_t nvr, std::size_t sizes[],
                        fmi3Binary values[], std::size_t n_values) {
    constexpr const char* kFn = "fmi3GetBinary";
    if (!check_binary_counts(kFn, vr, nvr, sizes, values, n_values)) return fmi2Error;
    for (std::size_t i = 0; i < nvr; ++i) {
      const std::optional<BusMember> m = bus_member(vr[i]);
      if (m != BusMember::kRxData && m != BusMember::kTxData) {
        log_error(kFn, "no Binary variable has value reference " + std::to_string(vr[i]));
        return fmi2Error;
      }
      const std::vector<std::uint8_t>& data = m == BusMember::kTxData ? bus_tx() : rx_;
      sizes[i] = data.size();
      values[i] = data.data();
    }
    return fmi2OK;
  }

  fmi2Status set_binary(const fmi3ValueReference vr[], std::size_t nvr, const std::size_t sizes[],
                        const fmi3Binary values[], std::size_t n_values) {
    constexpr const char* kFn = "fmi3SetBinary";
    if (!check_binary_counts(kFn, vr, nvr, sizes, values, n_values)) return fmi2Error;
    for (std::size_t i = 0; i < nvr; ++i) {
      const std::optional<BusMember> m = bus_member(vr[i]);
      if (m != BusMember::kRxData) {
        log_error(kFn, m ? "'" + bus_name(*m) + "' is an output"
                         : "no Binary input has value reference " + std::to_string(vr[i]));
        return fmi2Error;
      }
      if (state_ != kEventMode) {
        log_error(kFn, "'" + bus_name(*m) + "' is clocked: set it in Event Mode, not in " +
                           state_name(state_));
        return fmi2Error;
      }
      if (sizes[i] > 0 && values[i] == nullptr) {
        log_error(kFn, "'" + bus_name(*m) + "': value is NULL with a size of " +
                           std::to_string(sizes[i]));
        return fmi2Error;
      }
      rx_.assign(values[i], values[i] + sizes[i]);
    }
    return fmi2OK;
  }

  /// Tx_Clock reads active once per raising (the read lowers it).
  fmi2Status get_clock(const fmi3ValueReference vr[], std::size_t nvr, fmi3Clock values[]) {
    constexpr const char* kFn = "fmi3GetClock";
    if (!check_counts(kFn, vr, nvr, values, nvr)) return fmi2Error;
    for (std::size_t i = 0; i < nvr; ++i) {
      const std::optional<BusMember> m = bus_member(vr[i]);
      if (m != BusMember::kTxClock) {
        log_error(kFn, m ? "'" + bus_name(*m) + "' is not an output clock"
                         : "no output clock has value reference " + std::to_string(vr[i]));
        return fmi2Error;
      }
      values[i] = tx_clock_;
      if (tx_clock_) tx_collected_ = true;
      tx_clock_ = false;
    }
    return fmi2OK;
  }

  fmi2Status set_clock(const fmi3ValueReference vr[], std::size_t nvr, const fmi3Clock values[]) {
    constexpr const char* kFn = "fmi3SetClock";
    if (!check_counts(kFn, vr, nvr, values, nvr)) return fmi2Error;
    for (std::size_t i = 0; i < nvr; ++i) {
      const std::optional<BusMember> m = bus_member(vr[i]);
      if (m != BusMember::kRxClock) {
        log_error(kFn, m ? "'" + bus_name(*m) + "' is not an input clock"
                         : "no input clock has value reference " + std::to_string(vr[i]));
        return fmi2Error;
      }
      rx_clock_ = values[i];
    }
    return fmi2OK;
  }

  /// Variable index of an FMI 3.0 value reference (0 = time: -1), or a
  /// logged error for an unknown one or one of another type.
  std::optional<std::ptrdiff_t> find(const char* function, fmi3ValueReference vr, Access access) {
    const auto& variables = info().variables();
    if (vr == kFmi3TimeValueReference) {
      if (access == Access::kFloat64) return -1;
    } else if (vr <= variables.size()) {
      const std::size_t index = vr - fmi3_value_reference(0);
      if (static_cast<int>(variables[index].type) == static_cast<int>(access)) {
        return static_cast<std::ptrdiff_t>(index);
      }
      log_error(function, "value reference " + std::to_string(vr) + " is the " +
                              fmi3_type(variables[index].type) + " variable '" +
                              variables[index].name + "'");
      return std::nullopt;
    }
    log_error(function, "no variable of this type has value reference " + std::to_string(vr));
    return std::nullopt;
  }

  bool check_counts(const char* function, const void* vr, std::size_t nvr, const void* values,
                    std::size_t n_values) {
    if (nvr > 0 && (vr == nullptr || values == nullptr)) {
      log_error(function, "valueReferences or values is NULL with nValueReferences > 0");
      return false;
    }
    if (n_values != nvr) {
      log_error(function, "nValues = " + std::to_string(n_values) + " for " + std::to_string(nvr) +
                              " scalar variables (every variable of this FMU is a scalar)");
      return false;
    }
    return true;
  }

  template <typename T>
  fmi2Status get(const char* function, Access access, const fmi3ValueReference vr[],
                 std::size_t nvr, T out[], std::size_t n_values) {
    if (!check_counts(function, vr, nvr, out, n_values)) return fmi2Error;
    for (std::size_t i = 0; i < nvr; ++i) {
      const auto found = find(function, vr[i], access);
      if (!found) return fmi2Error;
      if (*found < 0) {
        if constexpr (std::is_same_v<T, fmi3Float64>) out[i] = time();
        continue;
      }
      const auto index = static_cast<std::size_t>(*found);
      if constexpr (std::is_same_v<T, fmi3Float64>) {
        out[i] = real_at(index);
      } else if constexpr (std::is_same_v<T, fmi3Int32>) {
        out[i] = integer_at(index);
      } else if constexpr (std::is_same_v<T, fmi3Boolean>) {
        out[i] = boolean_at(index) != 0;
      } else if constexpr (std::is_same_v<T, fmi3String>) {
        out[i] = string_at(index).c_str();
      }
    }
    return fmi2OK;
  }

  template <typename T>
  fmi2Status set(const char* function, Access access, const fmi3ValueReference vr[],
                 std::size_t nvr, const T values[], std::size_t n_values) {
    if (!check_counts(function, vr, nvr, values, n_values)) return fmi2Error;
    fmi2Status status = fmi2OK;
    for (std::size_t i = 0; i < nvr; ++i) {
      const auto found = find(function, vr[i], access);
      if (!found) return fmi2Error;
      if (*found < 0) {
        log_error(function, "the independent variable 'time' cannot be set");
        return fmi2Error;
      }
      const auto index = static_cast<std::size_t>(*found);
      if ((settable_in_[index] & state_) == 0) {
        return not_settable(function, index, state_name(state_));
      }
      if constexpr (std::is_same_v<T, fmi3Float64>) {
        const fmi2Status stored = store_real(function, index, values[i]);
        if (stored == fmi2Error) return stored;
        status = std::max(status, stored);
      } else if constexpr (std::is_same_v<T, fmi3Int32>) {
        status = std::max(status, store_integer(function, index, values[i]));
      } else if constexpr (std::is_same_v<T, fmi3Boolean>) {
        boolean_at(index) = values[i] ? 1 : 0;
      } else if constexpr (std::is_same_v<T, fmi3String>) {
        if (values[i] == nullptr) {
          log_error(function, "variable '" + info().variables()[index].name + "': value is NULL");
          return fmi2Error;
        }
        string_at(index) = values[i];
      }
    }
    return status;
  }

  /// A getter or setter of a type this FMU has no variable of.
  fmi2Status no_variables(const char* function, std::size_t nvr) {
    if (nvr == 0) return fmi2OK;
    log_error(function, std::string("this FMU has no variables of this type"));
    return fmi2Error;
  }

  fmi2Status do_step(double t, double h, fmi3Boolean* event_handling_needed,
                     fmi3Boolean* terminate_simulation, fmi3Boolean* early_return,
                     fmi3Float64* last_successful) {
    constexpr const char* kFn = "fmi3DoStep";
    if (event_handling_needed == nullptr || terminate_simulation == nullptr ||
        early_return == nullptr || last_successful == nullptr) {
      log_error(kFn, "an output argument is NULL");
      return fmi2Error;
    }
    const fmi2Status status = run_sending([&] { return step(kFn, t, h); });
    *event_handling_needed = event_mode_used_ && tx_clock_;
    *early_return = fmi3False;
    *terminate_simulation = terminate_requested();
    *last_successful = last_successful_time();
    if (status == fmi2Discard) state_ = kStepDiscarded;
    return status;
  }

  fmi2Status get_state(fmi3FMUState* state) {
    return SlaveHost::get_state("fmi3GetFMUState", state, state_);
  }
  fmi2Status set_state(fmi3FMUState state) {
    unsigned restored = state_;
    const fmi2Status status = SlaveHost::set_state("fmi3SetFMUState", state, kFatal, &restored);
    state_ = static_cast<State>(restored);
    return status;
  }
  fmi2Status free_state(fmi3FMUState* state) {
    return SlaveHost::free_state("fmi3FreeFMUState", state);
  }
  fmi2Status serialized_size(fmi3FMUState state, std::size_t* size) {
    return SlaveHost::serialized_size("fmi3SerializedFMUStateSize", state, size);
  }
  fmi2Status serialize(fmi3FMUState state, fmi3Byte out[], std::size_t size) {
    return SlaveHost::serialize("fmi3SerializeFMUState", state, out, size);
  }
  fmi2Status deserialize(const fmi3Byte in[], std::size_t size, fmi3FMUState* state) {
    return SlaveHost::deserialize("fmi3DeserializeFMUState", in, size, state, kFatal);
  }

 protected:
  void emit(fmi2Status status, const std::string& category, const std::string& message) override {
    if (logger_ != nullptr) {
      logger_(environment_, static_cast<fmi3Status>(status), category.c_str(), message.c_str());
    }
  }

 private:
  /// Run component code that may queue operations: what the importer
  /// collected (read Tx_Clock) goes first, and Tx_Clock then tells whether
  /// anything waits.
  template <typename Body>
  auto run_sending(Body&& body) -> decltype(body()) {
    if (tx_collected_) {
      bus_tx().clear();
      tx_collected_ = false;
    }
    struct Raise {
      Fmi3Instance& self;
      ~Raise() { self.tx_clock_ = !self.bus_tx().empty(); }
    } raise{*this};
    return body();
  }

  void clear_bus() {
    bus_tx().clear();
    rx_.clear();
    rx_clock_ = tx_clock_ = tx_collected_ = false;
  }

  fmi3Status fail(fmi3Status status) {
    state_ = status == fmi3Fatal || state_ == kFatal ? kFatal : kTerminated;
    return status;
  }

  /// FMI 3.0 "what may be set when" for a CS FMU without Event Mode:
  /// inputs and tunable parameters also in Step Mode.
  [[nodiscard]] static unsigned settable_states(const Variable& v) {
    const Settable can = settable(v);
    return (can.instantiated ? kInstantiated : 0u) |
           (can.initialization ? kInitializationMode : 0u) |
           (can.stepping ? kStepMode | kEventMode : 0u);
  }

  InstanceHandle handle_{kInstanceMagic, this};
  fmi3LogMessageCallback logger_;
  fmi3InstanceEnvironment environment_;
  std::vector<unsigned> settable_in_;  ///< per variable: states allowing fmi3Set<Type>
  State state_ = kInstantiated;
  bool event_mode_used_ = false;
  std::vector<std::uint8_t> rx_;  ///< Rx_Data as last set
  bool rx_clock_ = false;         ///< Rx_Clock set active, not yet updated
  bool tx_clock_ = false;         ///< Tx_Clock raised, not yet read
  bool tx_collected_ = false;     ///< Tx_Clock read: Tx_Data may go
};

namespace {

Fmi3Instance* instance_of(fmi3Instance c) {
  const auto* handle = static_cast<const InstanceHandle*>(c);
  return handle != nullptr && handle->magic == kInstanceMagic ? handle->instance : nullptr;
}

template <typename Body>
fmi3Status call(fmi3Instance c, const char* function, unsigned allowed, Body&& body) {
  Fmi3Instance* instance = instance_of(c);
  if (instance == nullptr) return fmi3Error;
  return instance->guarded(function, allowed, [&] { return body(*instance); });
}

/// The functions of capabilities this FMU does not have: allowed nowhere
/// it could be, refused with the capability named.
fmi3Status unsupported(fmi3Instance c, const char* function, unsigned allowed,
                       const char* capability) {
  return call(c, function, allowed,
              [&](Fmi3Instance& i) { return i.not_supported(function, capability); });
}

int g_instances_alive = 0;  // only consulted for canBeInstantiatedOnlyOncePerProcess

}  // namespace
}  // namespace telecosim::fmu

using telecosim::fmu::Fmi3Instance;
namespace fmu = telecosim::fmu;
using fmu::Access;

extern "C" {

const char* fmi3GetVersion(void) { return fmi3Version; }

fmi3Status fmi3SetDebugLogging(fmi3Instance instance, fmi3Boolean loggingOn, size_t nCategories,
                               const fmi3String categories[]) {
  return fmu::call(instance, "fmi3SetDebugLogging", fmu::kAnyButFatal, [&](Fmi3Instance& i) {
    return i.set_debug_logging("fmi3SetDebugLogging", loggingOn, nCategories, categories);
  });
}

fmi3Instance fmi3InstantiateModelExchange(fmi3String, fmi3String, fmi3String, fmi3Boolean,
                                          fmi3Boolean, fmi3InstanceEnvironment environment,
                                          fmi3LogMessageCallback logMessage) {
  if (logMessage != nullptr) {
    logMessage(environment, fmi3Error, "logStatusError",
               "fmi3InstantiateModelExchange: this is a Co-Simulation FMU only");
  }
  return nullptr;
}

fmi3Instance fmi3InstantiateScheduledExecution(fmi3String, fmi3String, fmi3String, fmi3Boolean,
                                               fmi3Boolean, fmi3InstanceEnvironment environment,
                                               fmi3LogMessageCallback logMessage,
                                               fmi3ClockUpdateCallback, fmi3LockPreemptionCallback,
                                               fmi3UnlockPreemptionCallback) {
  if (logMessage != nullptr) {
    logMessage(environment, fmi3Error, "logStatusError",
               "fmi3InstantiateScheduledExecution: this is a Co-Simulation FMU only");
  }
  return nullptr;
}

fmi3Instance fmi3InstantiateCoSimulation(
    fmi3String instanceName, fmi3String instantiationToken, fmi3String resourcePath,
    fmi3Boolean /*visible*/, fmi3Boolean loggingOn, fmi3Boolean eventModeUsed,
    fmi3Boolean /*earlyReturnAllowed: this FMU never returns early*/,
    const fmi3ValueReference /*requiredIntermediateVariables*/[],
    size_t nRequiredIntermediateVariables, fmi3InstanceEnvironment instanceEnvironment,
    fmi3LogMessageCallback logMessage, fmi3IntermediateUpdateCallback /*intermediateUpdate*/) {
  auto fail = [&](const std::string& why) -> fmi3Instance {
    if (logMessage != nullptr) {
      logMessage(instanceEnvironment, fmi3Error, "logStatusError",
                 ("fmi3InstantiateCoSimulation: " + why).c_str());
    }
    return nullptr;
  };
  try {
    const fmu::ModelInfo& info = fmu::model_info();
    if (instanceName == nullptr || instanceName[0] == '\0') {
      return fail("instanceName is NULL or empty");
    }
    if (instantiationToken == nullptr || info.guid() != instantiationToken) {
      return fail("instantiationToken mismatch: this binary is " + info.guid() +
                  ", the importer expects " +
                  (instantiationToken != nullptr ? instantiationToken : "NULL") +
                  " (modelDescription.xml and binary are from different builds)");
    }
    if (eventModeUsed && !info.definition().bus_terminal) {
      return fail("eventModeUsed = true, but model '" + info.definition().model_name +
                  "' has no Event Mode (hasEventMode=\"false\")");
    }
    if (nRequiredIntermediateVariables > 0) {
      return fail(
          "intermediate variables requested, but this FMU provides no intermediate "
          "update (providesIntermediateUpdate=\"false\")");
    }
    if (info.definition().capabilities.can_be_instantiated_only_once_per_process &&
        fmu::g_instances_alive > 0) {
      return fail("this FMU can be instantiated only once per process");
    }
    std::filesystem::path resources;
    if (resourcePath != nullptr && resourcePath[0] != '\0') resources = resourcePath;
    auto instance =
        std::make_unique<Fmi3Instance>(instanceName, instanceEnvironment, logMessage, loggingOn);
    instance->attach_slave(fmu::create_slave({info, instanceName, resources}));
    if (eventModeUsed) instance->use_event_mode();
    ++fmu::g_instances_alive;
    return instance.release()->handle();
  } catch (const std::exception& e) {
    return fail(e.what());
  } catch (...) {
    return fail("unknown exception");
  }
}

void fmi3FreeInstance(fmi3Instance instance) {
  Fmi3Instance* i = fmu::instance_of(instance);
  if (i == nullptr) return;
  i->invalidate();
  --fmu::g_instances_alive;
  delete i;
}

fmi3Status fmi3EnterInitializationMode(fmi3Instance instance, fmi3Boolean toleranceDefined,
                                       fmi3Float64 tolerance, fmi3Float64 startTime,
                                       fmi3Boolean stopTimeDefined, fmi3Float64 stopTime) {
  return fmu::call(instance, "fmi3EnterInitializationMode", fmu::kMaskEnterInitialization,
                   [&](Fmi3Instance& i) {
                     return i.enter_initialization_mode(toleranceDefined, tolerance, startTime,
                                                        stopTimeDefined, stopTime);
                   });
}

fmi3Status fmi3ExitInitializationMode(fmi3Instance instance) {
  return fmu::call(instance, "fmi3ExitInitializationMode", fmu::kMaskExitInitialization,
                   [](Fmi3Instance& i) { return i.exit_initialization_mode(); });
}

fmi3Status fmi3EnterEventMode(fmi3Instance instance) {
  return fmu::call(instance, "fmi3EnterEventMode", fmu::kStepMode,
                   [](Fmi3Instance& i) { return i.enter_event_mode(); });
}

fmi3Status fmi3Terminate(fmi3Instance instance) {
  return fmu::call(instance, "fmi3Terminate", fmu::kMaskTerminate,
                   [](Fmi3Instance& i) { return i.terminate_instance(); });
}

fmi3Status fmi3Reset(fmi3Instance instance) {
  return fmu::call(instance, "fmi3Reset", fmu::kAnyButFatal,
                   [](Fmi3Instance& i) { return i.reset_instance(); });
}

#define TELECOSIM_FMI3_TYPED(Type, access)                                                   \
  fmi3Status fmi3Get##Type(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, \
                           fmi3##Type values[], size_t nValues) {                            \
    return fmu::call(instance, "fmi3Get" #Type, fmu::kMaskGet, [&](Fmi3Instance& i) {        \
      return i.get("fmi3Get" #Type, access, vr, nvr, values, nValues);                       \
    });                                                                                      \
  }                                                                                          \
  fmi3Status fmi3Set##Type(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, \
                           const fmi3##Type values[], size_t nValues) {                      \
    return fmu::call(instance, "fmi3Set" #Type, fmu::kMaskSet, [&](Fmi3Instance& i) {        \
      return i.set("fmi3Set" #Type, access, vr, nvr, values, nValues);                       \
    });                                                                                      \
  }
TELECOSIM_FMI3_TYPED(Float64, Access::kFloat64)
TELECOSIM_FMI3_TYPED(Int32, Access::kInt32)
TELECOSIM_FMI3_TYPED(Boolean, Access::kBoolean)
TELECOSIM_FMI3_TYPED(String, Access::kString)
#undef TELECOSIM_FMI3_TYPED

// Types the variable tables do not use: any value reference is unknown.
#define TELECOSIM_FMI3_ABSENT(Type)                                                          \
  fmi3Status fmi3Get##Type(fmi3Instance instance, const fmi3ValueReference[], size_t nvr,    \
                           fmi3##Type[], size_t) {                                           \
    return fmu::call(instance, "fmi3Get" #Type, fmu::kMaskGet,                               \
                     [&](Fmi3Instance& i) { return i.no_variables("fmi3Get" #Type, nvr); }); \
  }                                                                                          \
  fmi3Status fmi3Set##Type(fmi3Instance instance, const fmi3ValueReference[], size_t nvr,    \
                           const fmi3##Type[], size_t) {                                     \
    return fmu::call(instance, "fmi3Set" #Type, fmu::kMaskSet,                               \
                     [&](Fmi3Instance& i) { return i.no_variables("fmi3Set" #Type, nvr); }); \
  }
TELECOSIM_FMI3_ABSENT(Float32)
TELECOSIM_FMI3_ABSENT(Int8)
TELECOSIM_FMI3_ABSENT(UInt8)
TELECOSIM_FMI3_ABSENT(Int16)
TELECOSIM_FMI3_ABSENT(UInt16)
TELECOSIM_FMI3_ABSENT(UInt32)
TELECOSIM_FMI3_ABSENT(Int64)
TELECOSIM_FMI3_ABSENT(UInt64)
#undef TELECOSIM_FMI3_ABSENT

fmi3Status fmi3GetBinary(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr,
                         size_t valueSizes[], fmi3Binary values[], size_t nValues) {
  return fmu::call(instance, "fmi3GetBinary", fmu::kMaskGet, [&](Fmi3Instance& i) {
    return i.get_binary(vr, nvr, valueSizes, values, nValues);
  });
}

fmi3Status fmi3SetBinary(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr,
                         const size_t valueSizes[], const fmi3Binary values[], size_t nValues) {
  return fmu::call(instance, "fmi3SetBinary", fmu::kMaskSet, [&](Fmi3Instance& i) {
    return i.set_binary(vr, nvr, valueSizes, values, nValues);
  });
}

fmi3Status fmi3GetClock(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr,
                        fmi3Clock values[]) {
  return fmu::call(instance, "fmi3GetClock", fmu::kEventMode,
                   [&](Fmi3Instance& i) { return i.get_clock(vr, nvr, values); });
}

fmi3Status fmi3SetClock(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr,
                        const fmi3Clock values[]) {
  return fmu::call(instance, "fmi3SetClock", fmu::kEventMode,
                   [&](Fmi3Instance& i) { return i.set_clock(vr, nvr, values); });
}

fmi3Status fmi3GetNumberOfVariableDependencies(fmi3Instance instance, fmi3ValueReference, size_t*) {
  return fmu::unsupported(instance, "fmi3GetNumberOfVariableDependencies", fmu::kMaskGet,
                          "providesPerElementDependencies=false");
}

fmi3Status fmi3GetVariableDependencies(fmi3Instance instance, fmi3ValueReference, size_t[],
                                       fmi3ValueReference[], size_t[], fmi3DependencyKind[],
                                       size_t) {
  return fmu::unsupported(instance, "fmi3GetVariableDependencies", fmu::kMaskGet,
                          "providesPerElementDependencies=false");
}

fmi3Status fmi3GetFMUState(fmi3Instance instance, fmi3FMUState* FMUState) {
  return fmu::call(instance, "fmi3GetFMUState", fmu::kAnyButFatal,
                   [&](Fmi3Instance& i) { return i.get_state(FMUState); });
}

fmi3Status fmi3SetFMUState(fmi3Instance instance, fmi3FMUState FMUState) {
  return fmu::call(instance, "fmi3SetFMUState", fmu::kAnyButFatal,
                   [&](Fmi3Instance& i) { return i.set_state(FMUState); });
}

fmi3Status fmi3FreeFMUState(fmi3Instance instance, fmi3FMUState* FMUState) {
  return fmu::call(instance, "fmi3FreeFMUState", fmu::kAnyButFatal,
                   [&](Fmi3Instance& i) { return i.free_state(FMUState); });
}

fmi3Status fmi3SerializedFMUStateSize(fmi3Instance instance, fmi3FMUState FMUState, size_t* size) {
  return fmu::call(instance, "fmi3SerializedFMUStateSize", fmu::kAnyButFatal,
                   [&](Fmi3Instance& i) { return i.serialized_size(FMUState, size); });
}

fmi3Status fmi3SerializeFMUState(fmi3Instance instance, fmi3FMUState FMUState,
                                 fmi3Byte serializedState[], size_t size) {
  return fmu::call(instance, "fmi3SerializeFMUState", fmu::kAnyButFatal,
                   [&](Fmi3Instance& i) { return i.serialize(FMUState, serializedState, size); });
}

fmi3Status fmi3DeserializeFMUState(fmi3Instance instance, const fmi3Byte serializedState[],
                                   size_t size, fmi3FMUState* FMUState) {
  return fmu::call(instance, "fmi3DeserializeFMUState", fmu::kAnyButFatal,
                   [&](Fmi3Instance& i) { return i.deserialize(serializedState, size, FMUState); });
}

fmi3Status fmi3GetDirectionalDerivative(fmi3Instance instance, const fmi3ValueReference[], size_t,
                                        const fmi3ValueReference[], size_t, const fmi3Float64[],
                                        size_t, fmi3Float64[], size_t) {
  return fmu::unsupported(instance, "fmi3GetDirectionalDerivative", fmu::kMaskDerivatives,
                          "providesDirectionalDerivatives=false");
}

fmi3Status fmi3GetAdjointDerivative(fmi3Instance instance, const fmi3ValueReference[], size_t,
                                    const fmi3ValueReference[], size_t, const fmi3Float64[], size_t,
                                    fmi3Float64[], size_t) {
  return fmu::unsupported(instance, "fmi3GetAdjointDerivative", fmu::kMaskDerivatives,
                          "providesAdjointDerivatives=false");
}

fmi3Status fmi3EnterConfigurationMode(fmi3Instance instance) {
  return fmu::unsupported(instance, "fmi3EnterConfigurationMode", fmu::kInstantiated,
                          "no structural parameters");
}

fmi3Status fmi3ExitConfigurationMode(fmi3Instance instance) {
  return fmu::unsupported(instance, "fmi3ExitConfigurationMode", fmu::kMaskNever,
                          "no structural parameters");
}

#define TELECOSIM_FMI3_CLOCK_FUNCTION(name, ...)                                            \
  fmi3Status name(fmi3Instance instance, const fmi3ValueReference[], size_t, __VA_ARGS__) { \
    return fmu::unsupported(instance, #name, fmu::kMaskNever, "no clocks");                 \
  }
TELECOSIM_FMI3_CLOCK_FUNCTION(fmi3GetIntervalDecimal, fmi3Float64[], fmi3IntervalQualifier[])
TELECOSIM_FMI3_CLOCK_FUNCTION(fmi3GetIntervalFraction, fmi3UInt64[], fmi3UInt64[],
                              fmi3IntervalQualifier[])
TELECOSIM_FMI3_CLOCK_FUNCTION(fmi3GetShiftDecimal, fmi3Float64[])
TELECOSIM_FMI3_CLOCK_FUNCTION(fmi3GetShiftFraction, fmi3UInt64[], fmi3UInt64[])
TELECOSIM_FMI3_CLOCK_FUNCTION(fmi3SetIntervalDecimal, const fmi3Float64[])
TELECOSIM_FMI3_CLOCK_FUNCTION(fmi3SetIntervalFraction, const fmi3UInt64[], const fmi3UInt64[])
TELECOSIM_FMI3_CLOCK_FUNCTION(fmi3SetShiftDecimal, const fmi3Float64[])
TELECOSIM_FMI3_CLOCK_FUNCTION(fmi3SetShiftFraction, const fmi3UInt64[], const fmi3UInt64[])
#undef TELECOSIM_FMI3_CLOCK_FUNCTION

fmi3Status fmi3EvaluateDiscreteStates(fmi3Instance instance) {
  return fmu::unsupported(instance, "fmi3EvaluateDiscreteStates", fmu::kMaskNever,
                          "providesEvaluateDiscreteStates=false");
}

fmi3Status fmi3UpdateDiscreteStates(fmi3Instance instance, fmi3Boolean* discreteStatesNeedUpdate,
                                    fmi3Boolean* terminateSimulation,
                                    fmi3Boolean* nominalsOfContinuousStatesChanged,
                                    fmi3Boolean* valuesOfContinuousStatesChanged,
                                    fmi3Boolean* nextEventTimeDefined, fmi3Float64* nextEventTime) {
  return fmu::call(instance, "fmi3UpdateDiscreteStates", fmu::kEventMode, [&](Fmi3Instance& i) {
    return i.update_discrete_states(
        discreteStatesNeedUpdate, terminateSimulation, nominalsOfContinuousStatesChanged,
        valuesOfContinuousStatesChanged, nextEventTimeDefined, nextEventTime);
  });
}

fmi3Status fmi3EnterStepMode(fmi3Instance instance) {
  return fmu::call(instance, "fmi3EnterStepMode", fmu::kEventMode,
                   [](Fmi3Instance& i) { return i.enter_step_mode(); });
}

fmi3Status fmi3GetOutputDerivatives(fmi3Instance instance, const fmi3ValueReference[], size_t,
                                    const fmi3Int32[], fmi3Float64[], size_t) {
  return fmu::unsupported(instance, "fmi3GetOutputDerivatives", fmu::kMaskOutputDerivatives,
                          "maxOutputDerivativeOrder=0");
}

fmi3Status fmi3DoStep(fmi3Instance instance, fmi3Float64 currentCommunicationPoint,
                      fmi3Float64 communicationStepSize,
                      fmi3Boolean /*noSetFMUStatePriorToCurrentPoint*/,
                      fmi3Boolean* eventHandlingNeeded, fmi3Boolean* terminateSimulation,
                      fmi3Boolean* earlyReturn, fmi3Float64* lastSuccessfulTime) {
  return fmu::call(instance, "fmi3DoStep", fmu::kMaskDoStep, [&](Fmi3Instance& i) {
    return i.do_step(currentCommunicationPoint, communicationStepSize, eventHandlingNeeded,
                     terminateSimulation, earlyReturn, lastSuccessfulTime);
  });
}

}  // extern "C"
