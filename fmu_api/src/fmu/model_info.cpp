#include "telecosim/fmu/model_info.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <map>
#include <stdexcept>
#include <utility>

#include "telecosim/fmu/model_description_writer.hpp"

namespace telecosim::fmu {
namespace {

bool is_c_identifier(const std::string& s) {
  if (s.empty() || std::isdigit(static_cast<unsigned char>(s[0]))) return false;
  for (char ch : s) {
    if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '_') return false;
  }
  return true;
}

bool start_matches_type(const Variable& v) {
  switch (v.type) {
    case VariableType::kReal:
      return std::holds_alternative<double>(v.start);
    case VariableType::kInteger:
      return std::holds_alternative<int>(v.start);
    case VariableType::kBoolean:
      return std::holds_alternative<bool>(v.start);
    case VariableType::kString:
      return std::holds_alternative<std::string>(v.start);
  }
  return false;
}

std::optional<double> numeric_start(const Variable& v) {
  if (const auto* d = std::get_if<double>(&v.start)) return *d;
  if (const auto* i = std::get_if<int>(&v.start)) return static_cast<double>(*i);
  return std::nullopt;
}

/// 64-bit FNV-1a; two different offsets give the 128 bits of the GUID.
std::uint64_t fnv1a(std::string_view text, std::uint64_t offset) {
  std::uint64_t hash = offset;
  for (unsigned char ch : text) {
    hash ^= ch;
    hash *= 0x100000001b3ull;
  }
  return hash;
}

std::string guid_of(std::string_view text) {
  const std::uint64_t hi = fnv1a(text, 0xcbf29ce484222325ull);
  const std::uint64_t lo = fnv1a(text, 0x84222325cbf29ce4ull);
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "{%08x-%04x-%04x-%04x-%012llx}",
                static_cast<unsigned>(hi >> 32), static_cast<unsigned>((hi >> 16) & 0xffff),
                static_cast<unsigned>(hi & 0xffff), static_cast<unsigned>(lo >> 48),
                static_cast<unsigned long long>(lo & 0xffffffffffffull));
  return buffer;
}

std::vector<std::string> validate(const ModelDefinition& d) {
  std::vector<std::string> problems;
  if (d.model_name.empty()) problems.push_back("modelName is empty");
  if (!is_c_identifier(d.model_identifier)) {
    problems.push_back("modelIdentifier '" + d.model_identifier + "' is not a C identifier");
  }
  std::map<std::string, std::size_t> by_name;
  std::map<std::pair<VariableType, fmi2ValueReference>, std::string> by_vr;
  for (const Variable& v : d.variables) {
    const std::string who = "variable '" + v.name + "': ";
    if (v.name.empty()) problems.push_back("a variable has an empty name");
    if (!by_name.emplace(v.name, 0).second) problems.push_back(who + "duplicate name");
    if (v.name == "time") {
      problems.push_back(who +
                         "the name is the FMI 3.0 independent variable's (value reference 0)");
    }
    if (v.value_reference >= ModelInfo::kMaxValueReference) {
      problems.push_back(who + "value reference " + std::to_string(v.value_reference) +
                         " is above the limit " +
                         std::to_string(ModelInfo::kMaxValueReference - 1));
    }
    const auto [it, inserted] = by_vr.emplace(std::pair{v.type, v.value_reference}, v.name);
    if (!inserted) {
      problems.push_back(who + std::string(to_string(v.type)) + " value reference " +
                         std::to_string(v.value_reference) + " is already used by '" + it->second +
                         "'");
    }
    if (const std::string reason =
            fmi2::check_combination(v.type, v.causality, v.variability, v.initial, v.has_start());
        !reason.empty()) {
      problems.push_back(who + reason);
    }
    if (v.has_start() && !start_matches_type(v)) {
      problems.push_back(who + "start value is not of type " + std::string(to_string(v.type)));
    }
    if ((v.min || v.max) && v.type != VariableType::kReal && v.type != VariableType::kInteger) {
      problems.push_back(who + "min/max only apply to Real and Integer");
    }
    if (v.min && v.max && *v.min > *v.max) {
      problems.push_back(who + "min " + format_real(*v.min) + " > max " + format_real(*v.max));
    }
    if (const auto s = numeric_start(v)) {
      if (!std::isfinite(*s)) problems.push_back(who + "start value is not finite");
      if ((v.min && *s < *v.min) || (v.max && *s > *v.max)) {
        problems.push_back(who + "start " + format_real(*s) + " is outside [min, max]");
      }
    }
  }
  if (const std::optional<BusTerminal>& t = d.bus_terminal) {
    const std::string who = "bus terminal '" + t->name + "': ";
    if (!is_c_identifier(t->name)) problems.push_back(who + "the name is not an identifier");
    for (const char* member : {".Rx_Data", ".Rx_Clock", ".Tx_Data", ".Tx_Clock"}) {
      if (by_name.contains(t->name + member)) {
        problems.push_back(who + "the table already has a variable '" + t->name + member + "'");
      }
    }
    // Bus operations in flight are not part of an FMU state.
    if (d.capabilities.can_get_and_set_fmu_state) {
      problems.push_back(who + "a component with a bus terminal cannot get and set FMU states");
    }
  }
  return problems;
}

}  // namespace

Variable real_input(std::string name, fmi2ValueReference vr, double start, std::string unit,
                    std::string description) {
  return {.name = std::move(name),
          .value_reference = vr,
          .type = VariableType::kReal,
          .causality = Causality::kInput,
          .variability = Variability::kContinuous,
          .start = start,
          .unit = std::move(unit),
          .description = std::move(description)};
}

Variable real_output(std::string name, fmi2ValueReference vr, std::string unit,
                     std::string description) {
  return {.name = std::move(name),
          .value_reference = vr,
          .type = VariableType::kReal,
          .causality = Causality::kOutput,
          .variability = Variability::kContinuous,
          .unit = std::move(unit),
          .description = std::move(description)};
}

Variable real_parameter(std::string name, fmi2ValueReference vr, double start, std::string unit,
                        std::string description, Variability variability) {
  return {.name = std::move(name),
          .value_reference = vr,
          .type = VariableType::kReal,
          .causality = Causality::kParameter,
          .variability = variability,
          .start = start,
          .unit = std::move(unit),
          .description = std::move(description)};
}

Variable integer_parameter(std::string name, fmi2ValueReference vr, int start,
                           std::string description, Variability variability) {
  return {.name = std::move(name),
          .value_reference = vr,
          .type = VariableType::kInteger,
          .causality = Causality::kParameter,
          .variability = variability,
          .start = start,
          .description = std::move(description)};
}

Variable boolean_input(std::string name, fmi2ValueReference vr, bool start,
                       std::string description) {
  return {.name = std::move(name),
          .value_reference = vr,
          .type = VariableType::kBoolean,
          .causality = Causality::kInput,
          .variability = Variability::kDiscrete,
          .start = start,
          .description = std::move(description)};
}

Variable boolean_output(std::string name, fmi2ValueReference vr, std::string description) {
  return {.name = std::move(name),
          .value_reference = vr,
          .type = VariableType::kBoolean,
          .causality = Causality::kOutput,
          .variability = Variability::kDiscrete,
          .description = std::move(description)};
}

Variable string_parameter(std::string name, fmi2ValueReference vr, std::string start,
                          std::string description) {
  return {.name = std::move(name),
          .value_reference = vr,
          .type = VariableType::kString,
          .causality = Causality::kParameter,
          .variability = Variability::kFixed,
          .start = std::move(start),
          .description = std::move(description)};
}

const std::vector<std::string>& ModelInfo::log_categories() {
  static const std::vector<std::string> categories{
      "logEvents",      "logStatusWarning", "logStatusDiscard",
      "logStatusError", "logStatusFatal",   "logCalls",
      "logAll"};
  return categories;
}

ModelInfo::ModelInfo(ModelDefinition definition) : definition_(std::move(definition)) {
  if (const std::vector<std::string> problems = validate(definition_); !problems.empty()) {
    std::string message = "invalid variable table of model '" + definition_.model_name + "':";
    for (const std::string& p : problems) message += "\n  - " + p;
    throw std::invalid_argument(message);
  }
  guid_ = guid_of(write_model_description(definition_, ""));
  slot_.resize(definition_.variables.size());
  for (std::size_t i = 0; i < definition_.variables.size(); ++i) {
    const Variable& v = definition_.variables[i];
    const auto type = static_cast<std::size_t>(v.type);
    auto& map = index_by_vr_[type];
    if (map.size() <= v.value_reference) map.resize(v.value_reference + 1, -1);
    map[v.value_reference] = static_cast<std::int32_t>(i);
    slot_[i] = counts_[type]++;
  }
}

}  // namespace telecosim::fmu
