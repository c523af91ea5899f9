#include "telecosim/contract/axis_contract.hpp"

#include <string>

namespace telecosim::fmu::axis_contract {

std::vector<Variable> variables(const char* fault_description) {
  std::vector<Variable> v;
  for (std::size_t a = 0; a < kAxes.size(); ++a) {
    const std::string n = kAxes[a].name;
    const std::string unit = kAxes[a].revolute ? "rad" : "m";
    Variable cmd = real_input("cmd." + n, at(kCmd, a), 0.0, "1",
                              "drive command, -1..1 = full valve either way (int8-quantised)");
    cmd.min = -1;
    cmd.max = 1;
    v.push_back(cmd);
    v.push_back(real_input("tau_ext." + n, at(kTauExt, a), 0.0, kAxes[a].revolute ? "N.m" : "N",
                           "external disturbance effort on the axis (twin only)"));
    v.push_back(real_output("q." + n, at(kQ, a), unit, "measured position (encoder)"));
    v.push_back(real_output("qd." + n, at(kQd, a), unit + "/s", "velocity estimate"));
    v.push_back(real_parameter("initial." + n, at(kInitial, a), kInitialPose[a], unit,
                               "initial position (static equilibrium; twin only)"));
    v.push_back(Variable{.name = "saturated." + n,
                         .value_reference = at(kSaturated, a),
                         .type = VariableType::kBoolean,
                         .causality = Causality::kOutput,
                         .variability = Variability::kDiscrete,
                         .description = "actuator effort at its limit (eq. 4a)"});
    v.push_back(Variable{.name = "stalled." + n,
                         .value_reference = at(kStalled, a),
                         .type = VariableType::kBoolean,
                         .causality = Causality::kOutput,
                         .variability = Variability::kDiscrete,
                         .description = "commanded but not moving for 0.5 s"});
  }
  for (std::size_t j = 0; j < kJoints.size(); ++j) {
    v.push_back(real_output(std::string("joint.") + kJoints[j], at(kJoint, j),
                            kAxes[kJointAxis[j]].revolute ? "rad" : "m",
                            "URDF joint position (for visualisation)"));
  }
  Variable payload = real_input("payload_mass_kg", kPayload, 0.0, "kg",
                                "mass hanging on the hook (engages/releases the panel)");
  payload.min = 0;
  payload.max = 10000;
  v.push_back(payload);
  v.push_back(boolean_output("fault", kFault, fault_description));
  v.push_back(boolean_output("ready", kReady, "initialised and not faulted"));
  return v;
}

}  // namespace telecosim::fmu::axis_contract
