#include "telecosim/fmi2/variable.hpp"

#include <array>
#include <cstddef>

namespace telecosim::fmi2 {
namespace {

constexpr std::array kTypeNames{"Real", "Integer", "Boolean", "String"};
constexpr std::array kCausalityNames{"parameter", "calculatedParameter", "input", "output",
                                     "local",     "independent"};
constexpr std::array kVariabilityNames{"constant", "fixed", "tunable", "discrete", "continuous"};
constexpr std::array kInitialNames{"exact", "approx", "calculated"};

template <typename Enum, std::size_t N>
std::optional<Enum> parse(std::string_view text, const std::array<const char*, N>& names) {
  for (std::size_t i = 0; i < N; ++i) {
    if (text == names[i]) return static_cast<Enum>(i);
  }
  return std::nullopt;
}

/// FMI 2.0 section 2.2.7: which causality/variability pairs exist at all.
bool is_legal_pair(Causality c, Variability v) {
  switch (c) {
    case Causality::kParameter:
    case Causality::kCalculatedParameter:
      return v == Variability::kFixed || v == Variability::kTunable;
    case Causality::kInput:
      return v == Variability::kDiscrete || v == Variability::kContinuous;
    case Causality::kOutput:
      return v == Variability::kConstant || v == Variability::kDiscrete ||
             v == Variability::kContinuous;
    case Causality::kLocal:
      return true;
    case Causality::kIndependent:
      return v == Variability::kContinuous;
  }
  return false;
}

/// FMI 2.0 section 2.2.7, the `initial` table: which values may be written.
bool is_allowed_initial(Causality c, Variability v, Initial i) {
  if (v == Variability::kConstant) return i == Initial::kExact;
  switch (c) {
    case Causality::kParameter:
      return i == Initial::kExact;
    case Causality::kCalculatedParameter:
      return i == Initial::kCalculated || i == Initial::kApprox;
    case Causality::kInput:
    case Causality::kIndependent:
      return false;
    case Causality::kOutput:
      return true;
    case Causality::kLocal:
      if (v == Variability::kFixed || v == Variability::kTunable) {
        return i == Initial::kCalculated || i == Initial::kApprox;
      }
      return true;
  }
  return false;
}

}  // namespace

std::string_view to_string(VariableType type) {
  return kTypeNames.at(static_cast<std::size_t>(type));
}
std::string_view to_string(Causality causality) {
  return kCausalityNames.at(static_cast<std::size_t>(causality));
}
std::string_view to_string(Variability variability) {
  return kVariabilityNames.at(static_cast<std::size_t>(variability));
}
std::string_view to_string(Initial initial) {
  return kInitialNames.at(static_cast<std::size_t>(initial));
}

std::optional<VariableType> parse_variable_type(std::string_view text) {
  return parse<VariableType>(text, kTypeNames);
}
std::optional<Causality> parse_causality(std::string_view text) {
  return parse<Causality>(text, kCausalityNames);
}
std::optional<Variability> parse_variability(std::string_view text) {
  return parse<Variability>(text, kVariabilityNames);
}
std::optional<Initial> parse_initial(std::string_view text) {
  return parse<Initial>(text, kInitialNames);
}

std::optional<Initial> default_initial(Causality c, Variability v) {
  if (v == Variability::kConstant) return Initial::kExact;
  switch (c) {
    case Causality::kParameter:
      return Initial::kExact;
    case Causality::kCalculatedParameter:
    case Causality::kOutput:
    case Causality::kLocal:
      return Initial::kCalculated;
    case Causality::kInput:
    case Causality::kIndependent:
      return std::nullopt;
  }
  return std::nullopt;
}

std::string check_combination(VariableType type, Causality c, Variability v,
                              std::optional<Initial> initial, bool has_start) {
  auto pair = [&] {
    return "causality=\"" + std::string(to_string(c)) + "\" with variability=\"" +
           std::string(to_string(v)) + "\"";
  };
  if (!is_legal_pair(c, v)) return pair() + " is not a legal combination in FMI 2.0";
  if (v == Variability::kContinuous && type != VariableType::kReal) {
    return "variability=\"continuous\" is only allowed for Real variables, not " +
           std::string(to_string(type));
  }
  if (initial && !is_allowed_initial(c, v, *initial)) {
    return "initial=\"" + std::string(to_string(*initial)) + "\" is not allowed for " + pair();
  }
  const std::optional<Initial> eff = effective_initial(c, v, initial);
  const bool start_required =
      c == Causality::kInput || (eff && (*eff == Initial::kExact || *eff == Initial::kApprox));
  const bool start_forbidden =
      c == Causality::kIndependent || (eff && *eff == Initial::kCalculated);
  if (start_required && !has_start) return "a start value is required for " + pair();
  if (start_forbidden && has_start) {
    return c == Causality::kIndependent
               ? std::string("the independent variable must not have a start value")
               : "a start value is not allowed with initial=\"calculated\" (" + pair() + ")";
  }
  return {};
}

}  // namespace telecosim::fmi2
