#pragma once
/// @file
/// Parameters of the twin's axes (actuators and joint non-linearities), read
/// from the YAML file beside the URDF (plant/resources/telehandler.yaml).

#include <array>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "telecosim/plant/hydraulics.hpp"
#include "telecosim/plant/joint_laws.hpp"

namespace telecosim::plant {

/// One joint-space axis. Units: the axis's (rad, rad/s, N.m for revolute;
/// m, m/s, N for prismatic). An axis of several URDF joints (the extension)
/// moves them together; its position is their sum.
struct AxisParameters {
  std::string name;
  std::vector<std::string> joints;
  bool revolute = true;
  // Hydraulic actuator: valve flow -> speed demand, pressure -> effort; its
  // relief bounds the effort (eq. 4a), flows bound how fast it builds (4b).
  ActuatorParameters actuator;
  double max_effort_rate = 0;      ///< r_max, eq. 4b on top of the circuit (0 = no limit)
  double hydraulic_stiffness = 0;  ///< beta: d tau/dt = beta (v_flow - v_motor)
  /// B_h: the valve and compensator resist a mismatch between the granted
  /// flow's speed and the actuator's, B_h (v_flow - v_motor) on top of the
  /// column's effort. It damps the oil column's mode and costs nothing at
  /// steady speed (where the two agree).
  double hydraulic_damping = 0;
  // Two-inertia compliance, eq. 2.
  bool compliance = true;
  double motor_inertia = 1;  ///< J_m
  double motor_damping = 0;  ///< B_m
  double stiffness = 0;      ///< K_m
  double link_damping = 0;   ///< B_l
  // Backlash with restitution, eq. 1.
  bool backlash = false;
  double backlash_half_gap = 0;  ///< delta_b (the gap is 2 delta_b)
  double restitution = 0;        ///< eps in [0, 1]
  // Friction, eq. 3, with configuration and load dependence.
  bool friction = true;
  FrictionParameters friction_law;
  double extension_friction_gain_per_m = 0;  ///< efforts x (1 + g e) with e the extension [m]
  double load_friction_gain_per_kg = 0;      ///< efforts x (1 + g m_payload)
  bool brake = false;                        ///< held still (locked) whenever its command is 0
  EncoderModel encoder;
};

/// The panel on the hook and the cable it swings on.
struct PayloadParameters {
  /// The hook: the child link of the winch's prismatic joint. The cable
  /// swings about the top of that joint (two angles, a Universal mobilizer
  /// inserted before it); empty = no hook, no payload body.
  std::string link;
  /// Panel (a uniform box; its mass is the FMU input payload_mass_kg) with
  /// its centre this far below the hook frame along the cable.
  double hook_to_panel_centre_m = 0.8;
  std::array<double, 3> panel_size_m{6.0, 1.2, 0.1};  ///< along the hook's x, y, z
  /// Damping ratio of the small swing about each cable axis (air, cable).
  double sway_damping_ratio = 0.02;
};

/// How the links' dynamics is evaluated each physics step.
enum class Integration {
  /// TreeDynamics (CRBA + RNEA on the tree Simbody builds): the same
  /// equations, about ten times cheaper.
  kFast,
  /// Simbody's realize(Acceleration): the reference the fast path is tested
  /// against.
  kReference
};

struct TwinParameters {
  double physics_step_s = 1e-3;
  Integration integration = Integration::kFast;
  /// Fast integration: the mass matrix (which moves with the configuration
  /// only) is recomputed at the start of every advance() and at least this
  /// often; the bias forces are exact every physics step.
  double mass_matrix_refresh_s = 0.01;
  /// Spring-damper that keeps the sections of a multi-joint axis (the
  /// telescope) moving together: q_k - q_first is pulled to 0 [N/m, N.s/m].
  double section_coupling_stiffness = 1e8;
  double section_coupling_damping = 2e5;
  PumpParameters pump;
  PayloadParameters payload;
  std::vector<AxisParameters> axes;  ///< in the order of kAxes (controller/axes.hpp)
};

/// Read the parameter file. Every axis of DESIGN.md section 4 must be present
/// (slew, luff, extension, fork, basket, crane, winch); keys carry the unit
/// of the axis kind (e.g. max_effort_Nm for a revolute axis, max_effort_N for
/// a prismatic one; the kind is taken from the first joint in the URDF).
/// @param joint_is_revolute maps a URDF joint name to its kind; throws for an
///        unknown joint.
/// @throws std::runtime_error naming the file, line and key: unknown key,
///         wrong unit for the axis kind, missing axis or hydraulics entry,
///         negative value, restitution outside [0, 1], tau_c > tau_s, a rod
///         not thinner than its bore, port relief below the main relief.
[[nodiscard]] TwinParameters load_twin_parameters(
    const std::filesystem::path& file,
    const std::function<bool(const std::string& joint)>& joint_is_revolute);

/// The key of an axis quantity in the parameter file: the quantity with the
/// unit suffix of the axis kind ("static_friction" -> "static_friction_Nm"
/// on a revolute axis, "static_friction_N" on a prismatic one), or the
/// quantity itself when it has no unit ("restitution").
/// @throws std::invalid_argument for an unknown quantity, listing the valid ones.
[[nodiscard]] std::string twin_axis_key(const std::string& quantity, bool revolute);

}  // namespace telecosim::plant
