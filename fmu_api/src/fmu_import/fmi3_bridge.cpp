#include "fmi3_bridge.hpp"

#include <limits>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

namespace telecosim::fmu_import::fmi3_bridge {
namespace {

/// The FMI 3.0 type behind a Real or Integer value reference, where it is
/// not the usual Float64 / Int32.
enum class Narrow { kFloat32, kInt8, kUInt8, kInt16, kUInt16 };

struct Bridge {
  const Fmi3Functions* f = nullptr;
  fmi3Instance instance = nullptr;
  fmi2CallbackLogger logger = nullptr;
  fmi2ComponentEnvironment environment = nullptr;
  std::string name;
  std::unordered_map<fmi3ValueReference, Narrow> narrow;  ///< only the non-Float64/Int32 ones
  std::unordered_map<fmi3ValueReference, std::string> names;
  bool tolerance_defined = false;
  double tolerance = 0;
  double start_time = 0;
  bool stop_time_defined = false;
  double stop_time = 0;
  double last_successful_time = 0;
  bool terminate_requested = false;
  bool event_mode_used = false;
  bool event_handling_needed = false;       ///< the last fmi3DoStep's
  std::unique_ptr<fmi3Boolean[]> booleans;  ///< fmi2Boolean (int) <-> fmi3Boolean (bool)
  std::size_t boolean_capacity = 0;

  void log(fmi2Status status, const std::string& message) const {
    if (logger != nullptr) {
      logger(environment, name.c_str(), status, "logStatusError", "%s", message.c_str());
    }
  }
  fmi3Boolean* boolean_buffer(std::size_t n) {
    if (n > boolean_capacity) {
      booleans = std::make_unique<fmi3Boolean[]>(n);
      boolean_capacity = n;
    }
    return booleans.get();
  }
};

Bridge* bridge(fmi2Component c) { return static_cast<Bridge*>(c); }

void log_message(fmi3InstanceEnvironment environment, fmi3Status status, fmi3String category,
                 fmi3String message) {
  const auto* b = static_cast<const Bridge*>(environment);
  if (b == nullptr || b->logger == nullptr) return;
  b->logger(b->environment, b->name.c_str(), static_cast<fmi2Status>(status),
            category != nullptr ? category : "", "%s", message != nullptr ? message : "");
}

fmi2Status status(fmi3Status s) { return static_cast<fmi2Status>(s); }

template <typename T>
fmi2Status get_narrow(Bridge* b, fmi3ValueReference vr, Narrow kind, T* out) {
  fmi3Status s = fmi3OK;
  switch (kind) {
    case Narrow::kFloat32: {
      fmi3Float32 v = 0;
      s = b->f->get_float32(b->instance, &vr, 1, &v, 1);
      *out = static_cast<T>(v);
      break;
    }
    case Narrow::kInt8: {
      fmi3Int8 v = 0;
      s = b->f->get_int8(b->instance, &vr, 1, &v, 1);
      *out = static_cast<T>(v);
      break;
    }
    case Narrow::kUInt8: {
      fmi3UInt8 v = 0;
      s = b->f->get_uint8(b->instance, &vr, 1, &v, 1);
      *out = static_cast<T>(v);
      break;
    }
    case Narrow::kInt16: {
      fmi3Int16 v = 0;
      s = b->f->get_int16(b->instance, &vr, 1, &v, 1);
      *out = static_cast<T>(v);
      break;
    }
    case Narrow::kUInt16: {
      fmi3UInt16 v = 0;
      s = b->f->get_uint16(b->instance, &vr, 1, &v, 1);
      *out = static_cast<T>(v);
      break;
    }
  }
  return status(s);
}

template <typename T>
bool fits(int value) {
  return value >= std::numeric_limits<T>::min() && value <= std::numeric_limits<T>::max();
}

fmi2Status set_narrow_integer(Bridge* b, fmi3ValueReference vr, Narrow kind, int value) {
  const char* type = kind == Narrow::kInt8    ? "Int8"
                     : kind == Narrow::kUInt8 ? "UInt8"
                     : kind == Narrow::kInt16 ? "Int16"
                                              : "UInt16";
  const bool ok = kind == Narrow::kInt8    ? fits<fmi3Int8>(value)
                  : kind == Narrow::kUInt8 ? fits<fmi3UInt8>(value)
                  : kind == Narrow::kInt16 ? fits<fmi3Int16>(value)
                                           : fits<fmi3UInt16>(value);
  if (!ok) {
    b->log(fmi2Error, "value " + std::to_string(value) + " does not fit variable '" + b->names[vr] +
                          "' (FMI 3.0 " + type + ")");
    return fmi2Error;
  }
  switch (kind) {
    case Narrow::kInt8: {
      const auto v = static_cast<fmi3Int8>(value);
      return status(b->f->set_int8(b->instance, &vr, 1, &v, 1));
    }
    case Narrow::kUInt8: {
      const auto v = static_cast<fmi3UInt8>(value);
      return status(b->f->set_uint8(b->instance, &vr, 1, &v, 1));
    }
    case Narrow::kInt16: {
      const auto v = static_cast<fmi3Int16>(value);
      return status(b->f->set_int16(b->instance, &vr, 1, &v, 1));
    }
    default: {
      const auto v = static_cast<fmi3UInt16>(value);
      return status(b->f->set_uint16(b->instance, &vr, 1, &v, 1));
    }
  }
}

/// Values one by one where a value reference is narrow, else in one call.
template <typename Whole, typename One>
fmi2Status each(Bridge* b, const fmi2ValueReference vr[], std::size_t n, Whole whole, One one) {
  bool all_wide = true;
  for (std::size_t i = 0; i < n && all_wide && !b->narrow.empty(); ++i) {
    all_wide = !b->narrow.contains(vr[i]);
  }
  if (all_wide) return whole();
  fmi2Status worst = fmi2OK;
  for (std::size_t i = 0; i < n; ++i) {
    const fmi2Status s = one(i);
    if (s > worst) worst = s;
    if (s >= fmi2Error) return s;
  }
  return worst;
}

fmi2Status get_real(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Real v[]) {
  Bridge* b = bridge(c);
  return each(
      b, vr, n, [&] { return status(b->f->get_float64(b->instance, vr, n, v, n)); },
      [&](std::size_t i) {
        const auto it = b->narrow.find(vr[i]);
        return it != b->narrow.end() ? get_narrow(b, vr[i], it->second, &v[i])
                                     : status(b->f->get_float64(b->instance, &vr[i], 1, &v[i], 1));
      });
}

fmi2Status set_real(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Real v[]) {
  Bridge* b = bridge(c);
  return each(
      b, vr, n, [&] { return status(b->f->set_float64(b->instance, vr, n, v, n)); },
      [&](std::size_t i) {
        if (b->narrow.contains(vr[i])) {
          const auto x = static_cast<fmi3Float32>(v[i]);
          return status(b->f->set_float32(b->instance, &vr[i], 1, &x, 1));
        }
        return status(b->f->set_float64(b->instance, &vr[i], 1, &v[i], 1));
      });
}

fmi2Status get_integer(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Integer v[]) {
  Bridge* b = bridge(c);
  return each(
      b, vr, n, [&] { return status(b->f->get_int32(b->instance, vr, n, v, n)); },
      [&](std::size_t i) {
        const auto it = b->narrow.find(vr[i]);
        return it != b->narrow.end() ? get_narrow(b, vr[i], it->second, &v[i])
                                     : status(b->f->get_int32(b->instance, &vr[i], 1, &v[i], 1));
      });
}

fmi2Status set_integer(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                       const fmi2Integer v[]) {
  Bridge* b = bridge(c);
  return each(
      b, vr, n, [&] { return status(b->f->set_int32(b->instance, vr, n, v, n)); },
      [&](std::size_t i) {
        const auto it = b->narrow.find(vr[i]);
        return it != b->narrow.end() ? set_narrow_integer(b, vr[i], it->second, v[i])
                                     : status(b->f->set_int32(b->instance, &vr[i], 1, &v[i], 1));
      });
}

fmi2Status get_boolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Boolean v[]) {
  Bridge* b = bridge(c);
  fmi3Boolean* values = b->boolean_buffer(n);
  const fmi2Status s = status(b->f->get_boolean(b->instance, vr, n, values, n));
  if (s < fmi2Error) {
    for (std::size_t i = 0; i < n; ++i) v[i] = values[i] ? fmi2True : fmi2False;
  }
  return s;
}

fmi2Status set_boolean(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                       const fmi2Boolean v[]) {
  Bridge* b = bridge(c);
  fmi3Boolean* values = b->boolean_buffer(n);
  for (std::size_t i = 0; i < n; ++i) values[i] = v[i] != fmi2False;
  return status(b->f->set_boolean(b->instance, vr, n, values, n));
}

fmi2Status get_string(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2String v[]) {
  Bridge* b = bridge(c);
  return status(b->f->get_string(b->instance, vr, n, v, n));
}

fmi2Status set_string(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                      const fmi2String v[]) {
  Bridge* b = bridge(c);
  return status(b->f->set_string(b->instance, vr, n, v, n));
}

const char* types_platform() { return "default"; }
const char* version() { return "3.0"; }

fmi2Status set_debug_logging(fmi2Component c, fmi2Boolean on, size_t n, const fmi2String cats[]) {
  Bridge* b = bridge(c);
  return status(b->f->set_debug_logging(b->instance, on != fmi2False, n, cats));
}

void free_instance(fmi2Component c) {
  std::unique_ptr<Bridge> b(bridge(c));
  if (b != nullptr) b->f->free_instance(b->instance);
}

fmi2Status setup_experiment(fmi2Component c, fmi2Boolean tolerance_defined, fmi2Real tolerance,
                            fmi2Real start_time, fmi2Boolean stop_time_defined,
                            fmi2Real stop_time) {
  Bridge* b = bridge(c);
  b->tolerance_defined = tolerance_defined != fmi2False;
  b->tolerance = tolerance;
  b->start_time = start_time;
  b->stop_time_defined = stop_time_defined != fmi2False;
  b->stop_time = stop_time;
  b->last_successful_time = start_time;
  return fmi2OK;
}

fmi2Status enter_initialization_mode(fmi2Component c) {
  Bridge* b = bridge(c);
  return status(b->f->enter_initialization_mode(b->instance, b->tolerance_defined, b->tolerance,
                                                b->start_time, b->stop_time_defined, b->stop_time));
}

fmi2Status exit_initialization_mode(fmi2Component c) {
  Bridge* b = bridge(c);
  return status(b->f->exit_initialization_mode(b->instance));
}

fmi2Status terminate(fmi2Component c) {
  Bridge* b = bridge(c);
  return status(b->f->terminate(b->instance));
}

fmi2Status reset(fmi2Component c) {
  Bridge* b = bridge(c);
  b->last_successful_time = 0;
  b->terminate_requested = false;
  return status(b->f->reset(b->instance));
}

fmi2Status do_step(fmi2Component c, fmi2Real t, fmi2Real h, fmi2Boolean no_set_state_prior) {
  Bridge* b = bridge(c);
  fmi3Boolean event_handling_needed = fmi3False, terminate_simulation = fmi3False,
              early_return = fmi3False;
  double last = t;
  const fmi2Status s =
      status(b->f->do_step(b->instance, t, h, no_set_state_prior != fmi2False,
                           &event_handling_needed, &terminate_simulation, &early_return, &last));
  if (s >= fmi2Error) return s;
  b->last_successful_time = last;
  b->terminate_requested = terminate_simulation;
  b->event_handling_needed = event_handling_needed && b->event_mode_used;
  if ((event_handling_needed && !b->event_mode_used) || early_return) {
    b->log(fmi2Error, std::string("fmi3DoStep asked for ") +
                          (early_return ? "an early return" : "Event Mode") +
                          ", which the FMU was instantiated without (eventModeUsed and "
                          "earlyReturnAllowed are false)");
    return fmi2Error;
  }
  return s;
}

fmi2Status cancel_step(fmi2Component c) {
  bridge(c)->log(fmi2Error, "fmi2CancelStep: FMI 3.0 has no asynchronous steps");
  return fmi2Error;
}

fmi2Status no_status(fmi2Component, fmi2StatusKind, void*) { return fmi2Discard; }

fmi2Status get_status(fmi2Component c, const fmi2StatusKind kind, fmi2Status* value) {
  return no_status(c, kind, value);
}
fmi2Status get_integer_status(fmi2Component c, const fmi2StatusKind kind, fmi2Integer* value) {
  return no_status(c, kind, value);
}
fmi2Status get_string_status(fmi2Component c, const fmi2StatusKind kind, fmi2String* value) {
  return no_status(c, kind, value);
}

fmi2Status get_real_status(fmi2Component c, const fmi2StatusKind kind, fmi2Real* value) {
  if (kind != fmi2LastSuccessfulTime || value == nullptr) return fmi2Discard;
  *value = bridge(c)->last_successful_time;
  return fmi2OK;
}

fmi2Status get_boolean_status(fmi2Component c, const fmi2StatusKind kind, fmi2Boolean* value) {
  if (kind != fmi2Terminated || value == nullptr) return fmi2Discard;
  *value = bridge(c)->terminate_requested ? fmi2True : fmi2False;
  return fmi2OK;
}

fmi2Status get_fmu_state(fmi2Component c, fmi2FMUstate* state) {
  Bridge* b = bridge(c);
  return status(b->f->get_fmu_state(b->instance, state));
}

fmi2Status set_fmu_state(fmi2Component c, fmi2FMUstate state) {
  Bridge* b = bridge(c);
  return status(b->f->set_fmu_state(b->instance, state));
}

fmi2Status free_fmu_state(fmi2Component c, fmi2FMUstate* state) {
  Bridge* b = bridge(c);
  return status(b->f->free_fmu_state(b->instance, state));
}

fmi2Status serialized_size(fmi2Component c, fmi2FMUstate state, size_t* size) {
  Bridge* b = bridge(c);
  return status(b->f->serialized_fmu_state_size(b->instance, state, size));
}

fmi2Status serialize(fmi2Component c, fmi2FMUstate state, fmi2Byte out[], size_t size) {
  Bridge* b = bridge(c);
  return status(
      b->f->serialize_fmu_state(b->instance, state, reinterpret_cast<fmi3Byte*>(out), size));
}

fmi2Status deserialize(fmi2Component c, const fmi2Byte in[], size_t size, fmi2FMUstate* state) {
  Bridge* b = bridge(c);
  return status(
      b->f->deserialize_fmu_state(b->instance, reinterpret_cast<const fmi3Byte*>(in), size, state));
}

}  // namespace

Fmi2Functions functions() {
  Fmi2Functions f;
  f.get_types_platform = types_platform;
  f.get_version = version;
  f.set_debug_logging = set_debug_logging;
  f.free_instance = free_instance;
  f.setup_experiment = setup_experiment;
  f.enter_initialization_mode = enter_initialization_mode;
  f.exit_initialization_mode = exit_initialization_mode;
  f.terminate = terminate;
  f.reset = reset;
  f.get_real = get_real;
  f.get_integer = get_integer;
  f.get_boolean = get_boolean;
  f.get_string = get_string;
  f.set_real = set_real;
  f.set_integer = set_integer;
  f.set_boolean = set_boolean;
  f.set_string = set_string;
  f.do_step = do_step;
  f.cancel_step = cancel_step;
  f.get_status = get_status;
  f.get_real_status = get_real_status;
  f.get_integer_status = get_integer_status;
  f.get_boolean_status = get_boolean_status;
  f.get_string_status = get_string_status;
  f.get_fmu_state = get_fmu_state;
  f.set_fmu_state = set_fmu_state;
  f.free_fmu_state = free_fmu_state;
  f.serialized_fmu_state_size = serialized_size;
  f.serialize_fmu_state = serialize;
  f.deserialize_fmu_state = deserialize;
  return f;
}

fmi3Instance native(fmi2Component c) { return bridge(c)->instance; }

bool event_handling_needed(fmi2Component c) { return bridge(c)->event_handling_needed; }

fmi2Component instantiate(const Fmi3Functions& f, const ModelDescription& md,
                          const std::filesystem::path& resources, const char* instance_name,
                          const fmi2CallbackFunctions* callbacks, bool logging_on,
                          ClockUse clocks) {
  auto b = std::make_unique<Bridge>();
  b->f = &f;
  b->logger = callbacks->logger;
  b->environment = callbacks->componentEnvironment;
  b->name = instance_name;
  for (const ScalarVariable& v : md.variables) {
    const std::string& t = v.fmi3_type;
    if (t == "Float32") b->narrow.emplace(v.value_reference, Narrow::kFloat32);
    if (t == "Int8") b->narrow.emplace(v.value_reference, Narrow::kInt8);
    if (t == "UInt8") b->narrow.emplace(v.value_reference, Narrow::kUInt8);
    if (t == "Int16") b->narrow.emplace(v.value_reference, Narrow::kInt16);
    if (t == "UInt16") b->narrow.emplace(v.value_reference, Narrow::kUInt16);
    if (b->narrow.contains(v.value_reference)) b->names.emplace(v.value_reference, v.name);
  }
  if (md.has_clocks && clocks == ClockUse::kRefused) {
    b->log(fmi2Error, "fmi3InstantiateCoSimulation: model '" + md.model_name +
                          "' has clocks outside an FMI-LS-BUS bus terminal; this master runs "
                          "Event Mode only for bus terminals");
    return nullptr;
  }
  b->event_mode_used = clocks == ClockUse::kEventMode;
  // resourcePath: a native directory path ending in a separator, or NULL.
  std::error_code ec;
  std::string path;
  if (std::filesystem::is_directory(resources, ec)) {
    path = std::filesystem::absolute(resources).string();
    if (path.empty() || path.back() != '/') path += '/';
  }
  b->instance = f.instantiate_co_simulation(
      instance_name, md.guid.c_str(), path.empty() ? nullptr : path.c_str(), fmi3False, logging_on,
      b->event_mode_used, /*earlyReturnAllowed=*/fmi3False, nullptr, 0, b.get(), log_message,
      nullptr);
  if (b->instance == nullptr) return nullptr;
  return b.release();
}

}  // namespace telecosim::fmu_import::fmi3_bridge
