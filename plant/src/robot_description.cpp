#include "telecosim/plant/robot_description.hpp"

#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <stdexcept>

namespace telecosim::plant {
namespace {

Eigen::Isometry3d pose(const urdf::Pose& p) {
  double x, y, z, w;
  p.rotation.getQuaternion(x, y, z, w);  // urdfdom's order is (x, y, z, w)
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix();
  X.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return X;
}

[[noreturn]] void fail(const std::string& source, const std::string& why) {
  throw std::runtime_error(source + ": " + why);
}

}  // namespace

std::optional<std::size_t> RobotDescription::find_joint(const std::string& name) const {
  for (std::size_t i = 0; i < joints.size(); ++i) {
    if (joints[i].name == name) return i;
  }
  return std::nullopt;
}

std::optional<std::size_t> RobotDescription::find_link(const std::string& name) const {
  for (std::size_t i = 0; i < links.size(); ++i) {
    if (links[i].name == name) return i;
  }
  return std::nullopt;
}

std::vector<Eigen::Isometry3d> RobotDescription::link_poses(const std::vector<double>& q) const {
  std::vector<Eigen::Isometry3d> X(links.size(), Eigen::Isometry3d::Identity());
  for (std::size_t j = 0; j < joints.size(); ++j) {
    const JointDescription& joint = joints[j];
    Eigen::Isometry3d X_JL = Eigen::Isometry3d::Identity();
    const double value = j < q.size() ? q[j] : 0.0;
    if (joint.type == JointType::kPrismatic) {
      X_JL.translation() = value * joint.axis_J;
    } else if (joint.type != JointType::kFixed) {
      X_JL.linear() = Eigen::AngleAxisd(value, joint.axis_J).toRotationMatrix();
    }
    X[joint.child_link] = X[joint.parent_link] * joint.X_PJ * X_JL;
  }
  return X;
}

RobotDescription parse_urdf(const std::string& xml, const std::string& source) {
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(xml);
  if (!model) fail(source, "not a valid URDF (urdfdom could not parse it)");
  const urdf::LinkConstSharedPtr root = model->getRoot();
  if (!root) fail(source, "the URDF has no root link");
  RobotDescription robot;
  robot.name = model->getName();
  std::map<std::string, std::size_t> link_index;
  // Depth-first from the root: parents before children.
  std::function<void(const urdf::LinkConstSharedPtr&, std::optional<std::size_t>)> visit =
      [&](const urdf::LinkConstSharedPtr& link, std::optional<std::size_t> parent_joint) {
        LinkDescription l;
        l.name = link->name;
        l.parent_joint = parent_joint;
        if (link->inertial) {
          const Eigen::Isometry3d X_LI = pose(link->inertial->origin);
          const auto& i = link->inertial;
          Eigen::Matrix3d I;
          I << i->ixx, i->ixy, i->ixz, i->ixy, i->iyy, i->iyz, i->ixz, i->iyz, i->izz;
          l.mass_kg = i->mass;
          l.p_LoLcm_L = X_LI.translation();
          l.I_Lcm_L = X_LI.linear() * I * X_LI.linear().transpose();
          const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(l.I_Lcm_L);
          if (eig.eigenvalues().minCoeff() < -1e-9 * std::max(1.0, eig.eigenvalues().maxCoeff())) {
            fail(source, "link '" + l.name + "': inertia is not positive semi-definite");
          }
        }
        if (parent_joint && !(l.mass_kg > 0)) {
          fail(source, "link '" + l.name +
                           "' has no positive mass: a moving link needs an "
                           "<inertial> with mass > 0");
        }
        const std::size_t index = robot.links.size();
        link_index[l.name] = index;
        robot.links.push_back(l);
        for (const urdf::JointSharedPtr& j : link->child_joints) {
          JointDescription d;
          d.name = j->name;
          switch (j->type) {
            case urdf::Joint::REVOLUTE:
              d.type = JointType::kRevolute;
              break;
            case urdf::Joint::CONTINUOUS:
              d.type = JointType::kContinuous;
              break;
            case urdf::Joint::PRISMATIC:
              d.type = JointType::kPrismatic;
              break;
            case urdf::Joint::FIXED:
              d.type = JointType::kFixed;
              break;
            default:
              fail(source, "joint '" + d.name +
                               "': type not supported (revolute, continuous, "
                               "prismatic or fixed)");
          }
          d.parent_link = index;
          d.X_PJ = pose(j->parent_to_joint_origin_transform);
          d.axis_J = Eigen::Vector3d(j->axis.x, j->axis.y, j->axis.z);
          if (d.type != JointType::kFixed) {
            if (d.axis_J.norm() < 1e-12) fail(source, "joint '" + d.name + "' has a zero axis");
            d.axis_J.normalize();
          }
          if (j->limits) {
            d.lower = j->limits->lower;
            d.upper = j->limits->upper;
            d.effort_limit = j->limits->effort;
            d.velocity_limit = j->limits->velocity;
          }
          const std::size_t joint_index = robot.joints.size();
          robot.joints.push_back(d);
          const urdf::LinkConstSharedPtr child = model->getLink(j->child_link_name);
          robot.joints[joint_index].child_link = robot.links.size();
          visit(child, joint_index);
        }
      };
  visit(root, std::nullopt);
  return robot;
}

RobotDescription load_urdf(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot open the URDF");
  std::stringstream text;
  text << in.rdbuf();
  return parse_urdf(text.str(), file.string());
}

}  // namespace telecosim::plant
