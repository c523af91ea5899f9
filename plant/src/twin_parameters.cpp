#include "telecosim/plant/twin_parameters.hpp"

#include <yaml-cpp/yaml.h>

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
  for (const auto& entry : root) {
    const std::string key = entry.first.as<std::string>();
    if (key != "physics_step_s" && key != "payload_link" && key != "axes" &&
        key != "section_coupling_stiffness_N_m" && key != "section_coupling_damping_Ns_m") {
      r.fail(entry.first, "unknown key '" + key +
                              "' (valid: axes, payload_link, physics_step_s, "
                              "section_coupling_stiffness_N_m, section_coupling_damping_Ns_m)");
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
  if (root["payload_link"]) t.payload_link = root["payload_link"].as<std::string>();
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
    const std::map<std::string, std::pair<double*, std::string>> reals{
        {"max_speed", {&p.max_speed, rev ? "rad_s" : "m_s"}},
        {"max_effort", {&p.max_effort, rev ? "Nm" : "N"}},
        {"max_effort_rate", {&p.max_effort_rate, rev ? "Nm_s" : "N_s"}},
        {"hydraulic_stiffness", {&p.hydraulic_stiffness, rev ? "Nm_rad" : "N_m"}},
        {"motor_inertia", {&p.motor_inertia, rev ? "kgm2" : "kg"}},
        {"motor_damping", {&p.motor_damping, rev ? "Nms_rad" : "Ns_m"}},
        {"stiffness", {&p.stiffness, rev ? "Nm_rad" : "N_m"}},
        {"link_damping", {&p.link_damping, rev ? "Nms_rad" : "Ns_m"}},
        {"backlash_half_gap", {&p.backlash_half_gap, rev ? "rad" : "m"}},
        {"static_friction", {&p.friction_law.static_effort, rev ? "Nm" : "N"}},
        {"coulomb_friction", {&p.friction_law.coulomb_effort, rev ? "Nm" : "N"}},
        {"viscous_friction", {&p.friction_law.viscous, rev ? "Nms_rad" : "Ns_m"}},
        {"stribeck_speed", {&p.friction_law.stribeck_speed, rev ? "rad_s" : "m_s"}},
        {"encoder_resolution", {&p.encoder.resolution, rev ? "rad" : "m"}},
        {"encoder_multi_turn_range", {&p.encoder.multi_turn_range, rev ? "rad" : "m"}},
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
      if (key == "joints") continue;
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
    if (p.max_speed <= 0 || p.max_effort <= 0)
      r.fail(a, "axis '" + name + "' needs max_speed and max_effort > 0");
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

}  // namespace telecosim::plant
