// The host's protocol stack against the virtual ECU in lockstep, compared
// with the twin driven directly by the same quantised commands.
#include "telecosim/hardware/virtual_ecu.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "telecosim/hardware/telehandler_host.hpp"

namespace telecosim::hardware {
namespace {

/// How far a basket reading through the CANopen encoder (2 pi / 4096 per
/// count) may differ from the twin's (telehandler.yaml: 1.5339808e-3 rad
/// per count) over the +-2048 counts of a turn, plus rounding.
const double kBasketScaleError = 2048 * std::abs(2 * M_PI / 4096 - 1.5339808e-3) + 1e-12;

std::unique_ptr<plant::Twin> make_twin(double basket = 0.0) {
  return load_twin(TELECOSIM_TELEHANDLER_URDF, TELECOSIM_TELEHANDLER_PARAMETERS,
                   {0.0, 0.3, 2.0, -0.3, basket, 0.0, 1.0});
}

/// One host cycle of 10 ms in lockstep: commands, then SYNC, then feedback.
struct Rig {
  explicit Rig(double basket = 0.0) : ecu(make_twin(basket), ecu_config) {}
  explicit Rig(VirtualEcuConfig config)
      : ecu_config(std::move(config)), ecu(make_twin(), ecu_config) {}
  VirtualEcuConfig ecu_config;
  VirtualEcu ecu;
  TelehandlerHost host{TelehandlerHostConfig{}};
  GatewayClient& gateway = host.gateway();
  const CanopenEncoder& basket = host.basket();
  const CanopenEncoder& winch = host.winch();

  void deliver(const std::vector<CanMessage>& frames) {
    for (const CanMessage& m : frames) host.receive(m);
  }
  void cycle() {
    std::vector<CanMessage> to_ecu = host.process(10'000);
    std::vector<CanMessage> replies;
    for (const CanMessage& m : to_ecu) {
      for (const CanMessage& r : ecu.receive(m)) replies.push_back(r);
    }
    CanMessage sync;
    sync.id = 0x080;
    sync.extended = false;
    sync.length = 0;
    for (const CanMessage& r : ecu.receive(sync)) replies.push_back(r);
    deliver(replies);
  }
};

TEST(VirtualEcu, LockstepMatchesTheTwinWithinTheProtocolResolution) {
  Rig rig;
  rig.deliver(rig.ecu.boot());
  for (int i = 0; i < 10; ++i) rig.cycle();  // bring-up: status, encoders configured
  ASSERT_TRUE(rig.gateway.comm_ok());
  ASSERT_TRUE(rig.basket.operational());
  ASSERT_TRUE(rig.winch.operational());
  ASSERT_TRUE(rig.gateway.request_enable(true));

  // The same machine driven directly, with the drive vector the ECU applies
  // (the command is applied from the step after the host sent it).
  auto direct = make_twin();
  direct->advance(10 * 5);  // the 10 bring-up steps at rest
  const std::array<double, kAxisCount> command{0.3, 0.4, -0.2, 0.25, 0.5, 0.0, 0.3};
  double worst_gateway = 0, worst_encoder = 0;
  for (int n = 0; n < 200; ++n) {
    rig.gateway.set_commands(n < 100 ? command : std::array<double, kAxisCount>{});
    rig.cycle();
    const std::array<std::int8_t, kAxisCount> sent = rig.gateway.sent_drive();
    for (std::size_t a = 0; a < kAxisCount; ++a) direct->set_command(a, drive_fraction(sent[a]));
    direct->advance(5);
    for (std::size_t a : {0u, 1u, 2u, 3u, 5u}) {
      worst_gateway = std::max(worst_gateway,
                               std::abs(*rig.gateway.position(a) - direct->measured_position(a)));
    }
    worst_encoder =
        std::max(worst_encoder, std::abs(*rig.basket.position() - direct->measured_position(4)));
    worst_encoder =
        std::max(worst_encoder, std::abs(*rig.winch.position() - direct->measured_position(6)));
  }
  // The ECU reports what the twin's sensors read. Bounds: half the
  // gateway's 1e-5 unit; the CANopen encoders carry the twin's readings
  // exactly (2 pi / 4096 per count is the basket's resolution, and the
  // winch's 1e-3 m is ten counts of 1e-4 m).
  EXPECT_LT(worst_gateway, 0.5e-5 + 1e-12);
  // Except for the scale: the twin's parameter file rounds the basket's
  // 2 pi / 4096 to 1.5339808e-3, 1.2e-11 per count, at most 2048 counts.
  EXPECT_LT(worst_encoder, kBasketScaleError);
  // It really moved: about 0.4 x 0.08 rad/s x 1 s on the luff.
  EXPECT_GT(std::abs(direct->axis_position(1) - 0.3), 0.02);
}

TEST(VirtualEcu, TheBasketReadsWhereItStandsAnywhereInItsRangeAndAcrossTheTurn) {
  // The basket's single-turn encoder wraps at 0 rad (raw 0); its URDF range
  // is +-pi. A basket starting at -0.05 reads -0.05 (not 2 pi - 0.05), and
  // a basket driven through 0 either way reads continuously.
  constexpr double kQuantum = 2 * M_PI / 4096;
  for (double start : {-3.14, -2.0, -0.75, -0.05, 0.0, 0.05, 1.0, 2.5, 3.14}) {
    Rig rig(start);
    rig.deliver(rig.ecu.boot());
    for (int i = 0; i < 10; ++i) rig.cycle();
    ASSERT_TRUE(rig.basket.operational()) << start;
    EXPECT_NEAR(*rig.basket.position(), start, kQuantum / 2 + 1e-12) << start;
  }
  for (double direction : {+1.0, -1.0}) {
    Rig rig(-0.05 * direction);
    rig.deliver(rig.ecu.boot());
    for (int i = 0; i < 10; ++i) rig.cycle();
    ASSERT_TRUE(rig.gateway.request_enable(true));
    rig.gateway.set_commands({0, 0, 0, 0, direction, 0, 0});
    double lowest = 10, highest = -10;
    for (int n = 0; n < 100; ++n) {
      rig.cycle();
      const double q = rig.ecu.twin().measured_position(4);
      ASSERT_NEAR(*rig.basket.position(), q, kBasketScaleError) << direction << " " << n;
      lowest = std::min(lowest, q);
      highest = std::max(highest, q);
    }
    EXPECT_LT(lowest, -0.04) << direction;  // it crossed 0 rad, where raw wraps 4095 <-> 0
    EXPECT_GT(highest, 0.04) << direction;
  }
}

TEST(VirtualEcu, APanelHookedAtTLoadsTheMachineFromTheStepThatStartsAtT) {
  // The host's bring-up as telehandler_can.fmu does it: feedback, then
  // enable and cycle until the gateway confirms; the master's t = 0 is the
  // next cycle. The crew hooks 1000 kg at t = 0.5 s and takes it off at 0.8 s.
  VirtualEcuConfig config;
  config.payload = {{0.5, 1000.0}, {0.8, 0.0}};
  Rig rig(config);
  rig.deliver(rig.ecu.boot());
  int cycles = 0;
  for (; cycles < 10; ++cycles) rig.cycle();
  ASSERT_TRUE(rig.gateway.request_enable(true));
  EXPECT_FALSE(rig.ecu.time_since_enabled_s());
  for (; !rig.gateway.enable_confirmed() && cycles < 20; ++cycles) rig.cycle();
  ASSERT_TRUE(rig.gateway.enable_confirmed());
  EXPECT_EQ(rig.ecu.time_since_enabled_s(), 0.0);
  // The twin with the master's events: a payload set at t_k acts on the
  // step [t_k, t_k+1]; once with the events a step early, as a check that
  // the comparison sees one step.
  auto on_time = make_twin(), early = make_twin();
  for (auto* t : {on_time.get(), early.get()}) t->advance(5 * cycles);
  double early_difference = 0;
  for (int n = 0; n < 100; ++n) {
    if (n == 50) on_time->set_payload(1000.0);
    if (n == 80) on_time->set_payload(0.0);
    if (n == 49) early->set_payload(1000.0);
    if (n == 79) early->set_payload(0.0);
    rig.cycle();
    on_time->advance(5);
    early->advance(5);
    for (std::size_t a = 0; a < kAxisCount; ++a) {
      ASSERT_EQ(rig.ecu.twin().axis_position(a), on_time->axis_position(a)) << a << " n " << n;
      early_difference = std::max(
          early_difference, std::abs(rig.ecu.twin().axis_position(a) - early->axis_position(a)));
    }
  }
  EXPECT_GT(early_difference, 1e-7);  // the panel's weight moves the machine within a step
  EXPECT_NEAR(*rig.ecu.time_since_enabled_s(), 1.0, 1e-12);
}

TEST(VirtualEcu, PayloadSchedulesAreParsedOrNamed) {
  const auto s = parse_payload_schedule("47:1000,94.5:0");
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].time_s, 47.0);
  EXPECT_EQ(s[0].mass_kg, 1000.0);
  EXPECT_EQ(s[1].time_s, 94.5);
  EXPECT_EQ(s[1].mass_kg, 0.0);
  EXPECT_TRUE(parse_payload_schedule("").empty());
  for (const char* bad : {"47", "47:", ":1000", "47:1000,", "a:1", "1:2x", "-1:5", "1:-5",
                          "5:1,5:2", "5:1,4:2", "nan:1", "1:inf"}) {
    try {
      (void)parse_payload_schedule(bad);
      ADD_FAILURE() << bad;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("--payload entry"), std::string::npos) << e.what();
    }
  }
}

TEST(VirtualEcu, NeutralWhenTheHostFallsSilent) {
  Rig rig;
  rig.deliver(rig.ecu.boot());
  for (int i = 0; i < 10; ++i) rig.cycle();
  ASSERT_TRUE(rig.gateway.request_enable(true));
  rig.gateway.set_commands({0.5, 0, 0, 0, 0, 0, 0});
  for (int i = 0; i < 5; ++i) rig.cycle();
  EXPECT_TRUE(rig.ecu.enabled());
  // SYNC keeps coming but no commands: after 100 ms the machine is neutral.
  CanMessage sync;
  sync.id = 0x080;
  sync.extended = false;
  for (int i = 0; i < 12; ++i) (void)rig.ecu.receive(sync);
  EXPECT_FALSE(rig.ecu.enabled());
}

TEST(VirtualEcu, EnableWithMotionIsRefusedAndCorruptFramesAreCounted) {
  Rig rig;
  Command c;
  c.enable = true;
  c.drive[0] = 40;
  c.counter = 1;
  for (const CanMessage& m : encode_command(c, {})) (void)rig.ecu.receive(m);
  EXPECT_FALSE(rig.ecu.enabled());
  CanMessage bad = encode_command(c, {})[0];
  bad.data[2] ^= 0x10;
  (void)rig.ecu.receive(bad);
  EXPECT_EQ(rig.ecu.rejected_frames(), 1);
  c.counter = 1;  // the same cycle again is stale
  for (const CanMessage& m : encode_command(c, {})) (void)rig.ecu.receive(m);
  EXPECT_EQ(rig.ecu.stale_cycles(), 1);
}

}  // namespace
}  // namespace telecosim::hardware
