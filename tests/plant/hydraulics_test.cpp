// The hydraulic circuit's laws against hand calculations.
#include "telecosim/plant/hydraulics.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

namespace telecosim::plant {
namespace {

PumpParameters pump() {
  PumpParameters p;
  p.max_flow_m3_s = 3e-3;
  p.margin_pressure_Pa = 2e6;
  p.relief_pressure_Pa = 3e7;
  p.power_limit_W = 40000;
  p.overrunning_pressure_Pa = 3e6;
  p.port_relief_pressure_Pa = 3.6e7;
  return p;
}

TEST(FlowSharing, OneValveAloneGetsItsFullFlow) {
  const std::array<FlowDemand, 3> d{{{1e-3, 1e7}, {0, 0}, {0, 0}}};
  const SupplyState s = share_flow(pump(), d.data(), d.size());
  EXPECT_DOUBLE_EQ(s.pump_pressure_Pa, 1.2e7);  // 100 bar + 20 bar margin
  EXPECT_DOUBLE_EQ(s.sharing, 1.0);
  EXPECT_DOUBLE_EQ(s.pump_flow_m3_s, 1e-3);
}

TEST(FlowSharing, DemandsBeyondThePumpAreScaledAlike) {
  // 2 + 1.5 + 0.5 L/s asked, highest load 80 bar: the pump gives
  // min(3 L/s, 40 kW / 100 bar = 4 L/s) = 3 L/s, so each valve 3/4 of its demand.
  const std::array<FlowDemand, 3> d{{{2e-3, 8e6}, {1.5e-3, 5e6}, {0.5e-3, 1e6}}};
  const SupplyState s = share_flow(pump(), d.data(), d.size());
  EXPECT_DOUBLE_EQ(s.pump_pressure_Pa, 1e7);
  EXPECT_DOUBLE_EQ(s.sharing, 0.75);
  EXPECT_DOUBLE_EQ(s.pump_flow_m3_s, 3e-3);
  // Two valves only, at 180 bar: power allows 40 kW / 200 bar = 2 L/s of 3.5.
  const std::array<FlowDemand, 2> two{{{2e-3, 1.8e7}, {1.5e-3, 5e6}}};
  const SupplyState t = share_flow(pump(), two.data(), two.size());
  EXPECT_DOUBLE_EQ(t.pump_pressure_Pa, 2e7);
  EXPECT_NEAR(t.sharing, 2.0 / 3.5, 1e-15);
  EXPECT_NEAR(t.pump_flow_m3_s, 2e-3, 1e-18);
}

TEST(FlowSharing, PressureStopsAtReliefAndStandbyIsTheMargin) {
  const std::array<FlowDemand, 1> d{{{2e-3, 3.5e7}}};
  const SupplyState s = share_flow(pump(), d.data(), d.size());
  EXPECT_DOUBLE_EQ(s.pump_pressure_Pa, 3e7);
  EXPECT_NEAR(s.pump_flow_m3_s, 4e4 / 3e7, 1e-18);  // power-limited at relief
  EXPECT_NEAR(s.sharing, 4e4 / 3e7 / 2e-3, 1e-15);
  const std::array<FlowDemand, 1> closed{{{0, 0}}};
  const SupplyState idle = share_flow(pump(), closed.data(), closed.size());
  EXPECT_DOUBLE_EQ(idle.pump_pressure_Pa, 2e6);
  EXPECT_DOUBLE_EQ(idle.pump_flow_m3_s, 0.0);
}

TEST(PinTriangle, LengthAndLeverArmByTheLawOfCosines) {
  ActuatorParameters a;
  a.kind = ActuatorParameters::Kind::kCylinder;
  a.pin_triangle = true;
  a.base_pin_distance_m = 3;
  a.rod_pin_distance_m = 4;
  a.angle_at_zero_rad = 3.14159265358979323846 / 2 - 0.25;
  a.bore_area_m2 = 0.02;
  a.annulus_area_m2 = 0.012;
  // At q = 0.25 the pins make a right angle: a 3-4-5 triangle, and the
  // lever arm is the height on the hypotenuse, 3 * 4 / 5.
  EXPECT_NEAR(a.cylinder_length(0.25), 5.0, 1e-12);
  EXPECT_NEAR(a.lever_arm(0.25), 2.4, 1e-12);
  EXPECT_NEAR(a.displacement(0.25, 1), 0.02 * 2.4, 1e-15);
  EXPECT_NEAR(a.displacement(0.25, -1), 0.012 * 2.4, 1e-15);
  // The lever arm is the derivative of the length (central difference).
  for (double q : {-0.5, 0.0, 0.4, 1.0}) {
    const double h = 1e-6;
    EXPECT_NEAR(a.lever_arm(q), (a.cylinder_length(q + h) - a.cylinder_length(q - h)) / (2 * h),
                1e-8);
  }
  ActuatorParameters prismatic = a;
  prismatic.pin_triangle = false;
  prismatic.motion_ratio = 2;
  EXPECT_DOUBLE_EQ(prismatic.lever_arm(1.0), 0.5);
}

TEST(OilColumn, FlowBuildsEffortUpToReliefAndNoFurther) {
  // beta = 1e8 per unit, h = 1 ms: 0.1 unit/s of flow speed adds 1e4 per step.
  const EffortStep a = step_effort(0, 1, 0.1, 0.0, 1e8, 1e-3, 1e6, 0, 2e6, 2e6);
  EXPECT_DOUBLE_EQ(a.effort, 1e4);
  EXPECT_FALSE(a.saturated);
  const EffortStep b = step_effort(0.995e6, 1, 0.1, 0.0, 1e8, 1e-3, 1e6, 0, 2e6, 2e6);
  EXPECT_DOUBLE_EQ(b.effort, 1e6);  // the relief passes the rest of the flow
  EXPECT_TRUE(b.saturated);
  // A load pushing the actuator back compresses the column beyond relief
  // (the load-holding valve holds), up to the port relief.
  const EffortStep c = step_effort(1e6, 1, 0.1, -0.05, 1e8, 1e-3, 1e6, 0, 2e6, 2e6);
  EXPECT_DOUBLE_EQ(c.effort, 1e6 + 5e3);
  const EffortStep d = step_effort(1.999e6, 1, 0.1, -0.05, 1e8, 1e-3, 1e6, 0, 2e6, 2e6);
  EXPECT_DOUBLE_EQ(d.effort, 2e6);
  EXPECT_TRUE(d.saturated);
  // Lowering (dir -1) under a supporting effort: the flow is along -1, so
  // the column's effort falls with the flow and rises as the load overruns.
  const EffortStep e = step_effort(5e5, -1, 0.1, -0.15, 1e8, 1e-3, 1e6, 0, 2e6, 2e6);
  EXPECT_DOUBLE_EQ(e.effort, 5e5 + 5e3);
  // Valve closed: the column follows the actuator alone; rate limit r_max.
  EXPECT_DOUBLE_EQ(step_effort(5e5, 0, 0.0, 0.01, 1e8, 1e-3, 1e6, 0, 2e6, 2e6).effort, 5e5 - 1e3);
  EXPECT_DOUBLE_EQ(step_effort(0, 1, 0.1, 0.0, 1e8, 1e-3, 1e6, 2e6, 2e6, 2e6).effort, 2e3);
}

TEST(OilColumn, LoadPressureOfPushingAndOverrunningLoads) {
  const PumpParameters p = pump();
  EXPECT_DOUBLE_EQ(load_pressure(p, 2e5, 1, 0.01), 2e7);    // lifting: effort / displacement
  EXPECT_DOUBLE_EQ(load_pressure(p, 2e5, -1, 0.01), 3e6);   // lowering it: the pilot pressure
  EXPECT_DOUBLE_EQ(load_pressure(p, -2e5, -1, 0.01), 2e7);  // pulling a load in
}

}  // namespace
}  // namespace telecosim::plant
