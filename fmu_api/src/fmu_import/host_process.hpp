#pragma once
/// @file
/// The importer's side of process isolation: fmi2 functions that forward each
/// call to the instance's `telecosim-fmu-host` child (host_channel.hpp).

#include <filesystem>

#include "telecosim/fmu_import/fmu.hpp"

namespace telecosim::fmu_import::host_process {

/// The function table of an isolated FMU. Its fmi2Instantiate is never
/// called (instantiate() below starts the host); the state functions are set
/// only when `cs` declares them, as for a loaded binary.
[[nodiscard]] Fmi2Functions forwarding_functions(const CoSimulationCapabilities& cs);

/// fmi2Instantiate in a new host process: the child loads `fmu.binary()` and
/// instantiates it. Each later call through forwarding_functions() waits at
/// most `call_timeout_s`; a child that dies or does not answer in time is
/// killed, and that call and all later ones return fmi2Fatal after logging
/// the function, the signal, exit status or timeout through `callbacks`.
/// @return NULL, after logging why, if the child cannot start, load the
///   binary or instantiate.
[[nodiscard]] fmi2Component instantiate(const Fmu& fmu, fmi2String instance_name, fmi2String guid,
                                        fmi2String resource_location,
                                        const fmi2CallbackFunctions* callbacks, bool visible,
                                        bool logging_on, double call_timeout_s);

/// `$TELECOSIM_FMU_HOST`, else `telecosim-fmu-host` beside this program,
/// else the one in the build tree.
[[nodiscard]] std::filesystem::path host_executable();

}  // namespace telecosim::fmu_import::host_process
