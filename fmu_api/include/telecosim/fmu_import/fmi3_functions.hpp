#pragma once
/// @file
/// The fmi3 function table of one FMU binary and how it is filled (the
/// Co-Simulation subset the importer calls). The master reaches an FMI 3.0
/// FMU through the fmi2-shaped table of fmi3_bridge (src/fmu_import), so
/// this table is what the bridge and the FMI 3.0 C API tests use.

#include <type_traits>

#include "fmi3/fmi3FunctionTypes.h"

namespace telecosim::fmu_import {

/// Addresses of the fmi3 functions of one binary that the importer and the
/// tests call (every FMI 3.0 binary exports them all).
struct Fmi3Functions {
  fmi3GetVersionTYPE* get_version = nullptr;
  fmi3SetDebugLoggingTYPE* set_debug_logging = nullptr;
  fmi3InstantiateCoSimulationTYPE* instantiate_co_simulation = nullptr;
  fmi3FreeInstanceTYPE* free_instance = nullptr;
  fmi3EnterInitializationModeTYPE* enter_initialization_mode = nullptr;
  fmi3ExitInitializationModeTYPE* exit_initialization_mode = nullptr;
  fmi3TerminateTYPE* terminate = nullptr;
  fmi3ResetTYPE* reset = nullptr;
  fmi3EnterEventModeTYPE* enter_event_mode = nullptr;
  fmi3EnterStepModeTYPE* enter_step_mode = nullptr;
  fmi3GetFloat64TYPE* get_float64 = nullptr;
  fmi3SetFloat64TYPE* set_float64 = nullptr;
  fmi3GetFloat32TYPE* get_float32 = nullptr;
  fmi3SetFloat32TYPE* set_float32 = nullptr;
  fmi3GetInt8TYPE* get_int8 = nullptr;
  fmi3SetInt8TYPE* set_int8 = nullptr;
  fmi3GetUInt8TYPE* get_uint8 = nullptr;
  fmi3SetUInt8TYPE* set_uint8 = nullptr;
  fmi3GetInt16TYPE* get_int16 = nullptr;
  fmi3SetInt16TYPE* set_int16 = nullptr;
  fmi3GetUInt16TYPE* get_uint16 = nullptr;
  fmi3SetUInt16TYPE* set_uint16 = nullptr;
  fmi3GetInt32TYPE* get_int32 = nullptr;
  fmi3SetInt32TYPE* set_int32 = nullptr;
  fmi3GetUInt64TYPE* get_uint64 = nullptr;
  fmi3SetUInt64TYPE* set_uint64 = nullptr;
  fmi3GetBooleanTYPE* get_boolean = nullptr;
  fmi3SetBooleanTYPE* set_boolean = nullptr;
  fmi3GetStringTYPE* get_string = nullptr;
  fmi3SetStringTYPE* set_string = nullptr;
  fmi3DoStepTYPE* do_step = nullptr;
  fmi3UpdateDiscreteStatesTYPE* update_discrete_states = nullptr;
  fmi3GetClockTYPE* get_clock = nullptr;
  fmi3SetClockTYPE* set_clock = nullptr;
  fmi3GetBinaryTYPE* get_binary = nullptr;
  fmi3SetBinaryTYPE* set_binary = nullptr;
  fmi3GetFMUStateTYPE* get_fmu_state = nullptr;
  fmi3SetFMUStateTYPE* set_fmu_state = nullptr;
  fmi3FreeFMUStateTYPE* free_fmu_state = nullptr;
  fmi3SerializedFMUStateSizeTYPE* serialized_fmu_state_size = nullptr;
  fmi3SerializeFMUStateTYPE* serialize_fmu_state = nullptr;
  fmi3DeserializeFMUStateTYPE* deserialize_fmu_state = nullptr;
};

/// Fill `f` with `lookup(symbol)`: the lifecycle, value and step functions
/// always, the FMU-state ones only when the description declares them.
/// @return the first missing symbol, or nullptr.
template <typename Lookup>
[[nodiscard]] const char* resolve_fmi3_functions(Fmi3Functions& f, bool can_get_and_set_state,
                                                 bool can_serialize_state, Lookup&& lookup) {
  const char* missing = nullptr;
  auto take = [&](const char* symbol, auto*& slot) {
    void* address = lookup(symbol);
    if (address == nullptr && missing == nullptr) missing = symbol;
    slot = reinterpret_cast<std::remove_reference_t<decltype(slot)>>(address);
  };
  take("fmi3GetVersion", f.get_version);
  take("fmi3SetDebugLogging", f.set_debug_logging);
  take("fmi3InstantiateCoSimulation", f.instantiate_co_simulation);
  take("fmi3FreeInstance", f.free_instance);
  take("fmi3EnterInitializationMode", f.enter_initialization_mode);
  take("fmi3ExitInitializationMode", f.exit_initialization_mode);
  take("fmi3Terminate", f.terminate);
  take("fmi3Reset", f.reset);
  take("fmi3EnterEventMode", f.enter_event_mode);
  take("fmi3EnterStepMode", f.enter_step_mode);
  take("fmi3GetFloat64", f.get_float64);
  take("fmi3SetFloat64", f.set_float64);
  take("fmi3GetFloat32", f.get_float32);
  take("fmi3SetFloat32", f.set_float32);
  take("fmi3GetInt8", f.get_int8);
  take("fmi3SetInt8", f.set_int8);
  take("fmi3GetUInt8", f.get_uint8);
  take("fmi3SetUInt8", f.set_uint8);
  take("fmi3GetInt16", f.get_int16);
  take("fmi3SetInt16", f.set_int16);
  take("fmi3GetUInt16", f.get_uint16);
  take("fmi3SetUInt16", f.set_uint16);
  take("fmi3GetInt32", f.get_int32);
  take("fmi3SetInt32", f.set_int32);
  take("fmi3GetUInt64", f.get_uint64);
  take("fmi3SetUInt64", f.set_uint64);
  take("fmi3GetBoolean", f.get_boolean);
  take("fmi3SetBoolean", f.set_boolean);
  take("fmi3GetString", f.get_string);
  take("fmi3SetString", f.set_string);
  take("fmi3DoStep", f.do_step);
  take("fmi3UpdateDiscreteStates", f.update_discrete_states);
  take("fmi3GetClock", f.get_clock);
  take("fmi3SetClock", f.set_clock);
  take("fmi3GetBinary", f.get_binary);
  take("fmi3SetBinary", f.set_binary);
  if (can_get_and_set_state) {
    take("fmi3GetFMUState", f.get_fmu_state);
    take("fmi3SetFMUState", f.set_fmu_state);
    take("fmi3FreeFMUState", f.free_fmu_state);
  }
  if (can_serialize_state) {
    take("fmi3SerializedFMUStateSize", f.serialized_fmu_state_size);
    take("fmi3SerializeFMUState", f.serialize_fmu_state);
    take("fmi3DeserializeFMUState", f.deserialize_fmu_state);
  }
  return missing;
}

}  // namespace telecosim::fmu_import
