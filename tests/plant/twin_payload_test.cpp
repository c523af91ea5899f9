// The payload on its cable against the pendulum's laws: period, energy,
// sway excited by slewing and its damping, and the inertia it adds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "telecosim/plant/twin.hpp"
#include "twin_test_util.hpp"

namespace telecosim::plant {
namespace {

using namespace test;

constexpr double kG = 9.80665;
constexpr double kPi = 3.14159265358979323846;

/// Every axis held rigidly (stiction far above any load), sway undamped
/// unless `damping_ratio` says otherwise.
TwinParameters held(double damping_ratio = 0.0) {
  TwinParameters p = parameters();
  for (AxisParameters& a : p.axes) {
    a.friction = true;
    a.friction_law.static_effort = 1e12;
  }
  p.payload.sway_damping_ratio = damping_ratio;
  return p;
}

/// The hook (URDF) and the panel (a box below it) as one compound
/// pendulum hanging `cable_m` below the cable's top: mass, depth of the
/// centre of mass, and the moments of inertia about the top for swings
/// about the hook's x and y axes.
struct Pendulum {
  double m, l, I_x, I_y;
};
Pendulum pendulum_by_hand(const TwinParameters& p, double cable_m, double panel_kg) {
  const RobotDescription r = urdf();
  const LinkDescription& hook = r.links[*r.find_link("winch_link")];
  const double z_hook = cable_m - hook.p_LoLcm_L.z();  // depths below the top
  const double z_panel = cable_m + p.payload.hook_to_panel_centre_m;
  const auto& s = p.payload.panel_size_m;
  Pendulum d;
  d.m = hook.mass_kg + panel_kg;
  d.l = (hook.mass_kg * z_hook + panel_kg * z_panel) / d.m;
  d.I_x = hook.I_Lcm_L(0, 0) + hook.mass_kg * z_hook * z_hook +
          panel_kg / 12 * (s[1] * s[1] + s[2] * s[2]) + panel_kg * z_panel * z_panel;
  d.I_y = hook.I_Lcm_L(1, 1) + hook.mass_kg * z_hook * z_hook +
          panel_kg / 12 * (s[0] * s[0] + s[2] * s[2]) + panel_kg * z_panel * z_panel;
  return d;
}

/// Period of the swing coordinate k about `centre`, from its crossings.
double measured_period(Twin& twin, std::size_t k, double centre, double duration_s) {
  const long steps = std::lround(duration_s / twin.parameters().physics_step_s);
  double previous = 0, first = -1, last = -1;
  int crossings = 0;
  for (long n = 0; n < steps; ++n) {
    twin.advance(1);
    const double x = twin.state().swing_q[k] - centre;
    if (n > 0 && x * previous < 0) {
      // Linear interpolation of the crossing time.
      const double t = twin.state().time_s - twin.parameters().physics_step_s * x / (x - previous);
      if (first < 0) first = t;
      last = t;
      ++crossings;
    }
    previous = x;
  }
  return 2 * (last - first) / (crossings - 1);
}

TEST(Payload, SmallSwingPeriodIsThatOfTheCompoundPendulum) {
  const double panel = 400;
  for (double cable : {1.0, 3.0, 6.0}) {
    for (std::size_t k : {0u, 1u}) {
      const TwinParameters p = held();
      Twin twin(urdf(), p);
      twin.set_configuration({0, 0.3, 2.0, 0.3, 0, 0, cable}, panel);
      TwinState s = twin.state();
      const double hanging = s.swing_q[k];
      s.swing_q[k] += 0.01;
      twin.set_state(s);
      const Pendulum d = pendulum_by_hand(p, cable, panel);
      const double I = k == 0 ? d.I_x : d.I_y;
      // The compound pendulum's period with the amplitude term of 0.01 rad
      // (theta0^2 / 16 = 6.25e-6 of it).
      const double expected = 2 * kPi * std::sqrt(I / (d.m * kG * d.l)) * (1 + 0.01 * 0.01 / 16);
      const double simple = 2 * kPi * std::sqrt(cable / kG);  // no inertia: far off
      EXPECT_GT(std::abs(expected - simple), 0.05 * simple);
      // Semi-implicit Euler stretches the period by (w h)^2 / 24, below 1e-6
      // here (w h < 0.005); the interpolated crossings are finer still.
      const double wh = 2 * kPi / expected * p.physics_step_s;
      EXPECT_NEAR(measured_period(twin, k, hanging, 4 * expected), expected,
                  (wh * wh / 24 + 1e-6) * expected)
          << "cable " << cable << " m, axis " << k;
    }
  }
}

TEST(Payload, UndampedSwayConservesEnergyToIntegratorTolerance) {
  auto drift = [](double h) {
    TwinParameters p = held();
    p.physics_step_s = h;
    Twin twin(urdf(), p);
    twin.set_configuration({0, 0.3, 2.0, 0.3, 0, 0, 3.0}, 400.0);
    TwinState s = twin.state();
    s.swing_q[0] += 0.1;
    s.swing_q[1] -= 0.05;
    twin.set_state(s);
    return energy_drift(twin, p, 10.0, std::lround(0.1 / h));
  };
  const EnergyDrift coarse = drift(2e-3), fine = drift(5e-4);
  // Unlike the free fall, the swing's error is not its half-step lag (that
  // is a tenth of it) but a steady loss, 0.17 J of ~80 J in 10 s at
  // 2 ms: the velocity form's error with the two swing angles' mass matrix
  // changing along the swing, first order in h. So the drift must vanish as
  // h -> 0: extrapolated from h and h / 4, what is left is the next order,
  // whose share of the error is about w h = 0.3 % (w = 1.7 rad/s); 5 %.
  EXPECT_LT(fine.worst, coarse.worst / 3);
  EXPECT_LT(std::abs(4 * fine.worst - coarse.worst) / 3, 0.05 * coarse.worst);
}

TEST(Payload, SlewingExcitesSwayThatDecaysWithTheStatedDamping) {
  const double zeta = 0.05;
  TwinParameters p = parameters();
  p.payload.sway_damping_ratio = zeta;
  Twin twin(urdf(), p);
  twin.set_configuration({0, 0.3, 2.0, 0.3, 0, 0, 3.0}, 400.0);
  twin.set_command(kSlew, 0.1);
  twin.advance(1000);
  twin.set_command(kSlew, 0.0);
  twin.advance(500);  // the turret stops; the panel keeps swinging
  // From here the machine is held still (every axis stuck, with a stiction
  // far above any load), so only the sway's own damping acts.
  TwinState s = twin.state();
  std::fill(s.u.begin(), s.u.end(), 0.0);
  s.motor_velocity.fill(0.0);
  s.stuck.fill(true);
  Twin rigid(urdf(), held(zeta));
  rigid.set_configuration({0, 0.3, 2.0, 0.3, 0, 0, 3.0}, 400.0);
  rigid.set_state(s);
  std::vector<double> peaks;
  double a = 0, b = 0;
  for (int n = 0; n < 15000 && peaks.size() < 6; ++n) {
    rigid.advance(1);
    const double c = rigid.payload().sway_across_jib_rad;
    if (n >= 2 && std::abs(b) > std::abs(a) && std::abs(b) >= std::abs(c))
      peaks.push_back(std::abs(b));
    a = b;
    b = c;
  }
  ASSERT_GE(peaks.size(), 5u);
  // The slew made it swing, and the swing is small (linear damping law).
  EXPECT_GT(peaks[0], 0.01);
  EXPECT_LT(peaks[0], 0.1);
  // Half a period apart: amplitude ratio exp(-pi zeta / sqrt(1 - zeta^2)).
  // The semi-implicit step decays by sqrt(1 - 2 zeta w h) instead of
  // exp(-zeta w h): (zeta w h)^2 per step, 3e-5 over the pi / (w h) = 670
  // steps of a half period (w h = 0.0047); the sampled peaks are low by at
  // most (w h / 2)^2 / 2 = 3e-6. Bound: a few times their sum.
  const double ratio = std::pow(peaks[4] / peaks[0], 1.0 / 4.0);
  EXPECT_NEAR(ratio, std::exp(-kPi * zeta / std::sqrt(1 - zeta * zeta)), 2e-4);
}

TEST(Payload, BothIntegrationsReportTheSameSwayAndPanelPosition) {
  TwinParameters fast = parameters(), reference = parameters();
  fast.integration = Integration::kFast;
  reference.integration = Integration::kReference;
  Twin a(urdf(), fast), b(urdf(), reference);
  a.set_configuration({0.4, 0.5, 3.0, 0.2, 0.3, 0.1, 2.0}, 300.0);
  b.set_configuration({0.4, 0.5, 3.0, 0.2, 0.3, 0.1, 2.0}, 300.0);
  TwinState s = a.state();
  s.swing_q = {0.12, -0.07};
  a.set_state(s);
  b.set_state(s);
  const PayloadReport x = a.payload(), y = b.payload();
  for (std::size_t k = 0; k < 3; ++k) EXPECT_NEAR(x.p_WPanel_W[k], y.p_WPanel_W[k], 1e-12);
  EXPECT_NEAR(x.sway_along_jib_rad, y.sway_along_jib_rad, 1e-12);
  EXPECT_NEAR(x.sway_across_jib_rad, y.sway_across_jib_rad, 1e-12);
  EXPECT_GT(std::abs(x.sway_across_jib_rad), 0.01);
}

TEST(Payload, ItsInertiaLowersTheLuffTwoInertiaFrequencyAsByHand) {
  // A heavy motor side (J_m >> J_l) makes the frequency sqrt(K / J_l): the
  // panel adds m v_z^2 (the cable is held rigid along its length) plus the
  // reduced mass m I_c / (I_c + m l^2) for the tip's horizontal motion
  // (the pendulum swings about its top), v the cable top's velocity per
  // unit luff rate.
  auto frequency = [](double panel) {
    TwinParameters p = held();
    AxisParameters& luff = p.axes[kLuff];
    luff.friction = false;
    luff.motor_damping = luff.link_damping = luff.hydraulic_stiffness = luff.hydraulic_damping = 0;
    luff.motor_inertia = 1e9;
    Twin twin(urdf(), p);
    twin.set_configuration({0, 0.3, 2.0, -0.3, 0, 0, 2.0}, panel);
    TwinState s = twin.state();
    s.effort[kLuff] = twin.transmission_effort(kLuff);
    s.motor_position[kLuff] += 1e-4;
    twin.set_state(s);
    double previous = 0, first = -1, last = -1;
    int crossings = 0;
    for (int n = 0; n < 1500; ++n) {
      twin.advance(1);
      const double x = twin.state().motor_position[kLuff] - twin.axis_position(kLuff) -
                       s.effort[kLuff] / luff.stiffness;
      if (n > 0 && x * previous < 0) {  // placed by linear interpolation
        const double t = twin.state().time_s - p.physics_step_s * x / (x - previous);
        if (first < 0) first = t;
        last = t;
        ++crossings;
      }
      previous = x;
    }
    return (crossings - 1) / (2 * (last - first));
  };
  const double empty = frequency(0.0), loaded = frequency(500.0);
  // The cable top's velocity per unit luff rate, from the URDF at this pose.
  const RobotDescription r = urdf();
  std::vector<double> q(r.joints.size(), 0.0);
  q[*r.find_joint("cylinder_to_arm1_joint")] = 0.3;
  for (const char* j :
       {"arm_link1_to_arm2_joint", "arm_link2_to_arm3_joint", "arm_link3_to_arm4_joint"})
    q[*r.find_joint(j)] = 2.0 / 3;
  q[*r.find_joint("arm_link4_to_armFork_joint")] = -0.3;
  const auto poses = r.link_poses(q);
  const JointDescription& luff = r.joints[*r.find_joint("cylinder_to_arm1_joint")];
  const JointDescription& cable = r.joints[*r.find_joint("winch_link_to_basket_crane_link")];
  const Eigen::Isometry3d X_luff = poses[luff.parent_link] * luff.X_PJ;
  const Eigen::Vector3d n = X_luff.linear() * luff.axis_J;
  const Eigen::Vector3d top = (poses[cable.parent_link] * cable.X_PJ).translation();
  const Eigen::Vector3d v = n.cross(top - X_luff.translation());
  // The panel alone (the hook is in both runs): its own moment about its
  // centre for the horizontal push along the jib (a swing about y).
  const TwinParameters p = parameters();
  const double m = 500, l = 2.0 + p.payload.hook_to_panel_centre_m;
  const auto& size = p.payload.panel_size_m;
  const double I_c = m / 12 * (size[0] * size[0] + size[2] * size[2]);
  // The hook's own reduced mass changes too (the compound pendulum's centre
  // moves): compare hook + panel with the hook alone.
  const LinkDescription& hook = r.links[*r.find_link("winch_link")];
  const double lh = 2.0 - hook.p_LoLcm_L.z();
  const double Ih = hook.I_Lcm_L(1, 1);
  const double mt = m + hook.mass_kg;
  const double lt = (m * l + hook.mass_kg * lh) / mt;
  const double It_c = I_c + m * (l - lt) * (l - lt) + Ih + hook.mass_kg * (lh - lt) * (lh - lt);
  const double added = m * v.z() * v.z() + (mt * It_c / (It_c + mt * lt * lt) -
                                            hook.mass_kg * Ih / (Ih + hook.mass_kg * lh * lh)) *
                                               v.head<2>().squaredNorm();
  // f ~ sqrt(K / J_l): J_l from the unloaded frequency, then the ratio
  // (which also cancels the step's frequency error, (w h)^2 / 24 at both,
  // to 1e-8).
  const double K = p.axes[kLuff].stiffness;
  const double J_empty = K / std::pow(2 * kPi * empty, 2);
  const double expected = std::sqrt(K / (J_empty + added)) / (2 * kPi);
  EXPECT_LT(loaded, empty * 0.95);
  // The model takes the pendulum as not following at all at 3.7 Hz; it
  // swings at 0.26 Hz, so its horizontal reduced mass responds with
  // 1 / (1 - (w_swing / w)^2) - 1 = 0.5 % more: 3e-5 of the frequency. The
  // measured difference is of that order (3.5e-5); other effects of the
  // rigid-cable model are of that size too, so 2e-4 bounds them with room.
  EXPECT_NEAR(loaded, expected, 2e-4 * expected);
}

}  // namespace
}  // namespace telecosim::plant
