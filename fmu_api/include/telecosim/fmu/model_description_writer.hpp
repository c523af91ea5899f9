#pragma once
/// @file
/// Generates modelDescription.xml from a component's variable table.

#include <string>
#include <string_view>

#include "telecosim/fmu/model_info.hpp"

namespace telecosim::fmu {

/// The FMI 2.0 Co-Simulation modelDescription.xml of `definition`, with
/// `guid` as its guid attribute: CoSimulation capabilities, UnitDefinitions
/// (with SI base-unit exponents for the units telecosim uses), LogCategories,
/// DefaultExperiment, ModelVariables in table order and ModelStructure
/// (Outputs; InitialUnknowns = outputs with initial approx/calculated and
/// calculated parameters, by the standard's rule in section 2.2.8).
/// Deterministic: the same definition gives the same bytes.
[[nodiscard]] std::string write_model_description(const ModelDefinition& definition,
                                                  std::string_view guid);

/// The FMI 3.0 Co-Simulation modelDescription.xml of the same table, with
/// `token` as its instantiationToken: Float64/Int32/Boolean/String scalars,
/// value references by fmi3_value_reference(), the independent variable
/// `time` first, then the bus terminal's variables if there is one (and
/// with it Event Mode) (docs/fmi-variables.md, "FMI 3.0").
[[nodiscard]] std::string write_model_description_fmi3(const ModelDefinition& definition,
                                                       std::string_view token);

/// The terminalsAndIcons/terminalsAndIcons.xml of a component with a bus
/// terminal: one Terminal of kind org.fmi-ls-bus.network-terminal.
/// @throws std::invalid_argument if the definition has no terminal.
[[nodiscard]] std::string write_terminals_and_icons(const ModelDefinition& definition);

/// extra/org.fmi-standard.fmi-ls-bus/fmi-ls-manifest.xml of the same: a
/// network FMU (isBusSimulationFMU="false") of FMI-LS-BUS 1.0.0.
/// @throws std::invalid_argument if the definition has no terminal.
[[nodiscard]] std::string write_ls_bus_manifest(const ModelDefinition& definition);

/// Shortest text that reads back as exactly `value` (std::to_chars).
[[nodiscard]] std::string format_real(double value);

}  // namespace telecosim::fmu
