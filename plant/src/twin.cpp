#include "telecosim/plant/twin.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "telecosim/plant/multibody_model.hpp"

namespace telecosim::plant {

namespace {

constexpr double kGravity = 9.80665;

/// Central inertia of a uniform box of mass m, in its own axes.
Eigen::Vector3d box_inertia(double m, const std::array<double, 3>& size) {
  const double x = size[0], y = size[1], z = size[2];
  return {m / 12 * (y * y + z * z), m / 12 * (x * x + z * z), m / 12 * (x * x + y * y)};
}

/// Mass properties of a uniform box of mass m with its centre at p (frame
/// H), about the origin of H, in H's axes.
SimTK::MassProperties box(double m, const std::array<double, 3>& size, const Eigen::Vector3d& p) {
  const Eigen::Vector3d I = box_inertia(m, size);
  const SimTK::Inertia central(I.x(), I.y(), I.z());
  const SimTK::Vec3 com(p.x(), p.y(), p.z());
  return SimTK::MassProperties(m, com, central.shiftFromMassCenter(com, m));
}

int direction(double command) { return command > 0 ? 1 : (command < 0 ? -1 : 0); }

/// The semi-implicit Euler step is stable for x'' + c x' + w^2 x = 0 when
/// w^2 h^2 + 2 c h < 4 (Jury's test on its update matrix). The twin asks for
/// 3.5, so that the modes it bounds rather than computes exactly (couplings,
/// a configuration nearby) stay stable too; a mode that fails names itself.
void check_mode(const std::string& what, double stiffness, double damping, double inertia,
                double h) {
  if (!(inertia > 0)) return;
  const double w2 = stiffness / inertia, c = damping / inertia;
  if (w2 * h * h + 2 * c * h <= 3.5) return;
  constexpr double kPi = 3.14159265358979323846;
  // The largest h with w^2 h^2 + 2 c h = 3.5.
  const double h_max = w2 > 0 ? (-c + std::sqrt(c * c + 3.5 * w2)) / w2 : 1.75 / c;
  throw std::runtime_error(what + " (" + std::to_string(std::sqrt(w2) / (2 * kPi)) + " Hz, " +
                           std::to_string(c) + " 1/s damping) needs physics_step_s below " +
                           std::to_string(h_max) + " s; it is " + std::to_string(h) + " s");
}

}  // namespace

class Twin::Impl {
 public:
  Impl(RobotDescription robot, const TwinParameters& p) : robot_(std::move(robot)), p_(p) {
    for (const AxisParameters& a : p.axes) {
      std::vector<std::size_t> joints;
      for (const std::string& j : a.joints) {
        const auto index = robot_.find_joint(j);
        if (!index) {
          throw std::runtime_error("axis '" + a.name + "' names joint '" + j +
                                   "', which the URDF does not have");
        }
        joints.push_back(*index);
      }
      axis_joints_.push_back(joints);
      // A pin triangle must not fold flat (zero lever arm) within the travel.
      const JointDescription& first = robot_.joints[joints[0]];
      if (a.actuator.pin_triangle && first.type == JointType::kRevolute) {
        constexpr double kPi = 3.14159265358979323846;
        const double low = a.actuator.angle_at_zero_rad + first.lower;
        const double high = a.actuator.angle_at_zero_rad + first.upper;
        if (low <= 0 || high >= kPi) {
          throw std::runtime_error("axis '" + a.name + "': its cylinder's pin angle runs from " +
                                   std::to_string(low) + " to " + std::to_string(high) +
                                   " rad over the joint's travel; it must stay in (0, pi)" +
                                   " (the lever arm vanishes at 0 and pi)");
        }
      }
    }
    if (!p.payload.link.empty()) {
      const auto link = robot_.find_link(p.payload.link);
      if (!link)
        throw std::runtime_error("payload link '" + p.payload.link + "' is not in the URDF");
      for (std::size_t j = 0; j < robot_.joints.size(); ++j) {
        if (robot_.joints[j].child_link == *link) cable_joint_ = j;
      }
      if (!cable_joint_ || robot_.joints[*cable_joint_].type != JointType::kPrismatic) {
        throw std::runtime_error("payload link '" + p.payload.link +
                                 "' must hang on a prismatic joint (the winch cable)");
      }
    }
    build(0.0);
  }

  /// (Re)build the Simbody system for a payload mass; the caller restores
  /// the state.
  void build(double payload_kg) {
    std::optional<HangingLoad> load;
    if (cable_joint_) {
      load = HangingLoad{};
      load->cable_joint = *cable_joint_;
      if (payload_kg > 0) {
        const JointDescription& cable = robot_.joints[*cable_joint_];
        load->payload_M_Hook = box(payload_kg, p_.payload.panel_size_m,
                                   p_.payload.hook_to_panel_centre_m * cable.axis_J);
      }
    }
    model_ = std::make_unique<MultibodyModel>(robot_, SimTK::Vec3(0, 0, -kGravity),
                                              std::vector<std::vector<std::size_t>>{}, load);
    state_ = model_->make_state();
    tree_.emplace(model_->tree());
    const int n = state_.getNU();
    mobility_forces_ = SimTK::Vector(n, 0.0);
    q_.setZero(n);
    u_.setZero(n);
    f_.setZero(n);
    udot_.setZero(n);
    lock_force_.setZero(n);
    locked_u_.assign(static_cast<std::size_t>(n), false);
    axis_locked_u_ = stop_locked_u_ = simbody_locked_u_ = locked_u_;
    joint_u_.clear();
    // A fixed joint has no mobility (-1; its weld's first index is another's).
    for (std::size_t j = 0; j < robot_.joints.size(); ++j) {
      joint_u_.push_back(robot_.joints[j].type == JointType::kFixed ? -1 : model_->mobility(j));
    }
    swing_u_ = model_->swing_body() ? model_->swing_body()->getFirstUIndex(state_) : -1;
    for (std::size_t k = 0; k < tree_->bodies().size(); ++k) {
      const int first = tree_->bodies()[k].first_mobility;
      if (first == swing_u_) swing_tree_body_ = k;
      if (cable_joint_ && first == joint_u_[*cable_joint_]) hook_tree_body_ = k;
    }
    locked_.fill(false);
    built_payload_kg_ = payload_kg;
    if (cable_joint_) hanging_ = hanging_body(payload_kg);
  }

  /// Mass, centre and inertia of what hangs on the cable (hook + panel), in
  /// the hook frame; the cable's pendulum parameters follow from them.
  struct Hanging {
    double mass_kg = 0;
    Eigen::Vector3d p_HoHcm_H = Eigen::Vector3d::Zero();
    Eigen::Matrix3d I_Hcm_H = Eigen::Matrix3d::Zero();
    /// The swing's two axes (the cable frame's x, then its y), in H.
    std::array<Eigen::Vector3d, 2> swing_axes_H;
  };
  Hanging hanging_body(double payload_kg) const {
    const JointDescription& cable = robot_.joints[*cable_joint_];
    const LinkDescription& hook = robot_.links[cable.child_link];
    const Eigen::Vector3d p_panel = p_.payload.hook_to_panel_centre_m * cable.axis_J;
    const Eigen::Matrix3d I_panel = box_inertia(payload_kg, p_.payload.panel_size_m).asDiagonal();
    Hanging h;
    h.mass_kg = hook.mass_kg + payload_kg;
    h.p_HoHcm_H = (hook.mass_kg * hook.p_LoLcm_L + payload_kg * p_panel) / h.mass_kg;
    auto shifted = [&](double m, const Eigen::Vector3d& c, const Eigen::Matrix3d& I) {
      const Eigen::Vector3d d = c - h.p_HoHcm_H;
      return Eigen::Matrix3d(
          I + m * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose()));
    };
    h.I_Hcm_H =
        shifted(hook.mass_kg, hook.p_LoLcm_L, hook.I_Lcm_L) + shifted(payload_kg, p_panel, I_panel);
    // The swing turns about the cable frame's x, then its y (MultibodyModel).
    const Eigen::Matrix3d R_JC =
        Eigen::Quaterniond::FromTwoVectors(-Eigen::Vector3d::UnitZ(), cable.axis_J)
            .toRotationMatrix();
    h.swing_axes_H = {R_JC.col(0), R_JC.col(1)};
    return h;
  }

  /// Viscous damping coefficients of the two swing angles for the damping
  /// ratio zeta of the small swing: c = 2 zeta sqrt(m g l I_pivot), with l
  /// the depth of the hanging centre of mass below the cable's top.
  std::array<double, 2> sway_damping(double cable_length) const {
    const JointDescription& cable = robot_.joints[*cable_joint_];
    // In the hook frame (= the cable frame up to a fixed turn about the
    // axis), the pivot is at -cable_length along the axis.
    const Eigen::Vector3d r = hanging_.p_HoHcm_H + cable_length * cable.axis_J;
    const double l = std::max(r.dot(cable.axis_J), 1e-3);
    std::array<double, 2> c{};
    const double m = hanging_.mass_kg;
    for (std::size_t k = 0; k < 2; ++k) {
      const Eigen::Vector3d& e = hanging_.swing_axes_H[k];
      const double I = e.dot(hanging_.I_Hcm_H * e) + m * l * l;
      c[k] = 2 * p_.payload.sway_damping_ratio * std::sqrt(m * kGravity * l * I);
    }
    return c;
  }

  RobotDescription robot_;
  const TwinParameters& p_;
  std::unique_ptr<MultibodyModel> model_;
  SimTK::State state_;
  std::vector<std::vector<std::size_t>> axis_joints_;
  std::optional<std::size_t> cable_joint_;
  Hanging hanging_;
  double built_payload_kg_ = 0;
  std::array<double, kTwinAxes> command_{};
  std::array<double, kTwinAxes> external_{};
  double payload_kg_ = 0;
  SimTK::Vector mobility_forces_;
  std::array<bool, kTwinAxes> locked_{};
  HydraulicReport hydraulics_;
  // The links' coordinates in Simbody's mobility order (u = qdot for every
  // mobilizer here), the forces on them and their accelerations: the step
  // works on these; Simbody's state is written from them where it is used.
  std::optional<TreeDynamics> tree_;
  TreeDynamics::Vector q_, u_, f_, udot_, lock_force_, mid_q_;
  /// Held mobilities: by an axis lock (stiction, brake), by an end stop, and
  /// the union the dynamics sees (Simbody's locks mirror it on the
  /// reference path).
  std::vector<bool> axis_locked_u_, stop_locked_u_, locked_u_, simbody_locked_u_;
  std::vector<int> joint_u_;
  int swing_u_ = -1;
  std::size_t swing_tree_body_ = 0, hook_tree_body_ = 0;  ///< with a cable
  /// Physics steps the fast path has used the current mass matrix for; a
  /// negative count asks for a new one.
  long mass_matrix_age_ = -1;

  double position(std::size_t axis) const {
    double q = 0;
    for (std::size_t j : axis_joints_[axis]) q += q_[joint_u_[j]];
    return q;
  }
  double velocity(std::size_t axis) const {
    double v = 0;
    for (std::size_t j : axis_joints_[axis]) v += u_[joint_u_[j]];
    return v;
  }
  void set_velocity(std::size_t axis, double v) {
    const double share = v / static_cast<double>(axis_joints_[axis].size());
    for (std::size_t j : axis_joints_[axis]) u_[joint_u_[j]] = share;
  }

  /// TwinState -> coordinates.
  void write(const TwinState& s) {
    for (std::size_t j = 0; j < s.q.size(); ++j) {
      if (joint_u_[j] < 0) continue;
      q_[joint_u_[j]] = s.q[j];
      u_[joint_u_[j]] = s.u[j];
    }
    if (swing_u_ >= 0) {
      for (std::size_t k = 0; k < 2; ++k) {
        q_[swing_u_ + static_cast<int>(k)] = s.swing_q[k];
        u_[swing_u_ + static_cast<int>(k)] = s.swing_u[k];
      }
    }
  }
  /// Coordinates -> TwinState; false if anything is not finite.
  bool read(TwinState& s) const {
    for (std::size_t j = 0; j < s.q.size(); ++j) {
      if (joint_u_[j] < 0) continue;
      s.q[j] = q_[joint_u_[j]];
      s.u[j] = u_[joint_u_[j]];
    }
    if (swing_u_ >= 0) {
      for (std::size_t k = 0; k < 2; ++k) {
        s.swing_q[k] = q_[swing_u_ + static_cast<int>(k)];
        s.swing_u[k] = u_[swing_u_ + static_cast<int>(k)];
      }
    }
    return q_.allFinite() && u_.allFinite();
  }
  /// Coordinates -> Simbody's state (for what Simbody computes).
  void sync_simbody() {
    for (int i = 0; i < q_.size(); ++i) {
      state_.updQ()[i] = q_[i];
      state_.updU()[i] = u_[i];
    }
  }

  /// Simbody's system at `s`, realised to `stage` (for its energies).
  const SimTK::MultibodySystem& realised(const TwinState& s, SimTK::Stage stage) {
    write(s);
    sync_simbody();
    model_->system().realize(state_, stage);
    return model_->system();
  }

  void apply_locks(const std::array<bool, kTwinAxes>& want) {
    for (std::size_t a = 0; a < kTwinAxes; ++a) {
      if (want[a] == locked_[a]) continue;
      if (want[a]) set_velocity(a, 0.0);
      for (std::size_t j : axis_joints_[a]) {
        axis_locked_u_[static_cast<std::size_t>(joint_u_[j])] = want[a];
      }
      locked_[a] = want[a];
    }
    merge_locks();
  }

  void merge_locks() {
    for (std::size_t i = 0; i < locked_u_.size(); ++i) {
      locked_u_[i] = axis_locked_u_[i] || stop_locked_u_[i];
    }
    if (p_.integration != Integration::kReference) return;
    for (std::size_t j = 0; j < joint_u_.size(); ++j) {
      if (joint_u_[j] < 0) continue;
      const auto i = static_cast<std::size_t>(joint_u_[j]);
      if (robot_.joints[j].type == JointType::kFixed || locked_u_[i] == simbody_locked_u_[i])
        continue;
      if (locked_u_[i]) {
        model_->joint_body(j).lockAt(state_, 0.0, SimTK::Motion::Velocity);
      } else {
        model_->joint_body(j).unlock(state_);
      }
      simbody_locked_u_[i] = locked_u_[i];
    }
  }

  /// Mobilities that hit an end stop in this step.
  std::vector<int> hits_;

  /// An inelastic impact at the end stops in hits_: the impulse along those
  /// mobilities that stops them, with the rest of the machine (what is not
  /// locked) taking its share of the momentum, Δu = -M_ff^-1 E λ with
  /// E^T (u + Δu) = 0. Zeroing the stopped velocities alone is not an impact
  /// of the coupled bodies: it can add kinetic energy, and did (a telescope
  /// hitting its stop set the hanging panel spinning).
  void inelastic_impact() {
    Eigen::MatrixXd M;
    if (p_.integration == Integration::kFast) {
      // At the impact's configuration (the held one is for the window);
      // the next step makes a new one for the rest of the window.
      tree_->update_kinematics(q_);
      tree_->update_mass_matrix();
      mass_matrix_age_ = -1;
      M = tree_->mass_matrix();
    } else {
      sync_simbody();
      model_->system().realize(state_, SimTK::Stage::Position);
      SimTK::Matrix Ms;
      model_->matter().calcM(state_, Ms);
      M.resize(Ms.nrow(), Ms.ncol());
      for (int r = 0; r < Ms.nrow(); ++r) {
        for (int c = 0; c < Ms.ncol(); ++c) M(r, c) = Ms(r, c);
      }
    }
    std::vector<int> free;
    for (int i = 0; i < u_.size(); ++i) {
      if (!locked_u_[static_cast<std::size_t>(i)]) free.push_back(i);
    }
    const auto nf = static_cast<Eigen::Index>(free.size());
    const auto nh = static_cast<Eigen::Index>(hits_.size());
    Eigen::MatrixXd M_ff(nf, nf), E = Eigen::MatrixXd::Zero(nf, nh);
    Eigen::VectorXd u_h(nh);
    for (Eigen::Index r = 0; r < nf; ++r) {
      for (Eigen::Index c = 0; c < nf; ++c) M_ff(r, c) = M(free[r], free[c]);
      for (Eigen::Index k = 0; k < nh; ++k) E(r, k) = free[r] == hits_[k] ? 1.0 : 0.0;
    }
    for (Eigen::Index k = 0; k < nh; ++k) u_h[k] = u_[hits_[k]];
    const Eigen::LLT<Eigen::MatrixXd> llt(M_ff);
    const Eigen::MatrixXd X = llt.solve(E);  // M_ff^-1 E
    const Eigen::VectorXd lambda = (E.transpose() * X).ldlt().solve(u_h);
    const Eigen::VectorXd du = -X * lambda;
    for (Eigen::Index r = 0; r < nf; ++r) u_[free[r]] += du[r];
    for (int i : hits_) u_[i] = 0;
  }

  /// End stops as one-sided constraints: a joint at a limit and not moving
  /// away is held for the step, so that what pushes it into the stop does
  /// not accelerate the rest of the machine (a clamp after the step would
  /// keep those reactions and pump energy into the swinging panel). A stop
  /// that would have to pull lets go, and the step is solved again.
  void dynamics_with_stops() {
    bool any = false;
    for (std::size_t j = 0; j < joint_u_.size(); ++j) {
      if (joint_u_[j] < 0) continue;
      const JointDescription& joint = robot_.joints[j];
      const auto i = static_cast<std::size_t>(joint_u_[j]);
      bool at_stop = false;
      if (joint.type == JointType::kRevolute || joint.type == JointType::kPrismatic) {
        at_stop = (q_[joint_u_[j]] <= joint.lower && u_[joint_u_[j]] <= 0) ||
                  (q_[joint_u_[j]] >= joint.upper && u_[joint_u_[j]] >= 0);
      }
      if (at_stop) u_[joint_u_[j]] = 0;
      stop_locked_u_[i] = at_stop;
      any = any || at_stop;
    }
    merge_locks();
    dynamics();
    if (!any) return;
    bool released = false;
    for (std::size_t j = 0; j < joint_u_.size(); ++j) {
      if (joint_u_[j] < 0) continue;
      const auto i = static_cast<std::size_t>(joint_u_[j]);
      if (!stop_locked_u_[i] || axis_locked_u_[i]) continue;
      const bool lower = q_[joint_u_[j]] <= robot_.joints[j].lower;
      const double push = lock_force_[joint_u_[j]];
      if ((lower && push < 0) || (!lower && push > 0)) {
        stop_locked_u_[i] = false;
        released = true;
      }
    }
    if (!released) return;
    merge_locks();
    dynamics();
  }

  /// udot_ and lock_force_ for the coordinates, forces f_ and locks.
  void dynamics() {
    if (p_.integration == Integration::kFast) {
      const long refresh = std::max(1L, std::lround(p_.mass_matrix_refresh_s / p_.physics_step_s));
      if (mass_matrix_age_ < 0 || mass_matrix_age_ >= refresh) {
        // At the configuration the window is expected to pass half-way (q
        // moving on at u): the held matrix's error is then second order in
        // the window instead of first.
        mid_q_ = q_ + (0.5 * static_cast<double>(refresh - 1) * p_.physics_step_s) * u_;
        tree_->update_kinematics(mid_q_);
        tree_->update_mass_matrix();
        mass_matrix_age_ = 0;
      }
      tree_->update_bias(q_, u_);
      ++mass_matrix_age_;
      tree_->accelerations(f_, locked_u_, udot_, lock_force_);
      return;
    }
    sync_simbody();
    for (int i = 0; i < f_.size(); ++i) mobility_forces_[i] = f_[i];
    model_->discrete_forces().setAllMobilityForces(state_, mobility_forces_);
    model_->system().realize(state_, SimTK::Stage::Acceleration);
    SimTK::Vector lock_forces;
    model_->upd_matter().findMotionForces(state_, lock_forces);
    for (int i = 0; i < f_.size(); ++i) {
      udot_[i] = state_.getUDot()[i];
      lock_force_[i] = -lock_forces[i];  // Simbody's sign: what the motion takes
    }
  }

  /// Mobility forces: `axis_force` on every joint of each axis (the power of
  /// an axis force F on the summed position is F times the summed velocity),
  /// plus the stiff spring-damper that keeps the sections of a multi-joint
  /// axis together (q_k = q_first), cheaper than a Simbody constraint, plus
  /// the cable's sway damping.
  void set_forces(const std::array<double, kTwinAxes>& axis_force) {
    f_.setZero();
    for (std::size_t a = 0; a < kTwinAxes; ++a) {
      const auto& joints = axis_joints_[a];
      for (std::size_t j : joints) f_[joint_u_[j]] += axis_force[a];
      const int first = joint_u_[joints[0]];
      for (std::size_t k = 1; k < joints.size(); ++k) {
        const int i = joint_u_[joints[k]];
        const double stretch = q_[i] - q_[first];
        const double rate = u_[i] - u_[first];
        const double f =
            -p_.section_coupling_stiffness * stretch - p_.section_coupling_damping * rate;
        f_[i] += f;
        f_[first] -= f;
      }
    }
    if (swing_u_ >= 0) {
      const auto c = sway_damping(q_[joint_u_[*cable_joint_]]);
      f_[swing_u_] = -c[0] * u_[swing_u_];
      f_[swing_u_ + 1] = -c[1] * u_[swing_u_ + 1];
    }
  }

  /// Swing angles that hang the cable vertically at the current positions.
  /// @pre the swing angles are 0.
  std::array<double, 2> hanging_swing() {
    const SimTK::MobilizedBody* swing = model_->swing_body();
    sync_simbody();
    model_->system().realize(state_, SimTK::Stage::Position);
    const SimTK::Rotation R_GF = swing->getParentMobilizedBody().getBodyRotation(state_) *
                                 swing->getInboardFrame(state_).R();
    // Rx(a) Ry(b) z = up expressed in F.
    const SimTK::Vec3 v = ~R_GF * SimTK::Vec3(0, 0, 1);
    return {std::atan2(-v[1], v[2]), std::asin(std::clamp(v[0], -1.0, 1.0))};
  }
};

Twin::Twin(RobotDescription robot, TwinParameters parameters) : parameters_(std::move(parameters)) {
  if (parameters_.axes.size() != kTwinAxes) {
    throw std::runtime_error("the twin needs parameters for its 7 axes");
  }
  // The motor side of each axis: its inertia on the transmission and the
  // oil column, damped by the motor and the valve.
  for (const AxisParameters& a : parameters_.axes) {
    if (!a.compliance) continue;
    check_mode("axis '" + a.name + "': the motor side on its transmission and oil column",
               a.stiffness + a.hydraulic_stiffness, a.motor_damping + a.hydraulic_damping,
               a.motor_inertia, parameters_.physics_step_s);
  }
  impl_ = std::make_unique<Impl>(std::move(robot), parameters_);
  state_.q.assign(impl_->robot_.joints.size(), 0.0);
  state_.u.assign(state_.q.size(), 0.0);
  set_configuration({}, 0.0);
}

Twin::~Twin() = default;

const RobotDescription& Twin::robot() const { return impl_->robot_; }
const HydraulicReport& Twin::hydraulics() const { return impl_->hydraulics_; }
bool Twin::has_cable() const { return impl_->cable_joint_.has_value(); }

double Twin::axis_position(std::size_t axis) const { return impl_->position(axis); }
double Twin::axis_velocity(std::size_t axis) const { return impl_->velocity(axis); }

double Twin::actuator_position(std::size_t axis) const {
  return parameters_.axes[axis].compliance ? state_.motor_position[axis] : axis_position(axis);
}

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
  if (m.built_payload_kg_ != m.payload_kg_) {
    m.build(m.payload_kg_);
    m.write(state_);
  }
  m.sync_simbody();
  m.model_->system().realize(m.state_, SimTK::Stage::Position);
  const SimTK::Vector per_joint = m.model_->holding_forces(m.state_, {});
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
  m.payload_kg_ = std::max(0.0, payload_kg);
  m.build(m.payload_kg_);
  state_ = TwinState{};
  state_.q.assign(m.robot_.joints.size(), 0.0);
  state_.u.assign(state_.q.size(), 0.0);
  for (std::size_t a = 0; a < kTwinAxes; ++a) {
    const double share = positions[a] / static_cast<double>(m.axis_joints_[a].size());
    for (std::size_t j : m.axis_joints_[a]) state_.q[j] = share;
  }
  m.write(state_);
  if (m.cable_joint_) {
    state_.swing_q = m.hanging_swing();
    m.write(state_);
  }
  // The link side at this configuration: each axis's transmission on the
  // inertia the links present to it, and the telescope's section couplings.
  for (std::size_t a = 0; a < kTwinAxes; ++a) {
    const AxisParameters& p = parameters_.axes[a];
    const double h = parameters_.physics_step_s;
    if (p.compliance) {
      // The two-inertia mode couples both sides: bound its rates by their
      // sum, w^2 <= (K + beta) / J_m + K / J_l (likewise the damping).
      const double jl = link_inertia(a);
      const double w2 = (p.stiffness + p.hydraulic_stiffness) / p.motor_inertia + p.stiffness / jl;
      const double c =
          (p.motor_damping + p.hydraulic_damping) / p.motor_inertia + p.link_damping / jl;
      check_mode("axis '" + p.name + "': the motor and the links on its transmission", w2, c, 1.0,
                 h);
    }
    const auto& joints = m.axis_joints_[a];
    if (joints.size() > 1) {
      // The sections against the first joint: each coupling's mode along
      // d = e_k - e_first is k d^T M^-1 d; the first joint carries all n - 1
      // of them, which raises the highest mode by up to n / 2 (equal
      // sections: 3k/m against 2k/m for n = 3). From the tree on either
      // integration (its M is Simbody's).
      TreeDynamics::Vector udot, lock_force;
      m.tree_->update(m.q_, m.u_);
      m.tree_->accelerations(m.f_, std::vector<bool>(m.locked_u_.size(), false), udot, lock_force);
      m.mass_matrix_age_ = -1;
      for (std::size_t k = 1; k < joints.size(); ++k) {
        TreeDynamics::Vector d = TreeDynamics::Vector::Zero(m.u_.size());
        d[m.joint_u_[joints[k]]] = 1;
        d[m.joint_u_[joints[0]]] = -1;
        const double n = 0.5 * static_cast<double>(joints.size());
        check_mode("axis '" + p.name + "': the coupling of joint '" +
                       m.robot_.joints[joints[k]].name + "'",
                   n * parameters_.section_coupling_stiffness,
                   n * parameters_.section_coupling_damping, m.tree_->effective_inertia(d), h);
      }
    }
  }
  const std::array<double, kTwinAxes> hold = holding_efforts();
  for (std::size_t a = 0; a < kTwinAxes; ++a) {
    const AxisParameters& p = parameters_.axes[a];
    // The load-holding valves hold up to the port relief.
    const double x = positions[a];
    const double limit_up =
        parameters_.pump.port_relief_pressure_Pa * p.actuator.displacement(x, 1);
    const double limit_down =
        parameters_.pump.port_relief_pressure_Pa * p.actuator.displacement(x, -1);
    state_.effort[a] = std::clamp(hold[a], -limit_down, limit_up);
    // Twist the transmission so that it carries the holding effort.
    const double gap = p.backlash ? p.backlash_half_gap : 0.0;
    const double twist = p.compliance ? state_.effort[a] / p.stiffness : 0.0;
    state_.motor_position[a] =
        positions[a] + twist + (twist != 0 ? std::copysign(gap, twist) : 0.0);
    state_.in_gap[a] = p.backlash && twist == 0;
    state_.holding_side[a] = state_.effort[a] > 0 ? 1 : (state_.effort[a] < 0 ? -1 : 0);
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
  impl_->write(state_);  // what the getters read before the next step
  // The Simbody locks are history (a lock holds the velocity it was set
  // at); the next step re-derives them from `stuck`, as a fresh twin does.
  impl_->apply_locks({});
}

double Twin::link_inertia(std::size_t axis) const {
  Impl& m = *impl_;
  // Response of the axis acceleration to a unit axis force, with this axis
  // free: two realizations of the constrained dynamics.
  const std::array<bool, kTwinAxes> locks = m.locked_;
  std::array<bool, kTwinAxes> free = locks;
  free[axis] = false;
  // apply_locks zeroes the velocity of what it locks: keep them.
  const TreeDynamics::Vector u = m.u_;
  m.apply_locks(free);
  double inertia = 0;
  if (parameters_.integration == Integration::kFast) {
    m.set_forces({});
    m.tree_->update(m.q_, m.u_);  // at this configuration
    m.tree_->accelerations(m.f_, m.locked_u_, m.udot_, m.lock_force_);
    m.mass_matrix_age_ = -1;
    TreeDynamics::Vector e = TreeDynamics::Vector::Zero(m.u_.size());
    for (std::size_t j : m.axis_joints_[axis]) e[m.joint_u_[j]] = 1;
    inertia = m.tree_->effective_inertia(e);
  } else {
    auto acceleration = [&](double force) {
      std::array<double, kTwinAxes> f{};
      f[axis] = force;
      m.set_forces(f);
      m.dynamics();
      double a = 0;
      for (std::size_t j : m.axis_joints_[axis]) a += m.udot_[m.joint_u_[j]];
      return a;
    };
    const double a0 = acceleration(0.0);
    inertia = 1.0 / (acceleration(1.0) - a0);
  }
  m.apply_locks(locks);
  m.u_ = u;
  return inertia;
}

double Twin::kinetic_energy() const {
  Impl& m = *impl_;
  double e = m.realised(state_, SimTK::Stage::Velocity).calcKineticEnergy(m.state_);
  for (std::size_t a = 0; a < kTwinAxes; ++a) {
    const AxisParameters& p = parameters_.axes[a];
    if (p.compliance) {
      e += 0.5 * p.motor_inertia * state_.motor_velocity[a] * state_.motor_velocity[a];
    }
  }
  return e;
}

double Twin::potential_energy() const {
  Impl& m = *impl_;
  double e = m.realised(state_, SimTK::Stage::Dynamics).calcPotentialEnergy(m.state_);
  for (std::size_t a = 0; a < kTwinAxes; ++a) {
    const auto& joints = m.axis_joints_[a];
    for (std::size_t k = 1; k < joints.size(); ++k) {
      const double d = state_.q[joints[k]] - state_.q[joints[0]];
      e += 0.5 * parameters_.section_coupling_stiffness * d * d;
    }
    const AxisParameters& p = parameters_.axes[a];
    if (!p.compliance) continue;
    const double gap = p.backlash ? p.backlash_half_gap : 0.0;
    const double twist = state_.motor_position[a] - axis_position(a);
    const double stretch = std::abs(twist) > gap ? twist - std::copysign(gap, twist) : 0.0;
    e += 0.5 * p.stiffness * stretch * stretch;
  }
  return e;
}

PayloadReport Twin::payload() const {
  Impl& m = *impl_;
  PayloadReport r;
  if (!m.cable_joint_) return r;
  m.write(state_);
  // The hook's body frame and the swing's frame C and inboard frame F, in
  // ground.
  Eigen::Isometry3d X_GHook;
  Eigen::Matrix3d R_GC, R_GF;
  if (parameters_.integration == Integration::kFast) {
    m.tree_->update_kinematics(m.q_);
    const TreeBody& swing = m.tree_->bodies()[m.swing_tree_body_];
    const Eigen::Isometry3d X_GC = m.tree_->pose_in_ground(m.swing_tree_body_);
    R_GC = X_GC.linear();
    R_GF = swing.parent < 0
               ? swing.X_PF.linear()
               : (m.tree_->pose_in_ground(static_cast<std::size_t>(swing.parent)) * swing.X_PF)
                     .linear();
    X_GHook =
        m.tree_->pose_in_ground(m.hook_tree_body_) * m.tree_->bodies()[m.hook_tree_body_].X_MB;
  } else {
    m.sync_simbody();
    m.model_->system().realize(m.state_, SimTK::Stage::Position);
    auto to_eigen = [](const SimTK::Rotation& R) {
      Eigen::Matrix3d e;
      for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) e(i, j) = R.asMat33()(i, j);
      }
      return e;
    };
    const SimTK::MobilizedBody& swing = *m.model_->swing_body();
    R_GC = to_eigen(swing.getBodyRotation(m.state_));
    R_GF = to_eigen(swing.getParentMobilizedBody().getBodyRotation(m.state_) *
                    swing.getInboardFrame(m.state_).R());
    const SimTK::Transform& X = m.model_->joint_body(*m.cable_joint_).getBodyTransform(m.state_);
    X_GHook.linear() = to_eigen(X.R());
    X_GHook.translation() = Eigen::Vector3d(X.p()[0], X.p()[1], X.p()[2]);
  }
  const JointDescription& cable = m.robot_.joints[*m.cable_joint_];
  const Eigen::Vector3d p_W = X_GHook * (m.p_.payload.hook_to_panel_centre_m * cable.axis_J);
  r.p_WPanel_W = {p_W.x(), p_W.y(), p_W.z()};
  // The cable hangs along -z of the swing frame; tilt it from the vertical
  // in the jib's heading (the swing's inboard frame x, made horizontal).
  const Eigen::Vector3d down = -R_GC.col(2);
  Eigen::Vector3d along(R_GF(0, 0), R_GF(1, 0), 0);
  if (along.norm() < 1e-9) along = Eigen::Vector3d::UnitX();  // jib vertical: any heading
  along.normalize();
  const Eigen::Vector3d across(-along.y(), along.x(), 0);
  r.sway_along_jib_rad = std::atan2(down.dot(along), -down.z());
  r.sway_across_jib_rad = std::atan2(down.dot(across), -down.z());
  return r;
}

void Twin::advance(long steps) {
  Impl& m = *impl_;
  const double h = parameters_.physics_step_s;
  const PumpParameters& pump = parameters_.pump;
  TwinState& s = state_;
  // A new payload mass (picked up or set down): the panel's body changes.
  if (m.built_payload_kg_ != m.payload_kg_) m.build(m.payload_kg_);
  // The coordinates mirror TwinState: write them once, then step on them.
  m.write(s);
  m.mass_matrix_age_ = -1;  // a new mass matrix at the start of every call
  // The drive as the gateway's int8 vector carries it (constant over the call).
  std::array<double, kTwinAxes> command{};
  for (std::size_t a = 0; a < kTwinAxes; ++a) {
    command[a] = drive_fraction(quantise_drive(m.command_[a]));
  }
  double extension = 0;
  for (long step = 0; step < steps && !s.fault; ++step) {
    extension = m.position(2);
    std::array<bool, kTwinAxes> locks{};
    std::array<double, kTwinAxes> axis_force{};
    std::array<double, kTwinAxes> transmitted{};
    std::array<double, kTwinAxes> old_velocity{};
    std::array<double, kTwinAxes> static_limit{};
    std::array<double, kTwinAxes> actuator_x{};
    std::array<ActuatorParameters::Displacements, kTwinAxes> k{};  ///< at actuator_x
    std::array<FlowDemand, kTwinAxes> demand{};
    std::array<double, kTwinAxes> actuator{};  ///< column effort + valve damping
    // The supply: every open valve's flow and load pressure.
    for (std::size_t a = 0; a < kTwinAxes; ++a) {
      const AxisParameters& p = parameters_.axes[a];
      actuator_x[a] = p.compliance ? s.motor_position[a] : m.position(a);
      k[a] = p.actuator.displacements(actuator_x[a]);
      const int dir = direction(command[a]);
      if (dir == 0) continue;
      demand[a].flow_m3_s = std::abs(command[a]) * p.actuator.valve_flow_m3_s;
      demand[a].load_pressure_Pa =
          load_pressure(pump, s.effort[a], dir, dir > 0 ? k[a].up : k[a].down);
    }
    m.hydraulics_.supply = share_flow(pump, demand.data(), demand.size());
    for (std::size_t a = 0; a < kTwinAxes; ++a) {
      const AxisParameters& p = parameters_.axes[a];
      const double v = m.velocity(a);
      old_velocity[a] = v;
      // Hydraulics: the oil column's effort follows the granted flow, up to
      // relief (eq. 4a as a consequence), rate-limited (4b).
      const int dir = direction(command[a]);
      const double k_up = k[a].up;
      const double k_down = k[a].down;
      const double k_in = dir >= 0 ? k_up : k_down;
      const double flow_speed = m.hydraulics_.supply.sharing * demand[a].flow_m3_s / k_in;
      const double v_motor = p.compliance ? s.motor_velocity[a] : v;
      const EffortStep e =
          step_effort(s.effort[a], dir, flow_speed, v_motor, p.hydraulic_stiffness, h,
                      pump.relief_pressure_Pa * k_in, p.max_effort_rate,
                      pump.port_relief_pressure_Pa * k_up, pump.port_relief_pressure_Pa * k_down);
      s.effort[a] = e.effort;
      s.saturated[a] = e.saturated;
      // The valve's damping of a flow mismatch; none while the relief passes
      // the flow (the actuator then gets what the column gives).
      const double flow_velocity = e.saturated ? v_motor : dir * flow_speed;
      actuator[a] = e.effort + p.hydraulic_damping * (flow_velocity - v_motor);
      m.hydraulics_.load_pressure_Pa[a] =
          std::abs(actuator[a]) / (actuator[a] >= 0 ? k_up : k_down);
      transmitted[a] = p.compliance ? transmission_effort(a) : actuator[a];
      // Friction efforts grow with extension and load.
      FrictionParameters f = p.friction_law;
      const double scale = 1 + p.extension_friction_gain_per_m * extension +
                           p.load_friction_gain_per_kg * m.payload_kg_;
      f.static_effort *= scale;
      f.coulomb_effort *= scale;
      static_limit[a] = f.static_effort;
      const bool braked = p.brake && command[a] == 0;
      if (!braked && p.brake && s.stuck[a] && !p.friction) s.stuck[a] = false;  // brake released
      locks[a] = braked || (p.friction && s.stuck[a]);
      double force = transmitted[a] + m.external_[a] - p.link_damping * v;
      if (p.friction && !locks[a]) force += sliding_friction(f, v);
      axis_force[a] = force;
    }
    m.apply_locks(locks);
    m.set_forces(axis_force);
    m.dynamics_with_stops();
    // Break-away: a stuck axis slides once the effort it needs to stay still
    // exceeds the static friction (the brake holds whatever it takes).
    for (std::size_t a = 0; a < kTwinAxes; ++a) {
      const AxisParameters& p = parameters_.axes[a];
      const bool braked = p.brake && command[a] == 0;
      if (!s.stuck[a] || braked) continue;
      double needed = 0;
      for (std::size_t j : m.axis_joints_[a]) {
        const int i = m.joint_u_[j];
        double f = std::abs(m.lock_force_[i]);
        if (m.stop_locked_u_[static_cast<std::size_t>(i)]) {
          // The stop takes what pushes into it; stiction only the rest.
          const bool lower = m.q_[i] <= m.robot_.joints[j].lower;
          f = lower ? std::max(0.0, -m.lock_force_[i]) : std::max(0.0, m.lock_force_[i]);
        }
        needed = std::max(needed, f);
      }
      if (needed > static_limit[a]) s.stuck[a] = false;
    }
    // Semi-implicit Euler: velocities first, positions with the new velocities.
    for (std::size_t a = 0; a < kTwinAxes; ++a) {
      const AxisParameters& p = parameters_.axes[a];
      if (!p.compliance) continue;
      const double accel =
          (actuator[a] - p.motor_damping * s.motor_velocity[a] - transmitted[a]) / p.motor_inertia;
      s.motor_velocity[a] += h * accel;
      // Over-centre valve (on the cylinders): lowering (moving against the
      // side whose load-holding valve carries the load), the outlet is
      // metered and the cylinder never runs ahead of the flow into its
      // inlet; the valve's back pressure is the effort that brakes it. The
      // side is the one latched while the valve was closed: once open, the
      // pump compresses the column towards dir within a few steps.
      const int dir = direction(command[a]);
      if (p.actuator.kind == ActuatorParameters::Kind::kCylinder && dir == 0 && s.effort[a] != 0) {
        s.holding_side[a] = s.effort[a] > 0 ? 1 : -1;
      }
      if (p.actuator.kind == ActuatorParameters::Kind::kCylinder && dir != 0 &&
          dir == -s.holding_side[a]) {
        const double limit = dir * m.hydraulics_.supply.sharing * demand[a].flow_m3_s /
                             (dir > 0 ? k[a].up : k[a].down);
        if (dir * (s.motor_velocity[a] - limit) > 0) {
          s.effort[a] += p.motor_inertia * (limit - s.motor_velocity[a]) / h;
          s.motor_velocity[a] = limit;
        }
      }
      s.motor_position[a] += h * s.motor_velocity[a];
    }
    // Every mobility (joints and the cable's swing; u = qdot for all of
    // them): u += h udot, then q += h u; locked joints stay still.
    TreeDynamics::Vector& u = m.u_;
    TreeDynamics::Vector& q = m.q_;
    u += h * m.udot_;
    for (std::size_t a = 0; a < kTwinAxes; ++a) {
      if (!m.locked_[a]) continue;
      for (std::size_t j : m.axis_joints_[a]) u[m.joint_u_[j]] = 0.0;
    }
    m.hits_.clear();
    for (std::size_t j = 0; j < s.q.size(); ++j) {
      if (m.joint_u_[j] < 0) continue;
      const auto& joint = m.robot_.joints[j];
      const int qi = m.joint_u_[j];
      const int ui = qi;
      q[qi] += h * u[ui];
      if (joint.type == JointType::kRevolute || joint.type == JointType::kPrismatic) {
        if (q[qi] < joint.lower) {
          q[qi] = joint.lower;
          if (u[ui] < 0) m.hits_.push_back(ui);
        } else if (q[qi] > joint.upper) {
          q[qi] = joint.upper;
          if (u[ui] > 0) m.hits_.push_back(ui);
        }
      }
    }
    if (!m.hits_.empty()) m.inelastic_impact();
    if (m.swing_u_ >= 0) {
      q[m.swing_u_] += h * u[m.swing_u_];
      q[m.swing_u_ + 1] += h * u[m.swing_u_ + 1];
    }
    for (std::size_t a = 0; a < kTwinAxes; ++a) {
      const AxisParameters& p = parameters_.axes[a];
      const double v = m.velocity(a);
      // Backlash re-engagement: Newton's restitution, eq. 1.
      if (p.compliance && p.backlash) {
        const bool in_gap = std::abs(s.motor_position[a] - m.position(a)) < p.backlash_half_gap;
        if (s.in_gap[a] && !in_gap) {
          // A link held by its end stop is a wall (J_l infinite): the motor
          // side bounces off it with the restitution.
          const double jl = link_inertia(a);
          const ImpactVelocities after =
              std::isfinite(jl)
                  ? restitution_impact(v, s.motor_velocity[a], jl, p.motor_inertia, p.restitution)
                  : ImpactVelocities{v,
                                     (1 + p.restitution) * v - p.restitution * s.motor_velocity[a]};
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
      // Stall: commanded but slower than 2 % of the valve's speed.
      const int dir = direction(command[a]);
      const double valve_speed =
          dir == 0 ? 0.0 : demand[a].flow_m3_s / (dir > 0 ? k[a].up : k[a].down);
      if (std::abs(command[a]) > 0.05 && std::abs(v_now) < 0.02 * valve_speed) {
        s.stall_time_s[a] += h;
      } else {
        s.stall_time_s[a] = 0;
      }
    }
    s.time_s += h;
    if (!m.read(s)) s.fault = true;
  }
}

}  // namespace telecosim::plant
