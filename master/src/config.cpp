#include "telecosim/master/config.hpp"

#include <algorithm>
#include <set>

#include "telecosim/master/yaml_reader.hpp"

namespace telecosim::master {
namespace {

namespace fs = std::filesystem;

/// "a.b -> c.d"
ConnectionConfig parse_connection(const Reader& r, const YAML::Node& node) {
  const std::string line = r.text(node, "connection");
  const std::size_t arrow = line.find("->");
  if (arrow == std::string::npos)
    r.fail(node, "a connection is 'component.output -> component.input'");
  auto trim = [](std::string s) {
    s.erase(0, s.find_first_not_of(" \t"));
    s.erase(s.find_last_not_of(" \t") + 1);
    return s;
  };
  ConnectionConfig c{trim(line.substr(0, arrow)), trim(line.substr(arrow + 2)), r.at(node)};
  for (const std::string* side : {&c.from, &c.to}) {
    if (side->find('.') == std::string::npos || side->front() == '.') {
      r.fail(node, "'" + *side + "' is not 'component.variable'");
    }
  }
  return c;
}

Config read_config(const fs::path& file);

}  // namespace

Config load_config(const fs::path& path) {
  const fs::path file = fs::absolute(path).lexically_normal();
  std::error_code ec;  // a name too long for the file system is no such file either
  if (!fs::is_regular_file(file, ec)) throw ConfigError({file, 0}, "no such config file");
  // yaml-cpp's own conversions (a key that is a list, a scalar read as a
  // map) carry a position, not a file: name both.
  try {
    return read_config(file);
  } catch (const YAML::Exception& e) {
    throw ConfigError({file, static_cast<std::size_t>(e.mark.line + 1)}, "YAML: " + e.msg);
  }
}

namespace {

Config read_config(const fs::path& file) {
  const YAML::Node root = load_yaml(file);
  const Reader r(file);
  Config c;
  c.file = file;
  if (root.IsNull()) throw ConfigError({file, 1}, "empty document: the config must be a mapping");
  if (!root.IsMap()) r.fail(root, "the config must be a mapping");
  r.keys(root, "the config",
         {"simulation", "components", "connections", "buses", "events", "record", "metrics",
          "comparison", "tuning"});  // `tuning` is read by telecosim tune (commissioning/)

  const YAML::Node sim = root["simulation"];
  if (!sim) r.fail(root, "missing 'simulation'");
  r.keys(sim, "simulation", {"start_time_s", "stop_time_s", "step_size_s", "algorithm", "order"});
  c.simulation_origin = r.at(sim);
  if (sim["start_time_s"]) c.start_time = r.seconds(sim["start_time_s"], "start_time_s");
  if (!sim["stop_time_s"]) r.fail(sim, "missing 'stop_time_s'");
  if (!sim["step_size_s"]) r.fail(sim, "missing 'step_size_s'");
  c.stop_time = r.seconds(sim["stop_time_s"], "stop_time_s");
  c.step_size = r.seconds(sim["step_size_s"], "step_size_s");
  if (c.step_size.count() <= 0) r.fail(sim["step_size_s"], "step_size_s must be > 0");
  if (c.stop_time <= c.start_time)
    r.fail(sim["stop_time_s"], "stop_time_s must be after start_time_s");
  if (const YAML::Node a = sim["algorithm"]) {
    c.algorithm = r.choice<Algorithm>(
        a, "algorithm",
        {{"gauss_seidel", Algorithm::kGaussSeidel}, {"jacobi", Algorithm::kJacobi}});
  }
  if (const YAML::Node o = sim["order"]) {
    if (!o.IsSequence()) r.fail(o, "'order' must be a list of component names");
    for (const YAML::Node& n : o) c.order.push_back(r.text(n, "order"));
  }

  const YAML::Node components = root["components"];
  if (!components || !components.IsMap() || components.size() == 0) {
    r.fail(components ? components : root, "'components' must map names to components");
  }
  std::set<std::string> names;
  for (const auto& entry : components) {
    ComponentConfig comp;
    comp.name = entry.first.as<std::string>();
    comp.origin = r.at(entry.first);
    if (comp.name.empty() || comp.name.find('.') != std::string::npos) {
      r.fail(entry.first, "component name '" + comp.name + "' must be non-empty without '.'");
    }
    names.insert(comp.name);
    r.keys(entry.second, "component '" + comp.name + "'",
           {"fmu", "parameters", "isolation", "call_timeout_s"});
    if (!entry.second["fmu"]) r.fail(entry.second, "component '" + comp.name + "' has no 'fmu'");
    comp.fmu = r.path(entry.second["fmu"], "fmu");
    if (std::error_code ec; !fs::exists(comp.fmu, ec)) {
      r.fail(entry.second["fmu"], "FMU file " + comp.fmu.string() + " does not exist");
    }
    if (const YAML::Node iso = entry.second["isolation"]) {
      const std::string mode = r.text(iso, "isolation");
      if (mode == "process") {
        comp.isolation = fmu_import::Isolation::kProcess;
      } else if (mode != "in_process") {
        r.fail(iso, "'isolation' must be 'in_process' or 'process', got '" + mode + "'");
      }
    }
    if (const YAML::Node timeout = entry.second["call_timeout_s"]) {
      comp.call_timeout_s = r.number(timeout, "call_timeout_s");
      if (!(comp.call_timeout_s > 0) || comp.call_timeout_s > 1e6) {
        r.fail(timeout, "'call_timeout_s' must be in (0, 1e6] s");
      }
      if (comp.isolation != fmu_import::Isolation::kProcess) {
        r.fail(timeout, "'call_timeout_s' applies only with 'isolation: process'");
      }
    }
    if (const YAML::Node p = entry.second["parameters"]) {
      if (!p.IsMap()) r.fail(p, "'parameters' must be a mapping");
      for (const auto& param : p) {
        const std::string name = param.first.as<std::string>();
        std::string value = r.text(param.second, name);
        // Parameters named *_file are paths: relative ones are relative to
        // the config file, like every other path in it.
        if (name.size() > 5 && name.ends_with("_file") && !value.empty() &&
            fs::path(value).is_relative()) {
          value = (file.parent_path() / value).lexically_normal().string();
        }
        comp.parameters.push_back({name, value, r.at(param.first)});
      }
    }
    c.components.push_back(std::move(comp));
  }

  if (const YAML::Node conns = root["connections"]) {
    if (!conns.IsSequence()) r.fail(conns, "'connections' must be a list");
    for (const YAML::Node& n : conns) c.connections.push_back(parse_connection(r, n));
  }

  if (const YAML::Node buses = root["buses"]) {
    if (!buses.IsSequence()) r.fail(buses, "'buses' must be a list of buses");
    for (const YAML::Node& n : buses) {
      if (!n.IsSequence() || n.size() < 2) {
        r.fail(n, "a bus is a list of at least two bus terminals, [component.terminal, ...]");
      }
      BusConfig bus{{}, r.at(n)};
      for (const YAML::Node& t : n) {
        std::string name = r.text(t, "bus terminal");
        const std::size_t dot = name.find('.');
        if (dot == std::string::npos || dot == 0 || dot + 1 == name.size()) {
          r.fail(t, "bus terminal '" + name + "' is not component.terminal");
        }
        if (!names.contains(name.substr(0, dot))) {
          r.fail(t, "bus terminal '" + name + "': unknown component '" + name.substr(0, dot) + "'");
        }
        for (const BusConfig& other : c.buses) {
          if (std::find(other.terminals.begin(), other.terminals.end(), name) !=
              other.terminals.end()) {
            r.fail(t, "bus terminal '" + name + "' is already on the bus at " + other.origin.str());
          }
        }
        if (std::find(bus.terminals.begin(), bus.terminals.end(), name) != bus.terminals.end()) {
          r.fail(t, "bus terminal '" + name + "' is twice on this bus");
        }
        bus.terminals.push_back(std::move(name));
      }
      c.buses.push_back(std::move(bus));
    }
  }

  if (const YAML::Node events = root["events"]) {
    if (!events.IsSequence()) r.fail(events, "'events' must be a list");
    for (const YAML::Node& n : events) {
      r.keys(n, "an event",
             {"time_s", "set", "ramp", "impulse", "value", "to", "duration_s", "amplitude",
              "width_s"});
      EventConfig e;
      e.origin = r.at(n);
      if (!n["time_s"]) r.fail(n, "an event needs 'time_s'");
      e.time = r.seconds(n["time_s"], "time_s");
      const int kinds = (n["set"] ? 1 : 0) + (n["ramp"] ? 1 : 0) + (n["impulse"] ? 1 : 0);
      if (kinds != 1) r.fail(n, "an event has exactly one of 'set', 'ramp', 'impulse'");
      auto need = [&](const char* key) {
        if (!n[key]) r.fail(n, std::string("this event needs '") + key + "'");
        return n[key];
      };
      if (n["set"]) {
        e.kind = EventConfig::Kind::kSet;
        e.variable = r.text(n["set"], "set");
        e.value = r.number(need("value"), "value");
      } else if (n["ramp"]) {
        e.kind = EventConfig::Kind::kRamp;
        e.variable = r.text(n["ramp"], "ramp");
        e.value = r.number(need("to"), "to");
        e.duration = r.seconds(need("duration_s"), "duration_s");
        if (e.duration.count() <= 0) r.fail(n["duration_s"], "duration_s must be > 0");
      } else {
        e.kind = EventConfig::Kind::kImpulse;
        e.variable = r.text(n["impulse"], "impulse");
        e.value = r.number(need("amplitude"), "amplitude");
        e.duration = r.seconds(need("width_s"), "width_s");
        if (e.duration.count() <= 0) r.fail(n["width_s"], "width_s must be > 0");
      }
      c.events.push_back(std::move(e));
    }
  }

  if (const YAML::Node rec = root["record"]) {
    r.keys(rec, "record", {"file", "variables", "decimation"});
    c.record.origin = r.at(rec);
    if (rec["file"]) c.record.file = r.path(rec["file"], "file");
    if (const YAML::Node v = rec["variables"]) {
      if (!v.IsSequence()) r.fail(v, "'variables' must be a list of patterns");
      for (const YAML::Node& p : v) c.record.variables.push_back(r.text(p, "variables"));
    }
    if (const YAML::Node d = rec["decimation"]) {
      const double k = r.number(d, "decimation");
      if (k < 1 || k != std::floor(k) || k > 1e9)
        r.fail(d, "decimation must be a whole number from 1 to 1e9");
      c.record.decimation = static_cast<int>(k);
    }
  }

  if (const YAML::Node metrics = root["metrics"]) {
    if (!metrics.IsSequence()) r.fail(metrics, "'metrics' must be a list");
    for (const YAML::Node& n : metrics) {
      r.keys(n, "a metrics entry",
             {"name", "reference", "measured", "command", "saturated", "settling_band"});
      MetricsConfig m;
      m.origin = r.at(n);
      if (!n["reference"] || !n["measured"]) r.fail(n, "metrics need 'reference' and 'measured'");
      m.reference = r.text(n["reference"], "reference");
      m.measured = r.text(n["measured"], "measured");
      m.name = n["name"] ? r.text(n["name"], "name") : m.measured;
      if (n["command"]) m.command = r.text(n["command"], "command");
      if (n["saturated"]) m.saturated = r.text(n["saturated"], "saturated");
      if (n["settling_band"]) {
        m.settling_band = r.number(n["settling_band"], "settling_band");
        if (!(m.settling_band > 0 && m.settling_band < 1)) {
          r.fail(n["settling_band"], "settling_band must be in (0, 1)");
        }
      }
      c.metrics.push_back(std::move(m));
    }
  }
  if (const YAML::Node cmp = root["comparison"]) {
    r.keys(cmp, "comparison", {"title", "controller", "paper"});
    if (cmp["title"]) c.comparison.title = r.text(cmp["title"], "title");
    if (cmp["controller"]) c.comparison.controller = r.text(cmp["controller"], "controller");
    if (const YAML::Node paper = cmp["paper"]) {
      if (!paper.IsMap()) r.fail(paper, "'paper' maps algorithm names to values");
      for (const auto& e : paper) {
        c.comparison.paper[e.first.as<std::string>()] = r.number(e.second, "paper");
      }
    }
  }
  if (c.comparison.title.empty()) c.comparison.title = file.stem().string();
  for (const std::string& name : c.order) {
    if (!names.contains(name)) {
      throw ConfigError(c.simulation_origin, "order names unknown component '" + name + "'");
    }
  }
  return c;
}

}  // namespace

void apply_override(Config& config, const std::string& assignment) {
  const std::size_t eq = assignment.find('=');
  const std::size_t dot = assignment.find('.');
  if (eq == std::string::npos || dot == std::string::npos || dot > eq) {
    throw std::invalid_argument("--set expects component.variable=value, got '" + assignment + "'");
  }
  const std::string component = assignment.substr(0, dot);
  for (ComponentConfig& c : config.components) {
    if (c.name != component) continue;
    const std::string variable = assignment.substr(dot + 1, eq - dot - 1);
    const std::string value = assignment.substr(eq + 1);
    for (ParameterValue& p : c.parameters) {
      if (p.name == variable) {
        p.text = value;
        p.origin = {"--set " + assignment, 0};
        return;
      }
    }
    c.parameters.push_back({variable, value, {"--set " + assignment, 0}});
    return;
  }
  throw std::invalid_argument("--set " + assignment + ": no component '" + component + "'");
}

}  // namespace telecosim::master
