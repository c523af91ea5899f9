#include "telecosim/controller/joint_follower.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

namespace telecosim::controller {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180;

TEST(AxisError, RevoluteAxesUseTheShortestAngle) {
  EXPECT_NEAR(axis_error(AxisKind::kRevolute, 179 * kDeg, -179 * kDeg), -2 * kDeg, 1e-12);
  EXPECT_NEAR(axis_error(AxisKind::kRevolute, -179 * kDeg, 179 * kDeg), 2 * kDeg, 1e-12);
  EXPECT_NEAR(axis_error(AxisKind::kRevolute, 0.5, 0.2), 0.3, 1e-15);
  EXPECT_NEAR(axis_error(AxisKind::kPrismatic, 19.0, -19.0), 38.0, 1e-15);
  EXPECT_NEAR(shortest_angle(3 * 3.14159265358979323846), 3.14159265358979323846, 1e-12);
}

/// Two axes with P-only laws (u = e), so outputs can be computed by hand.
JointFollower make(std::vector<FollowerAxis> axes) {
  std::vector<AxisLaw> laws;
  LoopSettings s;
  s.output_min = -10;
  s.output_max = 10;
  for (std::size_t i = 0; i < axes.size(); ++i)
    laws.emplace_back(Pid({.kp = 1, .ki = 0, .kd = 0}, s));
  return JointFollower(std::move(axes), std::move(laws), 0.01, 1.0);
}

struct Io {
  std::array<double, 2> ref{};
  std::array<double, 2> q{};
  std::array<AxisOutput, 2> out{};
  FollowerInput input() { return {ref, q}; }
};

TEST(JointFollower, TracksTheReferenceWithWrappedErrors) {
  auto f = make({{.kind = AxisKind::kRevolute}, {.kind = AxisKind::kPrismatic}});
  Io io;
  io.ref = {179 * kDeg, 2.0};
  io.q = {-179 * kDeg, 1.5};
  f.update(io.input(), io.out);
  EXPECT_NEAR(io.out[0].error, -2 * kDeg, 1e-12);
  EXPECT_NEAR(io.out[0].command, -2 * kDeg, 1e-12);
  EXPECT_NEAR(io.out[1].command, 0.5, 1e-15);
  EXPECT_EQ(f.mode(), FollowerMode::kTracking);
}

TEST(JointFollower, EstopLatchesZeroUntilReset) {
  auto f = make({{}, {}});
  Io io;
  io.ref = {1, 1};
  FollowerInput in = io.input();
  in.estop = true;
  f.update(in, io.out);
  EXPECT_EQ(io.out[0].command, 0.0);
  in.estop = false;  // released, but still latched
  f.update(in, io.out);
  EXPECT_EQ(io.out[0].command, 0.0);
  EXPECT_TRUE(f.estop_latched());
  in.estop_reset = true;  // rising edge clears
  f.update(in, io.out);
  EXPECT_FALSE(f.estop_latched());
  EXPECT_EQ(io.out[0].command, 1.0);
}

TEST(JointFollower, PauseHoldsThePositionAndResumeContinues) {
  auto f = make({{}, {}});
  Io io;
  io.ref = {1, 1};
  io.q = {0.3, 0.4};
  FollowerInput in = io.input();
  in.pause = true;
  f.update(in, io.out);
  EXPECT_EQ(f.mode(), FollowerMode::kPaused);
  EXPECT_EQ(io.out[0].command, 0.0);  // holding where it is
  io.q = {0.35, 0.4};                 // drifts: pushed back to 0.3
  f.update(in, io.out);
  EXPECT_NEAR(io.out[0].command, -0.05, 1e-15);
  in.pause = false;
  f.update(in, io.out);
  EXPECT_NEAR(io.out[0].command, 0.65, 1e-15);
}

TEST(JointFollower, DisabledAxesAndDisableOutputExactlyZero) {
  auto f = make({{.enabled = false}, {}});
  Io io;
  io.ref = {1, 1};
  f.update(io.input(), io.out);
  EXPECT_EQ(io.out[0].command, 0.0);
  EXPECT_EQ(io.out[1].command, 1.0);
  FollowerInput in = io.input();
  in.enable = false;
  f.update(in, io.out);
  EXPECT_EQ(io.out[1].command, 0.0);
  EXPECT_EQ(f.mode(), FollowerMode::kDisabled);
}

TEST(JointFollower, OutputAndSlewLimits) {
  auto f = make({{.output_min = -0.2, .output_max = 0.3, .slew_rate_per_s = 5}, {}});
  Io io;
  io.ref = {1, 0};
  f.update(io.input(), io.out);
  EXPECT_NEAR(io.out[0].command, 0.05, 1e-15);  // 5/s * 0.01 s from 0
  EXPECT_TRUE(io.out[0].saturated);
  for (int n = 0; n < 20; ++n) f.update(io.input(), io.out);
  EXPECT_EQ(io.out[0].command, 0.3);
}

TEST(JointFollower, FlowSharingCutsTheLowerRankAfterTheOutputLimitsAndBeforeTheSlewLimit) {
  std::vector<AxisLaw> laws;
  LoopSettings s;
  s.output_min = -10;
  s.output_max = 10;
  for (int i = 0; i < 2; ++i) laws.emplace_back(Pid({.kp = 1, .ki = 0, .kd = 0}, s));
  // Axis 0 limited to 0.8 (demand 0.8 x 2), axis 1 rated 1, budget 2: axis 1
  // (rank 2) gets the 0.4 left whatever its error, then at most 5/s x 0.01 s.
  JointFollower f({{.output_min = -1, .output_max = 0.8}, {.slew_rate_per_s = 5}}, std::move(laws),
                  0.01, 1.0, {.budget_m3_s = 2, .rated_flow_m3_s = {2, 1}, .priority = {1, 2}});
  Io io;
  io.ref = {1, 1};
  f.update(io.input(), io.out);
  EXPECT_EQ(io.out[0].command, 0.8);
  EXPECT_NEAR(io.out[1].command, 0.05, 1e-15);  // the slew limit, below the 0.4 share
  for (int n = 0; n < 20; ++n) f.update(io.input(), io.out);
  EXPECT_NEAR(io.out[1].command, 0.4, 1e-15);
  EXPECT_TRUE(io.out[1].saturated);
  EXPECT_EQ(io.out[1].error, 1);
  io.q[0] = 1;  // axis 0 there: axis 1 gets its whole command back
  for (int n = 0; n < 20; ++n) f.update(io.input(), io.out);
  EXPECT_EQ(io.out[0].command, 0);
  EXPECT_EQ(io.out[1].command, 1);
  EXPECT_FALSE(io.out[1].saturated);
  std::vector<AxisLaw> two(2, Pid({.kp = 1, .ki = 0, .kd = 0}, s));
  try {
    JointFollower({{}, {}}, two, 0.01, 1.0, {.budget_m3_s = 1});  // no flows, no ranks
    ADD_FAILURE() << "flow sharing without ranks accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "follower: flow sharing for 0 axes, but 2 axes");
  }
}

TEST(JointFollower, AnAxisWaitingForFlowDoesNotWindUp) {
  LoopSettings s;
  std::vector<AxisLaw> laws(2, Pid({.kp = 1, .ki = 2, .kd = 0}, s));
  // Budget 1 = axis 0 at full command: axis 1 (rank 2) gets nothing.
  JointFollower f({{}, {}}, std::move(laws), 0.01, 1.0,
                  {.budget_m3_s = 1, .rated_flow_m3_s = {1, 1}, .priority = {1, 2}});
  Io io;
  io.ref = {1, 0.2};
  for (int n = 0; n < 50; ++n) {
    f.update(io.input(), io.out);
    ASSERT_EQ(io.out[1].command, 0) << n;
    ASSERT_EQ(io.out[1].terms.integral, 0) << n;
  }
  // Axis 0 there: axis 1 gets its flow and integrates from 0, K_i h e per
  // sample (without the freeze it would start from 50 x 0.004 = 0.2).
  io.q[0] = 1;
  for (int n = 0; n < 10; ++n) f.update(io.input(), io.out);
  EXPECT_NEAR(io.out[1].terms.integral, 10 * 2 * 0.01 * 0.2, 1e-12);
  EXPECT_NEAR(io.out[1].command, 0.2 + 10 * 2 * 0.01 * 0.2, 1e-12);
}

TEST(JointFollower, WaypointsAdvanceOnlyWithinTolerance) {
  auto f = make({{.tolerance = 0.01}, {.kind = AxisKind::kPrismatic, .tolerance = 0.05}});
  f.start_trajectory({{"slew", "luff"}, {{1.0, {0.5, 2.0}}, {2.0, {1.0, 3.0}}}});
  Io io;
  io.q = {0.0, 2.0};
  f.update(io.input(), io.out);
  EXPECT_EQ(f.waypoint_index(), 0u);
  EXPECT_NEAR(io.out[0].command, 0.5, 1e-15);
  io.q = {0.495, 1.96};  // both inside their tolerances
  f.update(io.input(), io.out);
  EXPECT_EQ(f.waypoint_index(), 1u);
  io.q = {0.98, 3.0};  // slew 0.02 away: not yet
  f.update(io.input(), io.out);
  EXPECT_EQ(f.waypoint_index(), 1u);
  io.q = {0.995, 3.0};
  f.update(io.input(), io.out);
  EXPECT_TRUE(f.trajectory_done());
  EXPECT_FALSE(f.trajectory_active());
  io.q = {0.9, 3.0};  // keeps regulating at the last point
  f.update(io.input(), io.out);
  EXPECT_NEAR(io.out[0].command, 0.1, 1e-12);
}

TEST(JointFollower, AnUnreachedPointTimesOutAndHolds) {
  auto f = make({{}, {}});  // timeout 1 s
  f.start_trajectory({{"slew"}, {{1.0, {0.5}}}});
  Io io;
  for (int n = 0; n < 101; ++n) f.update(io.input(), io.out);
  EXPECT_TRUE(f.point_timed_out());
  EXPECT_FALSE(f.trajectory_active());
  EXPECT_EQ(io.out[0].command, 0.0);  // holding where it stopped
}

TEST(JointFollower, CancelDropsTheTrajectory) {
  auto f = make({{}, {}});
  f.start_trajectory({{"slew"}, {{1.0, {0.5}}}});
  Io io;
  FollowerInput in = io.input();
  in.cancel = true;
  f.update(in, io.out);
  EXPECT_FALSE(f.trajectory_active());
  EXPECT_EQ(f.mode(), FollowerMode::kHolding);
  EXPECT_EQ(io.out[0].command, 0.0);
}

TEST(JointFollower, StateRoundTripReplays) {
  // Laws with integral action, so that the state carries the history.
  auto integrating = [] {
    std::vector<AxisLaw> laws;
    LoopSettings s;
    s.output_min = -10;
    s.output_max = 10;
    for (int i = 0; i < 2; ++i) laws.emplace_back(Pid({.kp = 1, .ki = 2, .kd = 0}, s));
    return JointFollower({{}, {}}, std::move(laws), 0.01, 1.0);
  };
  auto a = integrating();
  auto restored = integrating();
  auto fresh = integrating();
  Io io;
  io.ref = {0.3, -0.2};
  for (int n = 0; n < 10; ++n) a.update(io.input(), io.out);
  std::vector<double> state;
  a.save_state(state);
  EXPECT_EQ(restored.load_state(state), state.size());
  Io other, unrestored;
  other.ref = unrestored.ref = io.ref;
  for (int n = 0; n < 10; ++n) {
    io.q = other.q = unrestored.q = {0.01 * n, 0.02 * n};
    a.update(io.input(), io.out);
    restored.update(other.input(), other.out);
    fresh.update(unrestored.input(), unrestored.out);
    for (std::size_t k = 0; k < 2; ++k) {
      EXPECT_EQ(io.out[k].command, other.out[k].command);
      // 10 samples of integral, 2 x 0.3 x 0.1 s = 0.06 on axis 0: not restored, it is missing.
      EXPECT_GT(std::abs(io.out[k].command - unrestored.out[k].command), 0.03) << n;
    }
  }
}

}  // namespace
}  // namespace telecosim::controller
