#pragma once
/// @file
/// An FMI 3.0 Co-Simulation FMU behind the importer's fmi2 function table,
/// so that Instance and the master hold both versions behind one interface
/// (DESIGN.md, section 9b). Each fmi2 call becomes the FMI 3.0 call of the
/// same meaning:
/// - fmi2SetupExperiment is kept and passed on by fmi3EnterInitializationMode;
/// - Real is Float64 or Float32 (rounded to nearest on set), Integer is Int32,
///   Int16, UInt16, Int8 or UInt8 (a value out of range is refused, named),
///   Boolean and String as they are;
/// - fmi3DoStep's lastSuccessfulTime and terminateSimulation answer
///   fmi2GetRealStatus(fmi2LastSuccessfulTime) and
///   fmi2GetBooleanStatus(fmi2Terminated); an fmi3Discard is an fmi2Discard;
/// - the FMU is instantiated without early return or intermediate update,
///   and with Event Mode only for an FMI-LS-BUS bus terminal the master
///   connects (ClockUse::kEventMode); its Event Mode calls go straight to
///   the FMU (Instance, native()). Clocks elsewhere are refused.

#include <filesystem>

#include "telecosim/fmu_import/fmi2_functions.hpp"
#include "telecosim/fmu_import/fmi3_functions.hpp"
#include "telecosim/fmu_import/model_description.hpp"

namespace telecosim::fmu_import::fmi3_bridge {

/// The fmi2 table whose functions translate to the FMI 3.0 binary's. Their
/// fmi2Component is what instantiate() returns; `instantiate` itself is
/// nullptr (use fmi3_bridge::instantiate).
[[nodiscard]] Fmi2Functions functions();

/// What the FMU's clocks may do.
enum class ClockUse {
  kRefused,    ///< an FMU with clocks is refused (they need Event Mode)
  kIdle,       ///< its clocks all belong to bus terminals left unconnected
  kEventMode,  ///< eventModeUsed: the master drives a bus terminal
};

/// fmi3InstantiateCoSimulation behind an fmi2Component. The FMU logs
/// through `callbacks->logger`. @return nullptr if the FMU refuses (its
/// reason logged).
[[nodiscard]] fmi2Component instantiate(const Fmi3Functions& f, const ModelDescription& md,
                                        const std::filesystem::path& resources,
                                        const char* instance_name,
                                        const fmi2CallbackFunctions* callbacks, bool logging_on,
                                        ClockUse clocks);

/// The FMI 3.0 instance behind a bridged component.
[[nodiscard]] fmi3Instance native(fmi2Component c);
/// Whether its last fmi3DoStep asked for Event Mode (only with kEventMode).
[[nodiscard]] bool event_handling_needed(fmi2Component c);

}  // namespace telecosim::fmu_import::fmi3_bridge
