// The fast joint-space dynamics against Simbody (a second implementation of
// the same equations) and against a pendulum written out by hand.
// C++17: this file includes Simbody headers.
#include "telecosim/plant/tree_dynamics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "telecosim/plant/multibody_model.hpp"

namespace telecosim::plant {
namespace {

using Vector = TreeDynamics::Vector;
using Matrix = TreeDynamics::Matrix;

/// The telehandler with the swinging cable and a panel welded to the hook.
std::unique_ptr<MultibodyModel> telehandler_with_panel() {
  RobotDescription robot = load_urdf(TELECOSIM_TELEHANDLER_URDF);
  HangingLoad load;
  load.cable_joint = *robot.find_joint("winch_link_to_basket_crane_link");
  load.payload_M_Hook = SimTK::MassProperties(
      400, SimTK::Vec3(0.1, -0.05, -0.8),
      SimTK::Inertia(SimTK::Vec3(0.1, -0.05, -0.8), 400) + SimTK::Inertia(48, 1200, 1230));
  return std::make_unique<MultibodyModel>(std::move(robot), SimTK::Vec3(0, 0, -9.80665),
                                          std::vector<std::vector<std::size_t>>{}, load);
}

TEST(TreeDynamics, MassMatrixAndBiasEqualSimbodysAtRandomStates) {
  auto model = telehandler_with_panel();
  TreeDynamics tree = model->tree();
  SimTK::State s = model->make_state();
  ASSERT_EQ(tree.mobilities(), s.getNU());
  ASSERT_EQ(s.getNQ(), s.getNU());  // u = qdot for every mobilizer here
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> angle(-1.2, 1.2), rate(-0.8, 0.8);
  for (int trial = 0; trial < 20; ++trial) {
    Vector q(s.getNQ()), u(s.getNU());
    for (int i = 0; i < s.getNQ(); ++i) {
      q[i] = angle(rng);
      u[i] = rate(rng);
      s.updQ()[i] = q[i];
      s.updU()[i] = u[i];
    }
    model->system().realize(s, SimTK::Stage::Velocity);
    SimTK::Matrix M;
    model->matter().calcM(s, M);
    SimTK::Vector residual;
    model->matter().calcResidualForceIgnoringConstraints(s, SimTK::Vector(s.getNU(), 0.0),
                                                         model->gravity_body_forces(s),
                                                         SimTK::Vector(s.getNU(), 0.0), residual);
    tree.update(q, u);
    double scale_M = 0, scale_b = 0;
    for (int i = 0; i < s.getNU(); ++i) {
      scale_b = std::max(scale_b, std::abs(residual[i]));
      for (int j = 0; j < s.getNU(); ++j) scale_M = std::max(scale_M, std::abs(M(i, j)));
    }
    for (int i = 0; i < s.getNU(); ++i) {
      // b = C(q, u) - g(q): Simbody's residual of M udot + C - applied at
      // udot = 0 with gravity as the only applied force.
      EXPECT_NEAR(tree.bias()[i], residual[i], 1e-10 * scale_b) << "trial " << trial << " u" << i;
      for (int j = 0; j < s.getNU(); ++j) {
        EXPECT_NEAR(tree.mass_matrix()(i, j), M(i, j), 1e-10 * scale_M)
            << "trial " << trial << " M(" << i << "," << j << ")";
      }
    }
  }
}

TEST(TreeDynamics, BodyPosesEqualSimbodys) {
  auto model = telehandler_with_panel();
  TreeDynamics tree = model->tree();
  SimTK::State s = model->make_state();
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> angle(-1.2, 1.2);
  Vector q(s.getNQ());
  for (int i = 0; i < s.getNQ(); ++i) s.updQ()[i] = q[i] = angle(rng);
  model->system().realize(s, SimTK::Stage::Position);
  tree.update_kinematics(q);
  int compared = 0;
  for (SimTK::MobilizedBodyIndex b(1); b < model->matter().getNumBodies(); ++b) {
    const SimTK::MobilizedBody& body = model->matter().getMobilizedBody(b);
    for (std::size_t k = 0; k < tree.bodies().size(); ++k) {
      if (body.getNumU(s) == 0 || tree.bodies()[k].first_mobility != body.getFirstUIndex(s))
        continue;
      const Eigen::Isometry3d X = tree.pose_in_ground(k) * tree.bodies()[k].X_MB;
      const SimTK::Transform& Y = body.getBodyTransform(s);
      for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(X.translation()[i], Y.p()[i], 1e-12) << "body " << k;
        for (int j = 0; j < 3; ++j) EXPECT_NEAR(X.linear()(i, j), Y.R().asMat33()(i, j), 1e-12);
      }
      ++compared;
    }
  }
  EXPECT_EQ(compared, static_cast<int>(tree.bodies().size()));
}

TEST(TreeDynamics, LockedMobilitiesStayStillAndTheirLocksCarryTheRest) {
  auto model = telehandler_with_panel();
  TreeDynamics tree = model->tree();
  const int n = tree.mobilities();
  Vector q = Vector::Constant(n, 0.3), u = Vector::Constant(n, 0.1), f = Vector::Zero(n);
  tree.update(q, u);
  std::vector<bool> locked(static_cast<std::size_t>(n), false);
  locked[1] = locked[5] = true;
  Vector udot, lock_force;
  tree.accelerations(f, locked, udot, lock_force);
  // M udot + b = f + lock force, with udot = 0 and lock force 0 where due.
  const Vector balance = tree.mass_matrix() * udot + tree.bias() - f - lock_force;
  EXPECT_LT(balance.cwiseAbs().maxCoeff(), 1e-9 * tree.bias().cwiseAbs().maxCoeff());
  for (int i = 0; i < n; ++i) {
    if (locked[static_cast<std::size_t>(i)]) {
      EXPECT_EQ(udot[i], 0.0);
    } else {
      EXPECT_EQ(lock_force[i], 0.0);
    }
  }
  // Simbody's motion forces for the same locks (its reference path) are the
  // same with the opposite sign (the force its prescribed motion takes).
  SimTK::State s = model->make_state();
  for (int i = 0; i < n; ++i) {
    s.updQ()[i] = q[i];
    s.updU()[i] = u[i];
  }
  for (SimTK::MobilizedBodyIndex b(1); b < model->matter().getNumBodies(); ++b) {
    const SimTK::MobilizedBody& body = model->matter().getMobilizedBody(b);
    if (body.getNumU(s) == 1 && locked[static_cast<std::size_t>(body.getFirstUIndex(s))]) {
      body.lockAt(s, u[body.getFirstUIndex(s)], SimTK::Motion::Velocity);
    }
  }
  model->system().realize(s, SimTK::Stage::Acceleration);
  SimTK::Vector motion;
  model->upd_matter().findMotionForces(s, motion);
  for (int i : {1, 5}) {
    EXPECT_NEAR(-motion[i], lock_force[i], 1e-9 * std::abs(lock_force[i])) << i;
    EXPECT_NEAR(s.getUDot()[i], 0.0, 1e-12);
  }
  // With every mobility free the effective inertia along e_i is 1 / (M^-1)_ii.
  std::fill(locked.begin(), locked.end(), false);
  tree.accelerations(f, locked, udot, lock_force);
  Vector e = Vector::Zero(n);
  e[1] = 1;
  const Matrix Minv = tree.mass_matrix().inverse();
  EXPECT_NEAR(tree.effective_inertia(e), 1 / Minv(1, 1), 1e-9 / Minv(1, 1));
}

TEST(TreeDynamics, APendulumOnAPinAsByHand) {
  // A rod of mass m and length L hanging from a pin about y (frame turned so
  // that the pin's z is the world's y): M = m L^2 / 3, b = m g (L/2) sin(q)
  // + 0 (no velocity product for one pin), whatever the rate.
  const double m = 2.5, L = 1.2, g = 9.81;
  TreeBody rod;
  rod.kind = MobilizerKind::kPin;
  rod.X_PF.linear() =
      Eigen::AngleAxisd(-3.14159265358979323846 / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  // The rod hangs along the world's down at q = 0.
  const Eigen::Vector3d down_F = rod.X_PF.linear().transpose() * Eigen::Vector3d(0, 0, -1);
  rod.mass_kg = m;
  rod.p_BoBcm_B = L / 2 * down_F;
  rod.I_Bcm_B = m * L * L / 12 * (Eigen::Matrix3d::Identity() - down_F * down_F.transpose());
  TreeDynamics tree({rod}, Eigen::Vector3d(0, 0, -g));
  for (double angle : {0.0, 0.4, -1.1}) {
    Vector q(1), u(1);
    q << angle;
    u << 2.0;
    tree.update(q, u);
    EXPECT_NEAR(tree.mass_matrix()(0, 0), m * L * L / 3, 1e-12);
    // Turned by q from hanging, gravity pulls it back with m g (L/2) sin q:
    // that is the effort that holds it.
    EXPECT_NEAR(tree.bias()[0], m * g * L / 2 * std::sin(angle), 1e-12);
  }
}

TEST(TreeDynamics, AMalformedTreeIsRejected) {
  TreeBody a;
  a.parent = 0;  // itself
  EXPECT_THROW(TreeDynamics({a}, Eigen::Vector3d::Zero()), std::invalid_argument);
  TreeBody b;
  b.first_mobility = 1;  // leaves mobility 0 out
  EXPECT_THROW(TreeDynamics({b}, Eigen::Vector3d::Zero()), std::invalid_argument);
}

}  // namespace
}  // namespace telecosim::plant
