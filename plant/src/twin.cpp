#include "telecosim/plant/twin.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "telecosim/plant/multibody_model.hpp"

namespace telecosim::plant {

class Twin::Impl {
 public:
  Impl(RobotDescription robot, const TwinParameters& p)
      : model_holder_(make_model(std::move(robot), p)),
        model_(*model_holder_),
        state_(model_.make_state()) {
    for (const AxisParameters& a : p.axes) {
      std::vector<std::size_t> joints;
      for (const std::string& name : a.joints) joints.push_back(*model_.robot().find_joint(name));
      axis_joints_.push_back(joints);
    }
    if (!p.payload_link.empty()) {
      const auto link = model_.robot().find_link(p.payload_link);
      if (!link)
        throw std::runtime_error("payload link '" + p.payload_link + "' is not in the URDF");
      payload_link_ = *link;
    }
    mobility_forces_ = SimTK::Vector(state_.getNU(), 0.0);
    locked_.fill(false);
    coupling_stiffness_ = p.section_coupling_stiffness;
    coupling_damping_ = p.section_coupling_damping;
  }

  /// Check the axis map against the URDF, then build the model with the
  /// joints of each multi-joint axis coupled.
  static std::unique_ptr<MultibodyModel> make_model(RobotDescription r, const TwinParameters& p) {
    for (const AxisParameters& a : p.axes) {
      for (const std::string& j : a.joints) {
        if (!r.find_joint(j)) {
          throw std::runtime_error("axis '" + a.name + "' names joint '" + j +
                                   "', which the URDF does not have");
        }
      }
    }
    return std::make_unique<MultibodyModel>(std::move(r), SimTK::Vec3(0, 0, -9.80665));
  }

  std::unique_ptr<MultibodyModel> model_holder_;
  MultibodyModel& model_;
  SimTK::State state_;
  std::vector<std::vector<std::size_t>> axis_joints_;
  std::optional<std::size_t> payload_link_;
  std::array<double, kTwinAxes> command_{};
  std::array<double, kTwinAxes> external_{};
  double payload_kg_ = 0;
  SimTK::Vector mobility_forces_;
  std::array<bool, kTwinAxes> locked_{};
  double coupling_stiffness_ = 0;
  double coupling_damping_ = 0;

  double position(std::size_t axis) const {
    double q = 0;
    for (std::size_t j : axis_joints_[axis]) q += model_.joint_position(state_, j);
    return q;
  }
  double velocity(std::size_t axis) const {
    double v = 0;
    for (std::size_t j : axis_joints_[axis]) v += model_.joint_velocity(state_, j);
    return v;
  }
  void set_velocity(std::size_t axis, double v) {
    const double share = v / static_cast<double>(axis_joints_[axis].size());
    for (std::size_t j : axis_joints_[axis]) model_.set_joint_velocity(state_, j, share);
  }

  void apply_locks(const std::array<bool, kTwinAxes>& want) {
    for (std::size_t a = 0; a < kTwinAxes; ++a) {
      if (want[a] == locked_[a]) continue;
      if (want[a]) set_velocity(a, 0.0);
      for (std::size_t j : axis_joints_[a]) {
        if (want[a]) {
          model_.joint_body(j).lock(state_, SimTK::Motion::Velocity);
        } else {
          model_.joint_body(j).unlock(state_);
        }
      }
      locked_[a] = want[a];
    }
  }

  /// Mobility forces: `axis_force` on every joint of each axis (the power of
  /// an axis force F on the summed position is F times the summed velocity),
  /// plus the stiff spring-damper that keeps the sections of a multi-joint
  /// axis together (q_k = q_first), cheaper than a Simbody constraint.
  void set_forces(const std::array<double, kTwinAxes>& axis_force) {
    mobility_forces_ = 0;
    for (std::size_t a = 0; a < kTwinAxes; ++a) {
      const auto& joints = axis_joints_[a];
      for (std::size_t j : joints) mobility_forces_[model_.mobility(j)] += axis_force[a];
      const std::size_t first = joints[0];
      for (std::size_t k = 1; k < joints.size(); ++k) {
        const double stretch =
            model_.joint_position(state_, joints[k]) - model_.joint_position(state_, first);
        const double rate =
            model_.joint_velocity(state_, joints[k]) - model_.joint_velocity(state_, first);
        const double f = -coupling_stiffness_ * stretch - coupling_damping_ * rate;
        mobility_forces_[model_.mobility(joints[k])] += f;
        mobility_forces_[model_.mobility(first)] -= f;
      }
    }
    model_.discrete_forces().setAllMobilityForces(state_, mobility_forces_);
    model_.discrete_forces().clearAllBodyForces(state_);
    if (payload_link_ && payload_kg_ > 0) {
      model_.discrete_forces().setOneBodyForce(
          state_, model_.link_body(*payload_link_),
          SimTK::SpatialVec(SimTK::Vec3(0), payload_kg_ * model_.gravity()));
    }
  }
};

Twin::Twin(RobotDescription robot, TwinParameters parameters) : parameters_(std::move(parameters)) {
  if (parameters_.axes.size() != kTwinAxes) {
    throw std::runtime_error("the twin needs parameters for its 7 axes");
  }
  impl_ = std::make_unique<Impl>(std::move(robot), parameters_);
  state_.q.assign(impl_->model_.robot().joints.size(), 0.0);
  state_.u.assign(state_.q.size(), 0.0);
  set_configuration({}, 0.0);
}

Twin::~Twin() = default;

const RobotDescription& Twin::robot() const { return impl_->model_.robot(); }

double Twin::axis_position(std::size_t axis) const { return impl_->position(axis); }
double Twin::axis_velocity(std::size_t axis) const { return impl_->velocity(axis); }

double Twin::measured_position(std::size_t axis) const {
  return parameters_.axes[axis].encoder.read(axis_position(axis));
}

double Twin::transmission_effort(std::size_t axis) const {
  const AxisParameters& p = parameters_.axes[axis];
  if (!p.compliance) return state_.effort[axis];
  return plant::transmission_effort(p.stiffness, p.backlash ? p.backlash_half_gap : 0.0,
                                    state_.motor_position[axis], axis_position(axis));
}

void Twin::set_command(std::size_t axis, double command) {
  if (!std::isfinite(command)) state_.fault = true;
  impl_->command_[axis] = std::isfinite(command) ? std::clamp(command, -1.0, 1.0) : 0.0;
}

void Twin::set_payload(double mass_kg) {
  if (!std::isfinite(mass_kg) || mass_kg < 0) state_.fault = true;
  impl_->payload_kg_ = std::isfinite(mass_kg) ? std::max(0.0, mass_kg) : 0.0;
}

void Twin::set_external_effort(std::size_t axis, double effort) {
  if (!std::isfinite(effort)) state_.fault = true;
  impl_->external_[axis] = std::isfinite(effort) ? effort : 0.0;
}

std::array<double, kTwinAxes> Twin::holding_efforts() const {
  Impl& m = *impl_;
  SimTK::Vector_<SimTK::SpatialVec> extra(m.model_.matter().getNumBodies(),
                                          SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0)));
  if (m.payload_link_) {
    extra[m.model_.link_body(*m.payload_link_).getMobilizedBodyIndex()] =
        SimTK::SpatialVec(SimTK::Vec3(0), m.payload_kg_ * m.model_.gravity());
  }
  m.model_.system().realize(m.state_, SimTK::Stage::Position);
  const SimTK::Vector per_joint = m.model_.holding_forces(m.state_, extra);
  std::array<double, kTwinAxes> holding{};
  for (std::size_t a = 0; a < kTwinAxes; ++a) {
    // An axis force F on each of its n coupled joints balances their sum.
    double sum = 0;
    for (std::size_t j : m.axis_joints_[a]) sum += per_joint[static_cast<int>(j)];
    holding[a] = sum / static_cast<double>(m.axis_joints_[a].size());
  }
  return holding;
}

void Twin::set_configuration(const std::array<double, kTwinAxes>& positions, double payload_kg) {
  Impl& m = *impl_;
  m.apply_locks({});
  m.payload_kg_ = std::max(0.0, payload_kg);
  state_ = TwinState{};
  state_.q.assign(m.model_.robot().joints.size(), 0.0);
  state_.u.assign(state_.q.size(), 0.0);
  for (std::size_t a = 0; a < kTwinAxes; ++a) {
    const double share = positions[a] / static_cast<double>(m.axis_joints_[a].size());
    for (std::size_t j : m.axis_joints_[a]) state_.q[j] = share;
  }
  for (std::size_t j = 0; j < state_.q.size(); ++j)
    m.model_.set_joint_position(m.state_, j, state_.q[j]);
  m.state_.updU() = 0;
  const std::array<double, kTwinAxes> hold = holding_efforts();
  for (std::size_t a = 0; a < kTwinAxes; ++a) {
    const AxisParameters& p = parameters_.axes[a];
    state_.effort[a] = std::clamp(hold[a], -p.max_effort, p.max_effort);
    // Twist the transmission so that it carries the holding effort.
    const double gap = p.backlash ? p.backlash_half_gap : 0.0;
    const double twist = p.compliance ? state_.effort[a] / p.stiffness : 0.0;
    state_.motor_position[a] =
        positions[a] + twist + (twist != 0 ? std::copysign(gap, twist) : 0.0);
    state_.in_gap[a] = p.backlash && twist == 0;
    state_.stuck[a] = p.friction || p.brake;  // at rest
  }
}

void Twin::set_state(const TwinState& s) {
  if (s.q.size() != state_.q.size() || s.u.size() != state_.u.size()) {
    throw std::invalid_argument("twin state does not match the model (" +
                                std::to_string(s.q.size()) + " joints, expected " +
                                std::to_string(state_.q.size()) + ")");
  }
  state_ = s;
}

double Twin::link_inertia(std::size_t axis) const {
  Impl& m = *impl_;
  // Response of the axis acceleration to a unit axis force, with this axis
  // free: two realizations of the constrained dynamics.
  const std::array<bool, kTwinAxes> locks = m.locked_;
  std::array<bool, kTwinAxes> free = locks;
  free[axis] = false;
  m.apply_locks(free);
  auto acceleration = [&](double force) {
    std::array<double, kTwinAxes> f{};
    f[axis] = force;
    m.set_forces(f);
    m.model_.system().realize(m.state_, SimTK::Stage::Acceleration);
    double a = 0;
    for (std::size_t j : m.axis_joints_[axis]) a += m.state_.getUDot()[m.model_.mobility(j)];
    return a;
  };
  const double a0 = acceleration(0.0);
  const double a1 = acceleration(1.0);
  m.apply_locks(locks);
  return 1.0 / (a1 - a0);
}

double Twin::mechanical_energy() const {
  Impl& m = *impl_;
  for (std::size_t j = 0; j < state_.q.size(); ++j) {
    m.model_.set_joint_position(m.state_, j, state_.q[j]);
    m.model_.set_joint_velocity(m.state_, j, state_.u[j]);
  }
  m.model_.system().realize(m.state_, SimTK::Stage::Dynamics);
  double e = m.model_.system().calcKineticEnergy(m.state_) +
             m.model_.system().calcPotentialEnergy(m.state_);
  if (m.payload_link_ && m.payload_kg_ > 0) {
    e -= m.payload_kg_ * ~m.model_.gravity() *
         m.model_.link_body(*m.payload_link_).getBodyOriginLocation(m.state_);
  }
  for (std::size_t a = 0; a < kTwinAxes; ++a) {
    const auto& joints = m.axis_joints_[a];
    for (std::size_t k = 1; k < joints.size(); ++k) {
      const double d = state_.q[joints[k]] - state_.q[joints[0]];
      e += 0.5 * parameters_.section_coupling_stiffness * d * d;
    }
  }
  for (std::size_t a = 0; a < kTwinAxes; ++a) {
    const AxisParameters& p = parameters_.axes[a];
    if (!p.compliance) continue;
    e += 0.5 * p.motor_inertia * state_.motor_velocity[a] * state_.motor_velocity[a];
    const double gap = p.backlash ? p.backlash_half_gap : 0.0;
    const double twist = state_.motor_position[a] - axis_position(a);
    const double stretch = std::abs(twist) > gap ? twist - std::copysign(gap, twist) : 0.0;
    e += 0.5 * p.stiffness * stretch * stretch;
  }
  return e;
}

void Twin::advance(long steps) {
  Impl& m = *impl_;
  const double h = parameters_.physics_step_s;
  TwinState& s = state_;
  const std::size_t nq = s.q.size();
  // The Simbody state mirrors TwinState; write it once, then step on it.
  for (std::size_t j = 0; j < nq; ++j) {
    m.model_.set_joint_position(m.state_, j, s.q[j]);
    m.model_.set_joint_velocity(m.state_, j, s.u[j]);
  }
  double extension = 0;
  for (long step = 0; step < steps && !s.fault; ++step) {
    extension = m.position(2);
    std::array<bool, kTwinAxes> locks{};
    std::array<double, kTwinAxes> axis_force{};
    std::array<double, kTwinAxes> transmitted{};
    std::array<double, kTwinAxes> old_velocity{};
    std::array<double, kTwinAxes> static_limit{};
    for (std::size_t a = 0; a < kTwinAxes; ++a) {
      const AxisParameters& p = parameters_.axes[a];
      const double cq = drive_fraction(quantise_drive(m.command_[a]));
      const double v = m.velocity(a);
      old_velocity[a] = v;
      // Hydraulics, eq. 4: effort rate from the flow mismatch, limited, then
      // the effort itself saturated.
      const double v_motor = p.compliance ? s.motor_velocity[a] : v;
      double rate = p.hydraulic_stiffness * (cq * p.max_speed - v_motor);
      if (p.max_effort_rate > 0) rate = std::clamp(rate, -p.max_effort_rate, p.max_effort_rate);
      double tau = s.effort[a] + h * rate;
      s.saturated[a] = std::abs(tau) >= p.max_effort;
      s.effort[a] = std::clamp(tau, -p.max_effort, p.max_effort);
      transmitted[a] = transmission_effort(a);
      // Friction efforts grow with extension and load.
      FrictionParameters f = p.friction_law;
      const double scale = 1 + p.extension_friction_gain_per_m * extension +
                           p.load_friction_gain_per_kg * m.payload_kg_;
      f.static_effort *= scale;
      f.coulomb_effort *= scale;
      static_limit[a] = f.static_effort;
      const bool braked = p.brake && cq == 0;
      if (!braked && p.brake && s.stuck[a] && !p.friction) s.stuck[a] = false;  // brake released
      locks[a] = braked || (p.friction && s.stuck[a]);
      double force = transmitted[a] + m.external_[a] - p.link_damping * v;
      if (p.friction && !locks[a]) force += sliding_friction(f, v);
      axis_force[a] = force;
    }
    m.apply_locks(locks);
    m.set_forces(axis_force);
    m.model_.system().realize(m.state_, SimTK::Stage::Acceleration);
    SimTK::Vector lock_forces;
    m.model_.upd_matter().findMotionForces(m.state_, lock_forces);
    const SimTK::Vector& udot = m.state_.getUDot();
    // Break-away: a stuck axis slides once the effort it needs to stay still
    // exceeds the static friction (the brake holds whatever it takes).
    for (std::size_t a = 0; a < kTwinAxes; ++a) {
      const AxisParameters& p = parameters_.axes[a];
      const bool braked = p.brake && drive_fraction(quantise_drive(m.command_[a])) == 0;
      if (!s.stuck[a] || braked) continue;
      double needed = 0;
      for (std::size_t j : m.axis_joints_[a]) {
        needed = std::max(needed, std::abs(lock_forces[m.model_.mobility(j)]));
      }
      if (needed > static_limit[a]) s.stuck[a] = false;
    }
    // Semi-implicit Euler: velocities first, positions with the new velocities.
    for (std::size_t a = 0; a < kTwinAxes; ++a) {
      const AxisParameters& p = parameters_.axes[a];
      if (!p.compliance) continue;
      const double accel =
          (s.effort[a] - p.motor_damping * s.motor_velocity[a] - transmitted[a]) / p.motor_inertia;
      s.motor_velocity[a] += h * accel;
      s.motor_position[a] += h * s.motor_velocity[a];
    }
    SimTK::Vector& u = m.state_.updU();
    for (std::size_t a = 0; a < kTwinAxes; ++a) {
      for (std::size_t j : m.axis_joints_[a]) {
        const SimTK::UIndex ui = m.model_.mobility(j);
        u[ui] = m.locked_[a] ? 0.0 : u[ui] + h * udot[ui];
      }
    }
    SimTK::Vector& q = m.state_.updQ();
    for (std::size_t j = 0; j < nq; ++j) {
      const auto& joint = m.model_.robot().joints[j];
      const int qi = m.model_.joint_body(j).getFirstQIndex(m.state_);
      const int ui = m.model_.mobility(j);
      q[qi] += h * u[ui];
      if (joint.type == JointType::kRevolute || joint.type == JointType::kPrismatic) {
        if (q[qi] < joint.lower) {
          q[qi] = joint.lower;
          u[ui] = std::max(0.0, u[ui]);  // inelastic end stop
        } else if (q[qi] > joint.upper) {
          q[qi] = joint.upper;
          u[ui] = std::min(0.0, u[ui]);
        }
      }
    }
    for (std::size_t a = 0; a < kTwinAxes; ++a) {
      const AxisParameters& p = parameters_.axes[a];
      const double v = m.velocity(a);
      // Backlash re-engagement: Newton's restitution, eq. 1.
      if (p.compliance && p.backlash) {
        const bool in_gap = std::abs(s.motor_position[a] - m.position(a)) < p.backlash_half_gap;
        if (s.in_gap[a] && !in_gap) {
          const ImpactVelocities after = restitution_impact(v, s.motor_velocity[a], link_inertia(a),
                                                            p.motor_inertia, p.restitution);
          m.set_velocity(a, after.link);
          s.motor_velocity[a] = after.motor;
          if (after.link != 0) s.stuck[a] = false;
        }
        s.in_gap[a] = in_gap;
      }
      // Stiction entry: the axis velocity reached or crossed zero.
      const double v_now = m.velocity(a);
      if (p.friction && !s.stuck[a] && old_velocity[a] != 0 && old_velocity[a] * v_now <= 0) {
        s.stuck[a] = true;
      }
      const double cq = drive_fraction(quantise_drive(m.command_[a]));
      if (std::abs(cq) > 0.05 && std::abs(v_now) < 0.02 * std::abs(cq) * p.max_speed) {
        s.stall_time_s[a] += h;
      } else {
        s.stall_time_s[a] = 0;
      }
    }
    s.time_s += h;
    for (std::size_t j = 0; j < nq; ++j) {
      s.q[j] = m.model_.joint_position(m.state_, j);
      s.u[j] = m.model_.joint_velocity(m.state_, j);
      if (!std::isfinite(s.q[j]) || !std::isfinite(s.u[j])) s.fault = true;
    }
  }
}

}  // namespace telecosim::plant
