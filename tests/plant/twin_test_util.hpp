#pragma once
// The telehandler model files the plant tests load.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "telecosim/plant/twin.hpp"

namespace telecosim::plant::test {

enum Axis : std::size_t { kSlew, kLuff, kExtension, kFork, kBasket, kCrane, kWinch };

inline RobotDescription urdf() { return load_urdf(TELECOSIM_TELEHANDLER_URDF); }

inline TwinParameters parameters() {
  const RobotDescription r = urdf();
  return load_twin_parameters(TELECOSIM_TELEHANDLER_PARAMETERS, [&](const std::string& joint) {
    const auto j = r.find_joint(joint);
    if (!j) throw std::runtime_error("no joint '" + joint + "'");
    return r.joints[*j].type != JointType::kPrismatic;
  });
}

/// How far a conservative twin's mechanical energy wanders over a run, and
/// how much of that the semi-implicit Euler step's leading error leaves
/// unexplained. For a constant mass matrix the step conserves
/// E + (h/2) u . dV/dq to second order, and h u . dV/dq is the potential
/// energy's change over the next step: E - E0 = (V_next - V) / 2, released
/// energy shown as kinetic half a step early (explicit Euler's error is the
/// opposite, and grows).
struct EnergyDrift {
  double worst = 0;        ///< max |E - E0| [J]
  double unexplained = 0;  ///< max |E - E0 - (V_next - V) / 2| [J]
};

/// Advances `twin` (parameters `p`, already in its initial state) for
/// `duration_s`, sampling every `stride` steps.
inline EnergyDrift energy_drift(Twin& twin, const TwinParameters& p, double duration_s,
                                long stride) {
  // The potential energy one step on comes from a copy: advancing the twin
  // itself by single steps would refresh its mass matrix every step.
  Twin probe(urdf(), p);
  const double e0 = twin.mechanical_energy();
  EnergyDrift d;
  const long steps = std::lround(duration_s / p.physics_step_s);
  for (long k = 0; k < steps; k += stride) {
    probe.set_state(twin.state());
    const double v = probe.potential_energy();
    probe.advance(1);
    const double error = twin.mechanical_energy() - e0;
    d.worst = std::max(d.worst, std::abs(error));
    d.unexplained = std::max(d.unexplained, std::abs(error - 0.5 * (probe.potential_energy() - v)));
    twin.advance(stride);
  }
  return d;
}

}  // namespace telecosim::plant::test
