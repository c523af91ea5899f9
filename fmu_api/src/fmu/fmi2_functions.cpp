/// @file
/// The FMI 2.0 Co-Simulation C API, written once for every telecosim
/// component. Compiled into each FMU binary (the OBJECT library
/// telecosim_fmi2_abi), where it binds to that component's model_info() and
/// create_slave().
///
/// Rules enforced here (FMI 2.0 sections 2.1 and 4.2.4):
/// - The state machine is data: each function has a mask of the states in
///   which it may be called; any other call logs "illegal call" with the
///   function and the state and returns fmi2Error.
/// - The worst status wins: a function returning fmi2Error moves the instance
///   to the Error state (where only getters, FMU state get/set, reset and
///   free are allowed), fmi2Fatal to Fatal.
/// - Nothing crosses the C ABI: every exception becomes fmi2Error with its
///   text logged under logStatusError.
/// - Bad values: a non-finite Real is rejected (fmi2Error, value not stored);
///   a Real or Integer outside [min, max] is clamped to the range and the call
///   returns fmi2Warning, logged with the variable's name and both values.

#include <algorithm>
#include <array>
#include <bitset>
#include <cmath>
#include <cstring>
#include <exception>
#include <string>
#include <utility>

#include "fmi2/fmi2Functions.h"
#include "telecosim/fmu/model_description_writer.hpp"
#include "telecosim/fmu/resource_uri.hpp"
#include "telecosim/fmu/slave.hpp"

namespace telecosim::fmu {

class Fmi2Instance;

namespace {

/// States of the FMI 2.0 Co-Simulation state machine, one bit each.
enum State : unsigned {
  kInstantiated = 1u << 0,
  kInitializationMode = 1u << 1,
  kStepComplete = 1u << 2,
  kStepInProgress = 1u << 3,
  kStepFailed = 1u << 4,
  kStepCanceled = 1u << 5,
  kTerminated = 1u << 6,
  kError = 1u << 7,
  kFatal = 1u << 8,
};

const char* state_name(State s) {
  switch (s) {
    case kInstantiated:
      return "instantiated";
    case kInitializationMode:
      return "initializationMode";
    case kStepComplete:
      return "stepComplete";
    case kStepInProgress:
      return "stepInProgress";
    case kStepFailed:
      return "stepFailed";
    case kStepCanceled:
      return "stepCanceled";
    case kTerminated:
      return "terminated";
    case kError:
      return "error";
    case kFatal:
      return "fatal";
  }
  return "?";
}

// Allowed states per function, from the standard's Co-Simulation state table.
constexpr unsigned kAnyButFatal = kInstantiated | kInitializationMode | kStepComplete |
                                  kStepInProgress | kStepFailed | kStepCanceled | kTerminated |
                                  kError;
constexpr unsigned kMaskSetDebugLogging = kAnyButFatal;
constexpr unsigned kMaskReset = kInstantiated | kInitializationMode | kStepComplete | kStepFailed |
                                kStepCanceled | kTerminated | kError;
constexpr unsigned kMaskSetupExperiment = kInstantiated;
constexpr unsigned kMaskEnterInitialization = kInstantiated;
constexpr unsigned kMaskExitInitialization = kInitializationMode;
constexpr unsigned kMaskTerminate = kStepComplete | kStepFailed;
constexpr unsigned kMaskGet =
    kInitializationMode | kStepComplete | kStepFailed | kStepCanceled | kTerminated | kError;
constexpr unsigned kMaskSet = kInstantiated | kInitializationMode | kStepComplete;
constexpr unsigned kMaskFmuState = kInstantiated | kInitializationMode | kStepComplete |
                                   kStepFailed | kStepCanceled | kTerminated | kError;
constexpr unsigned kMaskDoStep = kStepComplete;
constexpr unsigned kMaskCancelStep = kStepInProgress;
constexpr unsigned kMaskStatus =
    kStepComplete | kStepInProgress | kStepFailed | kStepCanceled | kTerminated;
constexpr unsigned kMaskInputDerivatives = kInstantiated | kInitializationMode | kStepComplete;
constexpr unsigned kMaskOutputDerivatives =
    kStepComplete | kStepFailed | kStepCanceled | kTerminated | kError;
constexpr unsigned kMaskDirectionalDerivative =
    kInitializationMode | kStepComplete | kStepFailed | kStepCanceled | kTerminated | kError;

constexpr std::uint32_t kInstanceMagic = 0x54435346;  // "TCSF"
constexpr std::uint32_t kStateMagic = 0x54435353;     // "TCSS"
constexpr std::uint32_t kStateFormatVersion = 1;

/// What an fmi2Component points to: a plain struct, so that a NULL or foreign
/// handle can be recognised by its magic before anything is dereferenced as
/// an instance.
struct ComponentHandle {
  std::uint32_t magic;
  Fmi2Instance* instance;
};

/// An FMU state as handed out by fmi2GetFMUstate: the serialised bytes.
struct SavedState {
  std::uint32_t magic = kStateMagic;
  std::vector<std::byte> bytes;
};

}  // namespace

/// One fmi2Component: the state machine and the importer's callbacks around
/// a component's Slave.
class Fmi2Instance final : public LogSink {
 public:
  Fmi2Instance(std::string name, const fmi2CallbackFunctions& callbacks, bool logging_on)
      : name_(std::move(name)),
        logger_(callbacks.logger),
        environment_(callbacks.componentEnvironment) {
    set_all_categories(logging_on);
  }

  void attach(std::unique_ptr<Slave> slave) {
    slave_ = std::move(slave);
    slave_->log_sink_ = this;
    for (const Variable& v : slave_->info().variables()) settable_in_.push_back(settable_states(v));
  }

  /// The handle given to the importer as the fmi2Component.
  [[nodiscard]] ComponentHandle* handle() { return &handle_; }
  void invalidate() { handle_.magic = 0; }

  void log(fmi2Status status, std::string_view category, std::string_view message) override {
    if (logger_ == nullptr) return;
    const std::size_t index = category_index(category);
    if (status == fmi2OK && !(index < enabled_.size() && enabled_[index])) return;
    // The logger formats printf-style: escape '%' so the text arrives intact.
    std::string escaped;
    escaped.reserve(message.size());
    for (char ch : message) {
      escaped += ch;
      if (ch == '%') escaped += '%';
    }
    const std::string cat(category);
    logger_(environment_, name_.c_str(), status, cat.c_str(), escaped.c_str());
  }

  void log_error(const char* function, const std::string& message) {
    log(fmi2Error, "logStatusError", std::string(function) + ": " + message);
  }

  [[nodiscard]] bool calls_logged() const { return log_calls_; }

  /// Run `body` if the state allows `function`; apply "worst status wins".
  template <typename Body>
  fmi2Status guarded(const char* function, unsigned allowed, Body&& body) {
    if ((state_ & allowed) == 0) {
      log_error(function, std::string("illegal call in state ") + state_name(state_));
      return fail(fmi2Error);
    }
    if (calls_logged()) log(fmi2OK, "logCalls", function);
    try {
      const fmi2Status status = body();
      return status >= fmi2Error ? fail(status) : status;
    } catch (const std::exception& e) {
      log_error(function, e.what());
    } catch (...) {
      log_error(function, "unknown exception");
    }
    return fail(fmi2Error);
  }

  fmi2Status set_debug_logging(bool on, size_t n, const fmi2String categories[]) {
    if (n == 0) {
      set_all_categories(on);
      return fmi2OK;
    }
    if (categories == nullptr) {
      log_error("fmi2SetDebugLogging", "categories is NULL with nCategories > 0");
      return fmi2Error;
    }
    fmi2Status status = fmi2OK;
    for (size_t i = 0; i < n; ++i) {
      const std::string_view name = categories[i] != nullptr ? categories[i] : "";
      const std::size_t index = category_index(name);
      if (index >= enabled_.size()) {
        log(fmi2Warning, "logStatusWarning",
            "fmi2SetDebugLogging: unknown log category '" + std::string(name) + "' ignored");
        status = fmi2Warning;
        continue;
      }
      if (name == "logAll") {
        set_all_categories(on);
      } else {
        enabled_[index] = on;
        log_calls_ = enabled_[category_index("logCalls")];
      }
    }
    return status;
  }

  fmi2Status setup_experiment(bool tolerance_defined, double tolerance, double start_time,
                              bool stop_time_defined, double stop_time) {
    if (!std::isfinite(start_time) || (stop_time_defined && !std::isfinite(stop_time))) {
      log_error("fmi2SetupExperiment", "startTime and stopTime must be finite");
      return fmi2Error;
    }
    if (stop_time_defined && stop_time < start_time) {
      log_error("fmi2SetupExperiment", "stopTime " + format_real(stop_time) +
                                           " is before startTime " + format_real(start_time));
      return fmi2Error;
    }
    setup_ = {start_time, stop_time_defined ? std::optional(stop_time) : std::nullopt,
              tolerance_defined ? std::optional(tolerance) : std::nullopt};
    time_s_ = start_time;
    last_successful_time_s_ = start_time;
    slave_->DoSetupExperiment(setup_);
    return fmi2OK;
  }

  fmi2Status enter_initialization() {
    slave_->DoEnterInitializationMode();
    state_ = kInitializationMode;
    return fmi2OK;
  }

  fmi2Status exit_initialization() {
    slave_->DoExitInitializationMode();
    state_ = kStepComplete;
    return fmi2OK;
  }

  fmi2Status terminate() {
    slave_->DoTerminate();
    state_ = kTerminated;
    return fmi2OK;
  }

  fmi2Status reset() {
    slave_->values_ = ValueStore::at_start(slave_->info());
    slave_->DoReset();
    setup_ = {};
    time_s_ = 0;
    last_successful_time_s_ = 0;
    terminate_requested_ = false;
    state_ = kInstantiated;
    return fmi2OK;
  }

  template <typename T>
  fmi2Status get(const char* function, VariableType type, const fmi2ValueReference vr[], size_t n,
                 T out[]) {
    if (n > 0 && (vr == nullptr || out == nullptr)) {
      log_error(function, "vr or value is NULL with nvr > 0");
      return fmi2Error;
    }
    const ModelInfo& info = slave_->info();
    for (size_t i = 0; i < n; ++i) {
      const std::int32_t index = info.index_of(type, vr[i]);
      if (index < 0) return unknown_reference(function, type, vr[i]);
      const std::uint32_t slot = info.slot_of(index);
      if constexpr (std::is_same_v<T, fmi2Real>) {
        out[i] = slave_->values_.reals[slot];
      } else if constexpr (std::is_same_v<T, fmi2String>) {
        out[i] = slave_->values_.strings[slot].c_str();
      } else if (type == VariableType::kInteger) {
        out[i] = slave_->values_.integers[slot];
      } else {
        out[i] = slave_->values_.booleans[slot];
      }
    }
    return fmi2OK;
  }

  template <typename T>
  fmi2Status set(const char* function, VariableType type, const fmi2ValueReference vr[], size_t n,
                 const T values[]) {
    if (n > 0 && (vr == nullptr || values == nullptr)) {
      log_error(function, "vr or value is NULL with nvr > 0");
      return fmi2Error;
    }
    const ModelInfo& info = slave_->info();
    fmi2Status status = fmi2OK;
    for (size_t i = 0; i < n; ++i) {
      const std::int32_t index = info.index_of(type, vr[i]);
      if (index < 0) return unknown_reference(function, type, vr[i]);
      const Variable& v = info.variables()[static_cast<std::size_t>(index)];
      if ((settable_in_[static_cast<std::size_t>(index)] & state_) == 0) {
        log_error(function, "variable '" + v.name +
                                "' (causality=" + std::string(to_string(v.causality)) +
                                ", variability=" + std::string(to_string(v.variability)) +
                                ") cannot be set in state " + state_name(state_));
        return fmi2Error;
      }
      const std::uint32_t slot = info.slot_of(index);
      if constexpr (std::is_same_v<T, fmi2Real>) {
        double value = values[i];
        if (!std::isfinite(value)) {
          log_error(function, "variable '" + v.name + "': value " + format_real(value) +
                                  " rejected (not finite); the previous value is kept");
          return fmi2Error;
        }
        status = std::max(status, clamp(function, v, value));
        slave_->values_.reals[slot] = value;
      } else if constexpr (std::is_same_v<T, fmi2String>) {
        if (values[i] == nullptr) {
          log_error(function, "variable '" + v.name + "': value is NULL");
          return fmi2Error;
        }
        slave_->values_.strings[slot] = values[i];
      } else if (type == VariableType::kInteger) {
        double value = values[i];
        status = std::max(status, clamp(function, v, value));
        slave_->values_.integers[slot] = static_cast<int>(value);
      } else {
        slave_->values_.booleans[slot] = values[i] != fmi2False ? fmi2True : fmi2False;
      }
    }
    return status;
  }

  fmi2Status do_step(double t, double h) {
    constexpr const char* kFn = "fmi2DoStep";
    if (!std::isfinite(t) || !std::isfinite(h) || h <= 0) {
      log_error(kFn, "communicationStepSize must be finite and > 0 (got " + format_real(h) +
                         ") at currentCommunicationPoint " + format_real(t));
      return fmi2Error;
    }
    const double tolerance = 1e-9 * std::max(1.0, std::abs(time_s_));
    if (std::abs(t - time_s_) > tolerance) {
      log_error(kFn, "expected currentCommunicationPoint = " + format_real(time_s_) + ", got " +
                         format_real(t));
      return fmi2Error;
    }
    if (setup_.stop_time_s && t + h > *setup_.stop_time_s + tolerance) {
      log_error(kFn, "step to " + format_real(t + h) + " passes stopTime " +
                         format_real(*setup_.stop_time_s));
      return fmi2Error;
    }
    const StepResult result = slave_->DoStep(t, h);
    if (result.status == fmi2Discard) {
      state_ = kStepFailed;
      last_successful_time_s_ = result.reached_time_s;
      terminate_requested_ = result.terminate_requested;
      log(fmi2Discard, "logStatusDiscard",
          std::string(kFn) + ": step discarded at " + format_real(result.reached_time_s) + ": " +
              result.message);
      return fmi2Discard;
    }
    if (result.status != fmi2OK && result.status != fmi2Warning) {
      log_error(kFn, "component returned an invalid step status");
      return fmi2Error;
    }
    if (result.status == fmi2Warning) {
      log(fmi2Warning, "logStatusWarning", std::string(kFn) + ": " + result.message);
    }
    time_s_ = t + h;
    last_successful_time_s_ = time_s_;
    terminate_requested_ = result.terminate_requested;
    return result.status;
  }

  fmi2Status status_real(fmi2StatusKind kind, fmi2Real* value) {
    if (kind != fmi2LastSuccessfulTime) return unsupported_status("fmi2GetRealStatus", kind);
    *value = last_successful_time_s_;
    return fmi2OK;
  }

  fmi2Status status_boolean(fmi2StatusKind kind, fmi2Boolean* value) {
    if (kind != fmi2Terminated) return unsupported_status("fmi2GetBooleanStatus", kind);
    *value = terminate_requested_ ? fmi2True : fmi2False;
    return fmi2OK;
  }

  fmi2Status unsupported_status(const char* function, fmi2StatusKind kind) {
    // FMI 2.0: a status the slave cannot give is answered with fmi2Discard.
    log(fmi2Discard, "logStatusDiscard",
        std::string(function) + ": status kind " + std::to_string(static_cast<int>(kind)) +
            " is not available (fmi2DoStep never returns fmi2Pending)");
    return fmi2Discard;
  }

  fmi2Status not_supported(const char* function, const char* capability) {
    log_error(function, std::string("not supported by this FMU (") + capability + ")");
    return fmi2Error;
  }

  [[nodiscard]] bool can_get_and_set_state() const {
    return slave_->info().definition().capabilities.can_get_and_set_fmu_state;
  }
  [[nodiscard]] bool can_serialize_state() const {
    return slave_->info().definition().capabilities.can_serialize_fmu_state;
  }

  fmi2Status get_state(fmi2FMUstate* state) {
    if (!can_get_and_set_state()) {
      return not_supported("fmi2GetFMUstate", "canGetAndSetFMUstate=false");
    }
    if (state == nullptr) {
      log_error("fmi2GetFMUstate", "FMUstate is NULL");
      return fmi2Error;
    }
    auto* saved = static_cast<SavedState*>(*state);
    if (saved != nullptr && saved->magic != kStateMagic) {
      log_error("fmi2GetFMUstate", "*FMUstate is not a state of this FMU");
      return fmi2Error;
    }
    std::vector<std::byte> bytes = capture();
    if (saved == nullptr) {
      *state = new SavedState{kStateMagic, std::move(bytes)};
    } else {
      saved->bytes = std::move(bytes);  // the standard reuses the given state
    }
    return fmi2OK;
  }

  fmi2Status set_state(fmi2FMUstate state) {
    if (!can_get_and_set_state()) {
      return not_supported("fmi2SetFMUstate", "canGetAndSetFMUstate=false");
    }
    const SavedState* saved = checked_state("fmi2SetFMUstate", state);
    if (saved == nullptr) return fmi2Error;
    restore(saved->bytes);
    return fmi2OK;
  }

  fmi2Status free_state(fmi2FMUstate* state) {
    if (state == nullptr || *state == nullptr) return fmi2OK;
    if (checked_state("fmi2FreeFMUstate", *state) == nullptr) return fmi2Error;
    delete static_cast<SavedState*>(*state);
    *state = nullptr;
    return fmi2OK;
  }

  fmi2Status serialized_size(fmi2FMUstate state, size_t* size) {
    if (!can_serialize_state()) {
      return not_supported("fmi2SerializedFMUstateSize", "canSerializeFMUstate=false");
    }
    const SavedState* saved = checked_state("fmi2SerializedFMUstateSize", state);
    if (saved == nullptr || size == nullptr) return fmi2Error;
    *size = saved->bytes.size();
    return fmi2OK;
  }

  fmi2Status serialize(fmi2FMUstate state, fmi2Byte out[], size_t size) {
    if (!can_serialize_state()) {
      return not_supported("fmi2SerializeFMUstate", "canSerializeFMUstate=false");
    }
    const SavedState* saved = checked_state("fmi2SerializeFMUstate", state);
    if (saved == nullptr) return fmi2Error;
    if (out == nullptr || size < saved->bytes.size()) {
      log_error("fmi2SerializeFMUstate", "buffer of " + std::to_string(size) +
                                             " bytes is too small for " +
                                             std::to_string(saved->bytes.size()));
      return fmi2Error;
    }
    std::memcpy(out, saved->bytes.data(), saved->bytes.size());
    return fmi2OK;
  }

  fmi2Status deserialize(const fmi2Byte in[], size_t size, fmi2FMUstate* state) {
    if (!can_serialize_state()) {
      return not_supported("fmi2DeSerializeFMUstate", "canSerializeFMUstate=false");
    }
    if (in == nullptr || state == nullptr) {
      log_error("fmi2DeSerializeFMUstate", "serializedState or FMUstate is NULL");
      return fmi2Error;
    }
    std::vector<std::byte> bytes(reinterpret_cast<const std::byte*>(in),
                                 reinterpret_cast<const std::byte*>(in) + size);
    parse(bytes, nullptr);  // validates; throws with the reason
    auto* saved = static_cast<SavedState*>(*state);
    if (saved != nullptr && saved->magic == kStateMagic) {
      saved->bytes = std::move(bytes);
    } else {
      *state = new SavedState{kStateMagic, std::move(bytes)};
    }
    return fmi2OK;
  }

  [[nodiscard]] State state() const { return state_; }

 private:
  [[nodiscard]] static std::size_t category_index(std::string_view category) {
    const auto& names = ModelInfo::log_categories();
    return static_cast<std::size_t>(std::find(names.begin(), names.end(), category) -
                                    names.begin());
  }

  void set_all_categories(bool on) {
    for (std::size_t i = 0; i < enabled_.size(); ++i) enabled_[i] = on;
    log_calls_ = on;
  }

  fmi2Status fail(fmi2Status status) {
    if (status == fmi2Fatal) {
      state_ = kFatal;
    } else if (state_ != kFatal) {
      state_ = kError;
    }
    return status;
  }

  fmi2Status unknown_reference(const char* function, VariableType type, fmi2ValueReference vr) {
    log_error(function, "no " + std::string(to_string(type)) + " variable has value reference " +
                            std::to_string(vr));
    return fmi2Error;
  }

  /// FMI 2.0 section 4.2.4: the states in which fmi2SetXXX may change `v`.
  [[nodiscard]] static unsigned settable_states(const Variable& v) {
    if (v.variability == Variability::kConstant) return 0;
    const std::optional<Initial> initial = v.effective_initial();
    const bool input = v.causality == Causality::kInput;
    unsigned states = 0;
    if (input || (initial && (*initial == Initial::kExact || *initial == Initial::kApprox))) {
      states |= kInstantiated;
    }
    if (input || (initial && *initial == Initial::kExact)) states |= kInitializationMode;
    if (input || (v.causality == Causality::kParameter && v.variability == Variability::kTunable)) {
      states |= kStepComplete;
    }
    return states;
  }

  fmi2Status clamp(const char* function, const Variable& v, double& value) {
    const double bounded = std::clamp(value, v.min.value_or(-HUGE_VAL), v.max.value_or(HUGE_VAL));
    if (bounded == value) return fmi2OK;
    log(fmi2Warning, "logStatusWarning",
        std::string(function) + ": variable '" + v.name + "': value " + format_real(value) +
            " is outside [" + format_real(v.min.value_or(-HUGE_VAL)) + ", " +
            format_real(v.max.value_or(HUGE_VAL)) + "], clamped to " + format_real(bounded));
    value = bounded;
    return fmi2Warning;
  }

  const SavedState* checked_state(const char* function, fmi2FMUstate state) {
    const auto* saved = static_cast<const SavedState*>(state);
    if (saved == nullptr || saved->magic != kStateMagic) {
      log_error(function, "FMUstate is NULL or not a state of this FMU");
      return nullptr;
    }
    return saved;
  }

  [[nodiscard]] std::vector<std::byte> capture() const {
    std::vector<std::byte> bytes;
    StateWriter w(bytes);
    w.write(kStateMagic);
    w.write(kStateFormatVersion);
    w.write_string(slave_->info().guid());
    w.write(static_cast<unsigned>(state_));
    w.write(time_s_);
    w.write(last_successful_time_s_);
    w.write(terminate_requested_);
    w.write(setup_.start_time_s);
    w.write(setup_.stop_time_s.has_value());
    w.write(setup_.stop_time_s.value_or(0.0));
    w.write(setup_.tolerance.has_value());
    w.write(setup_.tolerance.value_or(0.0));
    const ValueStore& v = slave_->values_;
    w.write_vector(v.reals);
    w.write_vector(v.integers);
    w.write_vector(v.booleans);
    w.write<std::uint64_t>(v.strings.size());
    for (const std::string& s : v.strings) w.write_string(s);
    std::vector<std::byte> component;
    StateWriter cw(component);
    slave_->DoSaveState(cw);
    w.write_vector(component);
    return bytes;
  }

  struct ParsedState {
    unsigned state = kInstantiated;
    double time_s = 0;
    double last_successful_time_s = 0;
    bool terminate_requested = false;
    ExperimentSetup setup;
    ValueStore values;
    std::vector<std::byte> component;
  };

  /// Decode a state written by capture(), checking that it belongs to this
  /// model. @throws std::runtime_error naming what does not match.
  void parse(const std::vector<std::byte>& bytes, ParsedState* out) const {
    StateReader r(bytes);
    if (r.read<std::uint32_t>() != kStateMagic) {
      throw std::runtime_error("not a telecosim FMU state (bad magic)");
    }
    if (const auto version = r.read<std::uint32_t>(); version != kStateFormatVersion) {
      throw std::runtime_error("state format version " + std::to_string(version) +
                               " is not supported");
    }
    const ModelInfo& info = slave_->info();
    if (const std::string guid = r.read_string(); guid != info.guid()) {
      throw std::runtime_error("state belongs to model GUID " + guid + ", this model is " +
                               info.guid());
    }
    ParsedState p;
    p.state = r.read<unsigned>();
    p.time_s = r.read<double>();
    p.last_successful_time_s = r.read<double>();
    p.terminate_requested = r.read<bool>();
    p.setup.start_time_s = r.read<double>();
    const bool has_stop = r.read<bool>();
    const double stop = r.read<double>();
    const bool has_tolerance = r.read<bool>();
    const double tolerance = r.read<double>();
    if (has_stop) p.setup.stop_time_s = stop;
    if (has_tolerance) p.setup.tolerance = tolerance;
    p.values.reals = r.read_vector<double>();
    p.values.integers = r.read_vector<int>();
    p.values.booleans = r.read_vector<int>();
    const auto strings = r.read<std::uint64_t>();
    if (strings > r.remaining()) throw std::runtime_error("serialized state is truncated");
    for (std::uint64_t i = 0; i < strings; ++i) p.values.strings.push_back(r.read_string());
    p.component = r.read_vector<std::byte>();
    if (p.values.reals.size() != info.count(VariableType::kReal) ||
        p.values.integers.size() != info.count(VariableType::kInteger) ||
        p.values.booleans.size() != info.count(VariableType::kBoolean) ||
        p.values.strings.size() != info.count(VariableType::kString)) {
      throw std::runtime_error("state has a different number of variables than the model");
    }
    if (std::bitset<32>(p.state).count() != 1 || p.state > kFatal) {
      throw std::runtime_error("state records an invalid machine state");
    }
    if (r.remaining() != 0) throw std::runtime_error("serialized state has trailing bytes");
    if (out != nullptr) *out = std::move(p);
  }

  void restore(const std::vector<std::byte>& bytes) {
    ParsedState p;
    parse(bytes, &p);
    // Values first, so that the component can rebuild from its restored
    // parameters; put them back if the component refuses its state.
    ValueStore previous = std::exchange(slave_->values_, std::move(p.values));
    try {
      StateReader component(p.component);
      slave_->DoLoadState(component);
    } catch (...) {
      slave_->values_ = std::move(previous);
      throw;
    }
    state_ = static_cast<State>(p.state);
    time_s_ = p.time_s;
    last_successful_time_s_ = p.last_successful_time_s;
    terminate_requested_ = p.terminate_requested;
    setup_ = p.setup;
  }

  ComponentHandle handle_{kInstanceMagic, this};
  std::string name_;
  fmi2CallbackLogger logger_;
  fmi2ComponentEnvironment environment_;
  std::array<bool, 7> enabled_{};
  bool log_calls_ = false;             ///< enabled_ of logCalls, read on every call
  std::vector<unsigned> settable_in_;  ///< per variable: states allowing fmi2SetXXX
  State state_ = kInstantiated;
  std::unique_ptr<Slave> slave_;
  ExperimentSetup setup_;
  double time_s_ = 0;
  double last_successful_time_s_ = 0;
  bool terminate_requested_ = false;
};

namespace {

/// The instance behind a handle, or nullptr for NULL or a foreign pointer
/// (nothing can be logged then: the logger lives in the instance).
Fmi2Instance* instance_of(fmi2Component c) {
  const auto* handle = static_cast<const ComponentHandle*>(c);
  return handle != nullptr && handle->magic == kInstanceMagic ? handle->instance : nullptr;
}

template <typename Body>
fmi2Status call(fmi2Component c, const char* function, unsigned allowed, Body&& body) {
  Fmi2Instance* instance = instance_of(c);
  if (instance == nullptr) return fmi2Error;
  return instance->guarded(function, allowed, [&] { return body(*instance); });
}

void log_without_instance(const fmi2CallbackFunctions* functions, fmi2String name,
                          const std::string& message) {
  if (functions == nullptr || functions->logger == nullptr) return;
  std::string escaped;
  for (char ch : message) {
    escaped += ch;
    if (ch == '%') escaped += '%';
  }
  functions->logger(functions->componentEnvironment, name != nullptr ? name : "", fmi2Error,
                    "logStatusError", escaped.c_str());
}

int g_instances_alive = 0;  // only consulted for canBeInstantiatedOnlyOncePerProcess

}  // namespace
}  // namespace telecosim::fmu

using telecosim::fmu::Fmi2Instance;
using telecosim::fmu::VariableType;
namespace fmu = telecosim::fmu;

extern "C" {

const char* fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
const char* fmi2GetVersion(void) { return fmi2Version; }

fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String fmuGUID,
                              fmi2String fmuResourceLocation,
                              const fmi2CallbackFunctions* functions, fmi2Boolean /*visible*/,
                              fmi2Boolean loggingOn) {
  if (functions == nullptr) return nullptr;
  auto fail = [&](const std::string& why) -> fmi2Component {
    fmu::log_without_instance(functions, instanceName, "fmi2Instantiate: " + why);
    return nullptr;
  };
  try {
    const fmu::ModelInfo& info = fmu::model_info();
    if (instanceName == nullptr || instanceName[0] == '\0') {
      return fail("instanceName is NULL or empty");
    }
    if (fmuType != fmi2CoSimulation) {
      return fail("model '" + info.definition().model_name +
                  "' is a Co-Simulation FMU only (fmuType must be fmi2CoSimulation)");
    }
    if (fmuGUID == nullptr || info.guid() != fmuGUID) {
      return fail("GUID mismatch: this binary is " + info.guid() + ", the importer expects " +
                  (fmuGUID != nullptr ? fmuGUID : "NULL") +
                  " (modelDescription.xml and binary are from different builds)");
    }
    if (info.definition().capabilities.can_be_instantiated_only_once_per_process &&
        fmu::g_instances_alive > 0) {
      return fail("this FMU can be instantiated only once per process");
    }
    std::filesystem::path resources;
    if (fmuResourceLocation != nullptr && fmuResourceLocation[0] != '\0') {
      resources = fmu::file_uri_to_path(fmuResourceLocation);
    }
    auto instance = std::make_unique<Fmi2Instance>(instanceName, *functions, loggingOn != 0);
    instance->attach(fmu::create_slave({info, instanceName, resources}));
    ++fmu::g_instances_alive;
    return instance.release()->handle();
  } catch (const std::exception& e) {
    return fail(e.what());
  } catch (...) {
    return fail("unknown exception");
  }
}

void fmi2FreeInstance(fmi2Component c) {
  Fmi2Instance* instance = fmu::instance_of(c);
  if (instance == nullptr) return;
  instance->invalidate();
  --fmu::g_instances_alive;
  delete instance;  // Slave destructors must not throw (they are noexcept)
}

fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean loggingOn, size_t nCategories,
                               const fmi2String categories[]) {
  return fmu::call(c, "fmi2SetDebugLogging", fmu::kMaskSetDebugLogging, [&](Fmi2Instance& i) {
    return i.set_debug_logging(loggingOn != 0, nCategories, categories);
  });
}

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean toleranceDefined, fmi2Real tolerance,
                               fmi2Real startTime, fmi2Boolean stopTimeDefined, fmi2Real stopTime) {
  return fmu::call(c, "fmi2SetupExperiment", fmu::kMaskSetupExperiment, [&](Fmi2Instance& i) {
    return i.setup_experiment(toleranceDefined != 0, tolerance, startTime, stopTimeDefined != 0,
                              stopTime);
  });
}

fmi2Status fmi2EnterInitializationMode(fmi2Component c) {
  return fmu::call(c, "fmi2EnterInitializationMode", fmu::kMaskEnterInitialization,
                   [](Fmi2Instance& i) { return i.enter_initialization(); });
}

fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
  return fmu::call(c, "fmi2ExitInitializationMode", fmu::kMaskExitInitialization,
                   [](Fmi2Instance& i) { return i.exit_initialization(); });
}

fmi2Status fmi2Terminate(fmi2Component c) {
  return fmu::call(c, "fmi2Terminate", fmu::kMaskTerminate,
                   [](Fmi2Instance& i) { return i.terminate(); });
}

fmi2Status fmi2Reset(fmi2Component c) {
  return fmu::call(c, "fmi2Reset", fmu::kMaskReset, [](Fmi2Instance& i) { return i.reset(); });
}

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                       fmi2Real value[]) {
  return fmu::call(c, "fmi2GetReal", fmu::kMaskGet, [&](Fmi2Instance& i) {
    return i.get("fmi2GetReal", VariableType::kReal, vr, nvr, value);
  });
}

fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          fmi2Integer value[]) {
  return fmu::call(c, "fmi2GetInteger", fmu::kMaskGet, [&](Fmi2Instance& i) {
    return i.get("fmi2GetInteger", VariableType::kInteger, vr, nvr, value);
  });
}

fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          fmi2Boolean value[]) {
  return fmu::call(c, "fmi2GetBoolean", fmu::kMaskGet, [&](Fmi2Instance& i) {
    return i.get("fmi2GetBoolean", VariableType::kBoolean, vr, nvr, value);
  });
}

fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                         fmi2String value[]) {
  return fmu::call(c, "fmi2GetString", fmu::kMaskGet, [&](Fmi2Instance& i) {
    return i.get("fmi2GetString", VariableType::kString, vr, nvr, value);
  });
}

fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                       const fmi2Real value[]) {
  return fmu::call(c, "fmi2SetReal", fmu::kMaskSet, [&](Fmi2Instance& i) {
    return i.set("fmi2SetReal", VariableType::kReal, vr, nvr, value);
  });
}

fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          const fmi2Integer value[]) {
  return fmu::call(c, "fmi2SetInteger", fmu::kMaskSet, [&](Fmi2Instance& i) {
    return i.set("fmi2SetInteger", VariableType::kInteger, vr, nvr, value);
  });
}

fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          const fmi2Boolean value[]) {
  return fmu::call(c, "fmi2SetBoolean", fmu::kMaskSet, [&](Fmi2Instance& i) {
    return i.set("fmi2SetBoolean", VariableType::kBoolean, vr, nvr, value);
  });
}

fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                         const fmi2String value[]) {
  return fmu::call(c, "fmi2SetString", fmu::kMaskSet, [&](Fmi2Instance& i) {
    return i.set("fmi2SetString", VariableType::kString, vr, nvr, value);
  });
}

fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate* FMUstate) {
  return fmu::call(c, "fmi2GetFMUstate", fmu::kMaskFmuState,
                   [&](Fmi2Instance& i) { return i.get_state(FMUstate); });
}

fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate FMUstate) {
  return fmu::call(c, "fmi2SetFMUstate", fmu::kMaskFmuState,
                   [&](Fmi2Instance& i) { return i.set_state(FMUstate); });
}

fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate* FMUstate) {
  return fmu::call(c, "fmi2FreeFMUstate", fmu::kMaskFmuState,
                   [&](Fmi2Instance& i) { return i.free_state(FMUstate); });
}

fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate FMUstate, size_t* size) {
  return fmu::call(c, "fmi2SerializedFMUstateSize", fmu::kMaskFmuState,
                   [&](Fmi2Instance& i) { return i.serialized_size(FMUstate, size); });
}

fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate FMUstate, fmi2Byte serializedState[],
                                 size_t size) {
  return fmu::call(c, "fmi2SerializeFMUstate", fmu::kMaskFmuState,
                   [&](Fmi2Instance& i) { return i.serialize(FMUstate, serializedState, size); });
}

fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte serializedState[], size_t size,
                                   fmi2FMUstate* FMUstate) {
  return fmu::call(c, "fmi2DeSerializeFMUstate", fmu::kMaskFmuState,
                   [&](Fmi2Instance& i) { return i.deserialize(serializedState, size, FMUstate); });
}

fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference[], size_t,
                                        const fmi2ValueReference[], size_t, const fmi2Real[],
                                        fmi2Real[]) {
  return fmu::call(c, "fmi2GetDirectionalDerivative", fmu::kMaskDirectionalDerivative,
                   [](Fmi2Instance& i) {
                     return i.not_supported("fmi2GetDirectionalDerivative",
                                            "providesDirectionalDerivative=false");
                   });
}

fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference[], size_t,
                                       const fmi2Integer[], const fmi2Real[]) {
  return fmu::call(
      c, "fmi2SetRealInputDerivatives", fmu::kMaskInputDerivatives, [](Fmi2Instance& i) {
        return i.not_supported("fmi2SetRealInputDerivatives", "canInterpolateInputs=false");
      });
}

fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference[], size_t,
                                        const fmi2Integer[], fmi2Real[]) {
  return fmu::call(
      c, "fmi2GetRealOutputDerivatives", fmu::kMaskOutputDerivatives, [](Fmi2Instance& i) {
        return i.not_supported("fmi2GetRealOutputDerivatives", "maxOutputDerivativeOrder=0");
      });
}

fmi2Status fmi2DoStep(fmi2Component c, fmi2Real currentCommunicationPoint,
                      fmi2Real communicationStepSize,
                      fmi2Boolean /*noSetFMUStatePriorToCurrentPoint*/) {
  return fmu::call(c, "fmi2DoStep", fmu::kMaskDoStep, [&](Fmi2Instance& i) {
    return i.do_step(currentCommunicationPoint, communicationStepSize);
  });
}

fmi2Status fmi2CancelStep(fmi2Component c) {
  // Steps are synchronous (canRunAsynchronuously=false): never in progress,
  // so every call is outside the allowed state and logged as such.
  return fmu::call(c, "fmi2CancelStep", fmu::kMaskCancelStep, [](Fmi2Instance&) { return fmi2OK; });
}

fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind s, fmi2Status*) {
  return fmu::call(c, "fmi2GetStatus", fmu::kMaskStatus,
                   [&](Fmi2Instance& i) { return i.unsupported_status("fmi2GetStatus", s); });
}

fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind s, fmi2Real* value) {
  return fmu::call(c, "fmi2GetRealStatus", fmu::kMaskStatus, [&](Fmi2Instance& i) {
    if (value == nullptr) throw std::invalid_argument("value is NULL");
    return i.status_real(s, value);
  });
}

fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind s, fmi2Integer*) {
  return fmu::call(c, "fmi2GetIntegerStatus", fmu::kMaskStatus, [&](Fmi2Instance& i) {
    return i.unsupported_status("fmi2GetIntegerStatus", s);
  });
}

fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind s, fmi2Boolean* value) {
  return fmu::call(c, "fmi2GetBooleanStatus", fmu::kMaskStatus, [&](Fmi2Instance& i) {
    if (value == nullptr) throw std::invalid_argument("value is NULL");
    return i.status_boolean(s, value);
  });
}

fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind s, fmi2String*) {
  return fmu::call(c, "fmi2GetStringStatus", fmu::kMaskStatus,
                   [&](Fmi2Instance& i) { return i.unsupported_status("fmi2GetStringStatus", s); });
}

}  // extern "C"
