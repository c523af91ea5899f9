#pragma once
/// @file
/// The joint-level laws of the paper's section 4.3 as pure functions (no
/// Simbody inside), each in the units of its axis: rad, rad/s, N.m for
/// revolute axes; m, m/s, N for prismatic ones.

#include <cstdint>

#include "telecosim/contract/drive_vector.hpp"

namespace telecosim::plant {

using contract::drive_fraction;
using contract::quantise_drive;

/// Stribeck friction with a stiction region, eq. 3.
struct FrictionParameters {
  double static_effort = 0;      ///< tau_s: breakaway effort
  double coulomb_effort = 0;     ///< tau_c <= tau_s
  double viscous = 0;            ///< B [effort per unit speed]
  double stribeck_speed = 1e-2;  ///< v_s [unit/s] > 0
  double stribeck_exponent = 2;  ///< gamma > 0
};

/// Sliding friction for v != 0 (eq. 3, second case), opposing the motion:
/// (tau_c + (tau_s - tau_c) exp(-(|v|/v_s)^gamma)) sgn(v) + B v, returned as
/// the effort the friction applies (negative for v > 0).
[[nodiscard]] double sliding_friction(const FrictionParameters& p, double speed);

/// Newtonian restitution at re-engagement of a backlash gap, eq. 1.
struct ImpactVelocities {
  double link = 0;
  double motor = 0;
};
/// @param link_inertia J_l, motor_inertia J_m (> 0); restitution eps in [0, 1].
/// Momentum J_l v_l + J_m v_m is conserved; eps = 1 conserves the kinetic
/// energy, eps = 0 leaves both at the common velocity.
[[nodiscard]] ImpactVelocities restitution_impact(double link_speed, double motor_speed,
                                                  double link_inertia, double motor_inertia,
                                                  double restitution);

/// Transmission effort of a compliant joint with backlash gap 2 delta_b
/// (|q_m - q| < delta_b is the gap): K (q_m - q - sgn(q_m - q) delta_b)
/// outside, 0 inside, eq. 2 with a dead zone.
[[nodiscard]] double transmission_effort(double stiffness, double gap_half_width,
                                         double motor_position, double link_position);

/// Encoder reading: `resolution` quantisation (0 = ideal), then either a
/// single-turn wrap to [-pi, pi) or a clamp to a multi-turn range [0, range]
/// (range 0 = none).
struct EncoderModel {
  double resolution = 0;
  bool single_turn = false;
  double multi_turn_range = 0;
  [[nodiscard]] double read(double position) const;
};

}  // namespace telecosim::plant
