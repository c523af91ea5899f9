#include "telecosim/fmu_import/instance.hpp"

#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <string>
#include <utility>

#include "fmi3_bridge.hpp"
#include "host_process.hpp"
#include "telecosim/fmu/resource_uri.hpp"
#include "telecosim/fmu_import/error.hpp"

namespace telecosim::fmu_import {
namespace {

void require_sizes(std::size_t nvr, std::size_t nvalues, const char* function) {
  if (nvr != nvalues) {
    throw FmuError(std::string(function) + ": " + std::to_string(nvr) + " value references but " +
                   std::to_string(nvalues) + " values");
  }
}

/// Whether every clock of `fmu` is a member of an FMI-LS-BUS network
/// terminal (which then stays idle while the master does not connect it).
bool clocks_in_bus_terminals(const Fmu& fmu) {
  std::set<std::string> members;
  auto collect = [&](const auto& self, const std::vector<Terminal>& terminals) -> void {
    for (const Terminal& t : terminals) {
      if (t.kind == "org.fmi-ls-bus.network-terminal") {
        for (const TerminalMember& m : t.members) members.insert(m.variable_name);
      }
      self(self, t.terminals);
    }
  };
  collect(collect, fmu.terminals());
  for (const UnexchangedVariable& u : fmu.description().unexchanged) {
    if (u.fmi3_type == "Clock" && !members.contains(u.name)) return false;
  }
  return true;
}

fmi3_bridge::ClockUse clock_use(const Fmu& fmu, bool event_mode_used) {
  if (event_mode_used) return fmi3_bridge::ClockUse::kEventMode;
  return clocks_in_bus_terminals(fmu) ? fmi3_bridge::ClockUse::kIdle
                                      : fmi3_bridge::ClockUse::kRefused;
}

}  // namespace

Instance::Instance(std::shared_ptr<const Fmu> fmu, std::string instance_name,
                   InstanceOptions options)
    : fmu_(std::move(fmu)),
      name_(std::move(instance_name)),
      options_(std::move(options)),
      resource_uri_(fmu::path_to_file_uri(std::filesystem::absolute(fmu_->resources_directory()))),
      callbacks_{&Instance::logger_callback, std::calloc, std::free, nullptr, this} {
  if (options_.event_mode_used && fmu_->description().fmi_major_version != 3) {
    throw FmuError(fmu_->source().string() + ": '" + name_ +
                   "' is FMI 2.0 Co-Simulation, which has no Event Mode");
  }
  const char* guid = fmu_->description().guid.c_str();
  component_ = fmu_->description().fmi_major_version == 3
                   ? fmi3_bridge::instantiate(fmu_->fmi3_functions(), fmu_->description(),
                                              fmu_->resources_directory(), name_.c_str(),
                                              &callbacks_, options_.logging_on,
                                              clock_use(*fmu_, options_.event_mode_used))
               : fmu_->isolation() == Isolation::kProcess
                   ? host_process::instantiate(*fmu_, name_.c_str(), guid, resource_uri_.c_str(),
                                               &callbacks_, false, options_.logging_on,
                                               options_.call_timeout_s)
                   : fmu_->functions().instantiate(name_.c_str(), fmi2CoSimulation, guid,
                                                   resource_uri_.c_str(), &callbacks_, fmi2False,
                                                   options_.logging_on ? fmi2True : fmi2False);
  if (component_ == nullptr) {
    const std::string why = last_problem();
    const char* function = fmu_->description().fmi_major_version == 3
                               ? "fmi3InstantiateCoSimulation"
                               : "fmi2Instantiate";
    throw FmuError(fmu_->source().string() + ": " + function + " of '" + name_ + "' failed" +
                   (why.empty() ? std::string() : ": " + why));
  }
}

Instance::~Instance() {
  const Fmi2Functions& f = fmu_->functions();
  if (stepping_ && !failed_) f.terminate(component_);
  f.free_instance(component_);
}

void Instance::logger_callback(fmi2ComponentEnvironment env, fmi2String, fmi2Status status,
                               fmi2String category, fmi2String message, ...) {
  if (env == nullptr) return;
  auto* self = static_cast<const Instance*>(env);
  char buffer[2048];
  va_list args;
  va_start(args, message);
  std::vsnprintf(buffer, sizeof buffer, message != nullptr ? message : "", args);
  va_end(args);
  self->record({status, category != nullptr ? category : "", buffer});
}

void Instance::record(LogRecord record) const {
  if (options_.on_log) options_.on_log(record);
  if (log_.size() == kLogCapacity) log_.pop_front();
  log_.push_back(std::move(record));
}

std::string Instance::last_problem() const {
  for (auto it = log_.rbegin(); it != log_.rend(); ++it) {
    if (it->status >= fmi2Warning) return it->message;
  }
  return {};
}

fmi2Status Instance::check(fmi2Status status, const char* function, bool discard_allowed) const {
  if (status == fmi2OK || status == fmi2Warning || (status == fmi2Discard && discard_allowed)) {
    return status;
  }
  if (status == fmi2Error || status == fmi2Fatal) failed_ = true;
  const std::string why = last_problem();
  throw FmiCallError(std::string(function) + " of '" + name_ + "' (" +
                         fmu_->description().model_name + ") returned " + to_string(status) +
                         (why.empty() ? std::string() : ": " + why),
                     status);
}

void Instance::setup_experiment(double start_time_s, std::optional<double> stop_time_s,
                                std::optional<double> tolerance) {
  check(fmu_->functions().setup_experiment(component_, tolerance.has_value(),
                                           tolerance.value_or(0.0), start_time_s,
                                           stop_time_s.has_value(), stop_time_s.value_or(0.0)),
        "fmi2SetupExperiment");
}

void Instance::enter_initialization_mode() {
  check(fmu_->functions().enter_initialization_mode(component_), "fmi2EnterInitializationMode");
}

void Instance::exit_initialization_mode() {
  check(fmu_->functions().exit_initialization_mode(component_), "fmi2ExitInitializationMode");
  stepping_ = true;
}

fmi2Status Instance::do_step(double current_time_s, double step_size_s) {
  return check(fmu_->functions().do_step(component_, current_time_s, step_size_s, fmi2True),
               "fmi2DoStep", true);
}

void Instance::terminate() {
  check(fmu_->functions().terminate(component_), "fmi2Terminate");
  stepping_ = false;
}

void Instance::reset() {
  check(fmu_->functions().reset(component_), "fmi2Reset");
  stepping_ = false;
  failed_ = false;
}

void Instance::get_reals(std::span<const fmi2ValueReference> vr, std::span<fmi2Real> values) const {
  require_sizes(vr.size(), values.size(), "fmi2GetReal");
  check(fmu_->functions().get_real(component_, vr.data(), vr.size(), values.data()), "fmi2GetReal");
}

void Instance::set_reals(std::span<const fmi2ValueReference> vr, std::span<const fmi2Real> values) {
  require_sizes(vr.size(), values.size(), "fmi2SetReal");
  check(fmu_->functions().set_real(component_, vr.data(), vr.size(), values.data()), "fmi2SetReal");
}

void Instance::get_integers(std::span<const fmi2ValueReference> vr,
                            std::span<fmi2Integer> values) const {
  require_sizes(vr.size(), values.size(), "fmi2GetInteger");
  check(fmu_->functions().get_integer(component_, vr.data(), vr.size(), values.data()),
        "fmi2GetInteger");
}

void Instance::set_integers(std::span<const fmi2ValueReference> vr,
                            std::span<const fmi2Integer> values) {
  require_sizes(vr.size(), values.size(), "fmi2SetInteger");
  check(fmu_->functions().set_integer(component_, vr.data(), vr.size(), values.data()),
        "fmi2SetInteger");
}

void Instance::get_booleans(std::span<const fmi2ValueReference> vr,
                            std::span<fmi2Boolean> values) const {
  require_sizes(vr.size(), values.size(), "fmi2GetBoolean");
  check(fmu_->functions().get_boolean(component_, vr.data(), vr.size(), values.data()),
        "fmi2GetBoolean");
}

void Instance::set_booleans(std::span<const fmi2ValueReference> vr,
                            std::span<const fmi2Boolean> values) {
  require_sizes(vr.size(), values.size(), "fmi2SetBoolean");
  check(fmu_->functions().set_boolean(component_, vr.data(), vr.size(), values.data()),
        "fmi2SetBoolean");
}

double Instance::get_real(fmi2ValueReference vr) const {
  double value = 0;
  get_reals({&vr, 1}, {&value, 1});
  return value;
}

void Instance::set_real(fmi2ValueReference vr, double value) { set_reals({&vr, 1}, {&value, 1}); }

int Instance::get_integer(fmi2ValueReference vr) const {
  int value = 0;
  get_integers({&vr, 1}, {&value, 1});
  return value;
}

void Instance::set_integer(fmi2ValueReference vr, int value) {
  set_integers({&vr, 1}, {&value, 1});
}

bool Instance::get_boolean(fmi2ValueReference vr) const {
  fmi2Boolean value = fmi2False;
  get_booleans({&vr, 1}, {&value, 1});
  return value != fmi2False;
}

void Instance::set_boolean(fmi2ValueReference vr, bool value) {
  const fmi2Boolean b = value ? fmi2True : fmi2False;
  set_booleans({&vr, 1}, {&b, 1});
}

std::string Instance::get_string(fmi2ValueReference vr) const {
  fmi2String value = nullptr;
  check(fmu_->functions().get_string(component_, &vr, 1, &value), "fmi2GetString");
  return value != nullptr ? value : "";
}

void Instance::set_string(fmi2ValueReference vr, const std::string& value) {
  fmi2String text = value.c_str();
  check(fmu_->functions().set_string(component_, &vr, 1, &text), "fmi2SetString");
}

fmi2ValueReference Instance::value_reference(std::string_view name, VariableType type) const {
  const ScalarVariable* v = description().find(name);
  if (v == nullptr) {
    throw FmuError("FMU '" + description().model_name + "' has no variable '" + std::string(name) +
                   "'");
  }
  if (v->type != type) {
    throw FmuError("variable '" + std::string(name) + "' of FMU '" + description().model_name +
                   "' is " + std::string(to_string(v->type)) + ", not " +
                   std::string(to_string(type)));
  }
  return v->value_reference;
}

double Instance::get_real(std::string_view name) const {
  return get_real(value_reference(name, VariableType::kReal));
}

void Instance::set_real(std::string_view name, double value) {
  set_real(value_reference(name, VariableType::kReal), value);
}

FmuState Instance::get_state() const {
  const Fmi2Functions& f = fmu_->functions();
  if (f.get_fmu_state == nullptr) {
    throw FmuError("FMU '" + description().model_name + "' cannot get and set its state");
  }
  FmuState state;
  check(f.get_fmu_state(component_, &state.state_), "fmi2GetFMUstate");
  state.owner_ = this;
  return state;
}

void Instance::set_state(const FmuState& state) {
  const Fmi2Functions& f = fmu_->functions();
  if (f.set_fmu_state == nullptr) {
    throw FmuError("FMU '" + description().model_name + "' cannot get and set its state");
  }
  if (state.owner_ != this)
    throw FmuError("fmi2SetFMUstate: the state belongs to another instance");
  check(f.set_fmu_state(component_, state.state_), "fmi2SetFMUstate");
  failed_ = false;  // a restored state is a good state (FMI 2.0, fmi2Error)
}

std::vector<fmi2Byte> Instance::serialize(const FmuState& state) const {
  const Fmi2Functions& f = fmu_->functions();
  if (f.serialize_fmu_state == nullptr) {
    throw FmuError("FMU '" + description().model_name + "' cannot serialize its state");
  }
  std::size_t size = 0;
  check(f.serialized_fmu_state_size(component_, state.state_, &size), "fmi2SerializedFMUstateSize");
  std::vector<fmi2Byte> bytes(size);
  check(f.serialize_fmu_state(component_, state.state_, bytes.data(), bytes.size()),
        "fmi2SerializeFMUstate");
  return bytes;
}

FmuState Instance::deserialize(std::span<const fmi2Byte> bytes) const {
  const Fmi2Functions& f = fmu_->functions();
  if (f.deserialize_fmu_state == nullptr) {
    throw FmuError("FMU '" + description().model_name + "' cannot serialize its state");
  }
  FmuState state;
  check(f.deserialize_fmu_state(component_, bytes.data(), bytes.size(), &state.state_),
        "fmi2DeSerializeFMUstate");
  state.owner_ = this;
  return state;
}

double Instance::last_successful_time() const {
  double t = 0;
  check(fmu_->functions().get_real_status(component_, fmi2LastSuccessfulTime, &t),
        "fmi2GetRealStatus");
  return t;
}

FmuState::FmuState(FmuState&& other) noexcept
    : owner_(std::exchange(other.owner_, nullptr)), state_(std::exchange(other.state_, nullptr)) {}

FmuState& FmuState::operator=(FmuState&& other) noexcept {
  if (this != &other) {
    FmuState discard(std::move(*this));
    owner_ = std::exchange(other.owner_, nullptr);
    state_ = std::exchange(other.state_, nullptr);
  }
  return *this;
}

FmuState::~FmuState() {
  if (owner_ != nullptr && state_ != nullptr) {
    owner_->fmu_->functions().free_fmu_state(owner_->component_, &state_);
  }
}

void* Instance::event_mode_instance(const char* function) const {
  if (!options_.event_mode_used) {
    throw FmuError(std::string(function) + " of '" + name_ +
                   "': the instance was created without Event Mode");
  }
  return fmi3_bridge::native(component_);
}

bool Instance::event_handling_needed() const {
  return options_.event_mode_used && fmi3_bridge::event_handling_needed(component_);
}

void Instance::enter_event_mode() {
  void* i = event_mode_instance("fmi3EnterEventMode");
  check(static_cast<fmi2Status>(fmu_->fmi3_functions().enter_event_mode(i)), "fmi3EnterEventMode");
}

void Instance::enter_step_mode() {
  void* i = event_mode_instance("fmi3EnterStepMode");
  check(static_cast<fmi2Status>(fmu_->fmi3_functions().enter_step_mode(i)), "fmi3EnterStepMode");
}

bool Instance::update_discrete_states() {
  void* i = event_mode_instance("fmi3UpdateDiscreteStates");
  fmi3Boolean need_update = fmi3False, terminate = fmi3False, nominals = fmi3False,
              values = fmi3False, next_defined = fmi3False;
  fmi3Float64 next = 0;
  check(static_cast<fmi2Status>(fmu_->fmi3_functions().update_discrete_states(
            i, &need_update, &terminate, &nominals, &values, &next_defined, &next)),
        "fmi3UpdateDiscreteStates");
  return need_update;
}

bool Instance::get_clock(std::uint32_t vr) {
  void* i = event_mode_instance("fmi3GetClock");
  fmi3Clock value = fmi3ClockInactive;
  check(static_cast<fmi2Status>(fmu_->fmi3_functions().get_clock(i, &vr, 1, &value)),
        "fmi3GetClock");
  return value;
}

void Instance::set_clock(std::uint32_t vr, bool active) {
  void* i = event_mode_instance("fmi3SetClock");
  const fmi3Clock value = active;
  check(static_cast<fmi2Status>(fmu_->fmi3_functions().set_clock(i, &vr, 1, &value)),
        "fmi3SetClock");
}

std::vector<std::uint8_t> Instance::get_binary(std::uint32_t vr) const {
  void* i = event_mode_instance("fmi3GetBinary");
  std::size_t size = 0;
  fmi3Binary value = nullptr;
  check(static_cast<fmi2Status>(fmu_->fmi3_functions().get_binary(i, &vr, 1, &size, &value, 1)),
        "fmi3GetBinary");
  if (size > 0 && value == nullptr) {
    throw FmuError("fmi3GetBinary of '" + name_ + "': NULL value of " + std::to_string(size) +
                   " bytes");
  }
  return size > 0 ? std::vector<std::uint8_t>(value, value + size) : std::vector<std::uint8_t>{};
}

void Instance::set_binary(std::uint32_t vr, std::span<const std::uint8_t> value) {
  void* i = event_mode_instance("fmi3SetBinary");
  const std::size_t size = value.size();
  const fmi3Binary data = value.data();
  check(static_cast<fmi2Status>(fmu_->fmi3_functions().set_binary(i, &vr, 1, &size, &data, 1)),
        "fmi3SetBinary");
}

}  // namespace telecosim::fmu_import
