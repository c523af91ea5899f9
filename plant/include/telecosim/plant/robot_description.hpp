#pragma once
/// @file
/// A URDF robot as plain data (no Simbody inside): links with their
/// inertials, joints with their origins and axes, in parent-before-child
/// order. Read with urdfdom; everything the twin needs from the URDF.
///
/// Frames (URDF conventions): each link has a frame L; a joint's origin is
/// the pose X_PJ of its frame J in the parent link frame P; at q = 0 the child
/// link frame coincides with J; a revolute joint rotates, a prismatic joint
/// translates, along `axis` expressed in J. A link's inertial is its mass, the
/// pose of its centre-of-mass frame in L, and its inertia about the centre of
/// mass in that frame.

#include <Eigen/Geometry>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace telecosim::plant {

struct LinkDescription {
  std::string name;
  double mass_kg = 0;
  Eigen::Vector3d p_LoLcm_L = Eigen::Vector3d::Zero();  ///< centre of mass in L
  Eigen::Matrix3d I_Lcm_L = Eigen::Matrix3d::Zero();    ///< inertia about it, in L axes
  std::optional<std::size_t> parent_joint;              ///< none for the root
};

enum class JointType { kRevolute, kContinuous, kPrismatic, kFixed };

struct JointDescription {
  std::string name;
  JointType type = JointType::kFixed;
  std::size_t parent_link = 0;
  std::size_t child_link = 0;
  Eigen::Isometry3d X_PJ = Eigen::Isometry3d::Identity();  ///< joint frame in the parent link
  Eigen::Vector3d axis_J = Eigen::Vector3d::UnitZ();       ///< unit vector
  double lower = 0;  ///< position limits [rad or m] (none for continuous/fixed)
  double upper = 0;
  double effort_limit = 0;    ///< [N.m or N], 0 = not given
  double velocity_limit = 0;  ///< [rad/s or m/s], 0 = not given
};

struct RobotDescription {
  std::string name;
  std::vector<LinkDescription> links;    ///< links[0] is the root
  std::vector<JointDescription> joints;  ///< parents before children

  [[nodiscard]] std::optional<std::size_t> find_joint(const std::string& name) const;
  [[nodiscard]] std::optional<std::size_t> find_link(const std::string& name) const;
  [[nodiscard]] bool is_movable(const JointDescription& j) const {
    return j.type != JointType::kFixed;
  }

  /// Pose of every link frame in the root frame for joint positions q (one
  /// per joint, fixed joints ignored): the direct composition of the URDF
  /// transforms, X_RL = X_RP X_PJ X_JL(q).
  [[nodiscard]] std::vector<Eigen::Isometry3d> link_poses(const std::vector<double>& q) const;
};

/// Parse a URDF file. @throws std::runtime_error naming the file and the
///   problem: unreadable or malformed XML, no single root, a joint type the
///   twin does not support (floating, planar), a zero axis, a non-root link
///   without positive mass (massless leaf links would make the dynamics
///   singular), an inertia that is not positive semi-definite.
[[nodiscard]] RobotDescription load_urdf(const std::filesystem::path& file);

/// The same from URDF text (`source` names it in messages).
[[nodiscard]] RobotDescription parse_urdf(const std::string& xml, const std::string& source);

}  // namespace telecosim::plant
