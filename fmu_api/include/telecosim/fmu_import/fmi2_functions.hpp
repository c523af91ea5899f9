#pragma once
/// @file
/// The fmi2 function table of one FMU binary and how it is filled, shared by
/// the importer (dlopen in the master) and `telecosim-fmu-host` (dlopen in a
/// child process, for an isolated component). Header-only: the host links
/// nothing of the importer.

#include <type_traits>

#include "fmi2/fmi2FunctionTypes.h"

namespace telecosim::fmu_import {

/// Addresses of the fmi2 functions of one binary. The common and
/// Co-Simulation lifecycle functions are always resolved; FMU-state and
/// serialisation functions only when the description declares the capability
/// (otherwise they are nullptr).
struct Fmi2Functions {
  fmi2GetTypesPlatformTYPE* get_types_platform = nullptr;
  fmi2GetVersionTYPE* get_version = nullptr;
  fmi2SetDebugLoggingTYPE* set_debug_logging = nullptr;
  fmi2InstantiateTYPE* instantiate = nullptr;
  fmi2FreeInstanceTYPE* free_instance = nullptr;
  fmi2SetupExperimentTYPE* setup_experiment = nullptr;
  fmi2EnterInitializationModeTYPE* enter_initialization_mode = nullptr;
  fmi2ExitInitializationModeTYPE* exit_initialization_mode = nullptr;
  fmi2TerminateTYPE* terminate = nullptr;
  fmi2ResetTYPE* reset = nullptr;
  fmi2GetRealTYPE* get_real = nullptr;
  fmi2GetIntegerTYPE* get_integer = nullptr;
  fmi2GetBooleanTYPE* get_boolean = nullptr;
  fmi2GetStringTYPE* get_string = nullptr;
  fmi2SetRealTYPE* set_real = nullptr;
  fmi2SetIntegerTYPE* set_integer = nullptr;
  fmi2SetBooleanTYPE* set_boolean = nullptr;
  fmi2SetStringTYPE* set_string = nullptr;
  fmi2DoStepTYPE* do_step = nullptr;
  fmi2CancelStepTYPE* cancel_step = nullptr;
  fmi2GetStatusTYPE* get_status = nullptr;
  fmi2GetRealStatusTYPE* get_real_status = nullptr;
  fmi2GetIntegerStatusTYPE* get_integer_status = nullptr;
  fmi2GetBooleanStatusTYPE* get_boolean_status = nullptr;
  fmi2GetStringStatusTYPE* get_string_status = nullptr;
  fmi2GetFMUstateTYPE* get_fmu_state = nullptr;
  fmi2SetFMUstateTYPE* set_fmu_state = nullptr;
  fmi2FreeFMUstateTYPE* free_fmu_state = nullptr;
  fmi2SerializedFMUstateSizeTYPE* serialized_fmu_state_size = nullptr;
  fmi2SerializeFMUstateTYPE* serialize_fmu_state = nullptr;
  fmi2DeSerializeFMUstateTYPE* deserialize_fmu_state = nullptr;
};

/// Fill `f` with `lookup(symbol)` for every function: the common and
/// Co-Simulation ones always, the FMU-state and serialisation ones only when
/// the description declares them. `lookup` returns the address or nullptr;
/// the first missing symbol is returned (nullptr if none is missing).
template <typename Lookup>
[[nodiscard]] const char* resolve_fmi2_functions(Fmi2Functions& f, bool can_get_and_set_state,
                                                 bool can_serialize_state, Lookup&& lookup) {
  const char* missing = nullptr;
  auto take = [&](const char* symbol, auto*& slot) {
    void* address = lookup(symbol);
    if (address == nullptr && missing == nullptr) missing = symbol;
    slot = reinterpret_cast<std::remove_reference_t<decltype(slot)>>(address);
  };
  take("fmi2GetTypesPlatform", f.get_types_platform);
  take("fmi2GetVersion", f.get_version);
  take("fmi2SetDebugLogging", f.set_debug_logging);
  take("fmi2Instantiate", f.instantiate);
  take("fmi2FreeInstance", f.free_instance);
  take("fmi2SetupExperiment", f.setup_experiment);
  take("fmi2EnterInitializationMode", f.enter_initialization_mode);
  take("fmi2ExitInitializationMode", f.exit_initialization_mode);
  take("fmi2Terminate", f.terminate);
  take("fmi2Reset", f.reset);
  take("fmi2GetReal", f.get_real);
  take("fmi2GetInteger", f.get_integer);
  take("fmi2GetBoolean", f.get_boolean);
  take("fmi2GetString", f.get_string);
  take("fmi2SetReal", f.set_real);
  take("fmi2SetInteger", f.set_integer);
  take("fmi2SetBoolean", f.set_boolean);
  take("fmi2SetString", f.set_string);
  take("fmi2DoStep", f.do_step);
  take("fmi2CancelStep", f.cancel_step);
  take("fmi2GetStatus", f.get_status);
  take("fmi2GetRealStatus", f.get_real_status);
  take("fmi2GetIntegerStatus", f.get_integer_status);
  take("fmi2GetBooleanStatus", f.get_boolean_status);
  take("fmi2GetStringStatus", f.get_string_status);
  if (can_get_and_set_state) {
    take("fmi2GetFMUstate", f.get_fmu_state);
    take("fmi2SetFMUstate", f.set_fmu_state);
    take("fmi2FreeFMUstate", f.free_fmu_state);
  }
  if (can_serialize_state) {
    take("fmi2SerializedFMUstateSize", f.serialized_fmu_state_size);
    take("fmi2SerializeFMUstate", f.serialize_fmu_state);
    take("fmi2DeSerializeFMUstate", f.deserialize_fmu_state);
  }
  return missing;
}

}  // namespace telecosim::fmu_import
