// The host's protocol stack against the virtual ECU in lockstep, compared
// with the twin driven directly by the same quantised commands.
#include "telecosim/hardware/virtual_ecu.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "telecosim/hardware/gateway_client.hpp"

namespace telecosim::hardware {
namespace {

std::unique_ptr<plant::Twin> make_twin() {
  plant::RobotDescription robot = plant::load_urdf(TELECOSIM_TELEHANDLER_URDF);
  const plant::RobotDescription& r = robot;
  plant::TwinParameters p =
      plant::load_twin_parameters(TELECOSIM_TELEHANDLER_PARAMETERS, [&](const std::string& j) {
        return r.joints[*r.find_joint(j)].type != plant::JointType::kPrismatic;
      });
  auto twin = std::make_unique<plant::Twin>(std::move(robot), std::move(p));
  twin->set_configuration({0.0, 0.3, 2.0, -0.3, 0.0, 0.0, 1.0}, 0.0);
  return twin;
}

/// One host cycle of 10 ms in lockstep: commands, then SYNC, then feedback.
struct Rig {
  VirtualEcuConfig ecu_config;
  VirtualEcu ecu{make_twin(), ecu_config};
  GatewayClient gateway{GatewayClientConfig{}};
  CanopenEncoder basket{ecu_config.basket};
  CanopenEncoder winch{ecu_config.winch};

  void deliver(const std::vector<CanMessage>& frames) {
    for (const CanMessage& m : frames) {
      gateway.receive(m);
      basket.receive(m);
      winch.receive(m);
    }
  }
  void cycle() {
    std::vector<CanMessage> to_ecu = gateway.process(10'000);
    for (CanopenEncoder* e : {&basket, &winch}) {
      for (const CanMessage& m : e->process(10'000)) to_ecu.push_back(m);
    }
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
  double worst_rad = 0, worst_m = 0;
  for (int n = 0; n < 200; ++n) {
    rig.gateway.set_commands(n < 100 ? command : std::array<double, kAxisCount>{});
    rig.cycle();
    const std::array<std::int8_t, kAxisCount> sent = rig.gateway.sent_drive();
    for (std::size_t a = 0; a < kAxisCount; ++a) direct->set_command(a, drive_fraction(sent[a]));
    direct->advance(5);
    for (std::size_t a : {0u, 1u, 3u, 5u}) {
      worst_rad =
          std::max(worst_rad, std::abs(*rig.gateway.position(a) - direct->axis_position(a)));
    }
    worst_m = std::max(worst_m, std::abs(*rig.gateway.position(2) - direct->axis_position(2)));
    worst_rad = std::max(
        worst_rad,
        std::abs(std::remainder(*rig.basket.position() - direct->axis_position(4), 2 * M_PI)));
    worst_m = std::max(worst_m, std::abs(*rig.winch.position() - direct->axis_position(6)));
  }
  // Bounds: the gateway's 1e-5 unit (half a count), the basket encoder's
  // 2 pi / 4096 and the winch encoder's 1e-4 m (half a count).
  EXPECT_LT(worst_rad, 0.5 * 2 * M_PI / 4096 + 1e-9);
  EXPECT_LT(worst_m, 0.5e-4 + 1e-9);
  // It really moved: about 0.4 x 0.08 rad/s x 1 s on the luff.
  EXPECT_GT(std::abs(direct->axis_position(1) - 0.3), 0.02);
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
