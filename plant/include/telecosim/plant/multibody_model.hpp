#pragma once
/// @file
/// A RobotDescription built as a Simbody multibody system with gravity.
///
/// URDF -> Simbody mapping (cf. Simbody's URDFReader example):
/// - the root link is Ground (the machine stands on its outriggers);
/// - revolute and continuous joints become MobilizedBody::Pin, prismatic
///   ones MobilizedBody::Slider, fixed ones MobilizedBody::Weld;
/// - a Pin turns about the z axis and a Slider moves along the x axis of its
///   F and M frames, so both frames are the joint frame rotated by R_JF, the
///   rotation that takes that native axis onto the URDF axis:
///   X_PF = X_PJ R_JF and X_BM = R_JF; at q = 0 the child frame is the joint
///   frame, and q is the URDF joint position (angle or displacement);
/// - Simbody wants the inertia about the body origin: the URDF inertia about
///   the centre of mass is shifted by the parallel-axis theorem.
///
/// Any translation unit that includes Simbody headers must be compiled
/// without NDEBUG (Debian's Simbody is built without it and its State
/// layout depends on it): plant/CMakeLists.txt does this.

#include <Simbody.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "telecosim/plant/robot_description.hpp"
#include "telecosim/plant/tree_dynamics.hpp"

namespace telecosim::plant {

/// A hanging load: a cable that swings about the top of a prismatic joint
/// (the winch) and a body welded to the hook at its end.
struct HangingLoad {
  /// The prismatic joint whose travel is the cable length. A Universal
  /// mobilizer (rotation about x, then about the new y, of the joint frame
  /// turned so that its -z is the joint axis) carries a massless cable frame
  /// at the joint's origin; the joint slides along that frame's -z. At zero
  /// swing the model is the URDF's.
  std::size_t cable_joint = 0;
  /// Welded to the joint's child link (the hook); mass 0 = none.
  SimTK::MassProperties payload_M_Hook{0, SimTK::Vec3(0), SimTK::Inertia(0)};
};

class MultibodyModel {
 public:
  /// @param g_W gravity in the world (root) frame [m/s^2].
  /// @param coupled_joints groups of joints that move together: for each
  ///   group, constraints q_k = q_first (CoordinateCoupler) for the others.
  /// @param load optional swinging cable and payload (HangingLoad).
  /// @throws std::invalid_argument if the load's joint is not prismatic.
  explicit MultibodyModel(RobotDescription robot, const SimTK::Vec3& g_W = {0, 0, -9.80665},
                          const std::vector<std::vector<std::size_t>>& coupled_joints = {},
                          const std::optional<HangingLoad>& load = std::nullopt);
  MultibodyModel(const MultibodyModel&) = delete;
  MultibodyModel& operator=(const MultibodyModel&) = delete;

  [[nodiscard]] const RobotDescription& robot() const { return robot_; }
  [[nodiscard]] SimTK::MultibodySystem& system() { return system_; }
  [[nodiscard]] const SimTK::SimbodyMatterSubsystem& matter() const { return matter_; }
  [[nodiscard]] SimTK::SimbodyMatterSubsystem& upd_matter() { return matter_; }
  [[nodiscard]] SimTK::GeneralForceSubsystem& forces() { return forces_; }
  [[nodiscard]] const SimTK::Vec3& gravity() const { return g_W_; }
  /// Mobility and body forces set before each realization (actuators,
  /// friction, payload).
  [[nodiscard]] const SimTK::Force::DiscreteForces& discrete_forces() const { return *discrete_; }

  /// The mobilized body of URDF joint `joint` (its child link).
  [[nodiscard]] const SimTK::MobilizedBody& joint_body(std::size_t joint) const {
    return matter_.getMobilizedBody(joint_bodies_[joint]);
  }
  /// The mobilized body carrying URDF link `link` (Ground for the root).
  [[nodiscard]] const SimTK::MobilizedBody& link_body(std::size_t link) const {
    return matter_.getMobilizedBody(link_bodies_[link]);
  }

  /// A default state after realizeTopology (every joint at 0).
  [[nodiscard]] SimTK::State make_state();

  /// Joint position (angle [rad] or displacement [m]) of a movable joint.
  [[nodiscard]] double joint_position(const SimTK::State& s, std::size_t joint) const;
  void set_joint_position(SimTK::State& s, std::size_t joint, double value) const;
  [[nodiscard]] double joint_velocity(const SimTK::State& s, std::size_t joint) const;
  void set_joint_velocity(SimTK::State& s, std::size_t joint, double value) const;

  /// Generalised forces [N.m or N per joint] that hold the robot still at the
  /// state's positions against gravity, plus `extra_body_forces` (Ground
  /// frame, about each body origin). @pre realized to Position.
  [[nodiscard]] SimTK::Vector holding_forces(
      const SimTK::State& s, const SimTK::Vector_<SimTK::SpatialVec>& extra_body_forces) const;

  /// Gravity on every body as Simbody body forces (moment about the body
  /// origin, force), in Ground. @pre realized to Position.
  [[nodiscard]] SimTK::Vector_<SimTK::SpatialVec> gravity_body_forces(const SimTK::State& s) const;

  /// The same tree for the fast joint-space dynamics: one TreeBody per
  /// mobilized body that moves (welded bodies merged into their parent),
  /// mobilities in Simbody's order, the default mass properties.
  [[nodiscard]] TreeDynamics tree() const;

  /// Map a per-joint vector (URDF joint order) to Simbody mobility order.
  [[nodiscard]] SimTK::UIndex mobility(std::size_t joint) const { return joint_u_[joint]; }

  /// The cable's swing mobilizer (two angles, u = qdot) if there is a
  /// HangingLoad; its frame F is fixed on the cable joint's parent.
  [[nodiscard]] const SimTK::MobilizedBody* swing_body() const {
    return swing_.isValid() ? &matter_.getMobilizedBody(swing_) : nullptr;
  }
  /// The payload body welded to the hook, if it has mass.
  [[nodiscard]] const SimTK::MobilizedBody* payload_body() const {
    return payload_.isValid() ? &matter_.getMobilizedBody(payload_) : nullptr;
  }

 private:
  RobotDescription robot_;
  SimTK::Vec3 g_W_;
  SimTK::MultibodySystem system_;
  SimTK::SimbodyMatterSubsystem matter_;
  SimTK::GeneralForceSubsystem forces_;
  std::vector<SimTK::MobilizedBodyIndex> link_bodies_;
  std::vector<SimTK::MobilizedBodyIndex> joint_bodies_;
  std::vector<SimTK::UIndex> joint_u_;
  SimTK::MobilizedBodyIndex swing_;
  SimTK::MobilizedBodyIndex payload_;
  std::unique_ptr<SimTK::Force::DiscreteForces> discrete_;
};

}  // namespace telecosim::plant
