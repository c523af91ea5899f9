// Exporting a Config as an SSP 1.0 archive (docs/config.md, "SSP").
#include <charconv>
#include <cmath>
#include <map>
#include <set>

#include "ssp_xml.hpp"
#include "telecosim/fmu_import/archive.hpp"
#include "telecosim/fmu_import/error.hpp"
#include "telecosim/master/sim_time.hpp"
#include "telecosim/master/ssp.hpp"
#include "telecosim/master/system.hpp"

namespace telecosim::master {
namespace {

namespace fs = std::filesystem;
using fmu_import::ScalarVariable;

/// The shortest text that reads back as exactly `x`.
std::string exact(double x) {
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, x);
  return ec == std::errc() ? std::string(buffer, end) : std::to_string(x);
}

std::string seconds(SimDuration t) { return exact(to_seconds(t)); }

/// SI exponents (kg m s A K mol cd rad) and factor of a unit string as our
/// FMUs write them ("N.m", "m/s", "rad/s", "m3/s", "1/s", "Pa"), or nullopt
/// for one we cannot decompose (then the connector carries no unit and a
/// tool takes the FMU's).
struct Si {
  std::array<int, 8> e{};
  double factor = 1;
};
std::optional<Si> decompose(const std::string& unit) {
  static const std::map<std::string, Si> symbols = {
      {"1", {}},
      {"kg", {{1, 0, 0, 0, 0, 0, 0, 0}}},
      {"m", {{0, 1, 0, 0, 0, 0, 0, 0}}},
      {"s", {{0, 0, 1, 0, 0, 0, 0, 0}}},
      {"A", {{0, 0, 0, 1, 0, 0, 0, 0}}},
      {"K", {{0, 0, 0, 0, 1, 0, 0, 0}}},
      {"mol", {{0, 0, 0, 0, 0, 1, 0, 0}}},
      {"cd", {{0, 0, 0, 0, 0, 0, 1, 0}}},
      {"rad", {{0, 0, 0, 0, 0, 0, 0, 1}}},
      {"N", {{1, 1, -2, 0, 0, 0, 0, 0}}},
      {"Pa", {{1, -1, -2, 0, 0, 0, 0, 0}}},
      {"J", {{1, 2, -2, 0, 0, 0, 0, 0}}},
      {"W", {{1, 2, -3, 0, 0, 0, 0, 0}}},
      {"Hz", {{0, 0, -1, 0, 0, 0, 0, 0}}},
      {"bar", {{1, -1, -2, 0, 0, 0, 0, 0}, 1e5}},
      {"min", {{0, 0, 1, 0, 0, 0, 0, 0}, 60}},
      {"L", {{0, 3, 0, 0, 0, 0, 0, 0}, 1e-3}},
  };
  if (unit.empty()) return std::nullopt;
  Si out;
  int sign = 1;
  std::size_t at = 0;
  while (at <= unit.size()) {
    const std::size_t next = unit.find_first_of("./", at);
    std::string token = unit.substr(at, next == std::string::npos ? std::string::npos : next - at);
    int power = 1;
    if (const std::size_t caret = token.find('^'); caret != std::string::npos) {
      power = std::atoi(token.c_str() + caret + 1);
      token.resize(caret);
    } else if (const std::size_t digits = token.find_first_of("0123456789");
               digits != std::string::npos && digits > 0) {
      power = std::atoi(token.c_str() + digits);
      token.resize(digits);
    }
    const auto s = symbols.find(token);
    if (s == symbols.end() || power == 0) return std::nullopt;
    for (std::size_t k = 0; k < 8; ++k) out.e[k] += sign * power * s->second.e[k];
    out.factor *= std::pow(s->second.factor, sign * power);
    if (next == std::string::npos) break;
    sign = unit[next] == '/' ? -1 : 1;
    at = next + 1;
  }
  return out;
}

std::string text_of(const std::variant<double, int, bool, std::string>& v) {
  if (const double* d = std::get_if<double>(&v)) return exact(*d);
  if (const int* i = std::get_if<int>(&v)) return std::to_string(*i);
  if (const bool* b = std::get_if<bool>(&v)) return *b ? "true" : "false";
  return std::get<std::string>(v);
}

/// A scratch directory removed on every path out.
struct Scratch {
  fs::path dir = fmu_import::make_private_directory(fs::temp_directory_path(), "telecosim-ssp");
  ~Scratch() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
};

/// An XML declaration and the root element `root`, its namespace declared
/// by `xmlns`, version 1.0 (every SSP file's root has one).
pugi::xml_node start_document(pugi::xml_document& doc, const char* root, const char* xmlns,
                              std::string_view ns) {
  pugi::xml_node decl = doc.append_child(pugi::node_declaration);
  decl.append_attribute("version") = "1.0";
  decl.append_attribute("encoding") = "UTF-8";
  pugi::xml_node r = doc.append_child(root);
  r.append_attribute(xmlns) = std::string(ns).c_str();
  r.append_attribute("version") = "1.0";
  return r;
}

void save(const pugi::xml_document& doc, const fs::path& file) {
  if (!doc.save_file(file.c_str(), "  ", pugi::format_default, pugi::encoding_utf8)) {
    throw fmu_import::FmuError("cannot write " + file.string());
  }
}

/// A unique archive name for `file` under `folder` ("resources/x.fmu", "resources/x-2.fmu").
std::string unique_name(std::set<std::string>& used, const std::string& folder,
                        const fs::path& file) {
  std::string name = folder + file.filename().string();
  for (int n = 2; used.contains(name); ++n)
    name = folder + file.stem().string() + "-" + std::to_string(n) + file.extension().string();
  used.insert(name);
  return name;
}

}  // namespace

void write_ssp(const Config& config, const fs::path& ssp) {
  const System system(config);  // typed parameters, '*' patterns expanded
  const Scratch scratch;
  std::vector<std::pair<std::string, fs::path>> entries;
  std::set<std::string> used;
  std::map<fs::path, std::string> fmu_names;

  pugi::xml_document doc;
  pugi::xml_node root =
      start_document(doc, "ssd:SystemStructureDescription", "xmlns:ssd", ssp::kSsd);
  root.append_attribute("xmlns:ssc") = std::string(ssp::kSsc).c_str();
  const std::string name = config.file.stem().string();
  root.append_attribute("name") = name.c_str();
  root.append_attribute("generationTool") = "telecosim";
  pugi::xml_node sys = root.append_child("ssd:System");
  sys.append_attribute("name") = name.c_str();
  pugi::xml_node elements = sys.append_child("ssd:Elements");

  std::map<std::string, std::string> units;  // name -> used
  const auto& components = system.components();
  for (std::size_t i = 0; i < components.size(); ++i) {
    const Component& c = components[i];
    const ComponentConfig& cc = config.components[i];
    const fs::path fmu = fs::absolute(cc.fmu).lexically_normal();
    if (!fmu_names.contains(fmu)) {
      fmu_names[fmu] = unique_name(used, "resources/", fmu);
      entries.push_back({fmu_names[fmu], fmu});
    }
    pugi::xml_node e = elements.append_child("ssd:Component");
    e.append_attribute("name") = c.name.c_str();
    e.append_attribute("type") = "application/x-fmu-sharedlibrary";
    e.append_attribute("source") = fmu_names[fmu].c_str();
    e.append_attribute("implementation") = "CoSimulation";

    // Connectors: every variable a connection or a parameter touches, in
    // the FMU's order.
    std::set<std::string> touched;
    for (const Connection& k : system.connections()) {
      if (k.from.component == i) touched.insert(k.from.name.substr(c.name.size() + 1));
      if (k.to.component == i) touched.insert(k.to.name.substr(c.name.size() + 1));
    }
    for (const Assignment& a : c.assignments)
      touched.insert(a.variable.name.substr(c.name.size() + 1));
    if (!touched.empty()) {
      pugi::xml_node connectors = e.append_child("ssd:Connectors");
      for (const ScalarVariable& v : c.fmu->description().variables) {
        if (!touched.contains(v.name) || *ssp::connector_kind(v.causality) == '\0') continue;
        pugi::xml_node k = connectors.append_child("ssd:Connector");
        k.append_attribute("name") = v.name.c_str();
        k.append_attribute("kind") = ssp::connector_kind(v.causality);
        pugi::xml_node t =
            k.append_child((std::string("ssc:") + ssp::type_element(v.type)).c_str());
        if (v.type == fmi2::VariableType::kReal && decompose(v.unit)) {
          t.append_attribute("unit") = v.unit.c_str();
          units[v.unit] = v.unit;
        }
      }
    }
    if (c.assignments.empty()) continue;
    // One parameter set per component; the files *_file parameters name go
    // into the archive, and the values point at them (relative to the SSD,
    // as a YAML config's are relative to the YAML file).
    pugi::xml_document set;
    pugi::xml_node ps = start_document(set, "ssv:ParameterSet", "xmlns:ssv", ssp::kSsv);
    ps.append_attribute("name") = c.name.c_str();
    pugi::xml_node params = ps.append_child("ssv:Parameters");
    for (const Assignment& a : c.assignments) {
      const std::string var = a.variable.name.substr(c.name.size() + 1);
      std::string value = text_of(a.value);
      if (a.variable.type == fmi2::VariableType::kString && var.size() > 5 &&
          var.ends_with("_file") && !value.empty()) {
        const std::string inside = unique_name(used, "resources/files/" + c.name + "/", value);
        entries.push_back({inside, value});
        value = inside;
      }
      pugi::xml_node p = params.append_child("ssv:Parameter");
      p.append_attribute("name") = var.c_str();
      pugi::xml_node v =
          p.append_child((std::string("ssv:") + ssp::type_element(a.variable.type)).c_str());
      v.append_attribute("value") = value.c_str();
    }
    const std::string ssv = unique_name(used, "resources/", c.name + ".ssv");
    fs::create_directories(scratch.dir / "resources");
    save(set, scratch.dir / ssv);
    entries.push_back({ssv, scratch.dir / ssv});
    pugi::xml_node bindings =
        e.insert_child_after("ssd:ParameterBindings", e.child("ssd:Connectors"));
    if (!e.child("ssd:Connectors")) bindings = e.prepend_child("ssd:ParameterBindings");
    pugi::xml_node b = bindings.append_child("ssd:ParameterBinding");
    b.append_attribute("type") = "application/x-ssp-parameter-set";
    b.append_attribute("source") = ssv.c_str();
  }

  if (!system.connections().empty()) {
    pugi::xml_node connections = sys.append_child("ssd:Connections");
    for (const Connection& k : system.connections()) {
      const auto split = [&](const VariableRef& r, const char* element, const char* connector,
                             pugi::xml_node n) {
        const std::string& comp = components[r.component].name;
        n.append_attribute(element) = comp.c_str();
        n.append_attribute(connector) = r.name.substr(comp.size() + 1).c_str();
      };
      pugi::xml_node n = connections.append_child("ssd:Connection");
      split(k.from, "startElement", "startConnector", n);
      split(k.to, "endElement", "endConnector", n);
      // Our master passes values as they are: where the units differ, say
      // so, rather than let another tool convert (or refuse).
      if (k.from.unit != k.to.unit) n.append_attribute("suppressUnitConversion") = "true";
    }
  }

  if (!units.empty()) {
    pugi::xml_node us = root.append_child("ssd:Units");
    for (const auto& [unit, _] : units) {
      const Si si = *decompose(unit);
      pugi::xml_node u = us.append_child("ssc:Unit");
      u.append_attribute("name") = unit.c_str();
      pugi::xml_node b = u.append_child("ssc:BaseUnit");
      int k = 0;
      for (const char* e : {"kg", "m", "s", "A", "K", "mol", "cd", "rad"}) {
        if (si.e[static_cast<std::size_t>(k)] != 0)
          b.append_attribute(e) = si.e[static_cast<std::size_t>(k)];
        ++k;
      }
      if (si.factor != 1) b.append_attribute("factor") = exact(si.factor).c_str();
    }
  }
  pugi::xml_node experiment = root.append_child("ssd:DefaultExperiment");
  experiment.append_attribute("startTime") = seconds(config.start_time).c_str();
  experiment.append_attribute("stopTime") = seconds(config.stop_time).c_str();

  // What SSP has no place for, in our annotation (other tools skip it).
  pugi::xml_node annotation = root.append_child("ssd:Annotations").append_child("ssc:Annotation");
  annotation.append_attribute("type") = ssp::kAnnotationType;
  pugi::xml_node master = annotation.append_child("tcs:Master");
  master.append_attribute("xmlns:tcs") = std::string(ssp::kTelecosim).c_str();
  master.append_attribute("stepSize") = seconds(config.step_size).c_str();
  master.append_attribute("algorithm") =
      config.algorithm == Algorithm::kJacobi ? "jacobi" : "gauss_seidel";
  if (!config.order.empty()) {
    std::string order;
    for (const std::string& o : config.order) order += (order.empty() ? "" : " ") + o;
    master.append_attribute("order") = order.c_str();
  }
  for (const ComponentConfig& c : config.components) {
    if (c.isolation != fmu_import::Isolation::kProcess) continue;
    pugi::xml_node n = master.append_child("tcs:Isolation");
    n.append_attribute("component") = c.name.c_str();
    n.append_attribute("callTimeout") = exact(c.call_timeout_s).c_str();
  }
  for (const EventConfig& ev : config.events) {
    pugi::xml_node n = master.append_child("tcs:Event");
    n.append_attribute("time") = seconds(ev.time).c_str();
    n.append_attribute("kind") = ev.kind == EventConfig::Kind::kSet    ? "set"
                                 : ev.kind == EventConfig::Kind::kRamp ? "ramp"
                                                                       : "impulse";
    n.append_attribute("variable") = ev.variable.c_str();
    n.append_attribute("value") = exact(ev.value).c_str();
    if (ev.kind != EventConfig::Kind::kSet)
      n.append_attribute("duration") = seconds(ev.duration).c_str();
  }
  for (const BusConfig& bus : config.buses) {
    std::string terminals;
    for (const std::string& t : bus.terminals) terminals += (terminals.empty() ? "" : " ") + t;
    master.append_child("tcs:Bus").append_attribute("terminals") = terminals.c_str();
  }
  if (!config.record.file.empty() || !config.record.variables.empty() ||
      config.record.decimation != 1) {
    pugi::xml_node n = master.append_child("tcs:Record");
    if (!config.record.file.empty()) {
      // Relative to the config's folder: read back relative to the .ssp's.
      n.append_attribute("file") =
          fs::relative(config.record.file, config.file.parent_path()).string().c_str();
    }
    if (config.record.decimation != 1) n.append_attribute("decimation") = config.record.decimation;
    std::string vars;
    for (const std::string& v : config.record.variables) vars += (vars.empty() ? "" : " ") + v;
    if (!vars.empty()) n.append_attribute("variables") = vars.c_str();
  }
  for (const MetricsConfig& m : config.metrics) {
    pugi::xml_node n = master.append_child("tcs:Metric");
    n.append_attribute("name") = m.name.c_str();
    n.append_attribute("reference") = m.reference.c_str();
    n.append_attribute("measured") = m.measured.c_str();
    if (!m.command.empty()) n.append_attribute("command") = m.command.c_str();
    if (!m.saturated.empty()) n.append_attribute("saturated") = m.saturated.c_str();
    n.append_attribute("settlingBand") = exact(m.settling_band).c_str();
  }
  if (!config.comparison.title.empty() || !config.comparison.paper.empty()) {
    pugi::xml_node n = master.append_child("tcs:Comparison");
    n.append_attribute("title") = config.comparison.title.c_str();
    n.append_attribute("controller") = config.comparison.controller.c_str();
    for (const auto& [algorithm, value] : config.comparison.paper) {
      pugi::xml_node p = n.append_child("tcs:Paper");
      p.append_attribute("algorithm") = algorithm.c_str();
      p.append_attribute("value") = exact(value).c_str();
    }
  }
  save(doc, scratch.dir / "SystemStructure.ssd");
  entries.insert(entries.begin(), {"SystemStructure.ssd", scratch.dir / "SystemStructure.ssd"});
  fmu_import::write_zip(ssp, entries);
}

}  // namespace telecosim::master
