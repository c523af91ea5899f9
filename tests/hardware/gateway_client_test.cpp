// The host's safety rules on a fake clock, against a minimal gateway that
// answers every command cycle with its status and the three position frames.
#include "telecosim/hardware/gateway_client.hpp"

#include <gtest/gtest.h>

#include <functional>

namespace telecosim::hardware {
namespace {

/// The gateway's side, as simple as the protocol allows: enabled while the
/// last command has the enable bit (and no stop), echoes its counter, every
/// position frame with a fresh sequence counter. `mangle` may damage or
/// drop (return false) any frame it sends.
struct FakeGateway {
  Command last;
  bool have_command = false;
  bool refuses_enable = false;
  bool freeze_echo = false;
  std::uint8_t echo = 0;
  std::uint8_t sequence = 0;
  std::uint8_t fault_code = 0;
  std::function<bool(CanMessage&)> mangle = [](CanMessage&) { return true; };

  void take(const CanMessage& m) {
    Command c = last;
    const auto index = decode_command_frame(m, {}, c, nullptr);
    ASSERT_TRUE(index.has_value());
    last = c;
    have_command = true;
    if (!freeze_echo) echo = c.counter;
  }
  std::vector<CanMessage> feedback() {
    Status s;
    s.state = fault_code != 0 ? MachineState::kFault
              : have_command && last.enable && !last.stop && !refuses_enable
                  ? MachineState::kEnabled
                  : MachineState::kReady;
    s.fault_code = fault_code;
    s.echoed_counter = echo;
    std::vector<CanMessage> out{
        encode_status(s, {}), encode_positions(kPgnPositionsSlewLuff, 0.1, 0.2, sequence, {}),
        encode_positions(kPgnPositionsExtensionFork, 2.0, -0.3, sequence, {}),
        encode_positions(kPgnPositionsCrane, 0.5, std::nullopt, sequence, {})};
    ++sequence;
    std::vector<CanMessage> kept;
    for (CanMessage& m : out)
      if (mangle(m)) kept.push_back(m);
    return kept;
  }
};

/// Advance by `ms` in 1 ms ticks; every 20 ms the gateway answers (unless
/// silent). @return the last command sent.
Command run(GatewayClient& c, FakeGateway& g, int ms, bool silent = false) {
  Command last;
  for (int t = 0; t < ms; ++t) {
    for (const CanMessage& m : c.process(1000)) {
      (void)decode_command_frame(m, {}, last, nullptr);
      g.take(m);
    }
    if (!silent && t % 20 == 19)
      for (const CanMessage& m : g.feedback()) c.receive(m);
  }
  return last;
}

void expect_neutral_stop(const Command& sent) {
  for (std::int8_t d : sent.drive) EXPECT_EQ(d, 0);
  EXPECT_FALSE(sent.enable);
  EXPECT_TRUE(sent.stop);
}

TEST(GatewayClient, EnablesOnlyAtRestAndThenDrives) {
  GatewayClient c({});
  FakeGateway g;
  (void)run(c, g, 40);
  ASSERT_TRUE(c.comm_ok()) << c.missing();
  c.set_commands({0.5, 0, 0, 0, 0, 0, 0});
  EXPECT_FALSE(c.request_enable(true));  // a non-zero command: refused
  Command sent = run(c, g, 40);
  EXPECT_FALSE(sent.enable);
  EXPECT_EQ(sent.drive[0], 0);
  c.set_commands({});
  EXPECT_TRUE(c.request_enable(true));
  EXPECT_FALSE(c.enable_confirmed());
  c.set_commands({0.5, -1.0, 0, 0, 0, 0, 2.0});
  sent = run(c, g, 40);
  EXPECT_TRUE(c.enable_confirmed());
  EXPECT_TRUE(sent.enable);
  EXPECT_EQ(sent.drive[0], 64);
  EXPECT_EQ(sent.drive[1], -127);
  EXPECT_EQ(sent.drive[6], 127);  // clamped to full valve
  EXPECT_EQ(c.fault(), MachineFault::kNone);
  EXPECT_EQ(c.rejected_frames(), 0);
}

TEST(GatewayClient, WaitsForEveryFeedbackMessageBeforeEnabling) {
  GatewayClient c({});
  FakeGateway g;
  g.mangle = [](CanMessage& m) { return J1939Id::unpack(m.id)->pgn != kPgnPositionsCrane; };
  (void)run(c, g, 100);
  EXPECT_FALSE(c.comm_ok());
  EXPECT_EQ(c.missing(), "position crane");
  EXPECT_FALSE(c.request_enable(true));
}

/// Enabled and driving slew at 0.3.
void drive(GatewayClient& c, FakeGateway& g) {
  (void)run(c, g, 40);
  c.set_commands({});
  ASSERT_TRUE(c.request_enable(true));
  c.set_commands({0.3, 0, 0, 0, 0, 0, 0});
  ASSERT_EQ(run(c, g, 40).drive[0], 38);
  ASSERT_TRUE(c.enable_confirmed());
}

TEST(GatewayClient, SilenceGoesNeutralAndLatchesUntilReset) {
  GatewayClient c({});
  FakeGateway g;
  drive(c, g);
  // The gateway falls silent (its last answer came at the end of the run
  // above): 100 ms later the feedback is stale, 101 ms it latches.
  Command sent = run(c, g, 100, true);
  EXPECT_EQ(c.fault(), MachineFault::kNone);
  sent = run(c, g, 20, true);
  EXPECT_EQ(c.fault(), MachineFault::kStaleFeedback);
  EXPECT_EQ(c.fault_report().text(), "stale feedback (status 101 ms old, limit 100 ms)");
  expect_neutral_stop(sent);
  // Feedback returns: still latched, until an explicit reset.
  sent = run(c, g, 60);
  EXPECT_EQ(c.fault(), MachineFault::kStaleFeedback);
  expect_neutral_stop(sent);
  EXPECT_FALSE(c.request_enable(true));
  c.reset_fault();
  c.set_commands({});
  EXPECT_TRUE(c.request_enable(true));
}

TEST(GatewayClient, OnePositionMessageFallingSilentIsStale) {
  GatewayClient c({});
  FakeGateway g;
  drive(c, g);
  g.mangle = [](CanMessage& m) { return J1939Id::unpack(m.id)->pgn != kPgnPositionsExtensionFork; };
  expect_neutral_stop(run(c, g, 120));
  EXPECT_EQ(c.fault_report().text(),
            "stale feedback (positions extension/fork 101 ms old, limit 100 ms)");
}

/// Corrupt the CRC of every frame of `pgn` after `from` frames of it.
std::function<bool(CanMessage&)> bad_crc(std::uint32_t pgn) {
  return [pgn](CanMessage& m) {
    if (J1939Id::unpack(m.id)->pgn == pgn) m.data[7] ^= 0x5A;
    return true;
  };
}

TEST(GatewayClient, ABadStatusBetweenValidPositionFramesIsCountedPerMessage) {
  // The status alone goes bad: the valid position frames in between must not
  // reset its count. Fifth status rejected (at 100 ms) latches, before the
  // status could go stale (101 ms).
  GatewayClient c({});
  FakeGateway g;
  drive(c, g);
  g.mangle = bad_crc(kPgnStatus);
  (void)run(c, g, 80);
  EXPECT_EQ(c.fault(), MachineFault::kNone);
  EXPECT_EQ(c.rejected_frames(), 4);
  const Command sent = run(c, g, 20);
  EXPECT_EQ(c.fault(), MachineFault::kBadFrames);
  EXPECT_EQ(c.fault_report().text(),
            "repeated bad frames (status rejected 5 times in a row, last: bad CRC)");
  EXPECT_EQ(c.rejected_frames(), 5);
  (void)sent;
  expect_neutral_stop(run(c, g, 20));
}

TEST(GatewayClient, EachPositionMessageHasItsOwnCount) {
  for (const auto& [pgn, name] : {std::pair{kPgnPositionsSlewLuff, "positions slew/luff"},
                                  std::pair{kPgnPositionsExtensionFork, "positions extension/fork"},
                                  std::pair{kPgnPositionsCrane, "position crane"}}) {
    GatewayClient c({});
    FakeGateway g;
    drive(c, g);
    g.mangle = bad_crc(pgn);
    expect_neutral_stop(run(c, g, 120));
    EXPECT_EQ(c.fault_report().text(), std::string("repeated bad frames (") + name +
                                           " rejected 5 times in a row, last: bad CRC)");
  }
}

TEST(GatewayClient, AValidFrameOfTheSameMessageResetsItsCount) {
  GatewayClient c({});
  FakeGateway g;
  drive(c, g);
  int n = 0;
  g.mangle = [&n](CanMessage& m) {  // every fifth status valid: 4 bad in a row at most
    if (J1939Id::unpack(m.id)->pgn == kPgnStatus && ++n % 5 != 0) m.data[7] ^= 1;
    return true;
  };
  (void)run(c, g, 400);
  EXPECT_EQ(c.fault(), MachineFault::kNone) << c.fault_report().text();
  EXPECT_EQ(c.rejected_frames(), 16);
}

TEST(GatewayClient, RepeatedPositionCountersAreRejected) {
  GatewayClient c({});
  FakeGateway g;
  drive(c, g);
  g.mangle = [](CanMessage& m) {  // slew/luff stuck on one sequence counter
    if (J1939Id::unpack(m.id)->pgn == kPgnPositionsSlewLuff)
      m = encode_positions(kPgnPositionsSlewLuff, 0.1, 0.2, 200, {});
    return true;
  };
  // The first frame with counter 200 is new; the next five repeat it (the
  // sixth answer, at 119 ms, latches; the next cycle is neutral).
  expect_neutral_stop(run(c, g, 140));
  EXPECT_EQ(c.fault_report().text(),
            "repeated bad frames (positions slew/luff rejected 5 times in a row, last: repeated "
            "sequence counter)");
}

TEST(GatewayClient, AGatewayThatStopsTakingCommandsIsCaughtByItsEcho) {
  GatewayClient c({});
  FakeGateway g;
  drive(c, g);
  g.freeze_echo = true;  // enabled, but our commands no longer reach it
  // Echo c holds for the next cycle (c == previous counter), then five stale
  // echoes in a row: the sixth answer after the freeze latches.
  (void)run(c, g, 100);
  EXPECT_EQ(c.fault(), MachineFault::kNone);
  expect_neutral_stop(run(c, g, 40));
  EXPECT_EQ(c.fault_report().text(),
            "repeated bad frames (command echo rejected 5 times in a row, last: stale command "
            "echo)");
}

TEST(GatewayClient, AGatewayThatDoesNotEnableLatchesAfterTheEnableTimeout) {
  GatewayClient c({});
  FakeGateway g;
  g.refuses_enable = true;  // an interlock
  (void)run(c, g, 40);
  ASSERT_TRUE(c.request_enable(true));
  (void)run(c, g, 200);
  EXPECT_EQ(c.fault(), MachineFault::kNone);
  expect_neutral_stop(run(c, g, 20));
  EXPECT_EQ(c.fault_report().text(),
            "gateway not enabled (no status reporting 'enabled' within 200 ms of the enable "
            "request; the gateway reports 'ready')");
}

TEST(GatewayClient, AGatewayLeavingEnabledLatches) {
  GatewayClient c({});
  FakeGateway g;
  drive(c, g);
  g.refuses_enable = true;  // an interlock trips during the run
  expect_neutral_stop(run(c, g, 40));
  EXPECT_EQ(c.fault_report().text(),
            "gateway not enabled (the gateway left 'enabled': it reports 'ready')");
}

TEST(GatewayClient, AGatewayFaultLatchesWithItsCode) {
  GatewayClient c({});
  FakeGateway g;
  drive(c, g);
  g.fault_code = 7;
  expect_neutral_stop(run(c, g, 40));
  EXPECT_EQ(c.fault_report().text(), "gateway fault (the gateway reports fault code 7)");
}

TEST(GatewayClient, CommandsAreSlewLimited) {
  GatewayClientConfig config;
  config.max_command_rate_per_s = 2.0;  // full scale in 0.5 s: 5 counts per 20 ms
  GatewayClient c(config);
  FakeGateway g;
  (void)run(c, g, 40);
  c.set_commands({});
  ASSERT_TRUE(c.request_enable(true));
  c.set_commands({1.0, 0, 0, 0, 0, 0, 0});
  int previous = 0;
  for (int cycle = 0; cycle < 30; ++cycle) {
    const Command sent = run(c, g, 20);
    EXPECT_LE(sent.drive[0] - previous, 5);
    previous = sent.drive[0];
  }
  EXPECT_EQ(previous, 127);
}

}  // namespace
}  // namespace telecosim::hardware
