// Reading SSP 1.0 systems into a Config (docs/config.md, "SSP").
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "ssp_xml.hpp"
#include "telecosim/fmu_import/archive.hpp"
#include "telecosim/fmu_import/error.hpp"
#include "telecosim/fmu_import/model_description.hpp"
#include "telecosim/master/sim_time.hpp"
#include "telecosim/master/ssp.hpp"

namespace telecosim::master {
namespace {

namespace fs = std::filesystem;
using fmu_import::ModelDescription;
using fmu_import::ScalarVariable;
using ssp::kSsc;
using ssp::kSsd;
using ssp::kSsm;
using ssp::kSsv;
using ssp::XmlFile;

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// A unit as SI exponents, factor and offset (ssc:BaseUnit).
struct BaseUnit {
  std::array<int, 8> exponents{};  // kg m s A K mol cd rad
  double factor = 1, offset = 0;
  bool operator==(const BaseUnit&) const = default;
};

std::map<std::string, BaseUnit> read_units(const XmlFile& f, pugi::xml_node units) {
  std::map<std::string, BaseUnit> out;
  if (!units) return out;
  for (pugi::xml_node u : f.children(units, kSsc, "Unit")) {
    const std::string name = u.attribute("name").value();
    const pugi::xml_node b = f.child(u, kSsc, "BaseUnit");
    BaseUnit bu;
    int k = 0;
    for (const char* e : {"kg", "m", "s", "A", "K", "mol", "cd", "rad"})
      bu.exponents[static_cast<std::size_t>(k++)] = b.attribute(e).as_int(0);
    bu.factor = b.attribute("factor").as_double(1.0);
    bu.offset = b.attribute("offset").as_double(0.0);
    if (!out.emplace(name, bu).second) f.fail(u, "a second unit named '" + name + "'");
  }
  return out;
}

/// A path inside the package: relative, no scheme, no "..", an existing file.
fs::path package_file(const XmlFile& f, pugi::xml_node node, const char* attribute,
                      const SspPackage& package) {
  const std::string uri = node.attribute(attribute).value();
  const std::size_t colon = uri.find(':');
  const bool scheme = colon != std::string::npos && uri.find('/') > colon;
  if (uri.empty() || scheme || uri.front() == '/' || uri.front() == '#') {
    f.fail(node, std::string(attribute) + "=\"" + uri +
                     "\": only relative references to files inside the SSP are supported");
  }
  for (const fs::path& part : fs::path(uri))
    if (part == "..") f.fail(node, std::string(attribute) + "=\"" + uri + "\" leaves the SSP");
  const fs::path p = package.root() / uri;
  if (!fs::is_regular_file(p))
    f.fail(node, std::string(attribute) + "=\"" + uri + "\": no such file in the SSP");
  return p;
}

std::string label(const SspPackage& package, const fs::path& file) {
  return (package.source() / fs::relative(file, package.root())).string();
}

struct ComponentInfo {
  std::size_t index = 0;  ///< into Config::components
  ModelDescription md;
  pugi::xml_node node;
  struct Connector {
    const ScalarVariable* variable;
    std::string kind;
    std::optional<BaseUnit> unit;  ///< declared on the connector
    pugi::xml_node node;
  };
  std::map<std::string, Connector> connectors;
};

class Reader {
 public:
  Reader(const SspPackage& package, std::optional<double> stop_time_s)
      : package_(package), stop_time_s_(stop_time_s) {}

  Config read() {
    const fs::path ssd_path = package_.root() / "SystemStructure.ssd";
    if (!fs::is_regular_file(ssd_path)) {
      throw ConfigError({package_.source(), 0}, "the SSP has no SystemStructure.ssd");
    }
    ssd_ = std::make_unique<XmlFile>(label(package_, ssd_path), read_file(ssd_path));
    const XmlFile& f = *ssd_;
    f.check_schema(ssp::Document::kSystemStructure);
    const pugi::xml_node root = f.root();
    units_ = read_units(f, f.child(root, kSsd, "Units"));
    config_.file = package_.source();
    config_.simulation_origin = f.origin(root);
    const pugi::xml_node system = f.child(root, kSsd, "System");
    refuse(system, kSsd, "Connectors", "connectors of the system itself");
    refuse(system, kSsd, "SignalDictionaries", "signal dictionaries");
    const pugi::xml_node elements = f.child(system, kSsd, "Elements");
    if (!elements) f.fail(system, "the system has no <ssd:Elements>: nothing to run");
    for (pugi::xml_node e : elements.children()) {
      if (e.type() != pugi::node_element) continue;
      if (f.is(e, kSsd, "System")) f.fail(e, "nested systems are not supported");
      if (f.is(e, kSsd, "SignalDictionaryReference"))
        f.fail(e, "signal dictionary references are not supported");
      component(e);
    }
    if (const pugi::xml_node c = f.child(system, kSsd, "Connections"))
      for (pugi::xml_node n : f.children(c, kSsd, "Connection")) connection(n);
    for (auto& [name, info] : components_) {
      if (const pugi::xml_node b = f.child(info.node, kSsd, "ParameterBindings"))
        for (pugi::xml_node n : f.children(b, kSsd, "ParameterBinding")) binding(n, &info);
    }
    // System-level bindings last: a higher level overrides a lower one.
    if (const pugi::xml_node b = f.child(system, kSsd, "ParameterBindings"))
      for (pugi::xml_node n : f.children(b, kSsd, "ParameterBinding")) binding(n, nullptr);
    experiment(f.child(root, kSsd, "DefaultExperiment"));
    master_annotation(root);
    return std::move(config_);
  }

 private:
  void refuse(pugi::xml_node parent, std::string_view ns, const char* local, const char* what) {
    if (const pugi::xml_node n = ssd_->child(parent, ns, local))
      ssd_->fail(n, std::string(what) + " are not supported");
  }

  std::optional<BaseUnit> unit_named(const XmlFile& f, pugi::xml_node node,
                                     const std::map<std::string, BaseUnit>& units) {
    const pugi::xml_attribute u = node.attribute("unit");
    if (!u) return std::nullopt;
    const auto it = units.find(u.value());
    if (it == units.end())
      f.fail(node, std::string("unit '") + u.value() + "' is not defined in the file's Units");
    return it->second;
  }

  void component(pugi::xml_node e) {
    const XmlFile& f = *ssd_;
    const std::string name = e.attribute("name").value();
    const std::string type = e.attribute("type").as_string("application/x-fmu-sharedlibrary");
    if (type != "application/x-fmu-sharedlibrary")
      f.fail(e, "component type '" + type + "' is not supported (only FMUs)");
    if (std::string_view(e.attribute("implementation").as_string("any")) == "ModelExchange")
      f.fail(e, "implementation=\"ModelExchange\": only Co-Simulation FMUs are run");
    if (name.find('.') != std::string::npos)
      f.fail(e, "component name '" + name + "' contains '.', which names its variables here");
    if (components_.contains(name)) f.fail(e, "a second element named '" + name + "'");
    ComponentConfig c;
    c.name = name;
    c.fmu = package_file(f, e, "source", package_);
    c.origin = f.origin(e);
    ComponentInfo info;
    info.index = config_.components.size();
    info.node = e;
    try {
      const auto xml = fmu_import::read_zip_entry(c.fmu, "modelDescription.xml");
      if (!xml) f.fail(e, "source " + c.fmu.filename().string() + " has no modelDescription.xml");
      info.md = fmu_import::parse_model_description(
          *xml, label(package_, c.fmu) + "/modelDescription.xml");
    } catch (const fmu_import::FmuError& error) {
      f.fail(e, error.what());
    }
    if (const pugi::xml_node cs = f.child(e, kSsd, "Connectors")) {
      for (pugi::xml_node n : f.children(cs, kSsd, "Connector")) connector(info, n);
    }
    config_.components.push_back(std::move(c));
    components_.emplace(name, std::move(info));
  }

  void connector(ComponentInfo& info, pugi::xml_node n) {
    const XmlFile& f = *ssd_;
    const std::string name = n.attribute("name").value();
    const std::string kind = n.attribute("kind").value();
    const ScalarVariable* v = info.md.find(name);
    if (v == nullptr) f.fail(n, "connector '" + name + "' is no variable of " + info.md.model_name);
    if (info.connectors.contains(name)) f.fail(n, "a second connector named '" + name + "'");
    if (kind != ssp::connector_kind(v->causality)) {
      f.fail(n, "kind=\"" + kind + "\" but " + name + " is a " +
                    std::string(fmi2::to_string(v->causality)) + " of the FMU");
    }
    ComponentInfo::Connector c{v, kind, std::nullopt, n};
    for (pugi::xml_node t : n.children()) {
      if (t.type() != pugi::node_element || f.ns(t) != kSsc) continue;
      if (XmlFile::local(t) != ssp::type_element(v->type)) {
        f.fail(t, "connector '" + name + "' is typed " + std::string(XmlFile::local(t)) +
                      " but the FMU's variable is " + ssp::type_element(v->type));
      }
      c.unit = unit_named(f, t, units_);
    }
    info.connectors.emplace(name, c);
  }

  ComponentInfo::Connector& endpoint(pugi::xml_node n, const char* element, const char* connector,
                                     std::string& name) {
    const XmlFile& f = *ssd_;
    if (!n.attribute(element)) {
      f.fail(n, std::string("no ") + element +
                    ": connections to the system's own connectors are not supported");
    }
    const std::string e = n.attribute(element).value();
    const auto it = components_.find(e);
    if (it == components_.end())
      f.fail(n, std::string(element) + "=\"" + e + "\" names no element of the system");
    const std::string c = n.attribute(connector).value();
    const auto conn = it->second.connectors.find(c);
    if (conn == it->second.connectors.end())
      f.fail(n, std::string(connector) + "=\"" + c + "\" is no connector of '" + e + "'");
    name = e + "." + c;
    return conn->second;
  }

  void connection(pugi::xml_node n) {
    const XmlFile& f = *ssd_;
    for (pugi::xml_node t : n.children()) {
      if (t.type() == pugi::node_element && f.ns(t) == kSsc)
        f.fail(t, "transformations on connections are not supported");
    }
    std::string start, end;
    const ComponentInfo::Connector& a = endpoint(n, "startElement", "startConnector", start);
    const ComponentInfo::Connector& b = endpoint(n, "endElement", "endConnector", end);
    const bool forward = a.kind == "output" && b.kind == "input";
    const bool backward = a.kind == "input" && b.kind == "output";
    if (!forward && !backward) {
      f.fail(n, "connects a " + a.kind + " to a " + b.kind +
                    (a.kind.find("arameter") != std::string::npos
                         ? " (parameter connections are not supported)"
                         : "; one end must be an output, the other an input"));
    }
    if (a.variable->type != b.variable->type) {
      f.fail(n, start + " (" + ssp::type_element(a.variable->type) + ") and " + end + " (" +
                    ssp::type_element(b.variable->type) + ") have different types");
    }
    if (a.unit && b.unit && !(*a.unit == *b.unit) &&
        !n.attribute("suppressUnitConversion").as_bool(false)) {
      f.fail(n, start + " and " + end + " have different units: unit conversion is not supported");
    }
    config_.connections.push_back({forward ? start : end, forward ? end : start, f.origin(n)});
  }

  /// The ssv:ParameterSet of a binding (its file or inline) and the file it is in.
  std::pair<pugi::xml_node, const XmlFile*> parameter_set(pugi::xml_node binding) {
    const XmlFile& f = *ssd_;
    const std::string type = binding.attribute("type").as_string("application/x-ssp-parameter-set");
    if (type != "application/x-ssp-parameter-set")
      f.fail(binding, "parameter source type '" + type + "' is not supported");
    if (std::string_view(binding.attribute("sourceBase").as_string("SSD")) == "component")
      f.fail(binding, "sourceBase=\"component\" is not supported");
    const pugi::xml_node inline_values = f.child(binding, kSsd, "ParameterValues");
    if (binding.attribute("source")) {
      if (inline_values) f.fail(inline_values, "a binding with a source has no inline values");
      const fs::path p = package_file(f, binding, "source", package_);
      files_.push_back(std::make_unique<XmlFile>(label(package_, p), read_file(p)));
      files_.back()->check_schema(ssp::Document::kParameterSet);
      return {files_.back()->root(), files_.back().get()};
    }
    if (!inline_values) f.fail(binding, "neither a source nor inline <ssd:ParameterValues>");
    std::vector<pugi::xml_node> sets;
    for (pugi::xml_node c : inline_values.children())
      if (c.type() == pugi::node_element) sets.push_back(c);
    if (sets.size() != 1) f.fail(inline_values, "must hold exactly one <ssv:ParameterSet>");
    f.check_schema(sets[0], ssp::Document::kParameterSet);
    return {sets[0], &f};
  }

  /// source name -> target name (and a linear transformation) of a binding's mapping.
  struct Mapped {
    std::string target;
    double factor = 1, offset = 0;
    bool linear = false;
  };
  std::map<std::string, Mapped> mapping(pugi::xml_node binding) {
    std::map<std::string, Mapped> out;
    const XmlFile& f = *ssd_;
    const pugi::xml_node m = f.child(binding, kSsd, "ParameterMapping");
    if (!m) return out;
    const std::string type = m.attribute("type").as_string("application/x-ssp-parameter-mapping");
    if (type != "application/x-ssp-parameter-mapping")
      f.fail(m, "parameter mapping type '" + type + "' is not supported");
    if (std::string_view(m.attribute("sourceBase").as_string("SSD")) == "component")
      f.fail(m, "sourceBase=\"component\" is not supported");
    pugi::xml_node root;
    const XmlFile* file = &f;
    if (m.attribute("source")) {
      for (pugi::xml_node c : m.children())
        if (c.type() == pugi::node_element)
          f.fail(c, "a mapping with a source has no inline content");
      const fs::path p = package_file(f, m, "source", package_);
      files_.push_back(std::make_unique<XmlFile>(label(package_, p), read_file(p)));
      file = files_.back().get();
      file->check_schema(ssp::Document::kParameterMapping);
      root = file->root();
    } else {
      std::vector<pugi::xml_node> maps;
      for (pugi::xml_node c : m.children())
        if (c.type() == pugi::node_element) maps.push_back(c);
      if (maps.size() != 1) f.fail(m, "must hold exactly one <ssm:ParameterMapping>");
      f.check_schema(maps[0], ssp::Document::kParameterMapping);
      root = maps[0];
    }
    for (pugi::xml_node e : file->children(root, kSsm, "MappingEntry")) {
      Mapped to{e.attribute("target").value()};
      for (pugi::xml_node t : e.children()) {
        if (t.type() != pugi::node_element) continue;
        if (file->is(t, kSsc, "LinearTransformation")) {
          to.linear = true;
          to.factor = t.attribute("factor").as_double(1.0);
          to.offset = t.attribute("offset").as_double(0.0);
        } else if (file->ns(t) == kSsc) {
          file->fail(t, "only linear transformations of parameters are supported");
        }
      }
      if (!out.emplace(e.attribute("source").value(), to).second)
        file->fail(
            e, std::string("a second entry for source '") + e.attribute("source").value() + "'");
    }
    return out;
  }

  void binding(pugi::xml_node n, ComponentInfo* owner) {
    const auto [set, file] = parameter_set(n);
    const std::map<std::string, Mapped> map = mapping(n);
    const std::string prefix = n.attribute("prefix").value();
    const auto units = read_units(*file, file->child(set, kSsv, "Units"));
    std::set<std::string> seen;
    for (pugi::xml_node p :
         file->children(file->child(set, kSsv, "Parameters"), kSsv, "Parameter")) {
      const std::string given = p.attribute("name").value();
      if (!seen.insert(given).second) file->fail(p, "a second parameter named '" + given + "'");
      std::string name = prefix + given;
      const Mapped* mapped = nullptr;
      if (const auto it = map.find(name); it != map.end()) {
        mapped = &it->second;
        name = mapped->target;
      }
      ComponentInfo* target = owner;
      std::string variable = name;
      if (owner == nullptr) {  // system level: "element.variable"
        const std::size_t dot = name.find('.');
        const auto it =
            dot == std::string::npos ? components_.end() : components_.find(name.substr(0, dot));
        if (it == components_.end()) {
          file->fail(p, "parameter '" + name +
                            "' names no element of the system (expected ELEMENT.VARIABLE)");
        }
        target = &it->second;
        variable = name.substr(dot + 1);
      }
      const ScalarVariable* v = target->md.find(variable);
      if (v == nullptr) {
        // The standard lets a tool ignore names that match nothing; a typo
        // silently dropped is a run with the wrong parameters, so we refuse.
        file->fail(p, "parameter '" + name + "' matches no variable of '" +
                          config_.components[target->index].name + "' (" + target->md.model_name +
                          ")");
      }
      config_.components[target->index].parameters.push_back(
          {variable, value_text(*file, p, *v, mapped, units), file->origin(p)});
      // Later bindings override earlier ones: keep the last value only.
      auto& params = config_.components[target->index].parameters;
      params.erase(std::remove_if(params.begin(), params.end() - 1,
                                  [&](const ParameterValue& q) { return q.name == variable; }),
                   params.end() - 1);
    }
  }

  std::string value_text(const XmlFile& f, pugi::xml_node p, const ScalarVariable& v,
                         const Mapped* mapped, const std::map<std::string, BaseUnit>& units) {
    pugi::xml_node value;
    for (pugi::xml_node c : p.children())
      if (c.type() == pugi::node_element && f.ns(c) == kSsv) value = c;
    const std::string_view kind = XmlFile::local(value);
    if (kind != ssp::type_element(v.type)) {
      f.fail(value, "parameter '" + std::string(p.attribute("name").value()) + "' is " +
                        std::string(kind) + " but " + v.name + " is " + ssp::type_element(v.type));
    }
    std::string text = value.attribute("value").value();
    if (v.type == fmi2::VariableType::kReal) {
      if (value.attribute("unit")) (void)unit_named(f, value, units);
      if (mapped && mapped->linear) {
        char buffer[32];
        const double x = mapped->factor * std::strtod(text.c_str(), nullptr) + mapped->offset;
        std::snprintf(buffer, sizeof buffer, "%.17g", x);
        text = buffer;
      }
    } else if (mapped && mapped->linear) {
      f.fail(value, "a linear transformation applies to Real parameters only");
    }
    if (v.type == fmi2::VariableType::kBoolean)
      text = (text == "true" || text == "1") ? "true" : "false";
    // Like a YAML config's: *_file parameters are relative to the system
    // description, here the SSP's root.
    if (v.type == fmi2::VariableType::kString && v.name.size() > 5 && v.name.ends_with("_file") &&
        !text.empty() && fs::path(text).is_relative()) {
      text = (package_.root() / text).lexically_normal().string();
    }
    return text;
  }

  void experiment(pugi::xml_node e) {
    const XmlFile& f = *ssd_;
    if (e && e.attribute("startTime"))
      config_.start_time = from_seconds(e.attribute("startTime").as_double());
    if (stop_time_s_) {
      config_.stop_time = from_seconds(*stop_time_s_);
    } else if (e && e.attribute("stopTime")) {
      config_.stop_time = from_seconds(e.attribute("stopTime").as_double());
    } else {
      f.fail(e ? e : f.root(), "no <ssd:DefaultExperiment stopTime>: give --stop-time");
    }
    if (config_.stop_time <= config_.start_time)
      f.fail(e ? e : f.root(), "the stop time must be after the start time");
    // Without our annotation: the smallest step any FMU proposes.
    for (const auto& [name, info] : components_) {
      if (const auto h = info.md.default_experiment.step_size_s; h && *h > 0) {
        const SimDuration step = from_seconds(*h);
        if (config_.step_size.count() == 0 || step < config_.step_size) config_.step_size = step;
      }
    }
  }

  void master_annotation(pugi::xml_node root);

  const SspPackage& package_;
  std::optional<double> stop_time_s_;
  std::unique_ptr<XmlFile> ssd_;
  std::vector<std::unique_ptr<XmlFile>> files_;
  std::map<std::string, BaseUnit> units_;
  std::map<std::string, ComponentInfo> components_;
  Config config_;
};

void Reader::master_annotation(pugi::xml_node root) {
  const XmlFile& f = *ssd_;
  pugi::xml_node master;
  if (const pugi::xml_node as = f.child(root, kSsd, "Annotations")) {
    for (pugi::xml_node a : f.children(as, kSsc, "Annotation")) {
      if (std::string_view(a.attribute("type").value()) != ssp::kAnnotationType) continue;
      for (pugi::xml_node c : a.children())
        if (c.type() == pugi::node_element) master = c;
    }
  }
  if (!master) {
    if (config_.step_size.count() == 0) {
      f.fail(root,
             "no step size: neither our org.telecosim.master annotation nor any FMU's "
             "DefaultExperiment gives one");
    }
    return;
  }
  if (!f.is(master, ssp::kTelecosim, "Master"))
    f.fail(master, "expected <Master> in namespace " + std::string(ssp::kTelecosim));
  // Our own elements, checked like the standard's: known attributes only.
  auto attributes = [&](pugi::xml_node n, std::initializer_list<std::string_view> known,
                        std::initializer_list<std::string_view> required) {
    for (pugi::xml_attribute a : n.attributes()) {
      const std::string_view name = a.name();
      if (name.starts_with("xmlns")) continue;
      if (std::find(known.begin(), known.end(), name) == known.end())
        f.fail(n, "unknown attribute '" + std::string(name) + "'");
    }
    for (std::string_view r : required)
      if (!n.attribute(std::string(r).c_str()))
        f.fail(n, "missing attribute '" + std::string(r) + "'");
  };
  auto number = [&](pugi::xml_node n, const char* name) {
    const std::string text = n.attribute(name).value();
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v))
      f.fail(n, std::string(name) + "=\"" + text + "\" is not a finite number");
    return v;
  };
  auto words = [](const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string w; in >> w;) out.push_back(w);
    return out;
  };
  attributes(master, {"stepSize", "algorithm", "order"}, {"stepSize"});
  config_.step_size = from_seconds(number(master, "stepSize"));
  if (config_.step_size.count() <= 0) f.fail(master, "stepSize must be > 0");
  const std::string algorithm = master.attribute("algorithm").as_string("gauss_seidel");
  if (algorithm == "jacobi") {
    config_.algorithm = Algorithm::kJacobi;
  } else if (algorithm != "gauss_seidel") {
    f.fail(master, "unknown algorithm '" + algorithm + "' (valid: gauss_seidel, jacobi)");
  }
  config_.order = words(master.attribute("order").value());
  for (const std::string& name : config_.order)
    if (!components_.contains(name))
      f.fail(master, "order names '" + name + "', no element of the system");
  for (pugi::xml_node n : master.children()) {
    if (n.type() != pugi::node_element) continue;
    if (f.ns(n) != ssp::kTelecosim) f.fail(n, "not an element of " + std::string(ssp::kTelecosim));
    const std::string_view what = XmlFile::local(n);
    if (what == "Isolation") {
      // A component run in a host process (`isolation: process`).
      attributes(n, {"component", "callTimeout"}, {"component"});
      const std::string name = n.attribute("component").value();
      const auto c = std::find_if(config_.components.begin(), config_.components.end(),
                                  [&](const ComponentConfig& k) { return k.name == name; });
      if (c == config_.components.end())
        f.fail(n, "isolation of '" + name + "', no element of the system");
      c->isolation = fmu_import::Isolation::kProcess;
      if (n.attribute("callTimeout")) {
        c->call_timeout_s = number(n, "callTimeout");
        if (!(c->call_timeout_s > 0) || c->call_timeout_s > 1e6)
          f.fail(n, "callTimeout must be in (0, 1e6] s");
      }
    } else if (what == "Event") {
      attributes(n, {"time", "kind", "variable", "value", "duration"},
                 {"time", "kind", "variable", "value"});
      EventConfig e;
      e.origin = f.origin(n);
      e.time = from_seconds(number(n, "time"));
      e.variable = n.attribute("variable").value();
      e.value = number(n, "value");
      const std::string kind = n.attribute("kind").value();
      if (kind == "set") {
        e.kind = EventConfig::Kind::kSet;
      } else if (kind == "ramp" || kind == "impulse") {
        e.kind = kind == "ramp" ? EventConfig::Kind::kRamp : EventConfig::Kind::kImpulse;
        if (!n.attribute("duration")) f.fail(n, "a " + kind + " needs a duration");
        e.duration = from_seconds(number(n, "duration"));
        if (e.duration.count() <= 0) f.fail(n, "duration must be > 0");
      } else {
        f.fail(n, "kind=\"" + kind + "\" is not set, ramp or impulse");
      }
      config_.events.push_back(e);
    } else if (what == "Bus") {
      // FMI-LS-BUS direct communication between bus terminals (`buses:`).
      attributes(n, {"terminals"}, {"terminals"});
      BusConfig bus{words(n.attribute("terminals").value()), f.origin(n)};
      if (bus.terminals.size() < 2) f.fail(n, "a bus joins at least two bus terminals");
      for (const std::string& t : bus.terminals) {
        if (!components_.contains(t.substr(0, t.find('.'))) || t.find('.') == std::string::npos)
          f.fail(n, "bus terminal '" + t + "' is not element.terminal of the system");
      }
      config_.buses.push_back(std::move(bus));
    } else if (what == "Record") {
      attributes(n, {"file", "decimation", "variables"}, {});
      config_.record.origin = f.origin(n);
      if (const pugi::xml_attribute file = n.attribute("file"); file && *file.value()) {
        // Relative to the .ssp, as a YAML config's is to the YAML file.
        const fs::path p = file.value();
        config_.record.file =
            p.is_relative() ? (package_.source().parent_path() / p).lexically_normal() : p;
      }
      config_.record.decimation = n.attribute("decimation").as_int(1);
      if (config_.record.decimation < 1) f.fail(n, "decimation must be at least 1");
      config_.record.variables = words(n.attribute("variables").value());
    } else if (what == "Metric") {
      attributes(n, {"name", "reference", "measured", "command", "saturated", "settlingBand"},
                 {"name", "reference", "measured"});
      MetricsConfig m;
      m.origin = f.origin(n);
      m.name = n.attribute("name").value();
      m.reference = n.attribute("reference").value();
      m.measured = n.attribute("measured").value();
      m.command = n.attribute("command").value();
      m.saturated = n.attribute("saturated").value();
      if (n.attribute("settlingBand")) m.settling_band = number(n, "settlingBand");
      config_.metrics.push_back(m);
    } else if (what == "Comparison") {
      attributes(n, {"title", "controller"}, {});
      config_.comparison.title = n.attribute("title").value();
      config_.comparison.controller = n.attribute("controller").as_string("ctrl");
      for (pugi::xml_node paper : n.children()) {
        if (paper.type() != pugi::node_element) continue;
        if (!f.is(paper, ssp::kTelecosim, "Paper")) f.fail(paper, "expected <Paper>");
        attributes(paper, {"algorithm", "value"}, {"algorithm", "value"});
        config_.comparison.paper[paper.attribute("algorithm").value()] = number(paper, "value");
      }
    } else {
      f.fail(n, "unknown element (valid: Isolation, Event, Bus, Record, Metric, Comparison)");
    }
  }
}

}  // namespace

SspPackage::SspPackage(const fs::path& ssp) : source_(fs::absolute(ssp).lexically_normal()) {
  if (!fs::is_regular_file(source_)) throw ConfigError({source_, 0}, "no such SSP file");
  try {
    root_ = fmu_import::make_private_directory(fs::temp_directory_path(), "telecosim-ssp");
    fmu_import::unzip(source_, root_);
  } catch (const fmu_import::FmuError& e) {
    std::error_code ec;
    if (!root_.empty()) fs::remove_all(root_, ec);
    throw ConfigError({source_, 0}, e.what());
  }
}

SspPackage::~SspPackage() {
  std::error_code ec;
  fs::remove_all(root_, ec);
}

Config read_ssp(const SspPackage& package, std::optional<double> stop_time_s) {
  return Reader(package, stop_time_s).read();
}

Config load_system_description(const fs::path& file, std::unique_ptr<SspPackage>& package,
                               std::optional<double> stop_time_s) {
  if (file.extension() == ".ssp") {
    package = std::make_unique<SspPackage>(file);
    return read_ssp(*package, stop_time_s);
  }
  Config c = load_config(file);
  if (stop_time_s) {
    c.stop_time = from_seconds(*stop_time_s);
    if (c.stop_time <= c.start_time)
      throw std::invalid_argument("--stop-time must be after the start time");
  }
  return c;
}

}  // namespace telecosim::master
