// The CANopen encoder client on a fake clock (process(elapsed_us)).
#include "telecosim/hardware/canopen_encoder.hpp"

#include <gtest/gtest.h>

namespace telecosim::hardware {
namespace {

/// Plays the encoder's side: answer the SDO, go operational on NMT start.
void bring_up(CanopenEncoder& client, std::uint8_t node, std::uint32_t raw) {
  client.receive(CanopenEncoder::heartbeat(node, 0x00));  // boot-up
  const auto sdo = client.process(1000);
  ASSERT_EQ(sdo.size(), 1u);
  EXPECT_EQ(sdo[0].id, 0x600u + node);
  EXPECT_FALSE(sdo[0].extended);
  // Expedited download, 2 bytes, of 0x1800 sub 5 = 10 ms.
  EXPECT_EQ(sdo[0].data[0], 0x2B);
  EXPECT_EQ(sdo[0].data[1], 0x00);
  EXPECT_EQ(sdo[0].data[2], 0x18);
  EXPECT_EQ(sdo[0].data[3], 0x05);
  EXPECT_EQ(sdo[0].data[4], 10);
  CanMessage ack = sdo[0];
  ack.id = 0x580u + node;
  ack.data = {0x60, 0x00, 0x18, 0x05, 0, 0, 0, 0};
  client.receive(ack);
  const auto start = client.process(1000);
  ASSERT_EQ(start.size(), 1u);
  EXPECT_EQ(start[0].id, 0x000u);
  EXPECT_EQ(start[0].data[0], 0x01);  // NMT start
  EXPECT_EQ(start[0].data[1], node);
  client.receive(CanopenEncoder::heartbeat(node, 0x05));
  client.receive(CanopenEncoder::tpdo_position(node, raw));
  (void)client.process(1000);
  EXPECT_TRUE(client.operational());
}

TEST(CanopenEncoder, BringsTheEncoderUpAndReadsPositions) {
  EncoderConfig c;
  c.node_id = 0x11;
  CanopenEncoder client(c);
  EXPECT_EQ(client.state(), CanopenEncoder::State::kWaitingForBoot);
  bring_up(client, 0x11, 1024);
  EXPECT_NEAR(*client.position(), 1024 / c.counts_per_unit, 1e-12);
  // Another node's frames are ignored.
  client.receive(CanopenEncoder::tpdo_position(0x12, 7));
  EXPECT_NEAR(*client.position(), 1024 / c.counts_per_unit, 1e-12);
}

TEST(CanopenEncoder, SingleTurnWrapIsUnwrapped) {
  EncoderConfig c;  // 4096 counts per turn
  CanopenEncoder client(c);
  bring_up(client, c.node_id, 4090);  // first reading in [-pi, pi): -6 counts
  EXPECT_NEAR(*client.position(), -6 / c.counts_per_unit, 1e-12);
  for (std::uint32_t raw : {4095u, 3u, 10u})
    client.receive(CanopenEncoder::tpdo_position(c.node_id, raw));
  // 4090 -> 4095 (+5) -> 3 (+4, across the turn) -> 10 (+7): 16 counts on.
  EXPECT_NEAR(*client.position(), (-6 + 16) / c.counts_per_unit, 1e-12);
  for (std::uint32_t raw : {4000u, 10u})
    client.receive(CanopenEncoder::tpdo_position(c.node_id, raw));
  EXPECT_NEAR(*client.position(), (-6 + 16) / c.counts_per_unit, 1e-12);  // -106 then +106
}

TEST(CanopenEncoder, TheFirstSingleTurnReadingLiesInTheJointRange) {
  // Every count of the turn, read first: the basket's URDF range [-pi, pi).
  const EncoderConfig c = basket_encoder_config();
  constexpr double kPi = 3.141592653589793;
  for (std::uint32_t raw = 0; raw < 4096; ++raw) {
    CanopenEncoder client(c);
    bring_up(client, c.node_id, raw);
    const double expected = (raw < 2048 ? raw : static_cast<double>(raw) - 4096) * 2 * kPi / 4096;
    ASSERT_NEAR(*client.position(), expected, 1e-12) << raw;
  }
}

TEST(CanopenEncoder, SingleTurnReadingsCrossTheTurnBoundaryBothWays) {
  // Raw 0 is the basket at 0 rad: a basket swinging through 0 wraps the raw
  // value between 0 and 4095 every time.
  const EncoderConfig c = basket_encoder_config();
  for (int direction : {+1, -1}) {
    CanopenEncoder client(c);
    const int start = -40 * direction;  // counts
    bring_up(client, c.node_id, static_cast<std::uint32_t>((start + 4096) % 4096));
    for (int k = 1; k <= 80; ++k) {
      const int counts = start + direction * k;
      client.receive(CanopenEncoder::tpdo_position(
          c.node_id, static_cast<std::uint32_t>((counts + 4096) % 4096)));
      ASSERT_NEAR(*client.position(), counts / c.counts_per_unit, 1e-12) << direction << " " << k;
    }
  }
}

TEST(CanopenEncoder, MultiTurnCounterWrapIsUnwrapped) {
  const EncoderConfig c = winch_encoder_config();  // 24 bits, 10000 counts per metre
  CanopenEncoder client(c);
  bring_up(client, c.node_id, 0xFFFFF0);  // read as signed: -16 counts
  EXPECT_NEAR(*client.position(), -16 / 10000.0, 1e-12);
  client.receive(CanopenEncoder::tpdo_position(c.node_id, 0x000010));  // +0x20 across 2^24
  EXPECT_NEAR(*client.position(), 16 / 10000.0, 1e-12);
  CanopenEncoder high(c);
  bring_up(high, c.node_id, 0x7FFFFF);  // the largest positive reading
  EXPECT_NEAR(*high.position(), 0x7FFFFF / 10000.0, 1e-9);
}

TEST(CanopenEncoder, BadFramesOfOneMessageLatchAFault) {
  const EncoderConfig c = basket_encoder_config();
  CanopenEncoder client(c);
  bring_up(client, c.node_id, 100);
  CanMessage short_tpdo = CanopenEncoder::tpdo_position(c.node_id, 100);
  short_tpdo.length = 3;
  const CanMessage beyond_turn = CanopenEncoder::tpdo_position(c.node_id, 4096);
  for (int i = 0; i < 4; ++i) {
    client.receive(i % 2 ? short_tpdo : beyond_turn);
    client.receive(CanopenEncoder::heartbeat(c.node_id, 0x05));  // another message: no reset
  }
  EXPECT_TRUE(client.operational());
  client.receive(short_tpdo);
  EXPECT_EQ(client.state(), CanopenEncoder::State::kFault);
  EXPECT_EQ(client.problem(), "position rejected 5 times in a row, last: wrong length");
  EXPECT_EQ(client.rejected_frames(), 5);
  client.receive(CanopenEncoder::tpdo_position(c.node_id, 100));  // latched: no way back
  EXPECT_FALSE(client.operational());
}

TEST(CanopenEncoder, SilenceIsStaleAndARebootReconfigures) {
  EncoderConfig c;
  CanopenEncoder client(c);
  bring_up(client, c.node_id, 100);
  // Positions keep coming but heartbeats stop: stale after the timeout.
  for (int i = 0; i < 40; ++i) {
    client.receive(CanopenEncoder::tpdo_position(c.node_id, 100));
    (void)client.process(10'000);
  }
  EXPECT_EQ(client.state(), CanopenEncoder::State::kStale);
  EXPECT_FALSE(client.operational());
  EXPECT_EQ(client.problem(), "heartbeat 301 ms old, limit 300 ms");  // 1 ms + 30 x 10 ms
  // The encoder reboots: boot-up heartbeat -> configured again, resumes.
  bring_up(client, c.node_id, 200);
  EXPECT_EQ(client.reconfigurations(), 1);
  // Heartbeats but no positions: stale too (and it then tries again).
  bool went_stale = false;
  for (int i = 0; i < 20; ++i) {
    client.receive(CanopenEncoder::heartbeat(c.node_id, 0x05));
    (void)client.process(10'000);
    went_stale = went_stale || client.state() == CanopenEncoder::State::kStale;
  }
  EXPECT_TRUE(went_stale);
  EXPECT_FALSE(client.operational());
}

TEST(CanopenEncoder, ARebootWhileOperationalIsNamed) {
  EncoderConfig c;
  CanopenEncoder client(c);
  bring_up(client, c.node_id, 100);
  EXPECT_EQ(client.problem(), "");
  client.receive(CanopenEncoder::heartbeat(c.node_id, 0x00));
  EXPECT_FALSE(client.operational());
  EXPECT_EQ(client.problem(),
            "rebooted: boot-up heartbeat while operational; configuring: SDO download of 0x1800 "
            "sub 5 unanswered");
}

TEST(CanopenEncoder, ALostNmtStartIsSentAgain) {
  EncoderConfig c;
  CanopenEncoder client(c);
  client.receive(CanopenEncoder::heartbeat(c.node_id, 0x00));
  CanMessage ack = client.process(1000).at(0);
  ack.id = 0x580u + c.node_id;
  ack.data = {0x60, 0x00, 0x18, 0x05, 0, 0, 0, 0};
  client.receive(ack);
  ASSERT_EQ(client.process(1000).size(), 1u);  // the NMT start, lost on the bus
  EXPECT_TRUE(client.process(1000).empty());
  // The encoder still reports pre-operational: the start goes out again.
  client.receive(CanopenEncoder::heartbeat(c.node_id, 0x7F));
  const auto again = client.process(1000);
  ASSERT_EQ(again.size(), 1u);
  EXPECT_EQ(again[0].id, 0x000u);
  EXPECT_EQ(again[0].data[0], 0x01);
  EXPECT_EQ(again[0].data[1], c.node_id);
  client.receive(CanopenEncoder::heartbeat(c.node_id, 0x05));
  client.receive(CanopenEncoder::tpdo_position(c.node_id, 5));
  EXPECT_TRUE(client.operational());
}

TEST(CanopenEncoder, AnUnansweredSdoIsRepeated) {
  EncoderConfig c;
  CanopenEncoder client(c);
  client.receive(CanopenEncoder::heartbeat(c.node_id, 0x7F));  // pre-operational
  EXPECT_EQ(client.process(1000).size(), 1u);
  EXPECT_EQ(client.process(50'000).size(), 0u);
  EXPECT_EQ(client.process(60'000).size(), 1u);  // timed out: sent again
}

}  // namespace
}  // namespace telecosim::hardware
