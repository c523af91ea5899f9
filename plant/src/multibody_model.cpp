#include "telecosim/plant/multibody_model.hpp"

#include <stdexcept>

namespace telecosim::plant {
namespace {

SimTK::Rotation to_simtk(const Eigen::Matrix3d& R) {
  SimTK::Mat33 m;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) m(i, j) = R(i, j);
  }
  return SimTK::Rotation(m, true);
}

SimTK::Vec3 to_simtk(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

SimTK::Transform to_simtk(const Eigen::Isometry3d& X) {
  return SimTK::Transform(to_simtk(Eigen::Matrix3d(X.linear())),
                          to_simtk(Eigen::Vector3d(X.translation())));
}

/// The rotation that takes `native` (a unit coordinate axis) onto `axis`.
Eigen::Matrix3d align(const Eigen::Vector3d& native, const Eigen::Vector3d& axis) {
  return Eigen::Quaterniond::FromTwoVectors(native, axis).toRotationMatrix();
}

SimTK::MassProperties mass_properties(const LinkDescription& l) {
  // Simbody: inertia about the body origin; shift from the centre of mass.
  SimTK::Mat33 I;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) I(i, j) = l.I_Lcm_L(i, j);
  }
  const SimTK::Vec3 com = to_simtk(l.p_LoLcm_L);
  const SimTK::Inertia about_com(
      SimTK::SymMat33(I(0, 0), I(1, 0), I(1, 1), I(2, 0), I(2, 1), I(2, 2)));
  return SimTK::MassProperties(l.mass_kg, com, about_com.shiftFromMassCenter(com, l.mass_kg));
}

Eigen::Isometry3d to_eigen(const SimTK::Transform& X) {
  Eigen::Isometry3d r = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) r.linear()(i, j) = X.R().asMat33()(i, j);
    r.translation()[i] = X.p()[i];
  }
  return r;
}

/// Mass, centre and central inertia of a part, in some frame.
struct Part {
  double mass = 0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  Eigen::Matrix3d I_com = Eigen::Matrix3d::Zero();
};

/// A Simbody body's mass properties re-expressed through X_AB (body B in A).
Part part_in(const SimTK::MassProperties& mp, const Eigen::Isometry3d& X_AB) {
  Part p;
  p.mass = mp.getMass();
  if (p.mass == 0) return p;
  const SimTK::Inertia central = mp.getInertia().shiftToMassCenter(mp.getMassCenter(), p.mass);
  Eigen::Matrix3d I;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) I(i, j) = central.toMat33()(i, j);
  }
  const SimTK::Vec3& c = mp.getMassCenter();
  p.com = X_AB * Eigen::Vector3d(c[0], c[1], c[2]);
  p.I_com = X_AB.linear() * I * X_AB.linear().transpose();
  return p;
}

/// Two parts as one (parallel-axis theorem about the joint centre of mass).
Part merged(const Part& a, const Part& b) {
  if (b.mass == 0) return a;
  if (a.mass == 0) return b;
  Part r;
  r.mass = a.mass + b.mass;
  r.com = (a.mass * a.com + b.mass * b.com) / r.mass;
  auto shifted = [&](const Part& p) {
    const Eigen::Vector3d d = p.com - r.com;
    return Eigen::Matrix3d(
        p.I_com + p.mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose()));
  };
  r.I_com = shifted(a) + shifted(b);
  return r;
}

}  // namespace

MultibodyModel::MultibodyModel(RobotDescription robot, const SimTK::Vec3& g_W,
                               const std::vector<std::vector<std::size_t>>& coupled_joints,
                               const std::optional<HangingLoad>& load)
    : robot_(std::move(robot)), g_W_(g_W), matter_(system_), forces_(system_) {
  if (load && (load->cable_joint >= robot_.joints.size() ||
               robot_.joints[load->cable_joint].type != JointType::kPrismatic)) {
    throw std::invalid_argument("the hanging load's cable joint must be a prismatic joint");
  }
  link_bodies_.assign(robot_.links.size(), SimTK::GroundIndex);
  joint_bodies_.assign(robot_.joints.size(), SimTK::GroundIndex);
  for (std::size_t j = 0; j < robot_.joints.size(); ++j) {
    const JointDescription& joint = robot_.joints[j];
    const SimTK::MobilizedBody& parent = matter_.getMobilizedBody(link_bodies_[joint.parent_link]);
    const SimTK::Body::Rigid body(mass_properties(robot_.links[joint.child_link]));
    SimTK::MobilizedBodyIndex index;
    switch (joint.type) {
      case JointType::kRevolute:
      case JointType::kContinuous: {
        const Eigen::Matrix3d R = align(Eigen::Vector3d::UnitZ(), joint.axis_J);
        Eigen::Isometry3d X_PF = joint.X_PJ;
        X_PF.linear() = X_PF.linear() * R;
        SimTK::MobilizedBody::Pin pin(const_cast<SimTK::MobilizedBody&>(parent), to_simtk(X_PF),
                                      body, SimTK::Transform(to_simtk(R), SimTK::Vec3(0)));
        index = pin.getMobilizedBodyIndex();
        break;
      }
      case JointType::kPrismatic: {
        const Eigen::Matrix3d R = align(Eigen::Vector3d::UnitX(), joint.axis_J);
        Eigen::Isometry3d X_PF = joint.X_PJ;
        X_PF.linear() = X_PF.linear() * R;
        const SimTK::MobilizedBody* slide_parent = &parent;
        if (load && load->cable_joint == j) {
          // Cable frame C: the joint frame turned so that -z_C is the axis;
          // it swings on the Universal, and the joint slides in it.
          const Eigen::Matrix3d R_JC = align(-Eigen::Vector3d::UnitZ(), joint.axis_J);
          Eigen::Isometry3d X_PC = joint.X_PJ;
          X_PC.linear() = X_PC.linear() * R_JC;
          SimTK::MobilizedBody::Universal swing(const_cast<SimTK::MobilizedBody&>(parent),
                                                to_simtk(X_PC), SimTK::Body::Massless(),
                                                SimTK::Transform());
          swing_ = swing.getMobilizedBodyIndex();
          slide_parent = &matter_.getMobilizedBody(swing_);
          X_PF = Eigen::Isometry3d::Identity();
          X_PF.linear() = R_JC.transpose() * R;
        }
        SimTK::MobilizedBody::Slider slider(const_cast<SimTK::MobilizedBody&>(*slide_parent),
                                            to_simtk(X_PF), body,
                                            SimTK::Transform(to_simtk(R), SimTK::Vec3(0)));
        index = slider.getMobilizedBodyIndex();
        if (load && load->cable_joint == j && load->payload_M_Hook.getMass() > 0) {
          SimTK::MobilizedBody::Weld panel(slider, SimTK::Transform(),
                                           SimTK::Body::Rigid(load->payload_M_Hook),
                                           SimTK::Transform());
          payload_ = panel.getMobilizedBodyIndex();
        }
        break;
      }
      case JointType::kFixed: {
        SimTK::MobilizedBody::Weld weld(const_cast<SimTK::MobilizedBody&>(parent),
                                        to_simtk(joint.X_PJ), body, SimTK::Transform());
        index = weld.getMobilizedBodyIndex();
        break;
      }
    }
    joint_bodies_[j] = index;
    link_bodies_[joint.child_link] = index;
  }
  for (const std::vector<std::size_t>& group : coupled_joints) {
    for (std::size_t k = 1; k < group.size(); ++k) {
      // f(q_first, q_k) = q_k - q_first = 0
      SimTK::Vector coefficients(3);
      coefficients[0] = -1;
      coefficients[1] = 1;
      coefficients[2] = 0;
      SimTK::Array_<SimTK::MobilizedBodyIndex> bodies{joint_bodies_[group[0]],
                                                      joint_bodies_[group[k]]};
      SimTK::Array_<SimTK::MobilizerQIndex> coordinates{SimTK::MobilizerQIndex(0),
                                                        SimTK::MobilizerQIndex(0)};
      SimTK::Constraint::CoordinateCoupler(matter_, new SimTK::Function::Linear(coefficients),
                                           bodies, coordinates);
    }
  }
  SimTK::Force::UniformGravity(forces_, matter_, g_W_);
  discrete_ = std::make_unique<SimTK::Force::DiscreteForces>(forces_, matter_);
  system_.realizeTopology();
  const SimTK::State& s = system_.getDefaultState();
  joint_u_.resize(robot_.joints.size());
  for (std::size_t j = 0; j < robot_.joints.size(); ++j) {
    joint_u_[j] = matter_.getMobilizedBody(joint_bodies_[j]).getFirstUIndex(s);
  }
}

SimTK::State MultibodyModel::make_state() {
  SimTK::State s = system_.getDefaultState();
  system_.realize(s, SimTK::Stage::Position);
  return s;
}

double MultibodyModel::joint_position(const SimTK::State& s, std::size_t joint) const {
  return joint_body(joint).getOneQ(s, SimTK::MobilizerQIndex(0));
}

void MultibodyModel::set_joint_position(SimTK::State& s, std::size_t joint, double value) const {
  joint_body(joint).setOneQ(s, SimTK::MobilizerQIndex(0), value);
}

double MultibodyModel::joint_velocity(const SimTK::State& s, std::size_t joint) const {
  return joint_body(joint).getOneU(s, SimTK::MobilizerUIndex(0));
}

void MultibodyModel::set_joint_velocity(SimTK::State& s, std::size_t joint, double value) const {
  joint_body(joint).setOneU(s, SimTK::MobilizerUIndex(0), value);
}

SimTK::Vector_<SimTK::SpatialVec> MultibodyModel::gravity_body_forces(const SimTK::State& s) const {
  SimTK::Vector_<SimTK::SpatialVec> f(matter_.getNumBodies(),
                                      SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0)));
  for (SimTK::MobilizedBodyIndex b(1); b < matter_.getNumBodies(); ++b) {
    const SimTK::MobilizedBody& body = matter_.getMobilizedBody(b);
    const SimTK::MassProperties& mp = body.getBodyMassProperties(s);
    const SimTK::Vec3 r_G = body.getBodyRotation(s) * mp.getMassCenter();
    const SimTK::Vec3 F = mp.getMass() * g_W_;
    f[b] = SimTK::SpatialVec(r_G % F, F);
  }
  return f;
}

SimTK::Vector MultibodyModel::holding_forces(
    const SimTK::State& s, const SimTK::Vector_<SimTK::SpatialVec>& extra_body_forces) const {
  SimTK::Vector_<SimTK::SpatialVec> body_forces = gravity_body_forces(s);
  if (extra_body_forces.size() == body_forces.size()) body_forces += extra_body_forces;
  // Residual of M udot + C(u) - applied at u = 0, udot = 0: minus the applied
  // generalised forces, i.e. what the actuators must supply to hold still.
  SimTK::Vector residual;
  SimTK::State still = s;
  still.updU() = 0;
  system_.realize(still, SimTK::Stage::Velocity);
  matter_.calcResidualForceIgnoringConstraints(still, SimTK::Vector(still.getNU(), 0.0),
                                               body_forces, SimTK::Vector(still.getNU(), 0.0),
                                               residual);
  SimTK::Vector per_joint(static_cast<int>(robot_.joints.size()), 0.0);
  for (std::size_t j = 0; j < robot_.joints.size(); ++j) {
    if (robot_.joints[j].type != JointType::kFixed)
      per_joint[static_cast<int>(j)] = residual[joint_u_[j]];
  }
  return per_joint;
}

TreeDynamics MultibodyModel::tree() const {
  const SimTK::State& state = system_.getDefaultState();
  // Each Simbody body lives in one tree body's frame (its own M frame, or
  // the frame of the body it is welded to): where, and through which X.
  const int count = matter_.getNumBodies();
  std::vector<int> owner(static_cast<std::size_t>(count), -1);
  std::vector<Eigen::Isometry3d> X_OwnerB(static_cast<std::size_t>(count),
                                          Eigen::Isometry3d::Identity());
  std::vector<TreeBody> bodies;
  std::vector<Part> parts;
  for (SimTK::MobilizedBodyIndex i(1); i < count; ++i) {
    const SimTK::MobilizedBody& b = matter_.getMobilizedBody(i);
    const auto parent =
        static_cast<std::size_t>(b.getParentMobilizedBody().getMobilizedBodyIndex());
    const Eigen::Isometry3d X_OwnerF = X_OwnerB[parent] * to_eigen(b.getDefaultInboardFrame());
    const Eigen::Isometry3d X_MB = to_eigen(b.getDefaultOutboardFrame()).inverse();
    const auto k = static_cast<std::size_t>(i);
    if (SimTK::MobilizedBody::Weld::isInstanceOf(b)) {
      owner[k] = owner[parent];
      X_OwnerB[k] = X_OwnerF * X_MB;
      if (owner[k] >= 0) {
        auto& p = parts[static_cast<std::size_t>(owner[k])];
        p = merged(p, part_in(b.getDefaultMassProperties(), X_OwnerB[k]));
      }
      continue;
    }
    TreeBody t;
    if (SimTK::MobilizedBody::Pin::isInstanceOf(b)) {
      t.kind = MobilizerKind::kPin;
    } else if (SimTK::MobilizedBody::Slider::isInstanceOf(b)) {
      t.kind = MobilizerKind::kSlider;
    } else if (SimTK::MobilizedBody::Universal::isInstanceOf(b)) {
      t.kind = MobilizerKind::kUniversal;
    } else {
      throw std::logic_error("the fast dynamics has no mobilizer like body " +
                             std::to_string(static_cast<int>(i)) + "'s");
    }
    t.parent = owner[parent];
    t.first_mobility = b.getFirstUIndex(state);
    t.X_PF = X_OwnerF;
    t.X_MB = X_MB;
    owner[k] = static_cast<int>(bodies.size());
    X_OwnerB[k] = X_MB;
    bodies.push_back(t);
    parts.push_back(part_in(b.getDefaultMassProperties(), X_MB));
  }
  for (std::size_t k = 0; k < bodies.size(); ++k) {
    bodies[k].mass_kg = parts[k].mass;
    bodies[k].p_BoBcm_B = parts[k].com;
    bodies[k].I_Bcm_B = parts[k].I_com;
  }
  return TreeDynamics(std::move(bodies), Eigen::Vector3d(g_W_[0], g_W_[1], g_W_[2]));
}

}  // namespace telecosim::plant
