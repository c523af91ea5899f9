#pragma once
/// @file
/// The one variable table of a component: the single source of truth from
/// which the framework implements the fmi2 C API and from which
/// modelDescription.xml is generated at build time.

#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "fmi2/fmi2TypesPlatform.h"
#include "telecosim/fmi2/variable.hpp"

namespace telecosim::fmu {

using fmi2::Causality;
using fmi2::Initial;
using fmi2::Variability;
using fmi2::VariableType;

/// A start value; its alternative must match the variable's type
/// (double for Real, int for Integer, bool for Boolean, string for String).
using StartValue = std::variant<std::monostate, double, int, bool, std::string>;

/// One scalar variable, as in a ScalarVariable element of the standard.
struct Variable {
  std::string name;
  fmi2ValueReference value_reference = 0;
  VariableType type = VariableType::kReal;
  Causality causality = Causality::kLocal;
  Variability variability = Variability::kContinuous;
  /// std::nullopt = the standard's default for causality/variability.
  std::optional<Initial> initial;
  StartValue start;
  /// Unit of a Real, in the standard's spelling ("m", "rad/s", "N.m", "1").
  std::string unit;
  std::string description;
  /// Range of a Real or Integer. Setting an input or parameter outside it is
  /// clamped with fmi2Warning (see docs/architecture.md, "Bad values").
  std::optional<double> min;
  std::optional<double> max;

  [[nodiscard]] bool has_start() const { return !std::holds_alternative<std::monostate>(start); }
  [[nodiscard]] std::optional<Initial> effective_initial() const {
    return fmi2::effective_initial(causality, variability, initial);
  }
};

/// Convenience constructors for the common kinds; any other combination can be
/// written as a Variable aggregate.
[[nodiscard]] Variable real_input(std::string name, fmi2ValueReference vr, double start,
                                  std::string unit, std::string description);
[[nodiscard]] Variable real_output(std::string name, fmi2ValueReference vr, std::string unit,
                                   std::string description);
[[nodiscard]] Variable real_parameter(std::string name, fmi2ValueReference vr, double start,
                                      std::string unit, std::string description,
                                      Variability variability = Variability::kFixed);
[[nodiscard]] Variable integer_parameter(std::string name, fmi2ValueReference vr, int start,
                                         std::string description,
                                         Variability variability = Variability::kFixed);
[[nodiscard]] Variable boolean_input(std::string name, fmi2ValueReference vr, bool start,
                                     std::string description);
[[nodiscard]] Variable boolean_output(std::string name, fmi2ValueReference vr,
                                      std::string description);
[[nodiscard]] Variable string_parameter(std::string name, fmi2ValueReference vr, std::string start,
                                        std::string description);

/// FMI 3.0 has one value-reference namespace for all variables (FMI 2.0 one
/// per type): there, 0 is the independent variable `time` and the variable at
/// position `index` of the table has index + 1.
inline constexpr std::uint32_t kFmi3TimeValueReference = 0;
[[nodiscard]] inline constexpr std::uint32_t fmi3_value_reference(std::size_t index) {
  return static_cast<std::uint32_t>(index + 1);
}

/// Honest capability flags of the CoSimulation element.
struct CoSimulationCapabilities {
  bool can_handle_variable_communication_step_size = true;
  bool can_get_and_set_fmu_state = false;
  bool can_serialize_fmu_state = false;
  bool can_be_instantiated_only_once_per_process = false;
  bool needs_execution_tool = false;
};

/// The DefaultExperiment element (all optional).
struct DefaultExperiment {
  std::optional<double> start_time_s;
  std::optional<double> stop_time_s;
  std::optional<double> tolerance;
  std::optional<double> step_size_s;
};

/// An FMI-LS-BUS CAN Bus Terminal (FMI 3.0 build only): four variables that
/// follow the table's in the FMI 3.0 description, `<name>.Rx_Data` and
/// `<name>.Tx_Data` (Binary, the LS-BUS operations) and `<name>.Rx_Clock`
/// and `<name>.Tx_Clock` (triggered clocks), with the terminal in
/// terminalsAndIcons.xml and the layered standard's manifest. The FMI 2.0
/// build has no Binary or clocks and leaves the terminal out.
struct BusTerminal {
  std::string name = "CAN";
  std::string description;
};

/// Offsets of the terminal's variables after the table's last one, in
/// FMI 3.0 value references: fmi3_value_reference(variables.size()) + offset.
enum class BusMember : std::uint32_t { kRxData, kRxClock, kTxData, kTxClock };
[[nodiscard]] inline constexpr std::uint32_t fmi3_bus_value_reference(std::size_t variable_count,
                                                                      BusMember member) {
  return fmi3_value_reference(variable_count) + static_cast<std::uint32_t>(member);
}

/// Everything modelDescription.xml says about a component.
struct ModelDefinition {
  std::string model_name;
  /// C identifier; also the name of the binary (`<id>.so`).
  std::string model_identifier;
  std::string description;
  std::string author;
  std::string version;
  CoSimulationCapabilities capabilities;
  DefaultExperiment default_experiment;
  std::vector<Variable> variables;
  /// FMI 3.0 only; a component with one has Event Mode there.
  std::optional<BusTerminal> bus_terminal;
};

/// A validated ModelDefinition with its derived GUID and lookup tables.
/// Immutable after construction; one static instance per component type.
class ModelInfo {
 public:
  /// Log categories every telecosim FMU offers to fmi2SetDebugLogging.
  static const std::vector<std::string>& log_categories();

  /// @throws std::invalid_argument listing every rule the definition breaks:
  ///   non-identifier modelIdentifier, empty or duplicate names, the name `time`
  ///   (the FMI 3.0 build's independent variable), duplicate value
  ///   references within one type, illegal causality/variability/initial,
  ///   missing or forbidden start, start of the wrong type, min > max, start
  ///   outside [min, max], value references above kMaxValueReference.
  explicit ModelInfo(ModelDefinition definition);

  /// Value references are stored densely per type; keep them small.
  static constexpr fmi2ValueReference kMaxValueReference = 1u << 20;

  [[nodiscard]] const ModelDefinition& definition() const { return definition_; }
  [[nodiscard]] const std::vector<Variable>& variables() const { return definition_.variables; }
  /// `{xxxxxxxx-xxxx-xxxx-xxxx-xxxxxxxxxxxx}`, a hash of everything in the
  /// description but the GUID itself, so any change of the table changes it.
  [[nodiscard]] const std::string& guid() const { return guid_; }

  /// Index into variables() of the variable (type, vr), or -1.
  [[nodiscard]] std::int32_t index_of(VariableType type, fmi2ValueReference vr) const {
    const auto& map = index_by_vr_[static_cast<std::size_t>(type)];
    return vr < map.size() ? map[vr] : -1;
  }
  /// Position of variable `index` among the variables of its type (its slot in
  /// a value store).
  [[nodiscard]] std::uint32_t slot_of(std::int32_t index) const {
    return slot_[static_cast<std::size_t>(index)];
  }
  /// Number of variables of a type.
  [[nodiscard]] std::uint32_t count(VariableType type) const {
    return counts_[static_cast<std::size_t>(type)];
  }

 private:
  ModelDefinition definition_;
  std::string guid_;
  std::vector<std::int32_t> index_by_vr_[4];
  std::vector<std::uint32_t> slot_;
  std::uint32_t counts_[4] = {0, 0, 0, 0};
};

}  // namespace telecosim::fmu
