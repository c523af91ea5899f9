#include "telecosim/commissioning/twin_parameter_file.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "telecosim/commissioning/exact_number.hpp"
#include "telecosim/controller/axes.hpp"
#include "telecosim/plant/twin_parameters.hpp"

namespace telecosim::commissioning {
namespace {

using controller::AxisKind;
using controller::kAxes;
using controller::kAxisCount;

std::string trim(const std::string& s) {
  const std::size_t b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

double bound(const std::string& text, const std::string& item) {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size()) {
    throw std::invalid_argument("--params '" + item + "': '" + text + "' is not a number");
  }
  return v;
}

}  // namespace

TwinParameterFile::TwinParameterFile(const std::filesystem::path& file) : file_(file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot open the twin parameter file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  text_ = buffer.str();
  std::string line;
  std::istringstream lines(text_);
  while (std::getline(lines, line)) lines_.push_back(line);
  try {
    (void)YAML::Load(text_);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(file.string() + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
}

bool TwinParameterFile::locate(FreeParameter& p) const {
  const YAML::Node root = YAML::Load(text_);
  const YAML::Node parent =
      p.axis ? root["axes"][std::string(kAxes[*p.axis].name)] : root["hydraulics"];
  if (!parent || !parent.IsMap() || !parent[p.key]) return false;
  const YAML::Node n = parent[p.key];
  p.line = static_cast<std::size_t>(n.Mark().line);
  p.column = static_cast<std::size_t>(n.Mark().column);
  try {
    p.prior = n.as<double>();
  } catch (const YAML::Exception&) {
    throw std::invalid_argument(file_.string() + ":" + std::to_string(p.line + 1) + ": '" + p.key +
                                "' is not a number");
  }
  return true;
}

std::vector<FreeParameter> TwinParameterFile::parse_spec(const std::string& spec) const {
  std::vector<FreeParameter> out;
  std::set<std::string> seen;
  std::stringstream items(spec);
  std::string item;
  while (std::getline(items, item, ',')) {
    item = trim(item);
    if (item.empty()) continue;
    std::string name = item;
    std::optional<std::pair<double, double>> bounds;
    if (const std::size_t eq = item.find('='); eq != std::string::npos) {
      name = trim(item.substr(0, eq));
      const std::string range = trim(item.substr(eq + 1));
      const std::size_t colon = range.find(':');
      if (colon == std::string::npos) {
        throw std::invalid_argument("--params '" + item + "': bounds are LOWER:UPPER");
      }
      bounds = {bound(trim(range.substr(0, colon)), item),
                bound(trim(range.substr(colon + 1)), item)};
    }
    const std::size_t dot = name.find('.');
    if (dot == std::string::npos) {
      throw std::invalid_argument("--params '" + item +
                                  "': name a parameter as AXIS.QUANTITY, *.QUANTITY or "
                                  "hydraulics.KEY");
    }
    const std::string scope = name.substr(0, dot);
    const std::string quantity = name.substr(dot + 1);
    std::vector<FreeParameter> candidates;
    if (scope == "hydraulics") {
      candidates.push_back({name, std::nullopt, quantity, 0, 0, 0});
    } else {
      std::vector<std::size_t> axes;
      if (scope == "*") {
        for (std::size_t a = 0; a < kAxisCount; ++a) axes.push_back(a);
      } else if (const auto a = controller::axis_index(scope)) {
        axes.push_back(*a);
      } else {
        throw std::invalid_argument(
            "--params '" + item + "': unknown axis '" + scope +
            "' (slew, luff, extension, fork, basket, crane, winch, * or hydraulics)");
      }
      for (std::size_t a : axes) {
        std::string key;
        try {
          key = plant::twin_axis_key(quantity, kAxes[a].kind == AxisKind::kRevolute);
        } catch (const std::invalid_argument& e) {
          throw std::invalid_argument("--params '" + item + "': " + e.what());
        }
        candidates.push_back({std::string(kAxes[a].name) + "." + quantity, a, key, 0, 0, 0});
      }
    }
    bool any = false;
    for (FreeParameter& p : candidates) {
      if (!locate(p)) {
        if (scope == "*") continue;  // a wildcard takes the axes that have it
        throw std::invalid_argument("--params '" + item + "': " + file_.string() + " has no '" +
                                    p.key + "' " +
                                    (p.axis ? "for axis " + std::string(kAxes[*p.axis].name)
                                            : std::string("under hydraulics")) +
                                    " (add it with its current value to identify it)");
      }
      if (!(p.prior > 0)) {
        throw std::invalid_argument("--params '" + item + "': " + p.name + " is " +
                                    exact_number(p.prior) + " in " + file_.string() +
                                    "; only a positive parameter can be identified (log scale)");
      }
      p.lower = bounds ? bounds->first : p.prior / 2;
      p.upper = bounds ? bounds->second : p.prior * 2;
      if (!(p.lower > 0 && p.lower <= p.prior && p.prior <= p.upper)) {
        throw std::invalid_argument("--params '" + item + "': bounds [" + exact_number(p.lower) +
                                    ", " + exact_number(p.upper) + "] must be positive and hold " +
                                    p.name + "'s prior " + exact_number(p.prior));
      }
      if (!seen.insert(p.name).second) {
        throw std::invalid_argument("--params: " + p.name + " is named twice");
      }
      out.push_back(p);
      any = true;
    }
    if (!any) {
      throw std::invalid_argument("--params '" + item + "': no axis of " + file_.string() +
                                  " has this parameter");
    }
  }
  if (out.empty()) throw std::invalid_argument("--params names no parameter");
  return out;
}

std::string TwinParameterFile::text_with(const std::vector<FreeParameter>& parameters,
                                         const std::vector<double>& values) const {
  if (values.size() != parameters.size()) {
    throw std::invalid_argument("text_with: " + std::to_string(values.size()) + " values for " +
                                std::to_string(parameters.size()) + " parameters");
  }
  std::vector<std::string> lines = lines_;
  // Right to left within a line, so that earlier columns stay valid.
  std::vector<std::size_t> order(parameters.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return std::pair(parameters[a].line, parameters[b].column) <
           std::pair(parameters[b].line, parameters[a].column);
  });
  for (std::size_t i : order) {
    const FreeParameter& p = parameters[i];
    if (p.line >= lines.size() || p.column >= lines[p.line].size()) {
      throw std::invalid_argument(file_.string() + ": no " + p.name + " at line " +
                                  std::to_string(p.line + 1));
    }
    std::string& line = lines[p.line];
    std::size_t end = p.column;
    while (end < line.size() && line[end] != ' ' && line[end] != '\t' && line[end] != ',' &&
           line[end] != '}' && line[end] != '#') {
      ++end;
    }
    line.replace(p.column, end - p.column, exact_number(values[i]));
  }
  std::string out;
  for (const std::string& l : lines) out += l + "\n";
  return out;
}

}  // namespace telecosim::commissioning
