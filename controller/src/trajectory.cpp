#include "telecosim/controller/trajectory.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "telecosim/controller/axes.hpp"

namespace telecosim::controller {
namespace {

[[noreturn]] void fail(const std::filesystem::path& file, std::size_t line,
                       const std::string& why) {
  throw std::runtime_error(file.string() + ":" + std::to_string(line) + ": " + why);
}

std::size_t line_of(const YAML::Node& node) {
  return static_cast<std::size_t>(node.Mark().line) + 1;
}

double finite_number(const std::filesystem::path& file, const YAML::Node& node,
                     const std::string& what) {
  double value = 0;
  try {
    value = node.as<double>();
  } catch (const YAML::Exception&) {
    fail(file, line_of(node), what + " is not a number");
  }
  if (!std::isfinite(value)) fail(file, line_of(node), what + " is not finite");
  return value;
}

void check_axes(const std::filesystem::path& file, std::size_t line,
                const std::vector<std::string>& axes) {
  std::set<std::string> seen;
  if (axes.empty()) fail(file, line, "no axes");
  for (const std::string& a : axes) {
    if (!axis_index(a)) {
      fail(file, line,
           "unknown axis '" + a + "' (valid: slew, luff, extension, fork, basket, crane, winch)");
    }
    if (!seen.insert(a).second) fail(file, line, "axis '" + a + "' appears twice");
  }
}

Trajectory load_yaml(const std::filesystem::path& file) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(file.string());
  } catch (const YAML::Exception& e) {
    fail(file, static_cast<std::size_t>(e.mark.line) + 1, e.msg);
  }
  Trajectory t;
  const YAML::Node axes = root["axes"];
  if (!axes || !axes.IsSequence()) fail(file, line_of(root), "'axes' must be a list of axis names");
  for (const YAML::Node& a : axes) t.axes.push_back(a.as<std::string>());
  check_axes(file, line_of(axes), t.axes);
  const YAML::Node points = root["points"];
  if (!points || !points.IsSequence()) fail(file, line_of(root), "'points' must be a list");
  for (const YAML::Node& p : points) {
    for (const auto& key : p) {
      const std::string k = key.first.as<std::string>();
      if (k != "time_from_start_s" && k != "positions" && k != "velocities") {
        fail(file, line_of(key.first),
             "unknown key '" + k + "' (valid: time_from_start_s, positions, velocities)");
      }
    }
    Waypoint w;
    if (!p["time_from_start_s"]) fail(file, line_of(p), "point without time_from_start_s");
    w.time_from_start_s = finite_number(file, p["time_from_start_s"], "time_from_start_s");
    auto vector = [&](const char* key) {
      const YAML::Node list = p[key];
      if (!list.IsSequence() || list.size() != t.axes.size()) {
        fail(file, line_of(list ? list : p),
             std::string(key) + " must list " + std::to_string(t.axes.size()) + " values");
      }
      std::vector<double> values;
      for (const YAML::Node& v : list) values.push_back(finite_number(file, v, key));
      return values;
    };
    if (!p["positions"]) fail(file, line_of(p), "point without positions");
    w.positions = vector("positions");
    if (p["velocities"]) w.velocities = vector("velocities");
    if (!t.points.empty() && !(w.time_from_start_s > t.points.back().time_from_start_s)) {
      fail(file, line_of(p), "time_from_start_s must increase strictly");
    }
    t.points.push_back(std::move(w));
  }
  if (t.points.empty()) fail(file, line_of(points), "no points");
  return t;
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  std::string cell;
  while (std::getline(in, cell, ',')) {
    cell.erase(0, cell.find_first_not_of(" \t\r"));
    cell.erase(cell.find_last_not_of(" \t\r") + 1);
    cells.push_back(cell);
  }
  return cells;
}

Trajectory load_csv(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot open");
  std::string line;
  std::size_t number = 0;
  Trajectory t;
  while (std::getline(in, line)) {
    ++number;
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[0] == '#') continue;
    const std::vector<std::string> cells = split(line);
    if (t.axes.empty()) {
      if (cells.empty() || cells[0] != "time_from_start_s") {
        fail(file, number, "the header must start with time_from_start_s");
      }
      t.axes.assign(cells.begin() + 1, cells.end());
      check_axes(file, number, t.axes);
      continue;
    }
    if (cells.size() != t.axes.size() + 1) {
      fail(file, number,
           "expected " + std::to_string(t.axes.size() + 1) + " columns, found " +
               std::to_string(cells.size()));
    }
    std::vector<double> values;
    for (const std::string& c : cells) {
      char* end = nullptr;
      const double v = std::strtod(c.c_str(), &end);
      if (c.empty() || *end != '\0' || !std::isfinite(v)) {
        fail(file, number, "'" + c + "' is not a finite number");
      }
      values.push_back(v);
    }
    Waypoint w{values[0], std::vector<double>(values.begin() + 1, values.end()), std::nullopt};
    if (!t.points.empty() && !(w.time_from_start_s > t.points.back().time_from_start_s)) {
      fail(file, number, "time_from_start_s must increase strictly");
    }
    t.points.push_back(std::move(w));
  }
  if (t.axes.empty()) fail(file, number, "no header");
  if (t.points.empty()) fail(file, number, "no points");
  return t;
}

}  // namespace

std::string_view to_string(Interpolation interpolation) {
  return interpolation == Interpolation::kLinear ? "linear" : "cubic";
}

Interpolation parse_interpolation(std::string_view name) {
  if (name == "linear") return Interpolation::kLinear;
  if (name == "cubic") return Interpolation::kCubic;
  throw std::invalid_argument("unknown interpolation '" + std::string(name) +
                              "' (valid: linear, cubic)");
}

Trajectory load_trajectory(const std::filesystem::path& file) {
  const std::string ext = file.extension().string();
  if (!std::filesystem::exists(file)) throw std::runtime_error(file.string() + ": no such file");
  if (ext == ".yaml" || ext == ".yml") return load_yaml(file);
  if (ext == ".csv") return load_csv(file);
  throw std::runtime_error(file.string() + ": unknown trajectory format '" + ext +
                           "' (valid: .yaml, .yml, .csv)");
}

void validate(const Trajectory& t) {
  if (t.points.empty()) throw std::invalid_argument("trajectory has no points");
  for (std::size_t i = 0; i < t.points.size(); ++i) {
    const Waypoint& w = t.points[i];
    if (w.positions.size() != t.axes.size() ||
        (w.velocities && w.velocities->size() != t.axes.size())) {
      throw std::invalid_argument("trajectory point " + std::to_string(i) + " has " +
                                  std::to_string(w.positions.size()) + " values for " +
                                  std::to_string(t.axes.size()) + " axes");
    }
    if (i > 0 && !(w.time_from_start_s > t.points[i - 1].time_from_start_s)) {
      throw std::invalid_argument("trajectory times must increase strictly (point " +
                                  std::to_string(i) + ")");
    }
  }
}

Sample sample(const Trajectory& t, std::size_t axis, double time, Interpolation interpolation) {
  const auto& p = t.points;
  if (time <= p.front().time_from_start_s) return {p.front().positions[axis], 0.0};
  if (time >= p.back().time_from_start_s) return {p.back().positions[axis], 0.0};
  const auto next = std::upper_bound(p.begin(), p.end(), time, [](double v, const Waypoint& w) {
    return v < w.time_from_start_s;
  });
  const Waypoint& b = *next;
  const Waypoint& a = *(next - 1);
  const double duration = b.time_from_start_s - a.time_from_start_s;
  const double s = (time - a.time_from_start_s) / duration;
  const double q0 = a.positions[axis];
  const double q1 = b.positions[axis];
  if (interpolation == Interpolation::kLinear) return {q0 + s * (q1 - q0), (q1 - q0) / duration};
  const double v0 = a.velocities ? (*a.velocities)[axis] * duration : 0.0;
  const double v1 = b.velocities ? (*b.velocities)[axis] * duration : 0.0;
  // Cubic Hermite basis on s in [0, 1]; velocities scaled to s.
  const double s2 = s * s;
  const double s3 = s2 * s;
  const double position = (2 * s3 - 3 * s2 + 1) * q0 + (s3 - 2 * s2 + s) * v0 +
                          (-2 * s3 + 3 * s2) * q1 + (s3 - s2) * v1;
  const double ds = (6 * s2 - 6 * s) * q0 + (3 * s2 - 4 * s + 1) * v0 + (-6 * s2 + 6 * s) * q1 +
                    (3 * s2 - 2 * s) * v1;
  return {position, ds / duration};
}

}  // namespace telecosim::controller
