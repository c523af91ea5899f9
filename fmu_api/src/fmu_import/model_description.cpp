#include "telecosim/fmu_import/model_description.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <map>
#include <pugixml.hpp>
#include <set>
#include <sstream>

#include "telecosim/fmu_import/error.hpp"
#include "telecosim/fmu_import/line_index.hpp"

namespace telecosim::fmu_import {
namespace {

class Parser {
 public:
  Parser(std::string_view xml, std::string source) : lines_(xml), source_(std::move(source)) {}

  [[noreturn]] void fail(pugi::xml_node node, const std::string& what) const {
    throw FmuError(source_ + ":" + std::to_string(lines_.line_of(node.offset_debug())) + ": " +
                   what);
  }

  std::string required(pugi::xml_node node, const char* name) const {
    pugi::xml_attribute a = node.attribute(name);
    if (!a) fail(node, std::string("<") + node.name() + "> lacks the attribute '" + name + "'");
    return a.value();
  }

  bool boolean(pugi::xml_node node, const char* name, bool fallback) const {
    pugi::xml_attribute a = node.attribute(name);
    if (!a) return fallback;
    const std::string_view v = a.value();
    if (v == "true" || v == "1") return true;
    if (v == "false" || v == "0") return false;
    fail(node, std::string("attribute '") + name + "' must be true or false, not '" +
                   std::string(v) + "'");
  }

  std::optional<double> real(pugi::xml_node node, const char* name) const {
    pugi::xml_attribute a = node.attribute(name);
    if (!a) return std::nullopt;
    const char* text = a.value();
    char* end = nullptr;
    errno = 0;
    const double value = std::strtod(text, &end);
    if (end == text || *end != '\0' || errno == ERANGE) {
      fail(node, std::string("attribute '") + name + "' is not a number: '" + text + "'");
    }
    return value;
  }

  unsigned long long unsigned_integer(pugi::xml_node node, const char* name) const {
    const std::string text = required(node, name);
    char* end = nullptr;
    errno = 0;
    const unsigned long long value = std::strtoull(text.c_str(), &end, 10);
    if (text.empty() || *end != '\0' || errno == ERANGE || text[0] == '-') {
      fail(node,
           std::string("attribute '") + name + "' is not an unsigned integer: '" + text + "'");
    }
    return value;
  }

  std::size_t line(pugi::xml_node node) const { return lines_.line_of(node.offset_debug()); }

  ScalarVariable variable(pugi::xml_node sv) const {
    ScalarVariable v;
    v.line = line(sv);
    v.name = required(sv, "name");
    const auto vr = unsigned_integer(sv, "valueReference");
    if (vr > 0xffffffffull) fail(sv, "valueReference " + std::to_string(vr) + " is too large");
    v.value_reference = static_cast<fmi2ValueReference>(vr);
    v.description = sv.attribute("description").value();
    const std::string causality = sv.attribute("causality").as_string("local");
    const std::string variability = sv.attribute("variability").as_string("continuous");
    const auto c = fmi2::parse_causality(causality);
    if (!c) fail(sv, "variable '" + v.name + "': unknown causality '" + causality + "'");
    const auto var = fmi2::parse_variability(variability);
    if (!var) fail(sv, "variable '" + v.name + "': unknown variability '" + variability + "'");
    v.causality = *c;
    v.variability = *var;
    if (pugi::xml_attribute initial = sv.attribute("initial")) {
      v.initial = fmi2::parse_initial(initial.value());
      if (!v.initial) {
        fail(sv, "variable '" + v.name + "': unknown initial '" + initial.value() + "'");
      }
    }
    pugi::xml_node element = sv.first_child();
    while (element && element.type() != pugi::node_element) element = element.next_sibling();
    if (!element) fail(sv, "variable '" + v.name + "' has no type element");
    const std::string_view type = element.name();
    if (type == "Enumeration") {
      v.type = VariableType::kInteger;
    } else if (const auto t = fmi2::parse_variable_type(type)) {
      v.type = *t;
    } else {
      fail(element, "variable '" + v.name + "': unknown type element <" + std::string(type) + ">");
    }
    if (pugi::xml_attribute start = element.attribute("start")) v.start = start.value();
    v.unit = element.attribute("unit").value();
    v.min = real(element, "min");
    v.max = real(element, "max");
    return v;
  }

  /// What both versions spell alike: the root's texts, the CoSimulation
  /// element's common capabilities, DefaultExperiment, LogCategories.
  /// @return the CoSimulation element.
  pugi::xml_node common(pugi::xml_node root, ModelDescription& md) const {
    md.description = root.attribute("description").value();
    md.generation_tool = root.attribute("generationTool").value();
    pugi::xml_node cs = root.child("CoSimulation");
    if (!cs) fail(root, "no <CoSimulation> element: not a Co-Simulation FMU");
    CoSimulationCapabilities& c = md.co_simulation;
    c.model_identifier = required(cs, "modelIdentifier");
    c.needs_execution_tool = boolean(cs, "needsExecutionTool", false);
    c.can_handle_variable_communication_step_size =
        boolean(cs, "canHandleVariableCommunicationStepSize", false);
    c.max_output_derivative_order = cs.attribute("maxOutputDerivativeOrder").as_int(0);
    c.can_be_instantiated_only_once_per_process =
        boolean(cs, "canBeInstantiatedOnlyOncePerProcess", false);
    if (pugi::xml_node ex = root.child("DefaultExperiment")) {
      md.default_experiment = {real(ex, "startTime"), real(ex, "stopTime"), real(ex, "tolerance"),
                               real(ex, "stepSize")};
    }
    for (pugi::xml_node cat : root.child("LogCategories").children("Category")) {
      md.log_categories.push_back(required(cat, "name"));
    }
    return cs;
  }

  /// One FMI 3.0 variable element: into `md.variables` if the master can
  /// exchange it, else into `md.unexchanged` with the reason.
  void fmi3_variable(pugi::xml_node e, ModelDescription& md) const {
    const std::string_view type = e.name();
    ScalarVariable v;
    v.line = line(e);
    v.name = required(e, "name");
    v.fmi3_type = std::string(type);
    const auto vr = unsigned_integer(e, "valueReference");
    if (vr > 0xffffffffull) fail(e, "valueReference " + std::to_string(vr) + " is too large");
    v.value_reference = static_cast<fmi2ValueReference>(vr);
    v.description = e.attribute("description").value();
    const bool is_float = type == "Float64" || type == "Float32";
    const std::string causality = e.attribute("causality").as_string("local");
    const bool structural = causality == "structuralParameter";
    const auto c =
        structural ? std::optional(Causality::kParameter) : fmi2::parse_causality(causality);
    if (!c) fail(e, "variable '" + v.name + "': unknown causality '" + causality + "'");
    v.causality = *c;
    const bool parameter =
        v.causality == Causality::kParameter || v.causality == Causality::kCalculatedParameter;
    const std::string variability = e.attribute("variability")
                                        .as_string(parameter  ? "fixed"
                                                   : is_float ? "continuous"
                                                              : "discrete");
    const auto var = fmi2::parse_variability(variability);
    if (!var) fail(e, "variable '" + v.name + "': unknown variability '" + variability + "'");
    v.variability = *var;
    if (pugi::xml_attribute initial = e.attribute("initial")) {
      v.initial = fmi2::parse_initial(initial.value());
      if (!v.initial) {
        fail(e, "variable '" + v.name + "': unknown initial '" + initial.value() + "'");
      }
      // FMI 3.0 lets an input say initial="exact", its only (and default) value.
      if (v.causality == Causality::kInput && *v.initial == Initial::kExact) v.initial.reset();
    }
    std::string reason;
    if (type == "Clock") {
      md.has_clocks = true;
      reason = "a clock (this master uses Event Mode only for the bus terminals in buses:)";
    } else if (structural) {
      reason = "a structural parameter (Configuration Mode is not used by this master)";
    } else if (e.child("Dimension")) {
      reason = "an array (this master exchanges scalars)";
    } else if (is_float) {
      v.type = VariableType::kReal;
    } else if (type == "Int8" || type == "UInt8" || type == "Int16" || type == "UInt16" ||
               type == "Int32") {
      v.type = VariableType::kInteger;
    } else if (type == "Boolean") {
      v.type = VariableType::kBoolean;
    } else if (type == "String") {
      v.type = VariableType::kString;
    } else if (type == "Int64" || type == "UInt32" || type == "UInt64" || type == "Enumeration") {
      reason = "of type " + std::string(type) + ", wider than the master's Integer (Int32)";
    } else if (type == "Binary") {
      reason =
          "of type Binary, which the master does not exchange (it moves Binary only "
          "between the bus terminals in buses:)";
    } else {
      fail(e, "variable '" + v.name + "': unknown type element <" + std::string(type) + ">");
    }
    if (!reason.empty()) {
      md.unexchanged.push_back({v.name, v.value_reference, v.fmi3_type, v.causality,
                                "variable '" + v.name + "' is " + reason, v.line});
      return;
    }
    if (type == "String") {
      if (pugi::xml_node start = e.child("Start")) v.start = start.attribute("value").value();
    } else if (pugi::xml_attribute start = e.attribute("start")) {
      v.start = start.value();
    }
    v.unit = e.attribute("unit").value();
    v.min = real(e, "min");
    v.max = real(e, "max");
    md.variables.push_back(std::move(v));
    md.index_by_name.emplace(md.variables.back().name, md.variables.size() - 1);
  }

  std::vector<std::uint32_t> references(pugi::xml_node structure, const char* element) const {
    std::vector<std::uint32_t> refs;
    for (pugi::xml_node u : structure.children(element)) {
      refs.push_back(static_cast<std::uint32_t>(unsigned_integer(u, "valueReference")));
    }
    return refs;
  }

  std::vector<std::size_t> unknowns(pugi::xml_node list) const {
    std::vector<std::size_t> indices;
    for (pugi::xml_node u : list.children("Unknown")) {
      indices.push_back(static_cast<std::size_t>(unsigned_integer(u, "index")));
    }
    return indices;
  }

 private:
  LineIndex lines_;
  std::string source_;
};

}  // namespace

namespace {

ModelDescription parse_fmi3(pugi::xml_node root, const Parser& p, ModelDescription md) {
  md.fmi_major_version = 3;
  md.model_name = p.required(root, "modelName");
  md.guid = p.required(root, "instantiationToken");
  const pugi::xml_node cs = p.common(root, md);
  CoSimulationCapabilities& c = md.co_simulation;
  c.can_get_and_set_fmu_state = p.boolean(cs, "canGetAndSetFMUState", false);
  c.can_serialize_fmu_state = p.boolean(cs, "canSerializeFMUState", false);
  c.provides_directional_derivative = p.boolean(cs, "providesDirectionalDerivatives", false);
  c.has_event_mode = p.boolean(cs, "hasEventMode", false);
  pugi::xml_node vars = root.child("ModelVariables");
  if (!vars) p.fail(root, "no <ModelVariables> element");
  for (pugi::xml_node e : vars.children()) {
    if (e.type() == pugi::node_element && std::string_view(e.name()) != "Annotations") {
      p.fmi3_variable(e, md);
    }
  }
  pugi::xml_node structure = root.child("ModelStructure");
  if (!structure) p.fail(root, "no <ModelStructure> element");
  md.output_references = p.references(structure, "Output");
  md.initial_unknown_references = p.references(structure, "InitialUnknown");
  auto indices = [&](const std::vector<std::uint32_t>& refs) {
    std::vector<std::size_t> out;
    for (std::uint32_t vr : refs) {
      for (std::size_t i = 0; i < md.variables.size(); ++i) {
        if (md.variables[i].value_reference == vr) out.push_back(i + 1);
      }
    }
    return out;
  };
  md.outputs = indices(md.output_references);
  md.initial_unknowns = indices(md.initial_unknown_references);
  return md;
}

}  // namespace

std::string ModelDescription::why_unexchanged(std::string_view name) const {
  for (const UnexchangedVariable& u : unexchanged) {
    if (u.name == name) return u.reason;
  }
  return {};
}

const ScalarVariable* ModelDescription::find(std::string_view name) const {
  const auto it = index_by_name.find(std::string(name));
  return it == index_by_name.end() ? nullptr : &variables[it->second];
}

ModelDescription parse_model_description(std::string_view xml, const std::string& source) {
  pugi::xml_document doc;
  const pugi::xml_parse_result parsed = doc.load_buffer(xml.data(), xml.size());
  Parser p(xml, source);
  if (!parsed) {
    LineIndex lines(xml);
    throw FmuError(source + ":" + std::to_string(lines.line_of(parsed.offset)) +
                   ": malformed XML: " + parsed.description());
  }
  pugi::xml_node root = doc.child("fmiModelDescription");
  if (!root) throw FmuError(source + ": no <fmiModelDescription> root element");

  ModelDescription md;
  md.fmi_version = p.required(root, "fmiVersion");
  if (md.fmi_version.starts_with("3.")) return parse_fmi3(root, p, std::move(md));
  if (md.fmi_version != "2.0") {
    p.fail(root, "fmiVersion is '" + md.fmi_version + "'; this importer reads FMI 2.0 and FMI 3.0");
  }
  md.model_name = p.required(root, "modelName");
  md.guid = p.required(root, "guid");
  const pugi::xml_node cs = p.common(root, md);
  CoSimulationCapabilities& c = md.co_simulation;
  c.can_interpolate_inputs = p.boolean(cs, "canInterpolateInputs", false);
  c.can_run_asynchronously = p.boolean(cs, "canRunAsynchronuously", false);
  c.can_not_use_memory_management_functions =
      p.boolean(cs, "canNotUseMemoryManagementFunctions", false);
  c.can_get_and_set_fmu_state = p.boolean(cs, "canGetAndSetFMUstate", false);
  c.can_serialize_fmu_state = p.boolean(cs, "canSerializeFMUstate", false);
  c.provides_directional_derivative = p.boolean(cs, "providesDirectionalDerivative", false);
  pugi::xml_node vars = root.child("ModelVariables");
  if (!vars) p.fail(root, "no <ModelVariables> element");
  for (pugi::xml_node sv : vars.children("ScalarVariable")) {
    md.variables.push_back(p.variable(sv));
    md.index_by_name.emplace(md.variables.back().name, md.variables.size() - 1);
  }
  pugi::xml_node structure = root.child("ModelStructure");
  if (!structure) p.fail(root, "no <ModelStructure> element");
  md.outputs = p.unknowns(structure.child("Outputs"));
  md.initial_unknowns = p.unknowns(structure.child("InitialUnknowns"));
  return md;
}

ModelDescription read_model_description(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw FmuError(file.string() + ": cannot open");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_model_description(text.str(), file.string());
}

namespace {

/// It names the binary (binaries/<platform>/<modelIdentifier>.so) and
/// prefixes the C functions: a C identifier, nothing that walks a path.
void check_model_identifier(const std::string& id, std::vector<std::string>& problems) {
  if (id.empty() || !(std::isalpha(static_cast<unsigned char>(id[0])) || id[0] == '_') ||
      !std::all_of(id.begin(), id.end(), [](char ch) {
        return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_';
      })) {
    problems.push_back("CoSimulation modelIdentifier '" + id + "' is not a C identifier");
  }
}

std::string who(std::size_t line, const std::string& name) {
  return "line " + std::to_string(line) + ": variable '" + name + "': ";
}

/// FMI 3.0: one value-reference namespace, exactly one independent
/// variable, ModelStructure by value reference.
std::vector<std::string> check_fmi3(const ModelDescription& md) {
  std::vector<std::string> problems;
  check_model_identifier(md.co_simulation.model_identifier, problems);
  std::map<std::string, std::size_t> names;
  std::map<std::uint32_t, std::string> references;
  std::set<std::uint32_t> outputs, initial_unknowns;
  auto unique = [&](const std::string& name, std::uint32_t vr, std::size_t line) {
    if (!names.emplace(name, line).second) problems.push_back(who(line, name) + "duplicate name");
    const auto [it, fresh] = references.emplace(vr, name);
    if (!fresh) {
      problems.push_back(who(line, name) + "value reference " + std::to_string(vr) +
                         " is also used by '" + it->second + "'");
    }
  };
  std::size_t independent = 0;
  for (const ScalarVariable& v : md.variables) {
    unique(v.name, v.value_reference, v.line);
    if (v.causality == Causality::kIndependent) ++independent;
    if (const std::string reason = fmi2::check_combination(v.type, v.causality, v.variability,
                                                           v.initial, v.start.has_value());
        !reason.empty()) {
      problems.push_back(who(v.line, v.name) + reason);
    }
    if (v.min && v.max && *v.min > *v.max) problems.push_back(who(v.line, v.name) + "min > max");
    const auto initial = fmi2::effective_initial(v.causality, v.variability, v.initial);
    if (v.causality == Causality::kOutput) {
      outputs.insert(v.value_reference);
      if (initial && *initial != Initial::kExact) initial_unknowns.insert(v.value_reference);
    }
    if (v.causality == Causality::kCalculatedParameter) {
      initial_unknowns.insert(v.value_reference);
    }
  }
  for (const UnexchangedVariable& u : md.unexchanged) {
    unique(u.name, u.value_reference, u.line);
    if (u.causality == Causality::kOutput) outputs.insert(u.value_reference);
  }
  if (independent != 1) {
    problems.push_back("ModelVariables: " + std::to_string(independent) +
                       " variables with causality=\"independent\"; FMI 3.0 requires exactly one");
  }
  auto check_list = [&](const std::vector<std::uint32_t>& list, const char* element,
                        const std::set<std::uint32_t>& required, bool exact) {
    const std::set<std::uint32_t> listed(list.begin(), list.end());
    for (std::uint32_t vr : list) {
      if (!references.contains(vr)) {
        problems.push_back(std::string(element) + ": no variable has value reference " +
                           std::to_string(vr));
      } else if (exact && !required.contains(vr)) {
        problems.push_back(std::string(element) + ": variable '" + references.at(vr) +
                           "' is not an output");
      }
    }
    for (std::uint32_t vr : required) {
      if (!listed.contains(vr)) {
        problems.push_back(std::string(element) + ": variable '" + references.at(vr) +
                           "' (value reference " + std::to_string(vr) + ") must be listed");
      }
    }
  };
  check_list(md.output_references, "ModelStructure/Output", outputs, true);
  check_list(md.initial_unknown_references, "ModelStructure/InitialUnknown", initial_unknowns,
             false);
  return problems;
}

}  // namespace

std::vector<std::string> check_model_description(const ModelDescription& md) {
  if (md.fmi_major_version == 3) return check_fmi3(md);
  std::vector<std::string> problems;
  std::map<std::string, std::size_t> names;
  std::map<std::pair<VariableType, fmi2ValueReference>, std::string> references;
  std::set<std::size_t> expected_outputs;
  std::set<std::size_t> expected_initial_unknowns;
  check_model_identifier(md.co_simulation.model_identifier, problems);
  for (std::size_t i = 0; i < md.variables.size(); ++i) {
    const ScalarVariable& v = md.variables[i];
    const std::string who = fmu_import::who(v.line, v.name);
    if (!names.emplace(v.name, i).second) problems.push_back(who + "duplicate name");
    const auto [it, fresh] = references.emplace(std::pair{v.type, v.value_reference}, v.name);
    if (!fresh) {
      problems.push_back(who + std::string(to_string(v.type)) + " value reference " +
                         std::to_string(v.value_reference) + " is also used by '" + it->second +
                         "'");
    }
    if (const std::string reason = fmi2::check_combination(v.type, v.causality, v.variability,
                                                           v.initial, v.start.has_value());
        !reason.empty()) {
      problems.push_back(who + reason);
    }
    if (v.min && v.max && *v.min > *v.max) problems.push_back(who + "min > max");
    const auto initial = fmi2::effective_initial(v.causality, v.variability, v.initial);
    if (v.causality == Causality::kOutput) {
      expected_outputs.insert(i + 1);
      if (initial && *initial != Initial::kExact) expected_initial_unknowns.insert(i + 1);
    }
    if (v.causality == Causality::kCalculatedParameter) expected_initial_unknowns.insert(i + 1);
  }
  auto check_list = [&](const std::vector<std::size_t>& list, const char* element,
                        const std::set<std::size_t>& required, bool exact) {
    for (std::size_t k = 0; k < list.size(); ++k) {
      if (list[k] < 1 || list[k] > md.variables.size()) {
        problems.push_back(std::string(element) + ": index " + std::to_string(list[k]) +
                           " is outside 1.." + std::to_string(md.variables.size()));
      }
      if (k > 0 && list[k] <= list[k - 1]) {
        problems.push_back(std::string(element) + ": indices are not in ascending order");
      }
    }
    const std::set<std::size_t> listed(list.begin(), list.end());
    for (std::size_t index : required) {
      if (!listed.contains(index)) {
        problems.push_back(std::string(element) + ": variable '" + md.variables[index - 1].name +
                           "' (index " + std::to_string(index) + ") must be listed");
      }
    }
    if (!exact) return;
    for (std::size_t index : listed) {
      if (!required.contains(index) && index >= 1 && index <= md.variables.size()) {
        problems.push_back(std::string(element) + ": variable '" + md.variables[index - 1].name +
                           "' (index " + std::to_string(index) + ") is not an output");
      }
    }
  };
  check_list(md.outputs, "ModelStructure/Outputs", expected_outputs, true);
  // InitialUnknowns may also hold states and derivatives (Model Exchange), so
  // only the required entries are checked.
  check_list(md.initial_unknowns, "ModelStructure/InitialUnknowns", expected_initial_unknowns,
             false);
  return problems;
}

}  // namespace telecosim::fmu_import
