// The host's safety rules on a fake clock.
#include "telecosim/hardware/gateway_client.hpp"

#include <gtest/gtest.h>

namespace telecosim::hardware {
namespace {

CanMessage status(MachineState state = MachineState::kReady) {
  Status s;
  s.state = state;
  return encode_status(s, {});
}

/// Advance by `ms` in 1 ms ticks with fresh status every 20 ms; return the
/// last command sent.
Command run(GatewayClient& c, int ms, bool feedback = true) {
  Command last;
  for (int t = 0; t < ms; ++t) {
    if (feedback && t % 20 == 0) c.receive(status());
    for (const CanMessage& m : c.process(1000)) (void)decode_command_frame(m, {}, last, nullptr);
  }
  return last;
}

TEST(GatewayClient, EnablesOnlyAtRestAndThenDrives) {
  GatewayClient c({});
  (void)run(c, 40);
  c.set_commands({0.5, 0, 0, 0, 0, 0, 0});
  EXPECT_FALSE(c.request_enable(true));  // a non-zero command: refused
  Command sent = run(c, 40);
  EXPECT_FALSE(sent.enable);
  EXPECT_EQ(sent.drive[0], 0);
  c.set_commands({});
  EXPECT_TRUE(c.request_enable(true));
  c.set_commands({0.5, -1.0, 0, 0, 0, 0, 2.0});
  sent = run(c, 40);
  EXPECT_TRUE(sent.enable);
  EXPECT_EQ(sent.drive[0], 64);
  EXPECT_EQ(sent.drive[1], -127);
  EXPECT_EQ(sent.drive[6], 127);  // clamped to full valve
}

TEST(GatewayClient, SilenceGoesNeutralAndLatchesUntilReset) {
  GatewayClient c({});
  (void)run(c, 40);
  c.set_commands({});
  ASSERT_TRUE(c.request_enable(true));
  c.set_commands({0.3, 0, 0, 0, 0, 0, 0});
  EXPECT_EQ(run(c, 40).drive[0], 38);
  // The gateway falls silent (its last status came 20 ms before the end of
  // the run above): after 100 ms the client is faulted, neutral, stop.
  Command sent = run(c, 70, false);
  EXPECT_EQ(c.fault(), ClientFault::kNone);
  sent = run(c, 30, false);
  EXPECT_EQ(c.fault(), ClientFault::kStaleFeedback);
  EXPECT_EQ(sent.drive[0], 0);
  EXPECT_TRUE(sent.stop);
  EXPECT_FALSE(sent.enable);
  // Feedback returns: still latched, until an explicit reset.
  sent = run(c, 60);
  EXPECT_EQ(c.fault(), ClientFault::kStaleFeedback);
  EXPECT_FALSE(c.request_enable(true));
  c.reset_fault();
  c.set_commands({});
  EXPECT_TRUE(c.request_enable(true));
}

TEST(GatewayClient, RepeatedBadFramesLatchAFaultAndAreCounted) {
  GatewayClient c({});
  (void)run(c, 40);
  CanMessage bad = status();
  bad.data[1] ^= 0xFF;  // breaks the CRC
  for (int i = 0; i < 4; ++i) c.receive(bad);
  EXPECT_EQ(c.fault(), ClientFault::kNone);  // not yet: 4 < 5
  c.receive(bad);
  EXPECT_EQ(c.fault(), ClientFault::kBadFrames);
  EXPECT_EQ(c.rejected_frames(), 5);
}

TEST(GatewayClient, RepeatedPositionFramesAreStale) {
  GatewayClient c({});
  const CanMessage p = encode_positions(kPgnPositionsSlewLuff, 0.1, 0.2, 4, {});
  c.receive(p);
  EXPECT_NEAR(*c.position(1), 0.2, 1e-12);
  c.receive(p);
  EXPECT_EQ(c.rejected_frames(), 1);
}

TEST(GatewayClient, AGatewayFaultLatches) {
  GatewayClient c({});
  c.receive(status(MachineState::kFault));
  EXPECT_EQ(c.fault(), ClientFault::kGatewayFault);
}

TEST(GatewayClient, CommandsAreSlewLimited) {
  GatewayClientConfig config;
  config.max_command_rate_per_s = 2.0;  // full scale in 0.5 s: 5 counts per 20 ms
  GatewayClient c(config);
  (void)run(c, 40);
  c.set_commands({});
  ASSERT_TRUE(c.request_enable(true));
  c.set_commands({1.0, 0, 0, 0, 0, 0, 0});
  int previous = 0;
  for (int cycle = 0; cycle < 30; ++cycle) {
    const Command sent = run(c, 20);
    EXPECT_LE(sent.drive[0] - previous, 5);
    previous = sent.drive[0];
  }
  EXPECT_EQ(previous, 127);
}

}  // namespace
}  // namespace telecosim::hardware
