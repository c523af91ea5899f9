// The twin's hydraulic circuit against hand calculations: flow sharing, the
// engine's power limit, relief, lowering and the cylinders' pin geometry.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "telecosim/plant/twin.hpp"
#include "twin_test_util.hpp"

namespace telecosim::plant {
namespace {

using namespace test;

/// Each axis's speed over one second of steady motion (after `settle_s`)
/// and the speed its granted flow asks for: `flow_speed(axis, x)` with x
/// the actuator's position where each step starts (the twin evaluates the
/// displacement there). Speeds are least-squares slopes over the second.
///
/// Oil is conserved step by step: the column's effort grows by
/// h beta (flow speed - actuator speed at the step's start), and the
/// actuator moves by h times its speed at the step's end (semi-implicit
/// Euler), so with F_k the flow's integral and tw the transmission's twist
///   q_k = q_0 + F_k - (tau_k - tau_0) / beta - (tw_k - tw_0) + h (v_k - v_0)
/// exactly, while no relief, rate limit or backlash impact intervenes (each
/// is checked). The slopes obey the same relation; the last term's slope
/// is bounded by h max|v_k - v_0| sum|t_k| / sum t_k^2.
struct MeanSpeed {
  double speed;       ///< slope of q [rad/s or m/s]
  double flow_speed;  ///< slope of F
  double relaxation;  ///< slope of tau / beta + tw
  double bound;       ///< on the slope of h (v_k - v_0)
};
std::vector<MeanSpeed> mean_speeds(Twin& twin, const std::vector<std::size_t>& axes,
                                   const std::function<double(std::size_t, double)>& flow_speed,
                                   double settle_s = 4.0) {
  const double h = twin.parameters().physics_step_s;
  twin.advance(std::lround(settle_s / h));
  const int n = 500;
  auto actuator_speed = [&](std::size_t a) {
    return twin.parameters().axes[a].compliance ? twin.state().motor_velocity[a]
                                                : twin.axis_velocity(a);
  };
  double s_tt = 0, s_abs = 0;  // sum t_k^2, sum |t_k|, t_k about the middle
  for (int k = 0; k <= n; ++k) {
    s_tt += std::pow((k - n / 2.0) * h, 2);
    s_abs += std::abs((k - n / 2.0) * h);
  }
  const std::size_t m = axes.size();
  std::vector<double> s_q(m, 0), s_f(m, 0), s_relax(m, 0), flow(m, 0), v0(m), dv(m, 0);
  for (std::size_t i = 0; i < m; ++i) v0[i] = actuator_speed(axes[i]);
  for (int k = 0; k <= n; ++k) {
    const double t = (k - n / 2.0) * h;
    for (std::size_t i = 0; i < m; ++i) {
      const std::size_t a = axes[i];
      const AxisParameters& p = twin.parameters().axes[a];
      const double twist =
          p.compliance ? twin.state().motor_position[a] - twin.axis_position(a) : 0;
      s_q[i] += t * twin.axis_position(a);
      s_f[i] += t * flow[i];
      s_relax[i] += t * (twin.effort(a) / p.hydraulic_stiffness + twist);
      dv[i] = std::max(dv[i], std::abs(actuator_speed(a) - v0[i]));
      flow[i] += h * flow_speed(a, twin.actuator_position(a));
    }
    if (k == n) break;
    const TwinState before = twin.state();
    twin.advance(1);
    for (std::size_t a : axes) {
      const AxisParameters& p = twin.parameters().axes[a];
      EXPECT_FALSE(twin.saturated(a)) << p.name;
      if (p.max_effort_rate > 0) {
        EXPECT_LT(std::abs(twin.effort(a) - before.effort[a]), h * p.max_effort_rate) << p.name;
      }
      EXPECT_FALSE(before.in_gap[a] && !twin.state().in_gap[a]) << p.name << ": an impact";
    }
  }
  std::vector<MeanSpeed> v(m);
  for (std::size_t i = 0; i < m; ++i) {
    v[i] = {s_q[i] / s_tt, s_f[i] / s_tt, s_relax[i] / s_tt, h * dv[i] * s_abs / s_tt};
  }
  return v;
}

/// The relation above, to its bound and the sums' rounding.
void expect_flow_conserved(const MeanSpeed& v, const std::string& what) {
  EXPECT_NEAR(v.speed, v.flow_speed - v.relaxation, v.bound + 1e-9 * std::abs(v.flow_speed))
      << what;
}

double quantised(double command) { return drive_fraction(quantise_drive(command)); }

/// The lever arm of a pin triangle written out: the law of cosines and the
/// derivative of the cylinder's length, L dL/dq = a b sin(theta).
double lever_arm_by_hand(const ActuatorParameters& c, double q) {
  const double a = c.base_pin_distance_m, b = c.rod_pin_distance_m, th = c.angle_at_zero_rad + q;
  return a * b * std::sin(th) / std::sqrt(a * a + b * b - 2 * a * b * std::cos(th));
}

TEST(TwinHydraulics, OneAxisAloneGetsItsFullValveFlow) {
  Twin twin(urdf(), parameters());
  twin.set_configuration({0, 0.3, 2.0, -0.3, 0, 0, 1.0}, 0.0);
  twin.set_command(kSlew, 1.0);
  const ActuatorParameters& slew = twin.parameters().axes[kSlew].actuator;
  const MeanSpeed v = mean_speeds(
      twin, {kSlew},
      [&](std::size_t, double) { return slew.valve_flow_m3_s / slew.motor_displacement; },
      8.0)[0];  // past the start's overshoot through the backlash (7 s)
  EXPECT_DOUBLE_EQ(twin.hydraulics().supply.sharing, 1.0);
  expect_flow_conserved(v, "slew");
}

TEST(TwinHydraulics, AxesBeyondThePumpShareItsFlowInProportion) {
  // Light loads (pump pressure < 120 bar): the pump's maximum flow, not its
  // power, is what runs out, so the shares follow from the flows alone.
  for (const std::vector<std::size_t>& axes :
       {std::vector<std::size_t>{kSlew, kLuff},
        std::vector<std::size_t>{kSlew, kLuff, kExtension}}) {
    Twin twin(urdf(), parameters());
    twin.set_configuration({0, 0.3, 2.0, -0.3, 0, 0, 1.0}, 0.0);
    const TwinParameters& p = twin.parameters();
    double demand = 0;
    for (std::size_t a : axes) {
      twin.set_command(a, 1.0);
      demand += p.axes[a].actuator.valve_flow_m3_s;
    }
    const double share = p.pump.max_flow_m3_s / demand;  // 0.769 and 0.526
    const std::vector<MeanSpeed> v = mean_speeds(twin, axes, [&](std::size_t a, double x) {
      return share * p.axes[a].actuator.valve_flow_m3_s / p.axes[a].actuator.displacement(x, 1);
    });
    ASSERT_LT(twin.hydraulics().supply.pump_pressure_Pa,
              p.pump.power_limit_W / p.pump.max_flow_m3_s);
    EXPECT_NEAR(twin.hydraulics().supply.sharing, share, 1e-12);
    for (std::size_t i = 0; i < axes.size(); ++i) {
      expect_flow_conserved(v[i], p.axes[axes[i]].name);
    }
  }
}

TEST(TwinHydraulics, RaisingTheBoomIsSlowedWhereThePumpReachesItsPowerLimit) {
  // Only the luff moves, friction off: at speed v and acceleration a its
  // effort is the static torque plus the dampers and the inertia,
  // tau = tau_hold + (B_m + B_l) v + (J_l + J_m) a, the pump runs at
  // p = tau / k + margin and delivers Q = min(valve, max, P / p); the
  // cylinder runs at Q / k and the boom at v = Q / k - tau' (1/beta + 1/K)
  // (the oil column and the transmission relax as the load torque falls
  // with the angle). Solved here by fixed-point iteration.
  const std::array<double, 3> masses{0.0, 1000.0, 3000.0};
  const std::array<bool, 3> power_limited{false, true, true};
  for (std::size_t i = 0; i < masses.size(); ++i) {
    TwinParameters p = parameters();
    // The other axes are braked (a heavy load makes their closed oil columns
    // ring), and the hanging panel, which swings as the boom starts (zeta =
    // 0.02 rings for a minute), is damped critically, so that the boom
    // reaches a steady speed.
    for (std::size_t a = 0; a < kTwinAxes; ++a) {
      p.axes[a].friction = false;
      p.axes[a].brake = a != kLuff;
    }
    p.payload.sway_damping_ratio = 1.0;
    Twin twin(urdf(), p);
    twin.set_configuration({0, 0.3, 6.0, 0.3, 0, 0, 1.0}, masses[i]);
    twin.set_command(kLuff, 1.0);
    twin.advance(2000);  // settle, then 1 s of least-squares slopes and means
    const int steps = 500;
    const double h = p.physics_step_s;
    double s_tt = 0, s_q = 0, s_v = 0, s_tw = 0, pump_mean = 0;
    double k = 0, hold = 0, inertia = 0;
    const AxisParameters& luff = p.axes[kLuff];
    for (int n = 0; n <= steps; ++n) {
      const double t = (n - steps / 2.0) * h;
      s_tt += t * t;
      s_q += t * twin.axis_position(kLuff);
      s_v += t * twin.axis_velocity(kLuff);
      // The oil column's and the transmission's give, as in mean_speeds.
      s_tw += t * (twin.effort(kLuff) / luff.hydraulic_stiffness +
                   twin.state().motor_position[kLuff] - twin.axis_position(kLuff));
      pump_mean += twin.hydraulics().supply.pump_pressure_Pa / (steps + 1);
      if (n == steps / 2) {  // the window's middle: the load there
        k = luff.actuator.displacement(twin.actuator_position(kLuff), 1);
        hold = twin.holding_efforts()[kLuff];
        inertia = twin.link_inertia(kLuff) + luff.motor_inertia;
      }
      if (n < steps) twin.advance(1);
    }
    const double speed = s_q / s_tt, acceleration = s_v / s_tt, relaxation = s_tw / s_tt;
    double v = 0, Q = 0, pump = 0;
    for (int n = 0; n < 100; ++n) {
      const double tau =
          hold + (luff.motor_damping + luff.link_damping) * v + inertia * acceleration;
      pump = tau / k + p.pump.margin_pressure_Pa;
      Q = std::min(
          {luff.actuator.valve_flow_m3_s, p.pump.max_flow_m3_s, p.pump.power_limit_W / pump});
      v = Q / k - relaxation;
    }
    // The estimate is quasi-static: it leaves out the motor side's lag
    // behind the link (its damping times the twist rate) and the hanging
    // panel's own motion, measured at 1e-4 to 7e-4 of the speed and the
    // pressure; leaving out a damper (the motor's) puts it off by more
    // than 2e-3.
    EXPECT_EQ(Q < luff.actuator.valve_flow_m3_s, power_limited[i]) << masses[i];
    EXPECT_NEAR(speed, v, 2e-3 * v) << masses[i] << " kg";
    EXPECT_NEAR(pump_mean, pump, 2e-3 * pump) << masses[i];
    if (power_limited[i]) {
      EXPECT_NEAR(
          twin.hydraulics().supply.pump_pressure_Pa * twin.hydraulics().supply.pump_flow_m3_s,
          p.pump.power_limit_W, 1e-9 * p.pump.power_limit_W);
    }
  }
}

TEST(TwinHydraulics, ALoadBeyondReliefStallsTheAxisAndNeverFalls) {
  Twin twin(urdf(), parameters());
  const std::array<double, kTwinAxes> pose{0, 0.3, 13.0, 0.3, 0, 0, 1.0};
  twin.set_configuration(pose, 3000.0);
  const PumpParameters& pump = twin.parameters().pump;
  const ActuatorParameters& luff = twin.parameters().axes[kLuff].actuator;
  const double hold = twin.holding_efforts()[kLuff];
  const double k = luff.displacement(twin.actuator_position(kLuff), 1);
  // The premise: more than relief x area x lever arm, less than the ports hold.
  ASSERT_GT(hold, pump.relief_pressure_Pa * k);
  ASSERT_LT(hold, pump.port_relief_pressure_Pa * k);
  const double q0 = twin.axis_position(kLuff);
  twin.set_command(kLuff, 1.0);
  bool saturated = true;
  for (int n = 0; n < 2000; ++n) {
    twin.advance(1);
    saturated = saturated && twin.saturated(kLuff);
    // Still to within one encoder count (the transmission's twist moves).
    ASSERT_NEAR(twin.axis_position(kLuff), q0, 1e-4);
  }
  EXPECT_TRUE(saturated);
  EXPECT_TRUE(twin.stalled(kLuff));
}

TEST(TwinHydraulics, LoweringNeverRunsAheadOfTheCommand) {
  for (double mass : {0.0, 1000.0}) {
    Twin twin(urdf(), parameters());
    twin.set_configuration({0, 0.7, 6.0, 0.7, 0, 0, 1.0}, mass);
    const ActuatorParameters& luff = twin.parameters().axes[kLuff].actuator;
    twin.set_command(kLuff, -0.5);
    double worst = 0;
    for (int n = 0; n < 2500; ++n) {
      // The valve's flow over the rod side's displacement where the step
      // starts (the lever arm is evaluated there).
      const double x = twin.actuator_position(kLuff);
      twin.advance(1);
      const double commanded = quantised(0.5) * luff.valve_flow_m3_s *
                               twin.hydraulics().supply.sharing / luff.displacement(x, -1);
      worst = std::max(worst, -twin.state().motor_velocity[kLuff] / commanded);
    }
    // The over-centre valve meters the cylinder: it never runs ahead of the
    // flow into its rod side (the boom itself may ring about it on the
    // compliant transmission, eq. 2). It does reach the commanded speed.
    EXPECT_LE(worst, 1 + 1e-12) << mass;
    EXPECT_GT(worst, 0.99) << mass;
    EXPECT_LT(twin.axis_position(kLuff), 0.7 - 0.05) << mass;
  }
}

TEST(TwinHydraulics, LuffSpeedAtConstantFlowFollowsThePinTriangle) {
  for (double q : {0.0, 0.25, 0.5, 0.75, 1.0}) {
    Twin twin(urdf(), parameters());
    twin.set_configuration({0, q, 2.0, q, 0, 0, 1.0}, 0.0);
    const ActuatorParameters& luff = twin.parameters().axes[kLuff].actuator;
    twin.set_command(kLuff, 0.4);
    const MeanSpeed v = mean_speeds(twin, {kLuff}, [&](std::size_t, double x) {
      return quantised(0.4) * luff.valve_flow_m3_s /
             (luff.bore_area_m2 * lever_arm_by_hand(luff, x));
    })[0];
    expect_flow_conserved(v, "slew");
  }
}

TEST(TwinHydraulics, HoldingPressureIsTheStaticTorqueOverAreaAndLeverArm) {
  for (double q : {0.0, 0.5, 1.0}) {
    Twin twin(urdf(), parameters());
    twin.set_configuration({0, q, 4.0, -q, 0, 0, 2.0}, 500.0);
    const double hold = twin.holding_efforts()[kLuff];
    twin.advance(1);
    const ActuatorParameters& luff = twin.parameters().axes[kLuff].actuator;
    // The lever arm where the cylinder is: at the link's angle plus the
    // transmission's twist under the holding torque.
    const double by_hand =
        hold / (luff.bore_area_m2 * lever_arm_by_hand(luff, twin.actuator_position(kLuff)));
    EXPECT_NEAR(twin.hydraulics().load_pressure_Pa[kLuff], by_hand, 1e-12 * by_hand) << q;
    EXPECT_FALSE(twin.saturated(kLuff));
  }
}

TEST(TwinHydraulics, APinTriangleThatFoldsFlatIsRejected) {
  TwinParameters p = parameters();
  p.axes[kFork].actuator.angle_at_zero_rad = 0.5;  // 0.5 - 1.3 < 0 at the lower stop
  try {
    Twin twin(urdf(), p);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("axis 'fork'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace telecosim::plant
