// The Simbody model built from the URDF against a direct evaluation of the
// URDF (transform composition and Newtonian statics written out here).
// C++17: this file includes Simbody headers.
#include "telecosim/plant/multibody_model.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <random>

namespace telecosim::plant {
namespace {

const RobotDescription& telehandler() {
  static const RobotDescription robot = load_urdf(TELECOSIM_TELEHANDLER_URDF);
  return robot;
}

std::vector<double> random_pose(const RobotDescription& robot, std::mt19937& rng) {
  std::vector<double> q(robot.joints.size(), 0.0);
  for (std::size_t j = 0; j < q.size(); ++j) {
    const JointDescription& joint = robot.joints[j];
    double lo = joint.lower, hi = joint.upper;
    if (joint.type == JointType::kContinuous) {
      lo = -3.14159;
      hi = 3.14159;
    }
    q[j] = std::uniform_real_distribution<double>(lo, hi)(rng);
  }
  return q;
}

TEST(RobotDescription, HasTheNineJointsOfThePaper) {
  const RobotDescription& r = telehandler();
  ASSERT_EQ(r.joints.size(), 9u);
  for (const char* name :
       {"base_to_cylinder_joint", "cylinder_to_arm1_joint", "arm_link1_to_arm2_joint",
        "arm_link2_to_arm3_joint", "arm_link3_to_arm4_joint", "arm_link4_to_armFork_joint",
        "basket_link_to_armFork_joint", "basket_crane_link_to_basket_link",
        "winch_link_to_basket_crane_link"}) {
    EXPECT_TRUE(r.find_joint(name).has_value()) << name;
  }
  EXPECT_EQ(r.links[0].name, "base_link");
}

TEST(MultibodyModel, ForwardKinematicsMatchesTheUrdfTransforms) {
  MultibodyModel model(telehandler());
  SimTK::State s = model.make_state();
  std::mt19937 rng(11);
  for (int trial = 0; trial < 20; ++trial) {
    const std::vector<double> q = random_pose(model.robot(), rng);
    for (std::size_t j = 0; j < q.size(); ++j) model.set_joint_position(s, j, q[j]);
    model.system().realize(s, SimTK::Stage::Position);
    const std::vector<Eigen::Isometry3d> expected = model.robot().link_poses(q);
    for (std::size_t l = 1; l < expected.size(); ++l) {
      const SimTK::Transform X = model.link_body(l).getBodyTransform(s);
      for (int i = 0; i < 3; ++i) {
        ASSERT_NEAR(X.p()[i], expected[l].translation()[i], 1e-9) << model.robot().links[l].name;
        for (int k = 0; k < 3; ++k)
          ASSERT_NEAR(X.R().asMat33()(i, k), expected[l].linear()(i, k), 1e-9);
      }
    }
  }
}

TEST(MultibodyModel, MassAndCentreOfMassMatchTheUrdfInertials) {
  MultibodyModel model(telehandler());
  SimTK::State s = model.make_state();
  std::mt19937 rng(5);
  const std::vector<double> q = random_pose(model.robot(), rng);
  for (std::size_t j = 0; j < q.size(); ++j) model.set_joint_position(s, j, q[j]);
  model.system().realize(s, SimTK::Stage::Position);
  const auto poses = model.robot().link_poses(q);
  double mass = 0;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (std::size_t l = 1; l < poses.size(); ++l) {  // the root is Ground
    const LinkDescription& link = model.robot().links[l];
    mass += link.mass_kg;
    moment += link.mass_kg * (poses[l] * link.p_LoLcm_L);
  }
  EXPECT_NEAR(model.matter().calcSystemMass(s), mass, 1e-9);
  const SimTK::Vec3 com = model.matter().calcSystemMassCenterLocationInGround(s);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(com[i], moment[i] / mass, 1e-9);
}

/// Holding effort of joint j by statics: the actuator balances the moment (or
/// force) of gravity of every link distal to it, tau = -sum (r x m g) . a.
double hand_holding(const RobotDescription& r, const std::vector<double>& q, std::size_t joint,
                    double g, const Eigen::Vector3d* payload_point, double payload_kg) {
  const auto poses = r.link_poses(q);
  const JointDescription& jd = r.joints[joint];
  const Eigen::Isometry3d X_WJ = poses[jd.parent_link] * jd.X_PJ;
  const Eigen::Vector3d a = X_WJ.linear() * jd.axis_J;
  const Eigen::Vector3d pivot = X_WJ.translation();
  const Eigen::Vector3d down(0, 0, -g);
  // Links distal to the joint: the child and every descendant.
  std::vector<bool> distal(r.links.size(), false);
  distal[jd.child_link] = true;
  for (const JointDescription& k : r.joints) {
    if (distal[k.parent_link]) distal[k.child_link] = true;
  }
  auto load = [&](const Eigen::Vector3d& point, double m) {
    const Eigen::Vector3d F = m * down;
    return jd.type == JointType::kPrismatic ? -F.dot(a) : -(point - pivot).cross(F).dot(a);
  };
  double tau = 0;
  for (std::size_t l = 0; l < r.links.size(); ++l) {
    if (distal[l]) tau += load(poses[l] * r.links[l].p_LoLcm_L, r.links[l].mass_kg);
  }
  if (payload_point != nullptr) tau += load(*payload_point, payload_kg);
  return tau;
}

TEST(MultibodyModel, HoldingEffortsAreMgrByHand) {
  MultibodyModel model(telehandler());
  const RobotDescription& r = model.robot();
  SimTK::State s = model.make_state();
  const std::size_t luff = *r.find_joint("cylinder_to_arm1_joint");
  const std::size_t ext = *r.find_joint("arm_link1_to_arm2_joint");
  const std::size_t winch_link = *r.find_link("winch_link");
  const double g = 9.80665;
  for (const auto& pose :
       std::vector<std::pair<double, double>>{{0.0, 0.0}, {0.5, 2.0}, {1.2, 4.4}}) {
    std::vector<double> q(r.joints.size(), 0.0);
    q[luff] = pose.first;
    q[ext] = q[ext + 1] = q[ext + 2] = pose.second;
    for (std::size_t j = 0; j < q.size(); ++j) model.set_joint_position(s, j, q[j]);
    model.system().realize(s, SimTK::Stage::Position);
    const SimTK::Vector held = model.holding_forces(s, {});
    EXPECT_NEAR(held[static_cast<int>(luff)], hand_holding(r, q, luff, g, nullptr, 0), 1e-6);
    EXPECT_NEAR(held[static_cast<int>(ext)], hand_holding(r, q, ext, g, nullptr, 0), 1e-6);
    // A 500 kg panel on the hook adds exactly its own share.
    const double payload = 500;
    const Eigen::Vector3d hook = r.link_poses(q)[winch_link].translation();
    SimTK::Vector_<SimTK::SpatialVec> extra(model.matter().getNumBodies(),
                                            SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0)));
    extra[model.link_body(winch_link).getMobilizedBodyIndex()] =
        SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0, 0, -payload * g));
    const SimTK::Vector loaded = model.holding_forces(s, extra);
    EXPECT_NEAR(
        loaded[static_cast<int>(luff)] - held[static_cast<int>(luff)],
        hand_holding(r, q, luff, g, &hook, payload) - hand_holding(r, q, luff, g, nullptr, 0),
        1e-6);
    EXPECT_GT(held[static_cast<int>(luff)], 0);  // gravity pulls the boom down
  }
}

TEST(RobotDescription, BadUrdfsGiveNamedErrors) {
  EXPECT_THROW((void)parse_urdf("<robot name='x'><link name='a'/>", "broken.urdf"),
               std::runtime_error);
  try {
    (void)parse_urdf(R"(<robot name="x"><link name="a"/><link name="b"/>
      <joint name="j" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
      <limit lower="0" upper="1" effort="1" velocity="1"/></joint></robot>)",
                     "massless.urdf");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("massless.urdf: link 'b' has no positive mass"));
  }
  EXPECT_THROW((void)load_urdf("/no/such.urdf"), std::runtime_error);
}

}  // namespace
}  // namespace telecosim::plant
