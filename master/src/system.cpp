#include "telecosim/master/system.hpp"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <map>
#include <set>

#include "telecosim/fmu_import/error.hpp"
#include "telecosim/master/names.hpp"

namespace telecosim::master {
namespace {

using fmu_import::ScalarVariable;

std::variant<double, int, bool, std::string> typed(const ScalarVariable& v, const std::string& text,
                                                   const Origin& origin, const std::string& name) {
  auto bad = [&](const char* type) {
    throw ConfigError(origin, "'" + text + "' is not a valid " + type + " for " + name);
  };
  switch (v.type) {
    case VariableType::kReal: {
      char* end = nullptr;
      const double d = std::strtod(text.c_str(), &end);
      if (text.empty() || *end != '\0' || !std::isfinite(d)) bad("Real");
      return d;
    }
    case VariableType::kInteger: {
      char* end = nullptr;
      errno = 0;
      const long n = std::strtol(text.c_str(), &end, 10);
      if (text.empty() || *end != '\0' || errno == ERANGE || n < INT32_MIN || n > INT32_MAX) {
        bad("Integer");
      }
      return static_cast<int>(n);
    }
    case VariableType::kBoolean:
      if (text == "true" || text == "1") return true;
      if (text == "false" || text == "0") return false;
      bad("Boolean (true or false)");
      break;
    case VariableType::kString:
      return text;
  }
  return text;
}

}  // namespace

std::shared_ptr<const fmu_import::Fmu> FmuLibrary::load(const std::filesystem::path& file,
                                                        fmu_import::Isolation isolation) {
  const std::lock_guard lock(mutex_);
  auto& fmu = loaded_[{file, isolation}];
  if (!fmu) fmu = fmu_import::Fmu::load(file, {.isolation = isolation});
  return fmu;
}

System::System(const Config& config, FmuLibrary* library) : config_(config) {
  // One load (unpack, dlopen) per distinct FMU file, shared by its instances.
  FmuLibrary own;
  FmuLibrary& fmus = library != nullptr ? *library : own;
  std::set<std::string> on_a_bus;
  for (const BusConfig& b : config_.buses) {
    for (const std::string& t : b.terminals) on_a_bus.insert(t.substr(0, t.find('.')));
  }
  for (const ComponentConfig& c : config_.components) {
    Component component;
    component.name = c.name;
    try {
      component.fmu = fmus.load(c.fmu, c.isolation);
      if (on_a_bus.contains(c.name) && component.fmu->description().fmi_major_version != 3) {
        throw ConfigError(c.origin, "component '" + c.name + "' is on a bus, but " +
                                        c.fmu.string() +
                                        " is FMI 2.0: bus terminals (FMI-LS-BUS) are FMI 3.0");
      }
      component.instance = std::make_unique<fmu_import::Instance>(
          component.fmu, c.name,
          fmu_import::InstanceOptions{.call_timeout_s = c.call_timeout_s,
                                      .event_mode_used = on_a_bus.contains(c.name)});
    } catch (const fmu_import::FmuError& e) {
      throw ConfigError(c.origin, "component '" + c.name + "': " + e.what());
    }
    components_.push_back(std::move(component));
  }
  for (std::size_t i = 0; i < components_.size(); ++i) {
    for (const ParameterValue& p : config_.components[i].parameters) {
      const VariableRef ref = resolve(components_[i].name + "." + p.name, p.origin);
      const ScalarVariable& v = *components_[i].fmu->description().find(p.name);
      if (v.causality != fmi2::Causality::kParameter && v.causality != fmi2::Causality::kInput) {
        throw ConfigError(p.origin, ref.name + " is a " +
                                        std::string(fmi2::to_string(v.causality)) +
                                        ", not a parameter or input");
      }
      // A file a parameter names must be there now, not fail deep inside
      // the FMU's initialisation (or not at all).
      if (v.type == VariableType::kString && p.name.ends_with("_file") && !p.text.empty()) {
        std::error_code ec;
        if (!std::filesystem::is_regular_file(p.text, ec) || ::access(p.text.c_str(), R_OK) != 0) {
          throw ConfigError(p.origin, ref.name + ": no readable file " + p.text);
        }
      }
      components_[i].assignments.push_back({ref, typed(v, p.text, p.origin, ref.name), p.origin});
    }
  }
  resolve_connections();
  resolve_buses();
  compute_order();

  std::set<std::pair<std::size_t, fmi2ValueReference>> connected;
  for (const Connection& c : connections_) connected.insert({c.to.component, c.to.vr});
  for (const EventConfig& e : config_.events) {
    const VariableRef ref = resolve(e.variable, e.origin);
    const ScalarVariable& v = *components_[ref.component].fmu->description().find(
        e.variable.substr(e.variable.find('.') + 1));
    if (ref.type != VariableType::kReal || v.causality != fmi2::Causality::kInput) {
      throw ConfigError(e.origin, "events act on Real inputs; " + ref.name + " is not one");
    }
    if (connected.contains({ref.component, ref.vr})) {
      throw ConfigError(e.origin, ref.name + " is connected; an event cannot also drive it");
    }
    event_targets_.push_back(ref);
  }

  std::set<std::string> seen;
  auto record = [&](const VariableRef& ref) {
    if (seen.insert(ref.name).second) recorded_.push_back(ref);
  };
  if (config_.record.variables.empty()) {
    for (const Component& c : components_) {
      for (const VariableRef& ref : expand(c.name + ".*", config_.record.origin, true, nullptr)) {
        record(ref);
      }
    }
  }
  for (const std::string& pattern : config_.record.variables) {
    for (const VariableRef& ref : expand(pattern, config_.record.origin, false, nullptr))
      record(ref);
  }
  // In-run metrics are computed from the results file: record their signals.
  for (const MetricsConfig& m : config_.metrics) {
    for (const std::string* name : {&m.reference, &m.measured, &m.command, &m.saturated}) {
      if (!name->empty()) record(resolve(*name, m.origin));
    }
  }
}

VariableRef System::resolve(const std::string& full, const Origin& origin) const {
  const std::size_t dot = full.find('.');
  const std::string component = full.substr(0, dot);
  const auto it = std::find_if(components_.begin(), components_.end(),
                               [&](const Component& c) { return c.name == component; });
  if (dot == std::string::npos || it == components_.end()) {
    std::vector<std::string> names;
    for (const Component& c : components_) names.push_back(c.name);
    throw ConfigError(origin, "unknown component '" + component + "' in '" + full + "'" +
                                  did_you_mean(component, names));
  }
  const std::string variable = full.substr(dot + 1);
  const auto& md = it->fmu->description();
  const ScalarVariable* v = md.find(variable);
  if (const std::string why = md.why_unexchanged(variable); v == nullptr && !why.empty()) {
    throw ConfigError(origin, "component '" + component + "' (" + md.model_name + "): " + why);
  }
  if (v == nullptr) {
    std::vector<std::string> names;
    for (const ScalarVariable& s : md.variables) names.push_back(s.name);
    throw ConfigError(origin, "component '" + component + "' (" + md.model_name +
                                  ") has no variable '" + variable + "'" +
                                  did_you_mean(variable, names));
  }
  return {static_cast<std::size_t>(it - components_.begin()), v->value_reference, v->type, full,
          v->unit};
}

std::vector<VariableRef> System::expand(const std::string& pattern, const Origin& origin,
                                        bool outputs_only,
                                        std::vector<std::string>* captures) const {
  if (pattern.find('*') == std::string::npos) return {resolve(pattern, origin)};
  std::vector<VariableRef> out;
  for (std::size_t c = 0; c < components_.size(); ++c) {
    for (const ScalarVariable& v : components_[c].fmu->description().variables) {
      if (outputs_only && v.causality != fmi2::Causality::kOutput) continue;
      const std::string full = components_[c].name + "." + v.name;
      std::string captured;
      if (glob_match(pattern, full, &captured)) {
        out.push_back({c, v.value_reference, v.type, full, v.unit});
        if (captures != nullptr) captures->push_back(captured);
      }
    }
  }
  if (out.empty()) throw ConfigError(origin, "'" + pattern + "' matches no variable");
  return out;
}

void System::resolve_connections() {
  std::set<std::pair<std::size_t, fmi2ValueReference>> targets;
  for (const ConnectionConfig& cc : config_.connections) {
    std::vector<std::string> captures;
    const std::vector<VariableRef> sources = expand(cc.from, cc.origin, true, &captures);
    for (std::size_t k = 0; k < sources.size(); ++k) {
      std::string destination = cc.to;
      if (const std::size_t star = destination.find('*'); star != std::string::npos) {
        if (cc.from.find('*') == std::string::npos) {
          throw ConfigError(cc.origin, "'" + cc.to + "' has a '*' but '" + cc.from + "' has none");
        }
        destination.replace(star, 1, captures[k]);
      } else if (sources.size() > 1) {
        throw ConfigError(cc.origin, "'" + cc.from + "' matches " + std::to_string(sources.size()) +
                                         " outputs but '" + cc.to + "' names one input");
      }
      VariableRef to;
      try {
        to = resolve(destination, cc.origin);
      } catch (const ConfigError& e) {
        throw ConfigError(cc.origin, "'" + cc.from + " -> " + cc.to + "': " + sources[k].name +
                                         " has no counterpart " + destination +
                                         " (the two sides match different sets)");
      }
      const auto& md = components_[to.component].fmu->description();
      const ScalarVariable& tv = *md.find(destination.substr(destination.find('.') + 1));
      if (tv.causality != fmi2::Causality::kInput) {
        throw ConfigError(cc.origin, destination + " is a " +
                                         std::string(fmi2::to_string(tv.causality)) +
                                         ", not an input: it cannot be connected to");
      }
      if (tv.type != sources[k].type) {
        throw ConfigError(cc.origin, "cannot connect " + sources[k].name + " (" +
                                         std::string(fmi2::to_string(sources[k].type)) + ") to " +
                                         destination + " (" +
                                         std::string(fmi2::to_string(tv.type)) + ")");
      }
      if (!targets.insert({to.component, to.vr}).second) {
        throw ConfigError(cc.origin, destination + " is connected twice");
      }
      connections_.push_back({sources[k], to, cc.origin});
    }
  }
}

void System::resolve_buses() {
  for (const BusConfig& b : config_.buses) {
    Bus bus{{}, b.origin};
    for (const std::string& full : b.terminals) {
      const std::size_t dot = full.find('.');
      const auto it = std::find_if(components_.begin(), components_.end(), [&](const Component& c) {
        return c.name == full.substr(0, dot);
      });
      const fmu_import::Fmu& fmu = *it->fmu;
      const std::string name = full.substr(dot + 1);
      const fmu_import::Terminal* terminal = nullptr;
      std::vector<std::string> names;
      for (const fmu_import::Terminal& t : fmu.terminals()) {
        if (t.kind != "org.fmi-ls-bus.network-terminal") continue;
        names.push_back(t.name);
        if (t.name == name) terminal = &t;
      }
      if (terminal == nullptr) {
        throw ConfigError(
            b.origin,
            "component '" + it->name + "' (" + fmu.description().model_name +
                ") has no FMI-LS-BUS bus terminal '" + name + "'" +
                (names.empty() ? std::string(" (it has none)") : did_you_mean(name, names)));
      }
      BusTerminalRef ref{static_cast<std::size_t>(it - components_.begin()), full};
      for (auto [member, vr] : {std::pair{"Rx_Data", &ref.rx_data},
                                {"Rx_Clock", &ref.rx_clock},
                                {"Tx_Data", &ref.tx_data},
                                {"Tx_Clock", &ref.tx_clock}}) {
        const fmu_import::TerminalMember* m = nullptr;
        for (const fmu_import::TerminalMember& candidate : terminal->members) {
          if (candidate.member_name == member) m = &candidate;
        }
        const fmu_import::UnexchangedVariable* v = nullptr;
        for (const fmu_import::UnexchangedVariable& u : fmu.description().unexchanged) {
          if (m != nullptr && u.name == m->variable_name) v = &u;
        }
        const char* type = std::string_view(member).ends_with("Clock") ? "Clock" : "Binary";
        if (v == nullptr || v->fmi3_type != type) {
          throw ConfigError(b.origin, "bus terminal '" + full + "' has no " + type + " member " +
                                          member + " (FMI-LS-BUS network terminal)");
        }
        *vr = v->value_reference;
      }
      bus.terminals.push_back(std::move(ref));
    }
    buses_.push_back(std::move(bus));
  }
}

void System::compute_order() {
  const std::size_t n = components_.size();
  if (!config_.order.empty()) {
    std::set<std::size_t> given;
    for (const std::string& name : config_.order) {
      for (std::size_t i = 0; i < n; ++i) {
        if (components_[i].name == name && given.insert(i).second) order_.push_back(i);
      }
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (!given.contains(i)) order_.push_back(i);  // unlisted: after, in config order
    }
    return;
  }
  // Topological order of "feeds into"; a cycle is broken at its first member
  // in config order, whose inputs from the cycle are then one step delayed.
  std::vector<std::set<std::size_t>> feeds(n);
  std::vector<int> indegree(n, 0);
  for (const Connection& c : connections_) {
    if (c.from.component != c.to.component &&
        feeds[c.from.component].insert(c.to.component).second) {
      ++indegree[c.to.component];
    }
  }
  std::vector<bool> placed(n, false);
  while (order_.size() < n) {
    std::size_t next = n;
    for (std::size_t i = 0; i < n && next == n; ++i) {
      if (!placed[i] && indegree[i] == 0) next = i;
    }
    if (next == n) {
      std::string members;
      std::size_t first = n;
      for (std::size_t i = 0; i < n; ++i) {
        if (placed[i]) continue;
        if (first == n) first = i;
        members += (members.empty() ? "" : ", ") + components_[i].name;
      }
      warnings_.push_back("feedback loop among " + members + ": '" + components_[first].name +
                          "' steps first, so its inputs from the loop lag one step (Jacobi); set "
                          "simulation.order to choose");
      next = first;
    }
    placed[next] = true;
    order_.push_back(next);
    for (std::size_t j : feeds[next]) --indegree[j];
  }
}

}  // namespace telecosim::master
