#include "telecosim/view/page.hpp"

#include <bit>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "telecosim/contract/axis_contract.hpp"
#include "telecosim/plant/robot_description.hpp"
#include "telecosim/plant/twin_parameters.hpp"

// The bundle, linked in by bundle.S (.incbin of web/build.mjs's output).
extern "C" const char telecosim_view_bundle_begin[];
extern "C" const char telecosim_view_bundle_end[];

namespace telecosim::view {
namespace {

namespace contract = fmu::axis_contract;

std::string read_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(file.string() + ": cannot read");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// `name` is `suffix` or ends with ".suffix" (any component prefix).
bool ends_with_name(const std::string& name, const std::string& suffix) {
  if (name == suffix) return true;
  return name.size() > suffix.size() &&
         name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0 &&
         name[name.size() - suffix.size() - 1] == '.';
}

/// The first column named `suffix` (with any prefix), or "".
std::string find_column(const master::CsvTable& t, const std::string& suffix) {
  for (const std::string& n : t.names) {
    if (ends_with_name(n, suffix)) return n;
  }
  return "";
}

/// JSON string literal; "</" escaped so that the text cannot end the
/// <script> element it sits in.
void json_string(std::string& out, std::string_view s) {
  out += '"';
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\r':
        out += "\\r";
        break;
      case '\t':
        out += "\\t";
        break;
      case '/':
        out += (i > 0 && s[i - 1] == '<') ? "\\/" : "/";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += c;
        }
    }
  }
  out += '"';
}

void json_number(std::string& out, double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  out += buf;
}

/// Little-endian float64 values as base64 (the page decodes them exactly).
void base64_doubles(std::string& out, const std::vector<double>& values) {
  static constexpr char kDigits[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  static_assert(std::endian::native == std::endian::little);
  const auto* bytes = reinterpret_cast<const unsigned char*>(values.data());
  const std::size_t n = values.size() * sizeof(double);
  out.reserve(out.size() + (n + 2) / 3 * 4 + 2);
  out += '"';
  std::size_t i = 0;
  for (; i + 3 <= n; i += 3) {
    const std::uint32_t v = (bytes[i] << 16) | (bytes[i + 1] << 8) | bytes[i + 2];
    out += kDigits[(v >> 18) & 63];
    out += kDigits[(v >> 12) & 63];
    out += kDigits[(v >> 6) & 63];
    out += kDigits[v & 63];
  }
  if (i < n) {
    const std::uint32_t v = (bytes[i] << 16) | (i + 1 < n ? bytes[i + 1] << 8 : 0);
    out += kDigits[(v >> 18) & 63];
    out += kDigits[(v >> 12) & 63];
    out += i + 1 < n ? kDigits[(v >> 6) & 63] : '=';
    out += '=';
  }
  out += '"';
}

void json_pose(std::string& out, const std::map<std::string, std::vector<PoseTerm>>& pose) {
  out += '{';
  bool first = true;
  for (const auto& [joint, terms] : pose) {
    if (!first) out += ',';
    first = false;
    json_string(out, joint);
    out += ":[";
    for (std::size_t k = 0; k < terms.size(); ++k) {
      if (k) out += ',';
      out += '[';
      json_string(out, terms[k].column);
      out += ',';
      json_number(out, terms[k].factor);
      out += ']';
    }
    out += ']';
  }
  out += '}';
}

/// Each movable URDF joint from the axis columns `<prefix><axis>`; the
/// joints of one axis share its value equally.
std::map<std::string, std::vector<PoseTerm>> pose_from_axes(const master::CsvTable& t,
                                                            const std::string& prefix,
                                                            const plant::RobotDescription& robot,
                                                            const std::string& where) {
  std::map<std::string, std::vector<PoseTerm>> pose;
  for (std::size_t a = 0; a < contract::kAxes.size(); ++a) {
    const std::string column = find_column(t, prefix + contract::kAxes[a].name);
    if (column.empty()) continue;
    std::vector<std::string> joints;
    for (std::size_t j = 0; j < contract::kJoints.size(); ++j) {
      if (contract::kJointAxis[j] == a) joints.push_back(contract::kJoints[j]);
    }
    for (const std::string& j : joints) {
      if (!robot.find_joint(j)) {
        throw std::runtime_error(where + ": column '" + column + "' moves joint '" + j +
                                 "', which the URDF '" + robot.name + "' does not have");
      }
      pose[j].push_back({column, 1.0 / static_cast<double>(joints.size())});
    }
  }
  return pose;
}

}  // namespace

Machine machine_from_twin(const std::filesystem::path& urdf,
                          const std::filesystem::path& twin_parameters) {
  const plant::RobotDescription robot = plant::load_urdf(urdf);
  const plant::TwinParameters p =
      plant::load_twin_parameters(twin_parameters, [&](const std::string& joint) {
        const auto j = robot.find_joint(joint);
        if (!j) throw std::runtime_error("no joint '" + joint + "'");
        return robot.joints[*j].type != plant::JointType::kPrismatic;
      });
  return Machine{urdf, p.payload.hook_to_panel_centre_m, p.payload.panel_size_m};
}

RunLayout layout(const RunTable& run, const Machine& machine) {
  const master::CsvTable& t = run.table;
  const std::string where = run.file.string();
  const plant::RobotDescription robot = plant::load_urdf(machine.urdf);
  const std::string urdf = machine.urdf.string();
  RunLayout l;
  // URDF joint columns: `<component>.joint.<name>` (not the sway angles).
  std::set<std::string> movable;
  for (const auto& j : robot.joints) {
    if (robot.is_movable(j)) movable.insert(j.name);
  }
  for (const std::string& n : t.names) {
    const auto at = n.find("joint.");
    if (at == std::string::npos || (at > 0 && n[at - 1] != '.')) continue;
    const std::string joint = n.substr(at + 6);
    if (joint.rfind("payload_swing_", 0) == 0) continue;
    if (!movable.count(joint)) {
      throw std::runtime_error(where + ": column '" + n + "' is joint '" + joint + "', which " +
                               urdf + " does not have (its movable joints: " +
                               [&] {
                                 std::string list;
                                 for (const auto& m : movable)
                                   list += (list.empty() ? "" : ", ") + m;
                                 return list;
                               }() +
                               ")");
    }
    l.pose[joint].push_back({n, 1.0});
  }
  if (!l.pose.empty()) {
    for (const std::string& j : movable) {
      if (!l.pose.count(j)) {
        throw std::runtime_error(where + ": no column 'joint." + j + "' for joint '" + j + "' of " +
                                 urdf);
      }
    }
  } else {
    l.pose = pose_from_axes(t, "q.", robot, where);
    if (l.pose.empty()) {
      throw std::runtime_error(
          where +
          ": no joint columns ('<component>.joint.<URDF joint>') and no axis columns "
          "('<component>.q.<axis>', axis one of slew, luff, extension, fork, basket, crane, "
          "winch): record plant.joint.* or plant.q.* to view the run");
    }
  }
  l.ref_pose = pose_from_axes(t, "ref.", robot, where);
  for (std::size_t a = 0; a < contract::kAxes.size(); ++a) {
    const std::string name = contract::kAxes[a].name;
    AxisColumns c{name,
                  find_column(t, "q." + name),
                  find_column(t, "ref." + name),
                  find_column(t, "cmd." + name),
                  find_column(t, "saturated." + name),
                  ""};
    if (c.q.empty()) continue;
    for (std::size_t j = 0; j < contract::kJoints.size(); ++j) {
      if (contract::kJointAxis[j] != a) continue;
      if (const auto k = robot.find_joint(contract::kJoints[j])) {
        c.link = robot.links[robot.joints[*k].child_link].name;
      }
      break;
    }
    l.axes.push_back(c);
  }
  l.fault = find_column(t, "fault");
  l.payload = find_column(t, "payload_mass_kg");
  l.swing = {find_column(t, "joint.payload_swing_x"), find_column(t, "joint.payload_swing_y")};
  if (l.swing[0].empty() || l.swing[1].empty()) l.swing = {"", ""};
  return l;
}

std::string_view bundle() {
  return {telecosim_view_bundle_begin,
          static_cast<std::size_t>(telecosim_view_bundle_end - telecosim_view_bundle_begin)};
}

std::string page(const std::vector<RunTable>& runs, const Machine& machine,
                 const std::string& title, bool live) {
  if (runs.empty()) throw std::invalid_argument("view: no run");
  std::string data;
  data += "{\"title\":";
  json_string(data, title);
  data += ",\"live\":";
  data += live ? "true" : "false";
  data += ",\"urdf\":";
  json_string(data, read_file(machine.urdf));
  data += ",\"panel\":{\"hook_to_panel_centre_m\":";
  json_number(data, machine.hook_to_panel_centre_m);
  data += ",\"size_m\":[";
  for (std::size_t k = 0; k < 3; ++k) {
    if (k) data += ',';
    json_number(data, machine.panel_size_m[k]);
  }
  data += "]},\"runs\":[";
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const RunTable& run = runs[r];
    const RunLayout l = layout(run, machine);
    if (r) data += ',';
    data += "{\"name\":";
    json_string(data, run.name);
    data += ",\"names\":[";
    for (std::size_t k = 0; k < run.table.names.size(); ++k) {
      if (k) data += ',';
      json_string(data, run.table.names[k]);
    }
    data += "],\"units\":{";
    for (std::size_t k = 0; k < run.table.names.size(); ++k) {
      if (k) data += ',';
      json_string(data, run.table.names[k]);
      data += ':';
      json_string(data, k < run.table.units.size() ? run.table.units[k] : "");
    }
    data += "},\"pose\":";
    json_pose(data, l.pose);
    data += ",\"ref_pose\":";
    if (l.ref_pose.empty()) {
      data += "null";
    } else {
      json_pose(data, l.ref_pose);
    }
    data += ",\"axes\":[";
    for (std::size_t k = 0; k < l.axes.size(); ++k) {
      const AxisColumns& a = l.axes[k];
      if (k) data += ',';
      data += "{\"name\":";
      json_string(data, a.name);
      for (const auto& [key, value] :
           {std::pair{"q", &a.q}, std::pair{"ref", &a.ref}, std::pair{"cmd", &a.cmd},
            std::pair{"saturated", &a.saturated}, std::pair{"link", &a.link}}) {
        data += ",\"";
        data += key;
        data += "\":";
        if (value->empty()) {
          data += "null";
        } else {
          json_string(data, *value);
        }
      }
      data += '}';
    }
    data += "],\"fault\":";
    if (l.fault.empty())
      data += "null";
    else
      json_string(data, l.fault);
    data += ",\"payload\":";
    if (l.payload.empty())
      data += "null";
    else
      json_string(data, l.payload);
    data += ",\"swing\":";
    if (l.swing[0].empty()) {
      data += "null";
    } else {
      data += '[';
      json_string(data, l.swing[0]);
      data += ',';
      json_string(data, l.swing[1]);
      data += ']';
    }
    if (!(live && r == 0)) {
      data += ",\"columns\":{";
      for (std::size_t k = 0; k < run.table.names.size(); ++k) {
        if (k) data += ',';
        json_string(data, run.table.names[k]);
        data += ':';
        base64_doubles(data, run.table.columns[k]);
      }
      data += '}';
    }
    data += '}';
  }
  data += "]}";

  std::string html;
  html.reserve(data.size() + bundle().size() + 4096);
  html += R"(<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<meta name="generator" content="telecosim view">
<title>telecosim</title>
<style>
  html, body { margin: 0; font: 13px system-ui, sans-serif; color: #1d2329; background: #fff; }
  #header { padding: 6px 12px; font-weight: 600; border-bottom: 1px solid #dde2e6; }
  #status { margin-left: 16px; font-weight: 400; color: #46505a; }
  #status.fault { color: #c0261a; font-weight: 600; }
  #scene { height: 52vh; min-height: 320px; }
  #timeline { display: flex; gap: 8px; align-items: center; padding: 6px 12px;
              border-top: 1px solid #dde2e6; border-bottom: 1px solid #dde2e6; }
  #scrub { flex: 1; }
  #plots { padding: 4px 8px; }
  .plot-row { display: flex; gap: 8px; }
  .plot { flex: 1; min-width: 0; }
</style>
</head>
<body>
<div id="header"></div>
<div id="scene"></div>
<div id="timeline"></div>
<div id="plots"></div>
<script type="application/json" id="telecosim-data">)";
  html += data;
  html += "</script>\n<script>";
  // The bundle cannot contain "</script": a string or regex in it would end
  // the element early; "<\/" means the same inside JavaScript literals.
  const std::string_view js = bundle();
  for (std::size_t i = 0; i < js.size(); ++i) {
    if (js[i] == '<' && i + 1 < js.size() && js[i + 1] == '/' &&
        js.compare(i + 2, 6, "script") == 0) {
      html += "<\\/";
      ++i;
    } else {
      html += js[i];
    }
  }
  html += "</script>\n</body>\n</html>\n";
  return html;
}

}  // namespace telecosim::view
