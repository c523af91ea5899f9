// The twin against physical laws and hand calculations.
#include "telecosim/plant/twin.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>

#include <cmath>

#include "twin_test_util.hpp"

namespace telecosim::plant {
namespace {

using namespace test;

/// Inertia of the links distal to the slew joint about its (vertical) axis,
/// by the parallel-axis theorem from the URDF, at every joint = 0. The hook
/// hangs on the cable's swing joint: for an instantaneous push its centre
/// moves with the cable top only through the reduced mass
/// m I_c / (I_c + m l^2) of a compound pendulum (I_c about its centre, l
/// below the pivot), while it turns with the turret about the vertical.
double slew_inertia_by_hand(const RobotDescription& r) {
  const auto poses = r.link_poses(std::vector<double>(r.joints.size(), 0.0));
  const JointDescription& slew = r.joints[*r.find_joint("base_to_cylinder_joint")];
  const JointDescription& cable = r.joints[*r.find_joint("winch_link_to_basket_crane_link")];
  const Eigen::Vector3d axis = (poses[slew.parent_link] * slew.X_PJ).linear() * slew.axis_J;
  const Eigen::Vector3d pivot = (poses[slew.parent_link] * slew.X_PJ).translation();
  double J = 0;
  for (std::size_t l = 1; l < r.links.size(); ++l) {
    const LinkDescription& link = r.links[l];
    const Eigen::Matrix3d R = poses[l].linear();
    const Eigen::Vector3d c = poses[l] * link.p_LoLcm_L - pivot;
    const Eigen::Vector3d d = c - c.dot(axis) * axis;  // distance from the axis
    double mass = link.mass_kg;
    if (l == cable.child_link) {
      // The hook's centre hangs straight below the cable top here (the
      // joints at 0 keep the jib level); the turret pushes it tangentially,
      // swinging it about the horizontal radial axis.
      const Eigen::Vector3d top = (poses[cable.parent_link] * cable.X_PJ).translation() - pivot;
      const Eigen::Vector3d radial = (top - top.dot(axis) * axis).normalized();
      const double I_c = radial.dot(R * link.I_Lcm_L * R.transpose() * radial);
      const double depth = (top - c).dot(axis);
      mass = link.mass_kg * I_c / (I_c + link.mass_kg * depth * depth);
    }
    J += axis.dot(R * link.I_Lcm_L * R.transpose() * axis) + mass * d.squaredNorm();
  }
  return J;
}

TEST(Twin, StandsStillInStaticEquilibrium) {
  Twin twin(urdf(), parameters());
  twin.set_configuration({0.3, 0.6, 6.0, -0.6, 0.2, 0.0, 3.0}, 300.0);
  const TwinState start = twin.state();
  std::array<double, kTwinAxes> axes{};
  for (std::size_t a = 0; a < kTwinAxes; ++a) axes[a] = twin.axis_position(a);
  twin.advance(2000);  // 2 s with every command at 0
  for (std::size_t a = 0; a < kTwinAxes; ++a)
    EXPECT_NEAR(twin.axis_position(a), axes[a], 1e-6) << a;
  for (std::size_t j = 0; j < start.q.size(); ++j)
    EXPECT_NEAR(twin.state().q[j], start.q[j], 1e-6) << j;
  EXPECT_FALSE(twin.fault());
}

TEST(Twin, HoldingEffortsMatchTheStaticsOfTheMultibodyModel) {
  Twin twin(urdf(), parameters());
  twin.set_configuration({0, 0.5, 4.0, 0, 0, 0, 2.0}, 0.0);
  const auto empty = twin.holding_efforts();
  twin.set_configuration({0, 0.5, 4.0, 0, 0, 0, 2.0}, 500.0);
  const auto loaded = twin.holding_efforts();
  EXPECT_GT(empty[kLuff], 0);
  // The cable hangs vertically (its swing settles it so), so the winch
  // carries the panel's whole weight: holding = m g a_z with a_z = -1.
  EXPECT_NEAR(loaded[kWinch] - empty[kWinch], -500 * 9.80665, 1e-6);
  EXPECT_NEAR(twin.state().q[*twin.robot().find_joint("winch_link_to_basket_crane_link")], 2.0,
              1e-12);
  EXPECT_GT(loaded[kLuff], empty[kLuff]);
}

TEST(Twin, FreeMotionConservesEnergyToIntegratorTolerance) {
  // Both integrations; the fast one's mass matrix is held for 5 steps (as
  // at 2 ms / 10 ms), so that its error, too, scales with h.
  for (const Integration integration : {Integration::kFast, Integration::kReference}) {
    auto drift = [integration](double h) {
      TwinParameters p = parameters();
      p.physics_step_s = h;
      p.integration = integration;
      p.mass_matrix_refresh_s = 5 * h;
      p.section_coupling_damping = 0;
      for (AxisParameters& a : p.axes) {
        a.friction = a.backlash = false;  // the crane keeps its brake: a lock does no work
        a.motor_damping = a.link_damping = a.hydraulic_stiffness = a.hydraulic_damping = 0;
      }
      Twin twin(urdf(), p);
      twin.set_configuration({0.2, 0.6, 3.0, 0.0, 0.0, 0.0, 2.0}, 0.0);
      TwinState s = twin.state();
      s.effort.fill(0.0);  // actuators off: the machine moves under gravity alone
      s.stuck.fill(false);
      s.stuck[kCrane] = true;
      twin.set_state(s);
      return energy_drift(twin, p, 0.5, 5);
    };
    const EnergyDrift coarse = drift(1e-3), fine = drift(2.5e-4);
    EXPECT_LT(fine.worst, coarse.worst / 3);  // first-order integrator: error ~ h
    // The step's own leading error explains the drift (energy_drift). What
    // it leaves is the mass matrix's change with the configuration, which
    // the velocity form does not conserve (a slow drift: 9 % of the error
    // after 0.5 s at h = 1 ms, 13 % at 0.25 ms, measured), and higher
    // orders; a fifth of the error bounds them. (The fall exchanges 2.8e4 J
    // of potential energy; the error is 65 J at 1 ms.)
    EXPECT_LT(coarse.unexplained, 0.2 * coarse.worst);
    EXPECT_LT(fine.unexplained, 0.2 * fine.worst);
  }
}

TEST(Twin, TwoInertiaNaturalFrequency) {
  TwinParameters p = parameters();
  AxisParameters& slew = p.axes[kSlew];
  slew.friction = slew.backlash = false;
  slew.motor_damping = slew.link_damping = slew.hydraulic_stiffness = slew.hydraulic_damping = 0;
  // Every other axis on its brake: the hand-computed inertia takes them as
  // rigid with the turret (a basket free to turn on its friction would slip
  // under the 16 Hz ringing and lower the inertia the slew sees by 0.4 %).
  for (std::size_t a = 0; a < kTwinAxes; ++a) p.axes[a].brake = a != kSlew;
  Twin twin(urdf(), p);
  twin.set_configuration({}, 0.0);
  TwinState s = twin.state();
  s.effort[kSlew] = 0;
  s.stuck[kSlew] = false;
  s.motor_position[kSlew] = 1e-3;  // twist the transmission and let go
  twin.set_state(s);
  const double h = p.physics_step_s;
  const double Jl = slew_inertia_by_hand(twin.robot());
  const double w = std::sqrt(slew.stiffness * (1 / slew.motor_inertia + 1 / Jl));
  // Semi-implicit Euler rings at cos(w_d h) = 1 - (w h)^2 / 2, i.e.
  // w_d = (2 / h) asin(w h / 2): 0.17 % above w at w h = 0.2.
  const double expected = 2 / h * std::asin(w * h / 2) / (2 * M_PI);
  // Zero crossings of the twist over 4 s, each placed by linear
  // interpolation between the steps around it. A sinusoid is straight at
  // its zero to second order, so each is placed to ~(w h)^2 h / 12 = 7 us:
  // 2e-6 of the 4 s span. The hook, taken as not following the ringing
  // (it swings at under 1 Hz), adds its (w_swing / w)^2 share of its few
  // per cent of J_l, and J_l is 3 % of the mode: below 1e-5. Hence 2e-5.
  int crossings = 0;
  double first = -1, last = -1;
  double previous = s.motor_position[kSlew];
  for (int k = 0; k < 2000; ++k) {
    twin.advance(1);
    const double twist = twin.state().motor_position[kSlew] - twin.axis_position(kSlew);
    if (twist * previous < 0) {
      const double t = twin.state().time_s - h * twist / (twist - previous);
      if (first < 0) first = t;
      last = t;
      ++crossings;
    }
    previous = twist;
  }
  const double measured = (crossings - 1) / (2 * (last - first));
  EXPECT_NEAR(measured, expected, 2e-5 * expected);
}

TEST(Twin, BacklashLinkStillInTheGapThenEq1AtReengagement) {
  for (double eps : {0.0, 1.0}) {
    TwinParameters p = parameters();
    AxisParameters& slew = p.axes[kSlew];
    slew.friction = false;
    slew.backlash = true;
    slew.restitution = eps;
    slew.motor_damping = slew.link_damping = slew.hydraulic_stiffness = slew.hydraulic_damping = 0;
    Twin twin(urdf(), p);
    twin.set_configuration({}, 0.0);
    TwinState s = twin.state();
    s.effort[kSlew] = 0;
    s.stuck[kSlew] = false;
    s.motor_position[kSlew] = 0;
    s.motor_velocity[kSlew] = -0.05;  // crossing the whole gap 2 delta_b
    s.in_gap[kSlew] = true;
    twin.set_state(s);
    const double gap = slew.backlash_half_gap;
    const double Jm = slew.motor_inertia;
    const double Jl = slew_inertia_by_hand(twin.robot());
    // While inside the gap the link does not move.
    while (twin.state().in_gap[kSlew]) {
      ASSERT_EQ(twin.axis_velocity(kSlew), 0.0);
      ASSERT_EQ(twin.axis_position(kSlew), 0.0);
      twin.advance(1);
      ASSERT_LT(twin.state().time_s, 1.0);
    }
    EXPECT_NEAR(twin.state().time_s, gap / 0.05, 2e-3);
    // Eq. 1 with the link at rest and the motor at -0.05 rad/s.
    const double vl = -0.05 * Jm * (1 + eps) / (Jl + Jm);
    const double vm = -0.05 * (Jm - eps * Jl) / (Jl + Jm);
    EXPECT_NEAR(twin.axis_velocity(kSlew), vl, 1e-3 * std::abs(vl)) << eps;
    EXPECT_NEAR(twin.state().motor_velocity[kSlew], vm, 1e-3 * std::abs(vm) + 1e-9) << eps;
  }
}

TwinParameters friction_only() {
  TwinParameters p = parameters();
  AxisParameters& slew = p.axes[kSlew];
  slew.compliance = slew.backlash = false;
  slew.hydraulic_stiffness = slew.hydraulic_damping = 0;
  slew.link_damping = 0;
  return p;
}

TEST(Twin, BelowBreakawayNoCreepAboveItSlides) {
  const TwinParameters p = friction_only();
  const double tau_s = p.axes[kSlew].friction_law.static_effort;
  Twin twin(urdf(), p);
  twin.set_configuration({}, 0.0);
  TwinState s = twin.state();
  s.effort[kSlew] = 0;
  twin.set_state(s);
  twin.set_external_effort(kSlew, 0.95 * tau_s);
  twin.advance(10000);  // 10 s
  EXPECT_EQ(twin.axis_position(kSlew), 0.0);
  twin.set_external_effort(kSlew, 1.05 * tau_s);
  twin.advance(1000);
  EXPECT_GT(twin.axis_position(kSlew), 0.0);
}

TEST(Twin, SteadySlidingMatchesEq3) {
  const TwinParameters p = friction_only();
  const FrictionParameters& f = p.axes[kSlew].friction_law;
  for (double target : {0.005, 0.02, 0.1}) {
    // The effort that balances eq. 3 at `target`, written out here.
    const double effort = f.coulomb_effort +
                          (f.static_effort - f.coulomb_effort) *
                              std::exp(-std::pow(target / f.stribeck_speed, f.stribeck_exponent)) +
                          f.viscous * target;
    Twin twin(urdf(), p);
    twin.set_configuration({}, 0.0);
    TwinState s = twin.state();
    s.effort[kSlew] = 0;
    s.stuck[kSlew] = false;
    s.u[0] = target;  // start at the speed: it must stay there
    twin.set_state(s);
    twin.set_external_effort(kSlew, effort);
    twin.advance(3000);
    EXPECT_NEAR(twin.axis_velocity(kSlew), target, 1e-3 * target) << target;
  }
}

TEST(Twin, EffortStopsAtReliefAndNeverExceedsItsRate) {
  Twin twin(urdf(), parameters());
  twin.set_configuration({0, 1.39, 0, 0, 0, 0, 0}, 0.0);
  twin.set_command(kLuff, 1.0);  // drive the boom into its upper stop
  const AxisParameters& luff = twin.parameters().axes[kLuff];
  const PumpParameters& pump = twin.parameters().pump;
  double previous = twin.effort(kLuff);
  bool saturated = false;
  for (int k = 0; k < 3000; ++k) {
    twin.advance(1);
    const double e = twin.effort(kLuff);
    const double k_up = luff.actuator.displacement(twin.actuator_position(kLuff), 1);
    ASSERT_LE(e, pump.port_relief_pressure_Pa * k_up);
    ASSERT_LE(std::abs(e - previous),
              luff.max_effort_rate * twin.parameters().physics_step_s * (1 + 1e-12));
    previous = e;
    saturated = saturated || twin.saturated(kLuff);
  }
  // Against the stop the pump builds the bore pressure up to relief (the
  // boom's rebound from the stop may compress the oil a little beyond it).
  const double k_up = luff.actuator.displacement(twin.actuator_position(kLuff), 1);
  EXPECT_GE(twin.effort(kLuff), pump.relief_pressure_Pa * k_up * (1 - 1e-12));
  EXPECT_GE(twin.hydraulics().load_pressure_Pa[kLuff], pump.relief_pressure_Pa * (1 - 1e-12));
  EXPECT_TRUE(saturated);
  EXPECT_TRUE(twin.stalled(kLuff));
}

TEST(Twin, RunsAreBitIdenticalAndStateReplays) {
  auto make = [] {
    auto t = std::make_unique<Twin>(urdf(), parameters());
    t->set_configuration({0.1, 0.5, 2.0, 0, 0, 0, 1.0}, 100.0);
    t->set_command(kSlew, 0.4);
    t->set_command(kExtension, -0.3);
    t->set_command(kLuff, -0.2);  // lowering: the over-centre valve meters it
    return t;
  };
  auto a = make();
  auto b = make();
  a->advance(500);
  b->advance(500);
  EXPECT_EQ(a->state().q, b->state().q);
  const TwinState saved = a->state();
  a->advance(700);
  const std::vector<double> after = a->state().q;
  const std::array<double, 2> swing = a->state().swing_q;
  EXPECT_NE(swing[0], 0.0);  // the hook swings
  a->set_state(saved);
  a->advance(700);
  EXPECT_EQ(a->state().q, after);
  EXPECT_EQ(a->state().swing_q, swing);
  auto fresh = make();
  fresh->set_state(saved);
  fresh->advance(700);
  EXPECT_EQ(fresh->state().q, after);
  EXPECT_EQ(fresh->state().swing_q, swing);
}

TEST(Twin, BadInputsAreNamedOrFault) {
  Twin twin(urdf(), parameters());
  twin.set_command(kLuff, std::nan(""));
  EXPECT_TRUE(twin.fault());
  TwinParameters p = parameters();
  p.axes[kFork].joints = {"no_such_joint"};
  try {
    Twin bad(urdf(), p);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("axis 'fork' names joint 'no_such_joint'"));
  }
}

}  // namespace
}  // namespace telecosim::plant

namespace telecosim::plant {
namespace {

TEST(Twin, FastIntegrationFollowsTheReference) {
  // The same commands (every axis moving, a panel picked up at 20 s and set
  // down at 45 s, the telescope into its end stop at 40.4 s) on both
  // integrations, open loop for 60 s: no feedback pulls the two back
  // together.
  auto worst_difference = [](double mass_matrix_refresh_s) {
    TwinParameters fast = parameters(), reference = parameters();
    fast.integration = Integration::kFast;
    fast.mass_matrix_refresh_s = mass_matrix_refresh_s;
    reference.integration = Integration::kReference;
    Twin a(urdf(), fast), b(urdf(), reference);
    const std::array<double, kTwinAxes> pose{0, 0.5, 3, 0.3, 0, 0, 2};
    a.set_configuration(pose, 0);
    b.set_configuration(pose, 0);
    std::array<double, kTwinAxes> worst{};
    for (int k = 0; k < 6000; ++k) {  // 60 s at 100 Hz
      const double t = 0.01 * k;
      for (Twin* twin : {&a, &b}) {
        for (std::size_t axis = 0; axis < kTwinAxes; ++axis) {
          twin->set_command(axis, 0.5 * std::sin(0.4 * t + static_cast<double>(axis)));
        }
        twin->set_payload(t >= 20 && t < 45 ? 400.0 : 0.0);
        twin->advance(5);
      }
      for (std::size_t axis = 0; axis < kTwinAxes; ++axis) {
        worst[axis] =
            std::max(worst[axis], std::abs(a.axis_position(axis) - b.axis_position(axis)));
      }
    }
    EXPECT_FALSE(a.fault());
    EXPECT_FALSE(b.fault());
    return worst;
  };
  const TwinParameters p = parameters();
  // With a fresh mass matrix every step the fast path evaluates the same
  // equations as Simbody (M and b to 1e-10): through stick-slip, impacts
  // and the panel, the runs stay together far below a count (measured
  // 5e-6 counts); 1e-4 of a count would show any difference in the laws.
  const auto fresh = worst_difference(p.physics_step_s);
  // With M held for 10 ms (the default) a break-away or a stick now and
  // then falls a step apart, and each such event moves an axis by a step's
  // motion, up to ten counts here. The budget it must stay within is a
  // tenth of the placement budget the experiments hold the closed loop to
  // (0.05 rad or m, experiments_test), like the IAE there.
  const auto held = worst_difference(p.mass_matrix_refresh_s);
  for (std::size_t axis = 0; axis < kTwinAxes; ++axis) {
    EXPECT_LE(fresh[axis], 1e-4 * p.axes[axis].encoder.resolution) << p.axes[axis].name;
    EXPECT_LE(held[axis], 0.1 * 0.05) << p.axes[axis].name;
  }
}

}  // namespace
}  // namespace telecosim::plant
