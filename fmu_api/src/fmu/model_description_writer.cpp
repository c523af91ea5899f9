#include "telecosim/fmu/model_description_writer.hpp"

#include <array>
#include <charconv>
#include <pugixml.hpp>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <system_error>

namespace telecosim::fmu {
namespace {

/// SI base-unit exponents of a unit, in the order of the BaseUnit element's
/// attributes kg, m, s, A, K, mol, cd, rad.
struct BaseUnitExponents {
  std::string_view name;
  std::array<int, 8> exponents;
};

constexpr std::array<std::string_view, 8> kBaseUnitAttributes{"kg", "m",   "s",  "A",
                                                              "K",  "mol", "cd", "rad"};

constexpr std::array kKnownUnits{
    BaseUnitExponents{"1", {0, 0, 0, 0, 0, 0, 0, 0}},
    BaseUnitExponents{"kg", {1, 0, 0, 0, 0, 0, 0, 0}},
    BaseUnitExponents{"m", {0, 1, 0, 0, 0, 0, 0, 0}},
    BaseUnitExponents{"s", {0, 0, 1, 0, 0, 0, 0, 0}},
    BaseUnitExponents{"rad", {0, 0, 0, 0, 0, 0, 0, 1}},
    BaseUnitExponents{"m/s", {0, 1, -1, 0, 0, 0, 0, 0}},
    BaseUnitExponents{"rad/s", {0, 0, -1, 0, 0, 0, 0, 1}},
    BaseUnitExponents{"m/s2", {0, 1, -2, 0, 0, 0, 0, 0}},
    BaseUnitExponents{"rad/s2", {0, 0, -2, 0, 0, 0, 0, 1}},
    BaseUnitExponents{"N", {1, 1, -2, 0, 0, 0, 0, 0}},
    BaseUnitExponents{"N.m", {1, 2, -2, 0, 0, 0, 0, 0}},
    BaseUnitExponents{"kg.m2", {1, 2, 0, 0, 0, 0, 0, 0}},
    BaseUnitExponents{"N/m", {1, 0, -2, 0, 0, 0, 0, 0}},
    BaseUnitExponents{"N.s/m", {1, 0, -1, 0, 0, 0, 0, 0}},
    BaseUnitExponents{"Pa", {1, -1, -2, 0, 0, 0, 0, 0}},
    BaseUnitExponents{"W", {1, 2, -3, 0, 0, 0, 0, 0}},
    BaseUnitExponents{"Hz", {0, 0, -1, 0, 0, 0, 0, 0}},
    BaseUnitExponents{"1/s", {0, 0, -1, 0, 0, 0, 0, 0}},
};

void add_bool(pugi::xml_node node, const char* name, bool value) {
  node.append_attribute(name) = value ? "true" : "false";
}

void add_real(pugi::xml_node node, const char* name, double value) {
  node.append_attribute(name) = format_real(value).c_str();
}

void add_start(pugi::xml_node element, const Variable& v) {
  if (const auto* d = std::get_if<double>(&v.start)) add_real(element, "start", *d);
  if (const auto* i = std::get_if<int>(&v.start)) element.append_attribute("start") = *i;
  if (const auto* b = std::get_if<bool>(&v.start)) add_bool(element, "start", *b);
  if (const auto* s = std::get_if<std::string>(&v.start)) {
    element.append_attribute("start") = s->c_str();
  }
}

void add_range(pugi::xml_node element, const Variable& v) {
  const bool integer = v.type == VariableType::kInteger;
  auto put = [&](const char* name, double value) {
    if (integer) {
      element.append_attribute(name) = static_cast<long long>(value);
    } else {
      add_real(element, name, value);
    }
  };
  if (v.min) put("min", *v.min);
  if (v.max) put("max", *v.max);
}

void add_unit_definitions(pugi::xml_node root, const ModelDefinition& definition) {
  std::set<std::string> units;
  for (const Variable& v : definition.variables) {
    if (v.type == VariableType::kReal && !v.unit.empty()) units.insert(v.unit);
  }
  if (units.empty()) return;
  pugi::xml_node defs = root.append_child("UnitDefinitions");
  for (const std::string& unit : units) {
    pugi::xml_node node = defs.append_child("Unit");
    node.append_attribute("name") = unit.c_str();
    for (const BaseUnitExponents& known : kKnownUnits) {
      if (known.name != unit) continue;
      pugi::xml_node base = node.append_child("BaseUnit");
      for (std::size_t i = 0; i < kBaseUnitAttributes.size(); ++i) {
        if (known.exponents[i] != 0) {
          base.append_attribute(std::string(kBaseUnitAttributes[i]).c_str()) = known.exponents[i];
        }
      }
    }
  }
}

void add_categories_and_experiment(pugi::xml_node root, const ModelDefinition& d) {
  pugi::xml_node categories = root.append_child("LogCategories");
  for (const std::string& name : ModelInfo::log_categories()) {
    categories.append_child("Category").append_attribute("name") = name.c_str();
  }
  const DefaultExperiment& e = d.default_experiment;
  if (e.start_time_s || e.stop_time_s || e.tolerance || e.step_size_s) {
    pugi::xml_node ex = root.append_child("DefaultExperiment");
    if (e.start_time_s) add_real(ex, "startTime", *e.start_time_s);
    if (e.stop_time_s) add_real(ex, "stopTime", *e.stop_time_s);
    if (e.tolerance) add_real(ex, "tolerance", *e.tolerance);
    if (e.step_size_s) add_real(ex, "stepSize", *e.step_size_s);
  }
}

pugi::xml_node add_root(pugi::xml_document& doc, const char* version) {
  pugi::xml_node decl = doc.append_child(pugi::node_declaration);
  decl.append_attribute("version") = "1.0";
  decl.append_attribute("encoding") = "UTF-8";
  pugi::xml_node root = doc.append_child("fmiModelDescription");
  root.append_attribute("fmiVersion") = version;
  return root;
}

void add_model_attributes(pugi::xml_node root, const ModelDefinition& d) {
  if (!d.description.empty()) root.append_attribute("description") = d.description.c_str();
  if (!d.author.empty()) root.append_attribute("author") = d.author.c_str();
  if (!d.version.empty()) root.append_attribute("version") = d.version.c_str();
  root.append_attribute("generationTool") = "telecosim fmu_api";
  root.append_attribute("variableNamingConvention") = "structured";
}

/// Outputs with initial approx/calculated and calculated parameters: the
/// InitialUnknowns of both versions (FMI 2.0 2.2.8, FMI 3.0 2.4.8).
bool is_initial_unknown(const Variable& v) {
  const std::optional<Initial> initial = v.effective_initial();
  return (v.causality == Causality::kOutput && initial && *initial != Initial::kExact) ||
         v.causality == Causality::kCalculatedParameter;
}

std::string to_text(const pugi::xml_document& doc) {
  std::ostringstream out;
  doc.save(out, "  ", pugi::format_default, pugi::encoding_utf8);
  return out.str();
}

}  // namespace

std::string format_real(double value) {
  std::array<char, 32> buffer{};
  const auto [end, ec] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  if (ec != std::errc{}) return "nan";
  return std::string(buffer.data(), end);
}

namespace {

/// The four variables of an LS-BUS CAN Bus Terminal (FMI-LS-BUS 1.0.0,
/// "Bus Terminal"): clocked Binary data with the CAN MIME type, triggered
/// clocks; the node's Tx_Clock is an output clock it raises when it sends.
void add_bus_terminal_variables(pugi::xml_node vars, const BusTerminal& t,
                                std::size_t variable_count) {
  constexpr const char* kMime = "application/org.fmi-standard.fmi-ls-bus.can; version=\"1.0.0\"";
  auto vr = [&](BusMember m) { return fmi3_bus_value_reference(variable_count, m); };
  // What every member has: name, value reference, description, causality.
  auto member = [&](const char* type, const char* name, BusMember self, const char* causality,
                    const char* description) {
    pugi::xml_node m = vars.append_child(type);
    m.append_attribute("name") = (t.name + "." + name).c_str();
    m.append_attribute("valueReference") = vr(self);
    m.append_attribute("description") = description;
    m.append_attribute("causality") = causality;
    m.append_attribute("variability") = "discrete";
    return m;
  };
  auto binary = [&](const char* name, BusMember self, BusMember clock, const char* causality,
                    const char* description) {
    pugi::xml_node b = member("Binary", name, self, causality, description);
    const bool input = std::string_view(causality) == "input";
    if (!input) b.append_attribute("initial") = "calculated";
    b.append_attribute("clocks") = vr(clock);
    b.append_attribute("mimeType") = kMime;
    b.append_attribute("maxSize") = 65536;
    if (input) b.append_child("Start").append_attribute("value") = "";
  };
  auto clock = [&](const char* name, BusMember self, const char* causality,
                   const char* description) {
    member("Clock", name, self, causality, description).append_attribute("intervalVariability") =
        "triggered";
  };
  binary("Rx_Data", BusMember::kRxData, BusMember::kRxClock, "input",
         "LS-BUS CAN operations received (Rx_Clock active)");
  clock("Rx_Clock", BusMember::kRxClock, "input", "the importer delivers Rx_Data");
  binary("Tx_Data", BusMember::kTxData, BusMember::kTxClock, "output",
         "LS-BUS CAN operations sent since Tx_Clock was last read");
  clock("Tx_Clock", BusMember::kTxClock, "output", "the FMU has operations in Tx_Data");
}

}  // namespace

std::string write_model_description(const ModelDefinition& d, std::string_view guid) {
  pugi::xml_document doc;
  pugi::xml_node root = add_root(doc, "2.0");
  root.append_attribute("modelName") = d.model_name.c_str();
  root.append_attribute("guid") = std::string(guid).c_str();
  add_model_attributes(root, d);
  root.append_attribute("numberOfEventIndicators") = 0;

  pugi::xml_node cs = root.append_child("CoSimulation");
  const CoSimulationCapabilities& c = d.capabilities;
  cs.append_attribute("modelIdentifier") = d.model_identifier.c_str();
  add_bool(cs, "needsExecutionTool", c.needs_execution_tool);
  add_bool(cs, "canHandleVariableCommunicationStepSize",
           c.can_handle_variable_communication_step_size);
  add_bool(cs, "canInterpolateInputs", false);
  cs.append_attribute("maxOutputDerivativeOrder") = 0;
  add_bool(cs, "canRunAsynchronuously", false);  // the standard's spelling
  add_bool(cs, "canBeInstantiatedOnlyOncePerProcess", c.can_be_instantiated_only_once_per_process);
  // Instances are C++ objects; the importer's allocator callbacks are not used.
  add_bool(cs, "canNotUseMemoryManagementFunctions", true);
  add_bool(cs, "canGetAndSetFMUstate", c.can_get_and_set_fmu_state);
  add_bool(cs, "canSerializeFMUstate", c.can_serialize_fmu_state);
  add_bool(cs, "providesDirectionalDerivative", false);

  add_unit_definitions(root, d);

  add_categories_and_experiment(root, d);

  pugi::xml_node vars = root.append_child("ModelVariables");
  std::vector<std::size_t> outputs;
  std::vector<std::size_t> initial_unknowns;
  for (std::size_t i = 0; i < d.variables.size(); ++i) {
    const Variable& v = d.variables[i];
    vars.append_child(pugi::node_comment)
        .set_value((" index " + std::to_string(i + 1) + " ").c_str());
    pugi::xml_node sv = vars.append_child("ScalarVariable");
    sv.append_attribute("name") = v.name.c_str();
    sv.append_attribute("valueReference") = v.value_reference;
    if (!v.description.empty()) sv.append_attribute("description") = v.description.c_str();
    sv.append_attribute("causality") = std::string(to_string(v.causality)).c_str();
    sv.append_attribute("variability") = std::string(to_string(v.variability)).c_str();
    const std::optional<Initial> initial = v.effective_initial();
    if (initial) sv.append_attribute("initial") = std::string(to_string(*initial)).c_str();
    pugi::xml_node element = sv.append_child(std::string(to_string(v.type)).c_str());
    add_start(element, v);
    if (v.type == VariableType::kReal && !v.unit.empty()) {
      element.append_attribute("unit") = v.unit.c_str();
    }
    if (v.type == VariableType::kReal || v.type == VariableType::kInteger) add_range(element, v);

    if (v.causality == Causality::kOutput) outputs.push_back(i + 1);
    if (is_initial_unknown(v)) initial_unknowns.push_back(i + 1);
  }

  // An omitted `dependencies` attribute means "depends on every known", the
  // conservative statement for a component whose dependencies are not traced.
  pugi::xml_node structure = root.append_child("ModelStructure");
  if (!outputs.empty()) {
    pugi::xml_node node = structure.append_child("Outputs");
    for (std::size_t index : outputs) {
      node.append_child("Unknown").append_attribute("index") = index;
    }
  }
  if (!initial_unknowns.empty()) {
    pugi::xml_node node = structure.append_child("InitialUnknowns");
    for (std::size_t index : initial_unknowns) {
      node.append_child("Unknown").append_attribute("index") = index;
    }
  }

  return to_text(doc);
}

std::string write_model_description_fmi3(const ModelDefinition& d, std::string_view token) {
  pugi::xml_document doc;
  pugi::xml_node root = add_root(doc, "3.0");
  root.append_attribute("modelName") = d.model_name.c_str();
  root.append_attribute("instantiationToken") = std::string(token).c_str();
  add_model_attributes(root, d);

  pugi::xml_node cs = root.append_child("CoSimulation");
  const CoSimulationCapabilities& c = d.capabilities;
  cs.append_attribute("modelIdentifier") = d.model_identifier.c_str();
  add_bool(cs, "needsExecutionTool", c.needs_execution_tool);
  add_bool(cs, "canBeInstantiatedOnlyOncePerProcess", c.can_be_instantiated_only_once_per_process);
  add_bool(cs, "canGetAndSetFMUState", c.can_get_and_set_fmu_state);
  add_bool(cs, "canSerializeFMUState", c.can_serialize_fmu_state);
  add_bool(cs, "providesDirectionalDerivatives", false);
  add_bool(cs, "providesAdjointDerivatives", false);
  add_bool(cs, "providesPerElementDependencies", false);
  add_bool(cs, "canHandleVariableCommunicationStepSize",
           c.can_handle_variable_communication_step_size);
  cs.append_attribute("maxOutputDerivativeOrder") = 0;
  add_bool(cs, "providesIntermediateUpdate", false);
  add_bool(cs, "mightReturnEarlyFromDoStep", false);
  add_bool(cs, "canReturnEarlyAfterIntermediateUpdate", false);
  // Event Mode exists for the bus terminal's clocks (FMI-LS-BUS).
  add_bool(cs, "hasEventMode", d.bus_terminal.has_value());
  add_bool(cs, "providesEvaluateDiscreteStates", false);

  add_unit_definitions(root, d);
  add_categories_and_experiment(root, d);

  pugi::xml_node vars = root.append_child("ModelVariables");
  pugi::xml_node time = vars.append_child("Float64");
  time.append_attribute("name") = "time";
  time.append_attribute("valueReference") = kFmi3TimeValueReference;
  time.append_attribute("description") = "Simulation time";
  time.append_attribute("causality") = "independent";
  time.append_attribute("variability") = "continuous";
  time.append_attribute("unit") = "s";
  std::vector<std::uint32_t> outputs;
  std::vector<std::uint32_t> initial_unknowns;
  for (std::size_t i = 0; i < d.variables.size(); ++i) {
    const Variable& v = d.variables[i];
    static constexpr const char* kElement[] = {"Float64", "Int32", "Boolean", "String"};
    pugi::xml_node element = vars.append_child(kElement[static_cast<std::size_t>(v.type)]);
    const std::uint32_t vr = fmi3_value_reference(i);
    element.append_attribute("name") = v.name.c_str();
    element.append_attribute("valueReference") = vr;
    if (!v.description.empty()) element.append_attribute("description") = v.description.c_str();
    element.append_attribute("causality") = std::string(to_string(v.causality)).c_str();
    element.append_attribute("variability") = std::string(to_string(v.variability)).c_str();
    const std::optional<Initial> initial = v.effective_initial();
    if (initial) element.append_attribute("initial") = std::string(to_string(*initial)).c_str();
    if (v.type == VariableType::kReal && !v.unit.empty()) {
      element.append_attribute("unit") = v.unit.c_str();
    }
    if (v.type == VariableType::kReal || v.type == VariableType::kInteger) add_range(element, v);
    // FMI 3.0 gives a String's start as a child element.
    if (const auto* text = std::get_if<std::string>(&v.start)) {
      element.append_child("Start").append_attribute("value") = text->c_str();
    } else {
      add_start(element, v);
    }
    if (v.causality == Causality::kOutput) outputs.push_back(vr);
    if (is_initial_unknown(v)) initial_unknowns.push_back(vr);
  }
  if (d.bus_terminal) {
    add_bus_terminal_variables(vars, *d.bus_terminal, d.variables.size());
    outputs.push_back(fmi3_bus_value_reference(d.variables.size(), BusMember::kTxData));
    outputs.push_back(fmi3_bus_value_reference(d.variables.size(), BusMember::kTxClock));
  }

  pugi::xml_node structure = root.append_child("ModelStructure");
  for (std::uint32_t vr : outputs) {
    structure.append_child("Output").append_attribute("valueReference") = vr;
  }
  for (std::uint32_t vr : initial_unknowns) {
    structure.append_child("InitialUnknown").append_attribute("valueReference") = vr;
  }
  return to_text(doc);
}

std::string write_terminals_and_icons(const ModelDefinition& d) {
  if (!d.bus_terminal) throw std::invalid_argument("model '" + d.model_name + "' has no terminal");
  const BusTerminal& t = *d.bus_terminal;
  pugi::xml_document doc;
  pugi::xml_node decl = doc.append_child(pugi::node_declaration);
  decl.append_attribute("version") = "1.0";
  decl.append_attribute("encoding") = "UTF-8";
  pugi::xml_node root = doc.append_child("fmiTerminalsAndIcons");
  root.append_attribute("fmiVersion") = "3.0";
  pugi::xml_node terminal = root.append_child("Terminals").append_child("Terminal");
  terminal.append_attribute("name") = t.name.c_str();
  terminal.append_attribute("matchingRule") = "org.fmi-ls-bus.transceiver";
  terminal.append_attribute("terminalKind") = "org.fmi-ls-bus.network-terminal";
  if (!t.description.empty()) terminal.append_attribute("description") = t.description.c_str();
  for (const char* member : {"Tx_Data", "Tx_Clock", "Rx_Data", "Rx_Clock"}) {
    pugi::xml_node m = terminal.append_child("TerminalMemberVariable");
    m.append_attribute("variableName") = (t.name + "." + member).c_str();
    m.append_attribute("memberName") = member;
    m.append_attribute("variableKind") = "signal";
  }
  return to_text(doc);
}

std::string write_ls_bus_manifest(const ModelDefinition& d) {
  if (!d.bus_terminal) throw std::invalid_argument("model '" + d.model_name + "' has no terminal");
  pugi::xml_document doc;
  pugi::xml_node decl = doc.append_child(pugi::node_declaration);
  decl.append_attribute("version") = "1.0";
  decl.append_attribute("encoding") = "UTF-8";
  pugi::xml_node root = doc.append_child("fmiLayeredStandardManifest");
  root.append_attribute("xmlns:fmi-ls") = "http://fmi-standard.org/fmi-ls-manifest";
  root.append_attribute("fmi-ls:fmi-ls-name") = "org.fmi-standard.fmi-ls-bus";
  root.append_attribute("fmi-ls:fmi-ls-version") = "1.0.0";
  // The text the LS-BUS 1.0.0 manifest schema fixes for this attribute.
  root.append_attribute("fmi-ls:fmi-ls-description") =
      "Layered Standard for the simulation of bus communication on a Physical Signal "
      "Abstraction or Network Abstraction based level.";
  root.append_attribute("isBusSimulationFMU") = "false";
  return to_text(doc);
}

}  // namespace telecosim::fmu
