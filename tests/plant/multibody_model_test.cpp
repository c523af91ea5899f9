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

// A hand-written URDF with rotated frames everywhere: a physical pendulum on
// a joint whose origin is rolled and yawed (so that the rod hangs straight
// down at q = 0 about a horizontal axis at 0.5 rad from x), and whose
// inertial frame is rotated too. Every expectation is worked out by hand.
constexpr double kPendulumMass = 2.5, kPendulumArm = 0.8, kYaw = 0.5;
constexpr double kIxx = 0.02, kIyy = 0.05, kIzz = 0.03;  // about the centre of mass
constexpr double kRoll = 0.3, kPitch = 0.2;              // of the inertial frame
const std::string kPendulumUrdf = R"(<robot name="pendulum">
  <link name="base"><inertial><mass value="10"/>
    <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <joint name="pivot" type="continuous">
    <parent link="base"/><child link="rod"/>
    <origin xyz="0.1 0.2 1.5" rpy="1.5707963267948966 0 0.5"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="rod"><inertial>
    <origin xyz="0 -0.8 0" rpy="0.3 0.2 0.1"/><mass value="2.5"/>
    <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.05" iyz="0" izz="0.03"/></inertial></link>
</robot>)";

/// Centre of mass in the world at angle q: R_PJ = Rz(0.5) Rx(pi/2) takes the
/// rod's (L sin q, -L cos q, 0) in J to (L sin q cos 0.5, L sin q sin 0.5,
/// -L cos q) from the pivot.
Eigen::Vector3d pendulum_com(double q) {
  const double L = kPendulumArm;
  return {0.1 + L * std::sin(q) * std::cos(kYaw), 0.2 + L * std::sin(q) * std::sin(kYaw),
          1.5 - L * std::cos(q)};
}

/// Inertia about the joint axis (z of the rod's frame): m L^2 plus z^T R D R^T z,
/// where the last row of R = Rz Ry Rx is (-sin p, cos p sin r, cos p cos r).
double pendulum_axis_inertia() {
  const double sp = std::sin(kPitch), cp = std::cos(kPitch);
  const double sr = std::sin(kRoll), cr = std::cos(kRoll);
  return kPendulumMass * kPendulumArm * kPendulumArm + kIxx * sp * sp + kIyy * cp * cp * sr * sr +
         kIzz * cp * cp * cr * cr;
}

TEST(MultibodyModel, AHandWrittenPendulumWithRotatedFramesMatchesItsClosedForm) {
  MultibodyModel model(parse_urdf(kPendulumUrdf, "pendulum.urdf"));
  ASSERT_EQ(model.robot().joints.size(), 1u);
  SimTK::State s = model.make_state();
  const double g = 9.80665;
  const SimTK::MobilizedBody& rod = model.joint_body(0);
  for (double q : {0.0, 0.4, -1.1, 2.5}) {
    model.set_joint_position(s, 0, q);
    model.set_joint_velocity(s, 0, 1.7);
    model.system().realize(s, SimTK::Stage::Velocity);
    // Kinematics: the centre of mass where the rotated frames put it.
    const SimTK::Vec3 com = rod.findMassCenterLocationInGround(s);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(com[i], pendulum_com(q)[i], 1e-12) << q;
    // Inertia: the kinetic energy of a rotation about the axis.
    EXPECT_NEAR(model.system().calcKineticEnergy(s), 0.5 * pendulum_axis_inertia() * 1.7 * 1.7,
                1e-12);
    // Statics: holding it takes m g L sin q.
    EXPECT_NEAR(model.holding_forces(s, {})[0], kPendulumMass * g * kPendulumArm * std::sin(q),
                1e-10);
  }

  // Dynamics: released from 0.02 rad it swings with the physical pendulum's
  // period 2 pi sqrt(I / (m g L)) (1 + theta0^2 / 16), the amplitude term
  // 2.5e-5 of it; the integrator's accuracy and the interpolated crossings
  // are good to 1e-8 of a period.
  model.set_joint_position(s, 0, 0.02);
  model.set_joint_velocity(s, 0, 0.0);
  SimTK::RungeKuttaMersonIntegrator integrator(model.system());
  integrator.setAccuracy(1e-12);
  SimTK::TimeStepper stepper(model.system(), integrator);
  stepper.initialize(s);
  const double period = 2 * SimTK::Pi *
                        std::sqrt(pendulum_axis_inertia() / (kPendulumMass * g * kPendulumArm)) *
                        (1 + 0.02 * 0.02 / 16);
  std::vector<double> crossings;  // downward zero crossings of q
  double t_prev = 0, q_prev = 0.02;
  const double dt = 1e-3;
  for (int k = 1; k <= static_cast<int>(5.2 * period / dt); ++k) {
    stepper.stepTo(k * dt);
    const double q = model.joint_position(integrator.getState(), 0);
    if (q_prev > 0 && q <= 0) crossings.push_back(t_prev + dt * q_prev / (q_prev - q));
    t_prev = k * dt;
    q_prev = q;
  }
  ASSERT_EQ(crossings.size(), 5u);
  EXPECT_NEAR((crossings.back() - crossings.front()) / 4, period, 1e-8 * period);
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
