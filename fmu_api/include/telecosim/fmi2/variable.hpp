#pragma once
/// @file
/// The FMI 2.0 vocabulary of a scalar variable (type, causality, variability,
/// initial) and the standard's rules on how they combine (FMI 2.0, section
/// 2.2.7, the causality x variability table and the `initial` table). Shared
/// by the slave framework (to validate a component's variable table), the
/// modelDescription.xml writer and the importer (to validate a third-party
/// description), so the rules exist once.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace telecosim::fmi2 {

/// Base type of a scalar variable. Enumerations are Integer-typed in the C API
/// and read as kInteger by the importer.
enum class VariableType : std::uint8_t { kReal, kInteger, kBoolean, kString };

enum class Causality : std::uint8_t {
  kParameter,
  kCalculatedParameter,
  kInput,
  kOutput,
  kLocal,
  kIndependent,
};

enum class Variability : std::uint8_t {
  kConstant,
  kFixed,
  kTunable,
  kDiscrete,
  kContinuous,
};

/// The `initial` attribute. Absent where the standard forbids it (inputs,
/// the independent variable), which is modelled as std::nullopt.
enum class Initial : std::uint8_t { kExact, kApprox, kCalculated };

[[nodiscard]] std::string_view to_string(VariableType type);
[[nodiscard]] std::string_view to_string(Causality causality);
[[nodiscard]] std::string_view to_string(Variability variability);
[[nodiscard]] std::string_view to_string(Initial initial);

/// Parse the XML spelling ("Real", "calculatedParameter", "tunable", ...).
/// Return std::nullopt for anything the standard does not define.
[[nodiscard]] std::optional<VariableType> parse_variable_type(std::string_view text);
[[nodiscard]] std::optional<Causality> parse_causality(std::string_view text);
[[nodiscard]] std::optional<Variability> parse_variability(std::string_view text);
[[nodiscard]] std::optional<Initial> parse_initial(std::string_view text);

/// The `initial` the standard implies when the attribute is omitted, or
/// std::nullopt where `initial` is not allowed at all.
/// @pre the causality/variability pair is legal (see check_combination).
[[nodiscard]] std::optional<Initial> default_initial(Causality causality, Variability variability);

/// Check one variable's attributes against the standard's tables.
/// @param initial the attribute as written (std::nullopt = omitted).
/// @param has_start whether a start value is given.
/// @return an empty string if legal, otherwise the reason, phrased so that it
///         can follow "variable 'x': ".
[[nodiscard]] std::string check_combination(VariableType type, Causality causality,
                                            Variability variability, std::optional<Initial> initial,
                                            bool has_start);

/// The effective `initial`: as written, else the default of the table.
[[nodiscard]] inline std::optional<Initial> effective_initial(Causality causality,
                                                              Variability variability,
                                                              std::optional<Initial> initial) {
  return initial ? initial : default_initial(causality, variability);
}

}  // namespace telecosim::fmi2
