#pragma once
/// @file
/// The telehandler twin: the Simbody multibody model of the URDF driven by
/// one hydraulic actuator per joint-space axis through the joint
/// non-linearities of the paper's section 4.3.
///
/// Per axis (units of the axis; docs/twin.md has the equations):
///   drive command c in [-1, 1] -> int8 drive vector -> c_q = k/127
///   valve flow             Q = |c_q| Q_valve x the supply's sharing factor
///                          (one load-sensing pump for all axes, hydraulics.hpp)
///   speed from the flow    v_d = Q / displacement(q_m, direction)
///   hydraulic effort       d tau/dt = sat(beta (v_d - v_m); +-r_max)   (4b)
///                          bounded by relief pressure x displacement     (4a)
///   motor side             J_m dv_m/dt = tau - B_m v_m - tau_t         (2)
///   transmission           tau_t = K_m dz(q_m - q; delta_b)            (2, dead zone)
///   re-engagement          velocities jump by Newton's law, eq. 1
///   link side (Simbody)    generalised force tau_t - B_l v + f(v) + tau_ext,
///                          f the Stribeck friction of eq. 3 with a true
///                          stiction region (the joint is locked while the
///                          effort it needs to stay still is below tau_s)
/// The payload: the hook and the panel welded to it swing on the winch
/// cable (two angles about the cable's top, MultibodyModel's HangingLoad);
/// a change of payload mass rebuilds the Simbody system with the panel's
/// mass and inertia, keeping the state.
/// Integration: fixed physics step h (physics_step_s) by semi-implicit Euler
/// on the whole state; Simbody computes the constrained accelerations. All
/// of the twin's memory is in TwinState, so save/restore is exact.
///
/// Simbody types stay in twin.cpp: this header is usable from C++20 code.

#include <array>
#include <memory>
#include <vector>

#include "telecosim/plant/hydraulics.hpp"
#include "telecosim/plant/robot_description.hpp"
#include "telecosim/plant/twin_parameters.hpp"

namespace telecosim::plant {

inline constexpr std::size_t kTwinAxes = 7;

/// Everything that evolves; a plain vector of numbers for FMU state.
struct TwinState {
  std::vector<double> q;            ///< URDF joint positions
  std::vector<double> u;            ///< URDF joint velocities
  std::array<double, 2> swing_q{};  ///< cable swing angles (about x, then the new y) [rad]
  std::array<double, 2> swing_u{};  ///< their rates [rad/s]
  std::array<double, kTwinAxes> motor_position{};
  std::array<double, kTwinAxes> motor_velocity{};
  std::array<double, kTwinAxes> effort{};  ///< hydraulic effort tau
  std::array<double, kTwinAxes> stall_time_s{};
  std::array<bool, kTwinAxes> stuck{};   ///< in the stiction region (locked)
  std::array<bool, kTwinAxes> in_gap{};  ///< inside the backlash gap
  std::array<bool, kTwinAxes> saturated{};
  /// Cylinders: the sign of the effort their load-holding valves carry,
  /// latched while the valve is closed (+1: bore side); motion against it
  /// is lowering, which the over-centre valve meters.
  std::array<int, kTwinAxes> holding_side{};
  double time_s = 0;
  bool fault = false;
};

/// What the hydraulic circuit did in the last physics step.
struct HydraulicReport {
  SupplyState supply;
  /// Pressure in the chamber (or motor port) carrying each axis's effort [Pa].
  std::array<double, kTwinAxes> load_pressure_Pa{};
};

/// Where the payload hangs.
struct PayloadReport {
  std::array<double, 3> p_WPanel_W{};  ///< panel centre (or where it would be) [m]
  /// Tilt of the cable from the vertical along and across the jib (the
  /// horizontal projection of the cable top frame's x) [rad].
  double sway_along_jib_rad = 0;
  double sway_across_jib_rad = 0;
};

class Twin {
 public:
  /// @throws std::runtime_error if an axis names a joint that the URDF lacks.
  Twin(RobotDescription robot, TwinParameters parameters);
  ~Twin();
  Twin(const Twin&) = delete;
  Twin& operator=(const Twin&) = delete;

  /// Put the machine at rest at `axis_positions` in static equilibrium: the
  /// links still, the hydraulics holding the gravity load (effort = holding
  /// effort, transmission twisted accordingly). Resets everything else.
  void set_configuration(const std::array<double, kTwinAxes>& axis_positions, double payload_kg);

  /// Inputs, held until changed. A non-finite value sets `fault`.
  void set_command(std::size_t axis, double command);
  void set_payload(double mass_kg);
  void set_external_effort(std::size_t axis, double effort);

  /// Advance by `steps` physics steps.
  void advance(long steps);

  [[nodiscard]] double axis_position(std::size_t axis) const;
  [[nodiscard]] double axis_velocity(std::size_t axis) const;
  [[nodiscard]] double measured_position(std::size_t axis) const;
  [[nodiscard]] bool saturated(std::size_t axis) const { return state_.saturated[axis]; }
  [[nodiscard]] bool stalled(std::size_t axis) const { return state_.stall_time_s[axis] > 0.5; }
  [[nodiscard]] bool fault() const { return state_.fault; }
  [[nodiscard]] const TwinState& state() const { return state_; }
  /// @throws std::invalid_argument if the sizes do not match this model.
  void set_state(const TwinState& state);
  [[nodiscard]] double effort(std::size_t axis) const { return state_.effort[axis]; }
  [[nodiscard]] double transmission_effort(std::size_t axis) const;
  [[nodiscard]] const TwinParameters& parameters() const { return parameters_; }
  [[nodiscard]] TwinParameters& mutable_parameters() { return parameters_; }
  [[nodiscard]] const RobotDescription& robot() const;

  /// Kinetic energy of the links and of the motor sides [J].
  [[nodiscard]] double kinetic_energy() const;
  /// Gravitational potential energy of the links plus the elastic energy of
  /// the transmissions and the telescope's section couplings [J].
  [[nodiscard]] double potential_energy() const;
  /// kinetic_energy() + potential_energy() [J].
  [[nodiscard]] double mechanical_energy() const { return kinetic_energy() + potential_energy(); }
  /// Effective inertia of the links seen by an axis at the current state.
  [[nodiscard]] double link_inertia(std::size_t axis) const;
  [[nodiscard]] const HydraulicReport& hydraulics() const;
  [[nodiscard]] PayloadReport payload() const;
  /// Whether the model has a swinging cable (a payload link is configured).
  [[nodiscard]] bool has_cable() const;
  /// Position the actuator geometry is evaluated at: the motor side of a
  /// compliant axis, the link otherwise.
  [[nodiscard]] double actuator_position(std::size_t axis) const;
  /// Holding effort of each axis against gravity (and payload) at rest.
  [[nodiscard]] std::array<double, kTwinAxes> holding_efforts() const;

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
  TwinParameters parameters_;
  TwinState state_;
};

}  // namespace telecosim::plant
