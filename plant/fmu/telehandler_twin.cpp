/// @file
/// telehandler_twin.fmu: the Simbody twin behind the axis contract of
/// DESIGN.md section 4 (the same variables as the CAN hardware component).
///
/// Timing: fmi2DoStep(t, H) applies the inputs set before the step over
/// [t, t + H] in H / physics_step_s physics steps (H must be a whole multiple
/// of the physics step: otherwise fmi2Error names both); outputs are the
/// state at t + H. qd.<axis> is the backward difference of the encoder
/// reading over the communication step (the shortest angle on the
/// single-turn basket encoder).

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "telecosim/contract/axis_contract.hpp"
#include "telecosim/fmu/slave.hpp"
#include "telecosim/plant/twin.hpp"

namespace telecosim::fmu {
namespace {

namespace pl = telecosim::plant;

using namespace axis_contract;

constexpr fmi2ValueReference kEnableFriction = kFirstOwnBoolean,
                             kEnableBacklash = kFirstOwnBoolean + 1,
                             kEnableCompliance = kFirstOwnBoolean + 2;
constexpr fmi2ValueReference kUrdfFile = kFirstOwnString, kParameterFile = kFirstOwnString + 1;
// Twin-only outputs: the hydraulic circuit and the payload.
constexpr fmi2ValueReference kPumpPressure = kFirstOwnReal, kPumpFlow = kFirstOwnReal + 1,
                             kFlowSharing = kFirstOwnReal + 2, kLoadPressure = kFirstOwnReal + 10,
                             kPayloadPosition = kFirstOwnReal + 20, kSwayAlong = kFirstOwnReal + 23,
                             kSwayAcross = kFirstOwnReal + 24, kSwingJoint = kFirstOwnReal + 25;
// Scale factors on the parameter file's values, for domain randomisation and
// what-if runs without editing the file.
constexpr fmi2ValueReference kScaleFriction = kFirstOwnReal + 40,
                             kScaleBacklash = kFirstOwnReal + 41,
                             kScaleStiffness = kFirstOwnReal + 42,
                             kScaleValveFlow = kFirstOwnReal + 43;

class TelehandlerTwin final : public Slave {
 public:
  explicit TelehandlerTwin(const SlaveContext& context) : Slave(context) {}

 protected:
  void DoExitInitializationMode() override {
    build();
    for (std::size_t a = 0; a < kAxes.size(); ++a)
      previous_measured_[a] = twin_->measured_position(a);
    write_outputs(0.0);
  }

  StepResult DoStep(double, double step_s) override {
    const double h = twin_->parameters().physics_step_s;
    const double ratio = step_s / h;
    const long steps = std::lround(ratio);
    if (steps < 1 || std::abs(ratio - static_cast<double>(steps)) > 1e-9 * ratio) {
      throw std::invalid_argument("communication step " + std::to_string(step_s) +
                                  " s is not a whole multiple of the twin's physics step " +
                                  std::to_string(h) + " s");
    }
    for (std::size_t a = 0; a < kAxes.size(); ++a) {
      twin_->set_command(a, real(at(kCmd, a)));
      twin_->set_external_effort(a, real(at(kTauExt, a)));
    }
    twin_->set_payload(real(kPayload));
    twin_->advance(steps);
    write_outputs(step_s);
    return StepResult::ok();
  }

  void DoReset() override { twin_.reset(); }

  void DoSaveState(StateWriter& w) const override {
    w.write(twin_ != nullptr);
    if (!twin_) return;
    const pl::TwinState& s = twin_->state();
    w.write_vector(s.q);
    w.write_vector(s.u);
    w.write(s.swing_q);
    w.write(s.swing_u);
    w.write(s.motor_position);
    w.write(s.motor_velocity);
    w.write(s.effort);
    w.write(s.stall_time_s);
    w.write(s.stuck);
    w.write(s.in_gap);
    w.write(s.saturated);
    w.write(s.holding_side);
    w.write(s.time_s);
    w.write(s.fault);
    w.write(previous_measured_);
  }

  void DoLoadState(StateReader& r) override {
    if (!r.read<bool>()) {
      twin_.reset();
      return;
    }
    if (!twin_) build();  // from the restored parameters
    pl::TwinState s;
    s.q = r.read_vector<double>();
    s.u = r.read_vector<double>();
    s.swing_q = r.read<decltype(s.swing_q)>();
    s.swing_u = r.read<decltype(s.swing_u)>();
    s.motor_position = r.read<decltype(s.motor_position)>();
    s.motor_velocity = r.read<decltype(s.motor_velocity)>();
    s.effort = r.read<decltype(s.effort)>();
    s.stall_time_s = r.read<decltype(s.stall_time_s)>();
    s.stuck = r.read<decltype(s.stuck)>();
    s.in_gap = r.read<decltype(s.in_gap)>();
    s.saturated = r.read<decltype(s.saturated)>();
    s.holding_side = r.read<decltype(s.holding_side)>();
    s.time_s = r.read<double>();
    s.fault = r.read<bool>();
    previous_measured_ = r.read<decltype(previous_measured_)>();
    twin_->set_state(s);
    twin_->set_payload(real(kPayload));
  }

 private:
  void build() {
    pl::RobotDescription robot = pl::load_urdf(file_or_resource(kUrdfFile, "telehandler.urdf"));
    const pl::RobotDescription& r = robot;
    pl::TwinParameters p = pl::load_twin_parameters(
        file_or_resource(kParameterFile, "telehandler.yaml"), [&](const std::string& joint) {
          const auto j = r.find_joint(joint);
          if (!j) throw std::runtime_error("the URDF has no joint '" + joint + "'");
          return r.joints[*j].type != pl::JointType::kPrismatic;
        });
    auto scale = [&](fmi2ValueReference vr, const char* name) {
      const double s = real(vr);
      if (!(std::isfinite(s) && s > 0)) {
        throw std::invalid_argument(std::string(name) + " must be finite and > 0 (got " +
                                    std::to_string(s) + ")");
      }
      return s;
    };
    const double friction = scale(kScaleFriction, "scale.friction");
    const double backlash = scale(kScaleBacklash, "scale.backlash");
    const double stiffness = scale(kScaleStiffness, "scale.stiffness");
    const double valve_flow = scale(kScaleValveFlow, "scale.valve_flow");
    for (pl::AxisParameters& a : p.axes) {
      a.friction = a.friction && boolean(kEnableFriction);
      a.backlash = a.backlash && boolean(kEnableBacklash);
      a.compliance = a.compliance && boolean(kEnableCompliance);
      a.friction_law.static_effort *= friction;
      a.friction_law.coulomb_effort *= friction;
      a.friction_law.viscous *= friction;
      a.backlash_half_gap *= backlash;
      a.stiffness *= stiffness;
      a.actuator.valve_flow_m3_s *= valve_flow;
    }
    for (std::size_t j = 0; j < kJoints.size(); ++j) joint_index_[j] = robot.find_joint(kJoints[j]);
    twin_ = std::make_unique<pl::Twin>(std::move(robot), std::move(p));
    std::array<double, 7> initial{};
    for (std::size_t a = 0; a < kAxes.size(); ++a) initial[a] = real(at(kInitial, a));
    twin_->set_configuration(initial, real(kPayload));
  }

  void write_outputs(double step_s) {
    constexpr double kPi = 3.14159265358979323846;
    for (std::size_t a = 0; a < kAxes.size(); ++a) {
      const double q = twin_->measured_position(a);
      double dq = q - previous_measured_[a];
      if (twin_->parameters().axes[a].encoder.single_turn) dq = std::remainder(dq, 2 * kPi);
      real(at(kQ, a)) = q;
      real(at(kQd, a)) = step_s > 0 ? dq / step_s : 0.0;
      previous_measured_[a] = q;
      set_boolean(at(kSaturated, a), twin_->saturated(a));
      set_boolean(at(kStalled, a), twin_->stalled(a));
    }
    for (std::size_t j = 0; j < kJoints.size(); ++j) {
      real(at(kJoint, j)) = joint_index_[j] ? twin_->state().q[*joint_index_[j]] : 0.0;
    }
    const pl::HydraulicReport& hydraulics = twin_->hydraulics();
    real(kPumpPressure) = hydraulics.supply.pump_pressure_Pa;
    real(kPumpFlow) = hydraulics.supply.pump_flow_m3_s;
    real(kFlowSharing) = hydraulics.supply.sharing;
    for (std::size_t a = 0; a < kAxes.size(); ++a)
      real(at(kLoadPressure, a)) = hydraulics.load_pressure_Pa[a];
    if (twin_->has_cable()) {
      const pl::PayloadReport payload = twin_->payload();
      for (std::size_t k = 0; k < 3; ++k) real(at(kPayloadPosition, k)) = payload.p_WPanel_W[k];
      real(kSwayAlong) = payload.sway_along_jib_rad;
      real(kSwayAcross) = payload.sway_across_jib_rad;
      for (std::size_t k = 0; k < 2; ++k) real(at(kSwingJoint, k)) = twin_->state().swing_q[k];
    }
    if (twin_->fault() && !boolean(kFault)) {
      log(fmi2Warning, "logStatusWarning", "twin fault: non-finite state or input; outputs frozen");
    }
    set_boolean(kFault, twin_->fault());
    set_boolean(kReady, !twin_->fault());
  }

  std::unique_ptr<pl::Twin> twin_;
  std::array<double, 7> previous_measured_{};
  std::array<std::optional<std::size_t>, 9> joint_index_{};
};

std::vector<Variable> variables() {
  std::vector<Variable> v = axis_contract::variables("non-finite state or input; outputs frozen");
  for (const auto& [name, vr, what] :
       {std::tuple{"enable_friction", kEnableFriction, "Stribeck friction and stiction (eq. 3)"},
        std::tuple{"enable_backlash", kEnableBacklash, "backlash with restitution (eq. 1)"},
        std::tuple{"enable_compliance", kEnableCompliance, "two-inertia compliance (eq. 2)"}}) {
    v.push_back(Variable{.name = name,
                         .value_reference = vr,
                         .type = VariableType::kBoolean,
                         .causality = Causality::kParameter,
                         .variability = Variability::kFixed,
                         .start = true,
                         .description = std::string(what) + " on the axes that have it"});
  }
  v.push_back(
      real_output("pump_pressure", kPumpPressure, "Pa",
                  "load-sensing pump pressure: highest load pressure + margin, at most relief"));
  v.push_back(real_output("pump_flow", kPumpFlow, "m3/s", "flow the pump delivers to the valves"));
  v.push_back(real_output("flow_sharing", kFlowSharing, "1",
                          "fraction of its demand every open valve receives (1 = all satisfied)"));
  for (std::size_t a = 0; a < kAxes.size(); ++a) {
    v.push_back(real_output(std::string("load_pressure.") + kAxes[a].name, at(kLoadPressure, a),
                            "Pa", "pressure in the chamber or port carrying the axis's effort"));
  }
  for (std::size_t k = 0; k < 3; ++k) {
    v.push_back(real_output(std::string("payload_position.") + "xyz"[k], at(kPayloadPosition, k),
                            "m",
                            "panel centre (where it hangs, also without a panel), base frame"));
  }
  v.push_back(real_output("payload_sway_along", kSwayAlong, "rad",
                          "cable tilt from the vertical along the jib"));
  v.push_back(real_output("payload_sway_across", kSwayAcross, "rad",
                          "cable tilt from the vertical across the jib"));
  for (std::size_t k = 0; k < 2; ++k) {
    v.push_back(real_output(std::string("joint.payload_swing_") + "xy"[k], at(kSwingJoint, k),
                            "rad",
                            k == 0 ? "cable swing about the winch joint frame's x (visualisation)"
                                   : "cable swing about the swung frame's y (visualisation)"));
  }
  for (const auto& [name, vr, what] :
       {std::tuple{"scale.friction", kScaleFriction,
                   "static, Coulomb and viscous friction of every axis (eq. 3)"},
        std::tuple{"scale.backlash", kScaleBacklash, "backlash half-gap delta_b of every axis"},
        std::tuple{"scale.stiffness", kScaleStiffness,
                   "two-inertia stiffness K_m of every axis (eq. 2)"},
        std::tuple{"scale.valve_flow", kScaleValveFlow,
                   "valve flow at full opening of every axis (speed per command)"}}) {
    v.push_back(
        real_parameter(name, vr, 1.0, "1", std::string("factor on the parameter file's ") + what));
  }
  v.push_back(string_parameter("urdf_file", kUrdfFile, "",
                               "URDF of the machine; empty = resources/telehandler.urdf"));
  v.push_back(string_parameter("parameter_file", kParameterFile, "",
                               "axis parameters (YAML); empty = resources/telehandler.yaml"));
  return v;
}

}  // namespace

const ModelInfo& model_info() {
  static const ModelInfo info(ModelDefinition{
      .model_name = "TelehandlerTwin",
      .model_identifier = "telehandler_twin",
      .description = "Simbody twin of a rotating telehandler with joint non-linearities",
      .author = "telecosim",
      .version = "1.0",
      .capabilities = {.can_handle_variable_communication_step_size = true,
                       .can_get_and_set_fmu_state = true,
                       .can_serialize_fmu_state = true},
      .default_experiment = {.start_time_s = 0.0, .step_size_s = 0.01},
      .variables = variables()});
  return info;
}

std::unique_ptr<Slave> create_slave(const SlaveContext& context) {
  return std::make_unique<TelehandlerTwin>(context);
}

}  // namespace telecosim::fmu
