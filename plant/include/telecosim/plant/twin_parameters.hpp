#pragma once
/// @file
/// Parameters of the twin's axes (actuators and joint non-linearities), read
/// from the YAML file beside the URDF (plant/resources/telehandler.yaml).

#include <array>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "telecosim/plant/joint_laws.hpp"

namespace telecosim::plant {

/// One joint-space axis. Units: the axis's (rad, rad/s, N.m for revolute;
/// m, m/s, N for prismatic). An axis of several URDF joints (the extension)
/// moves them together; its position is their sum.
struct AxisParameters {
  std::string name;
  std::vector<std::string> joints;
  bool revolute = true;
  // Hydraulic actuator: valve -> velocity demand -> effort (eq. 4).
  double max_speed = 0;            ///< speed demanded at full valve
  double max_effort = 0;           ///< tau_max, eq. 4a
  double max_effort_rate = 0;      ///< r_max, eq. 4b (0 = no limit)
  double hydraulic_stiffness = 0;  ///< beta: d tau/dt = beta (v_demand - v_motor)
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

struct TwinParameters {
  double physics_step_s = 1e-3;
  /// Spring-damper that keeps the sections of a multi-joint axis (the
  /// telescope) moving together: q_k - q_first is pulled to 0 [N/m, N.s/m].
  double section_coupling_stiffness = 1e8;
  double section_coupling_damping = 2e5;
  std::string payload_link;
  std::vector<AxisParameters> axes;  ///< in the order of kAxes (controller/axes.hpp)
};

/// Read the parameter file. Every axis of DESIGN.md section 4 must be present
/// (slew, luff, extension, fork, basket, crane, winch); keys carry the unit
/// of the axis kind (e.g. max_effort_Nm for a revolute axis, max_effort_N for
/// a prismatic one; the kind is taken from the first joint in the URDF).
/// @param joint_is_revolute maps a URDF joint name to its kind; throws for an
///        unknown joint.
/// @throws std::runtime_error naming the file, line and key: unknown key,
///         wrong unit for the axis kind, missing axis, negative value,
///         restitution outside [0, 1], tau_c > tau_s.
[[nodiscard]] TwinParameters load_twin_parameters(
    const std::filesystem::path& file,
    const std::function<bool(const std::string& joint)>& joint_is_revolute);

}  // namespace telecosim::plant
