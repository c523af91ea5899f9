#include "telecosim/commissioning/machine_log.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "telecosim/master/csv_table.hpp"
#include "telecosim/master/yaml_reader.hpp"

namespace telecosim::commissioning {
namespace {

using controller::AxisKind;
using controller::kAxes;
using controller::kAxisCount;

/// The contract's unit of a log variable.
std::string contract_unit(const std::string& name) {
  if (name == "time") return "s";
  if (name == "payload_mass_kg") return "kg";
  const std::size_t dot = name.find('.');
  const std::string what = name.substr(0, dot);
  const auto axis = controller::axis_index(name.substr(dot + 1));
  const bool revolute = axis && kAxes[*axis].kind == AxisKind::kRevolute;
  if (what == "cmd") return "1";
  if (what == "q") return revolute ? "rad" : "m";
  return revolute ? "N.m" : "N";  // tau_ext
}

class LogReader {
 public:
  LogReader(std::filesystem::path file, const ColumnMap& map)
      : file_(std::move(file)), map_(map), table_(master::read_csv(file_)) {}

  [[noreturn]] void fail(const std::string& why) const {
    throw std::runtime_error(file_.string() + ": " + why);
  }
  [[noreturn]] void fail_at(std::size_t row, const std::string& why) const {
    throw std::runtime_error(file_.string() + ":" + std::to_string(table_.lines[row]) + ": " + why);
  }
  [[nodiscard]] std::size_t rows() const { return table_.rows(); }
  [[nodiscard]] const std::vector<std::size_t>& lines() const { return table_.lines; }

  /// The contract variable's values in contract units, or nullopt if the
  /// log does not have it.
  std::optional<std::vector<double>> variable(const std::string& name) const {
    std::optional<std::size_t> column;
    const ColumnMapping* mapping = nullptr;
    if (auto m = map_.columns.find(name); m != map_.columns.end()) {
      mapping = &m->second;
      for (std::size_t c = 0; c < table_.names.size(); ++c) {
        if (table_.names[c] == mapping->column) column = c;
      }
      if (!column) {
        fail("no column '" + mapping->column + "' (mapped to " + name + " by " +
             map_.file.string() + ")");
      }
    } else {
      for (std::size_t c = 0; c < table_.names.size(); ++c) {
        const std::string& n = table_.names[c];
        const bool match =
            n == name ||
            (n.size() > name.size() && n.compare(n.size() - name.size(), name.size(), name) == 0 &&
             n[n.size() - name.size() - 1] == '.');
        if (!match) continue;
        if (column) {
          fail("columns '" + table_.names[*column] + "' and '" + n + "' both match " + name +
               "; choose one with a column map (--columns)");
        }
        column = c;
      }
      if (!column) return std::nullopt;
    }
    const std::string& header = table_.names[*column];
    const std::string& unit = table_.units[*column];
    const std::string expected = contract_unit(name);
    if (mapping != nullptr && !mapping->unit.empty() && !unit.empty() && unit != mapping->unit) {
      fail("column '" + header + "' is in " + unit + " but " + map_.file.string() + " says " +
           mapping->unit);
    }
    if (mapping == nullptr && !unit.empty() && unit != expected &&
        !(expected == "1" && unit == "-")) {
      fail("column '" + header + "' is in " + unit + ", the twin's " + name + " is in " + expected +
           ": convert it with a column map (--columns, scale and offset)");
    }
    std::vector<double> values = table_.columns[*column];
    const double scale = mapping ? mapping->scale : 1.0;
    const double offset = mapping ? mapping->offset : 0.0;
    for (std::size_t k = 0; k < values.size(); ++k) {
      if (!std::isfinite(values[k])) {
        fail_at(k, "column '" + header + "': " + std::to_string(values[k]) + " is not finite");
      }
      values[k] = scale * values[k] + offset;
    }
    return values;
  }

 private:
  std::filesystem::path file_;
  const ColumnMap& map_;
  master::CsvTable table_;
};

}  // namespace

ColumnMap load_column_map(const std::filesystem::path& file) {
  const master::Reader r(file);
  const YAML::Node root = master::load_yaml(file);
  if (!root.IsMap()) r.fail(root, "a column map maps log variables to columns");
  ColumnMap map;
  map.file = file;
  std::vector<std::string> valid{"time", "payload_mass_kg"};
  for (const auto& a : kAxes) {
    for (const char* what : {"cmd.", "q.", "tau_ext."}) valid.push_back(what + std::string(a.name));
  }
  for (const auto& entry : root) {
    const std::string name = entry.first.as<std::string>();
    if (std::find(valid.begin(), valid.end(), name) == valid.end()) {
      r.fail(entry.first, "'" + name + "' is not a log variable (time, cmd.<axis>, q.<axis>, " +
                              "tau_ext.<axis>, payload_mass_kg)");
    }
    ColumnMapping m;
    const YAML::Node& n = entry.second;
    if (n.IsScalar()) {
      m.column = n.as<std::string>();
    } else {
      r.keys(n, name, {"column", "scale", "offset", "unit"});
      if (!n["column"]) r.fail(n, "'" + name + "' needs 'column'");
      m.column = r.text(n["column"], "column");
      if (n["scale"]) m.scale = r.number(n["scale"], "scale");
      if (n["offset"]) m.offset = r.number(n["offset"], "offset");
      if (n["unit"]) m.unit = r.text(n["unit"], "unit");
      if (m.scale == 0) r.fail(n["scale"], "'scale' must not be 0");
    }
    map.columns[name] = m;
  }
  return map;
}

MachineLog read_machine_log(const std::filesystem::path& file, const ColumnMap& map,
                            std::optional<double> minimum_duration_s) {
  const LogReader reader(file, map);
  MachineLog log;
  log.file = file;
  auto time = reader.variable("time");
  if (!time) reader.fail("no time column");
  if (reader.rows() < 2)
    reader.fail("needs at least two rows, has " + std::to_string(reader.rows()));
  log.time_s = std::move(*time);
  log.lines = reader.lines();
  log.step_s = log.time_s[1] - log.time_s[0];
  for (std::size_t k = 1; k < log.rows(); ++k) {
    const double dt = log.time_s[k] - log.time_s[k - 1];
    if (!(dt > 0)) {
      reader.fail_at(k, "time " + std::to_string(log.time_s[k]) +
                            " s does not increase (previous " + std::to_string(log.time_s[k - 1]) +
                            " s)");
    }
    if (std::abs(dt - log.step_s) > 1e-6 * log.step_s + 1e-12 * std::abs(log.time_s[k])) {
      reader.fail_at(k, "time step " + std::to_string(dt) + " s differs from the first, " +
                            std::to_string(log.step_s) +
                            " s: the replay needs a uniformly sampled log (resample it)");
    }
  }
  if (minimum_duration_s && log.duration_s() < *minimum_duration_s - 0.5 * log.step_s) {
    reader.fail_at(log.rows() - 1, "the log ends at " + std::to_string(log.time_s.back()) +
                                       " s, shorter than its excitation (" +
                                       std::to_string(*minimum_duration_s) + " s)");
  }
  bool any = false;
  for (std::size_t a = 0; a < kAxisCount; ++a) {
    const std::string axis(kAxes[a].name);
    if (auto v = reader.variable("cmd." + axis)) log.cmd[a] = std::move(*v);
    if (auto v = reader.variable("q." + axis)) log.q[a] = std::move(*v);
    if (auto v = reader.variable("tau_ext." + axis)) log.tau_ext[a] = std::move(*v);
    if (!log.q[a].empty() && log.cmd[a].empty()) {
      reader.fail("q." + axis + " is logged but cmd." + axis +
                  " is not: the replay needs the commands sent");
    }
    any = any || !log.q[a].empty();
  }
  if (!any) reader.fail("no q.<axis> column: nothing to compare the replay with");
  if (auto v = reader.variable("payload_mass_kg")) log.payload_mass_kg = std::move(*v);
  return log;
}

}  // namespace telecosim::commissioning
