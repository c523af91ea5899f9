#include "telecosim/plant/twin_parameters.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>

namespace telecosim::plant {
namespace {

const std::vector<std::string> kAxisNames{"slew",   "luff",  "extension", "fork",
                                          "basket", "crane", "winch"};

class Reader {
 public:
  explicit Reader(std::filesystem::path file) : file_(std::move(file)) {}
  [[noreturn]] void fail(const YAML::Node& n, const std::string& why) const {
    throw std::runtime_error(file_.string() + ":" + std::to_string(n.Mark().line + 1) + ": " + why);
  }
  double number(const YAML::Node& n, const std::string& key) const {
    double v = 0;
    try {
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      fail(n, "'" + key + "' must be a number");
    }
    if (!std::isfinite(v)) fail(n, "'" + key + "' must be finite");
    return v;
  }
  /// The entry `key` of map `m`, a positive number.
  double positive(const YAML::Node& m, const std::string& key) const {
    if (!m[key]) fail(m, "'" + key + "' is missing");
    const double v = number(m[key], key);
    if (!(v > 0)) fail(m[key], "'" + key + "' must be > 0");
    return v;
  }
  /// Fail on a key of map `m` that is not in `valid`, listing them.
  void only(const YAML::Node& m, const std::vector<std::string>& valid) const {
    for (const auto& entry : m) {
      const std::string key = entry.first.as<std::string>();
      if (std::find(valid.begin(), valid.end(), key) != valid.end()) continue;
      std::string list;
      for (const std::string& v : valid) list += (list.empty() ? "" : ", ") + v;
      fail(entry.first, "unknown key '" + key + "' (valid: " + list + ")");
    }
  }
  bool flag(const YAML::Node& n, const std::string& key) const {
    try {
      return n.as<bool>();
    } catch (const YAML::Exception&) {
      fail(n, "'" + key + "' must be true or false");
    }
  }

 private:
  std::filesystem::path file_;
};

PumpParameters read_pump(const Reader& r, const YAML::Node& root) {
  const YAML::Node h = root["hydraulics"];
  if (!h || !h.IsMap()) r.fail(root, "'hydraulics' must describe the pump (a map)");
  r.only(h, {"pump_max_flow_m3_s", "margin_pressure_Pa", "relief_pressure_Pa", "power_limit_W",
             "overrunning_pressure_Pa", "port_relief_pressure_Pa"});
  PumpParameters p;
  p.max_flow_m3_s = r.positive(h, "pump_max_flow_m3_s");
  p.margin_pressure_Pa = r.positive(h, "margin_pressure_Pa");
  p.relief_pressure_Pa = r.positive(h, "relief_pressure_Pa");
  p.power_limit_W = r.positive(h, "power_limit_W");
  p.overrunning_pressure_Pa = r.positive(h, "overrunning_pressure_Pa");
  p.port_relief_pressure_Pa = r.positive(h, "port_relief_pressure_Pa");
  if (p.port_relief_pressure_Pa < p.relief_pressure_Pa) {
    r.fail(h["port_relief_pressure_Pa"], "port_relief_pressure_Pa must be >= relief_pressure_Pa");
  }
  if (p.margin_pressure_Pa >= p.relief_pressure_Pa) {
    r.fail(h["margin_pressure_Pa"], "margin_pressure_Pa must be below relief_pressure_Pa");
  }
  return p;
}

PayloadParameters read_payload(const Reader& r, const YAML::Node& n) {
  if (!n.IsMap()) r.fail(n, "'payload' must be a map");
  r.only(n, {"link", "hook_to_panel_centre_m", "panel_size_m", "sway_damping_ratio"});
  PayloadParameters p;
  if (!n["link"]) r.fail(n, "'payload' needs 'link', the hook's URDF link");
  p.link = n["link"].as<std::string>();
  if (n["hook_to_panel_centre_m"]) {
    p.hook_to_panel_centre_m = r.number(n["hook_to_panel_centre_m"], "hook_to_panel_centre_m");
  }
  if (const YAML::Node size = n["panel_size_m"]) {
    if (!size.IsSequence() || size.size() != 3) r.fail(size, "'panel_size_m' must be [x, y, z]");
    for (std::size_t i = 0; i < 3; ++i) {
      p.panel_size_m[i] = r.number(size[i], "panel_size_m");
      if (!(p.panel_size_m[i] > 0)) r.fail(size[i], "'panel_size_m' entries must be > 0");
    }
  }
  if (n["sway_damping_ratio"]) {
    p.sway_damping_ratio = r.number(n["sway_damping_ratio"], "sway_damping_ratio");
    if (p.sway_damping_ratio < 0 || p.sway_damping_ratio >= 1)
      r.fail(n["sway_damping_ratio"], "'sway_damping_ratio' must be in [0, 1)");
  }
  return p;
}

/// The actuator keys of one axis (the rest of its keys are read by the caller).
ActuatorParameters read_actuator(const Reader& r, const YAML::Node& a, const std::string& axis,
                                 bool revolute) {
  ActuatorParameters p;
  const YAML::Node kind = a["actuator"];
  const std::string k = kind ? kind.as<std::string>() : "";
  if (k == "cylinder") {
    p.kind = ActuatorParameters::Kind::kCylinder;
  } else if (k == "motor") {
    p.kind = ActuatorParameters::Kind::kMotor;
  } else {
    r.fail(kind ? kind : a, "axis '" + axis + "': 'actuator' must be cylinder or motor");
  }
  p.valve_flow_m3_s = r.positive(a, "valve_flow_m3_s");
  if (p.kind == ActuatorParameters::Kind::kMotor) {
    p.motor_displacement = r.positive(
        a, revolute ? "hydraulic_motor_displacement_m3_rad" : "hydraulic_motor_displacement_m3_m");
    return p;
  }
  constexpr double kPi = 3.14159265358979323846;
  double count = 1;
  if (a["cylinder_count"]) count = r.positive(a, "cylinder_count");
  const double bore = r.positive(a, "cylinder_bore_diameter_m");
  const double rod = r.positive(a, "cylinder_rod_diameter_m");
  if (rod >= bore) {
    r.fail(a["cylinder_rod_diameter_m"],
           "axis '" + axis + "': the rod must be thinner than the bore");
  }
  p.bore_area_m2 = count * kPi / 4 * bore * bore;
  p.annulus_area_m2 = count * kPi / 4 * (bore * bore - rod * rod);
  if (revolute) {
    p.pin_triangle = true;
    p.base_pin_distance_m = r.positive(a, "cylinder_base_pin_distance_m");
    p.rod_pin_distance_m = r.positive(a, "cylinder_rod_pin_distance_m");
    if (!a["cylinder_angle_at_zero_rad"]) r.fail(a, "'cylinder_angle_at_zero_rad' is missing");
    p.angle_at_zero_rad = r.number(a["cylinder_angle_at_zero_rad"], "cylinder_angle_at_zero_rad");
  } else if (a["cylinder_motion_ratio"]) {
    p.motion_ratio = r.positive(a, "cylinder_motion_ratio");
  }
  return p;
}

/// Keys read_actuator consumes.
const std::vector<std::string> kActuatorKeys{"actuator",
                                             "valve_flow_m3_s",
                                             "hydraulic_motor_displacement_m3_rad",
                                             "hydraulic_motor_displacement_m3_m",
                                             "cylinder_count",
                                             "cylinder_bore_diameter_m",
                                             "cylinder_rod_diameter_m",
                                             "cylinder_base_pin_distance_m",
                                             "cylinder_rod_pin_distance_m",
                                             "cylinder_angle_at_zero_rad",
                                             "cylinder_motion_ratio"};

// Unit suffix of each axis quantity with a unit: revolute, prismatic.
struct QuantityUnit {
  const char* quantity;
  const char* revolute;
  const char* prismatic;
};
constexpr QuantityUnit kQuantityUnits[]{
    {"valve_flow", "m3_s", "m3_s"},           {"hydraulic_motor_displacement", "m3_rad", "m3_m"},
    {"max_effort_rate", "Nm_s", "N_s"},       {"hydraulic_stiffness", "Nm_rad", "N_m"},
    {"hydraulic_damping", "Nms_rad", "Ns_m"}, {"motor_inertia", "kgm2", "kg"},
    {"motor_damping", "Nms_rad", "Ns_m"},     {"stiffness", "Nm_rad", "N_m"},
    {"link_damping", "Nms_rad", "Ns_m"},      {"backlash_half_gap", "rad", "m"},
    {"static_friction", "Nm", "N"},           {"coulomb_friction", "Nm", "N"},
    {"viscous_friction", "Nms_rad", "Ns_m"},  {"stribeck_speed", "rad_s", "m_s"},
    {"encoder_resolution", "rad", "m"},       {"encoder_multi_turn_range", "rad", "m"},
};
// Axis quantities without a unit suffix.
constexpr const char* kPlainQuantities[]{"restitution", "stribeck_exponent",
                                         "extension_friction_gain_per_m",
                                         "load_friction_gain_per_kg"};

std::string unit_suffix(const std::string& quantity, bool revolute) {
  for (const QuantityUnit& q : kQuantityUnits) {
    if (quantity == q.quantity) return revolute ? q.revolute : q.prismatic;
  }
  throw std::invalid_argument("no unit for '" + quantity + "'");
}

}  // namespace

TwinParameters load_twin_parameters(
    const std::filesystem::path& file,
    const std::function<bool(const std::string&)>& joint_is_revolute) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(file.string());
  } catch (const YAML::BadFile&) {
    throw std::runtime_error(file.string() + ": cannot open the twin parameter file");
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(file.string() + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  const Reader r(file);
  TwinParameters t;
  r.only(root, {"physics_step_s", "integration", "mass_matrix_refresh_s",
                "section_coupling_stiffness_N_m", "section_coupling_damping_Ns_m", "hydraulics",
                "payload", "axes"});
  if (root["mass_matrix_refresh_s"]) {
    t.mass_matrix_refresh_s = r.positive(root, "mass_matrix_refresh_s");
  }
  if (const YAML::Node n = root["integration"]) {
    const std::string how = n.IsScalar() ? n.as<std::string>() : "";
    if (how == "fast") {
      t.integration = Integration::kFast;
    } else if (how == "reference") {
      t.integration = Integration::kReference;
    } else {
      r.fail(n, "'integration' must be fast or reference");
    }
  }
  if (root["physics_step_s"]) t.physics_step_s = r.number(root["physics_step_s"], "physics_step_s");
  if (!(t.physics_step_s > 0)) r.fail(root["physics_step_s"], "physics_step_s must be > 0");
  if (root["section_coupling_stiffness_N_m"]) {
    t.section_coupling_stiffness =
        r.number(root["section_coupling_stiffness_N_m"], "section_coupling_stiffness_N_m");
  }
  if (root["section_coupling_damping_Ns_m"]) {
    t.section_coupling_damping =
        r.number(root["section_coupling_damping_Ns_m"], "section_coupling_damping_Ns_m");
  }
  t.pump = read_pump(r, root);
  if (const YAML::Node payload = root["payload"]) t.payload = read_payload(r, payload);
  const YAML::Node axes = root["axes"];
  if (!axes || !axes.IsMap()) r.fail(root, "'axes' must map axis names to their parameters");
  for (const auto& entry : axes) {
    const std::string name = entry.first.as<std::string>();
    if (std::find(kAxisNames.begin(), kAxisNames.end(), name) == kAxisNames.end()) {
      r.fail(entry.first, "unknown axis '" + name +
                              "' (valid: slew, luff, extension, fork, basket, crane, winch)");
    }
  }
  for (const std::string& name : kAxisNames) {
    const YAML::Node a = axes[name];
    if (!a) r.fail(axes, "axis '" + name + "' is missing");
    AxisParameters p;
    p.name = name;
    const YAML::Node joints = a["joints"];
    if (!joints || !joints.IsSequence() || joints.size() == 0) {
      r.fail(a, "axis '" + name + "' needs 'joints', a list of URDF joint names");
    }
    for (const YAML::Node& j : joints) {
      const std::string joint = j.as<std::string>();
      try {
        p.revolute = joint_is_revolute(joint);
      } catch (const std::exception& e) {
        r.fail(j, "axis '" + name + "': " + e.what());
      }
      p.joints.push_back(joint);
    }
    // Unit suffixes by quantity, for this axis kind.
    const bool rev = p.revolute;
    auto suffix = [rev](const char* quantity) { return unit_suffix(quantity, rev); };
    const std::map<std::string, std::pair<double*, std::string>> reals{
        {"max_effort_rate", {&p.max_effort_rate, suffix("max_effort_rate")}},
        {"hydraulic_stiffness", {&p.hydraulic_stiffness, suffix("hydraulic_stiffness")}},
        {"hydraulic_damping", {&p.hydraulic_damping, suffix("hydraulic_damping")}},
        {"motor_inertia", {&p.motor_inertia, suffix("motor_inertia")}},
        {"motor_damping", {&p.motor_damping, suffix("motor_damping")}},
        {"stiffness", {&p.stiffness, suffix("stiffness")}},
        {"link_damping", {&p.link_damping, suffix("link_damping")}},
        {"backlash_half_gap", {&p.backlash_half_gap, suffix("backlash_half_gap")}},
        {"static_friction", {&p.friction_law.static_effort, suffix("static_friction")}},
        {"coulomb_friction", {&p.friction_law.coulomb_effort, suffix("coulomb_friction")}},
        {"viscous_friction", {&p.friction_law.viscous, suffix("viscous_friction")}},
        {"stribeck_speed", {&p.friction_law.stribeck_speed, suffix("stribeck_speed")}},
        {"encoder_resolution", {&p.encoder.resolution, suffix("encoder_resolution")}},
        {"encoder_multi_turn_range",
         {&p.encoder.multi_turn_range, suffix("encoder_multi_turn_range")}},
    };
    std::map<std::string, double*> plain{
        {"restitution", &p.restitution},
        {"stribeck_exponent", &p.friction_law.stribeck_exponent},
        {"extension_friction_gain_per_m", &p.extension_friction_gain_per_m},
        {"load_friction_gain_per_kg", &p.load_friction_gain_per_kg}};
    std::map<std::string, bool*> flags{{"compliance", &p.compliance},
                                       {"backlash", &p.backlash},
                                       {"friction", &p.friction},
                                       {"brake", &p.brake},
                                       {"encoder_single_turn", &p.encoder.single_turn}};
    for (const auto& e : a) {
      const std::string key = e.first.as<std::string>();
      if (key == "joints" ||
          std::find(kActuatorKeys.begin(), kActuatorKeys.end(), key) != kActuatorKeys.end())
        continue;
      if (auto f = flags.find(key); f != flags.end()) {
        *f->second = r.flag(e.second, key);
        continue;
      }
      if (auto q = plain.find(key); q != plain.end()) {
        *q->second = r.number(e.second, key);
        continue;
      }
      bool found = false;
      std::string longest_base;
      for (const auto& [base, target] : reals) {
        if (key == base + "_" + target.second) {
          *target.first = r.number(e.second, key);
          found = true;
        } else if (key.rfind(base + "_", 0) == 0 && base.size() > longest_base.size()) {
          longest_base = base;
        }
      }
      if (!found && !longest_base.empty()) {
        r.fail(e.first, "axis '" + name + "' is " + (rev ? "revolute" : "prismatic") + ": '" + key +
                            "' should be '" + longest_base + "_" + reals.at(longest_base).second +
                            "'");
      }
      if (!found) r.fail(e.first, "unknown key '" + key + "' for axis '" + name + "'");
    }
    p.actuator = read_actuator(r, a, name, rev);
    for (const auto& [base, target] : reals) {
      if (*target.first < 0) r.fail(a, "axis '" + name + "': " + base + " must be >= 0");
    }
    if (p.restitution < 0 || p.restitution > 1)
      r.fail(a, "axis '" + name + "': restitution must be in [0, 1]");
    if (p.friction_law.coulomb_effort > p.friction_law.static_effort) {
      r.fail(a, "axis '" + name + "': coulomb friction exceeds static friction");
    }
    if (p.compliance && (p.stiffness <= 0 || p.motor_inertia <= 0)) {
      r.fail(a, "axis '" + name + "': compliance needs stiffness and motor_inertia > 0");
    }
    if (!(p.friction_law.stribeck_speed > 0))
      r.fail(a, "axis '" + name + "': stribeck speed must be > 0");
    t.axes.push_back(p);
  }
  return t;
}

std::string twin_axis_key(const std::string& quantity, bool revolute) {
  for (const QuantityUnit& q : kQuantityUnits) {
    if (quantity == q.quantity) return quantity + "_" + (revolute ? q.revolute : q.prismatic);
  }
  for (const char* plain : kPlainQuantities) {
    if (quantity == plain) return quantity;
  }
  std::string list;
  for (const QuantityUnit& q : kQuantityUnits)
    list += std::string(list.empty() ? "" : ", ") + q.quantity;
  for (const char* plain : kPlainQuantities) list += std::string(", ") + plain;
  throw std::invalid_argument("unknown axis quantity '" + quantity + "' (valid: " + list + ")");
}

}  // namespace telecosim::plant
