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
