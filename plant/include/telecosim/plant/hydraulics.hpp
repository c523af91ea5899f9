#pragma once
/// @file
/// The machine's hydraulic circuit as pure laws (no Simbody inside): one
/// load-sensing variable pump shared by every axis, pressure-compensated
/// proportional valves with flow sharing, and per axis an actuator (a
/// cylinder on a pin triangle, a cylinder on a prismatic axis, or a rotary
/// motor) that turns flow into joint speed and pressure into joint effort.
/// Units: SI (Pa, m^3/s, W); joint quantities in the axis's units (rad or m,
/// N.m or N). docs/twin.md has the equations and the default values.
///
/// The paper's eq. 4 saturations are consequences of this circuit: the
/// relief valve bounds the effort (4a) and the pump and valve flows bound how
/// fast it can build (4b).

#include <cstddef>

namespace telecosim::plant {

/// The load-sensing pump, shared by all axes.
struct PumpParameters {
  double max_flow_m3_s = 0;            ///< displacement x engine speed
  double margin_pressure_Pa = 0;       ///< pump pressure above the highest load pressure
  double relief_pressure_Pa = 0;       ///< main relief (pressure cut-off)
  double power_limit_W = 0;            ///< engine power available to the pump: p Q <= P
  double overrunning_pressure_Pa = 0;  ///< load pressure of a function its load drives
                                       ///< (lowering through an over-centre valve)
  double port_relief_pressure_Pa = 0;  ///< load-holding valves' relief (>= main relief)
};

/// What one axis asks of the supply in a step.
struct FlowDemand {
  double flow_m3_s = 0;         ///< spool opening x rated valve flow (0: valve closed)
  double load_pressure_Pa = 0;  ///< pressure its inlet needs (only if flow > 0)
};

/// What the supply delivers.
struct SupplyState {
  double pump_pressure_Pa = 0;
  double pump_flow_m3_s = 0;
  double sharing = 1;  ///< fraction of its demand every valve receives, in (0, 1]
};

/// Load sensing and flow sharing: the pump runs at the highest load pressure
/// of the open valves plus the margin (at most relief; standby = the margin
/// when all are closed) and can deliver min(max flow, power / pressure). If
/// the open valves ask for more, every one gets the same fraction of its
/// demand (post-compensated valves: all functions slow in proportion).
/// @pre parameters positive; demands non-negative.
/// (The plant library is C++17, for Simbody: a pointer and a count.)
[[nodiscard]] SupplyState share_flow(const PumpParameters& pump, const FlowDemand* demands,
                                     std::size_t count);

/// The actuator of one axis: how flow becomes joint speed and pressure joint
/// effort. `displacement(q, dir)` is the oil volume the inlet takes per unit
/// of joint motion in direction dir: speed = flow / displacement, effort =
/// pressure x displacement (the same volume makes the power balance p Q =
/// effort x speed exact).
struct ActuatorParameters {
  enum class Kind { kCylinder, kMotor };
  Kind kind = Kind::kMotor;
  double valve_flow_m3_s = 0;  ///< flow at full spool opening
  // Rotary motor (through its gearing): volume per unit joint motion.
  double motor_displacement = 0;  ///< m^3/rad or m^3/m
  // Cylinder(s): areas of all cylinders of the axis together.
  double bore_area_m2 = 0;     ///< piston side: extends the cylinder
  double annulus_area_m2 = 0;  ///< rod side: retracts it
  /// Revolute axis: the cylinder spans a pin triangle. The base pin is at
  /// distance a from the joint, the rod pin at b; the angle between the two
  /// pin lines is theta = theta0 + q, so the length is
  /// L = sqrt(a^2 + b^2 - 2 a b cos theta) and the lever arm
  /// dL/dq = a b sin(theta) / L (the cylinder extends as q grows).
  bool pin_triangle = false;
  double base_pin_distance_m = 0;  ///< a
  double rod_pin_distance_m = 0;   ///< b
  double angle_at_zero_rad = 0;    ///< theta0
  /// Prismatic axis: joint travel per unit of cylinder travel (chains or
  /// ropes in a telescope), so the lever arm is 1 / ratio.
  double motion_ratio = 1;

  /// Cylinder length [m] at joint position q (pin triangle only).
  [[nodiscard]] double cylinder_length(double q) const;
  /// dL/dq [m/rad or m/m] of a cylinder at joint position q.
  [[nodiscard]] double lever_arm(double q) const;
  /// Inlet volume per unit of joint motion for motion in direction dir
  /// (+1: bore side of a cylinder; -1: rod side) at joint position q.
  [[nodiscard]] double displacement(double q, int dir) const;
  /// Both directions at once (one lever-arm evaluation).
  struct Displacements {
    double up = 0, down = 0;  ///< displacement(q, +1), displacement(q, -1)
  };
  [[nodiscard]] Displacements displacements(double q) const;
};

/// The oil column of one axis over one step h: the effort follows the flow
/// mismatch, d tau/dt = beta (v_flow - v_actuator) (beta = the column's
/// stiffness), with
/// - the valve open in direction dir (+1/-1) at speed `flow_speed` >= 0 (the
///   granted flow over the displacement): pump flow raises the effort along
///   dir only up to `relief_effort` (the relief valve passes the rest), but a
///   load that pushes the actuator back compresses the oil beyond it (the
///   load-holding valve holds);
/// - the valve closed (dir = 0): the column is locked, its effort follows the
///   actuator's motion alone;
/// - an optional rate limit r_max (eq. 4b, 0 = none) on the effort's change;
/// - the port reliefs bounding the effort to [-port_negative, port_positive].
/// `saturated` is set while the effort is at the relief or a port relief.
struct EffortStep {
  double effort = 0;
  bool saturated = false;
};
[[nodiscard]] EffortStep step_effort(double effort, int dir, double flow_speed,
                                     double actuator_speed, double stiffness, double step_s,
                                     double relief_effort, double rate_limit, double port_positive,
                                     double port_negative);

/// The load pressure an open valve reports to the pump: the effort along the
/// direction of motion over the inlet displacement when the actuator pushes
/// its load, the over-centre pilot pressure when the load drives the motion.
[[nodiscard]] double load_pressure(const PumpParameters& pump, double effort, int dir,
                                   double displacement);

}  // namespace telecosim::plant
