// The J1939 codec against the published CRC check value, hand-computed
// identifiers and hand-written frames (docs/can-protocol.md).
#include "telecosim/hardware/telehandler_protocol.hpp"

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>
#include <string>
#include <string_view>

#include "telecosim/hardware/crc8.hpp"

namespace telecosim::hardware {
namespace {

TEST(Crc8, PublishedCheckValueOfSaeJ1850) {
  constexpr std::string_view check = "123456789";
  const auto* p = reinterpret_cast<const std::uint8_t*>(check.data());
  EXPECT_EQ(crc8_sae_j1850({p, check.size()}), 0x4B);
  EXPECT_EQ(crc8_sae_j1850({}), 0x00);  // init 0xFF xor-out 0xFF
}

TEST(J1939Id, HandComputedIdentifiers) {
  // Priority 3, PGN 0xEF00 (proprietary A) from 0x27 to 0x80:
  // 011 0 0 11101111 10000000 00100111 = 0x0CEF8027.
  EXPECT_EQ((J1939Id{3, 0xEF00, 0x27, 0x80}.pack()), 0x0CEF8027u);
  // Priority 3, PGN 0xFF10 (PDU2) from 0x80: 0x0CFF1080.
  EXPECT_EQ((J1939Id{3, 0xFF10, 0x80, 0xFF}.pack()), 0x0CFF1080u);
  // A standard PGN: EEC1 (61444 = 0xF004), priority 3, from 0x00: 0x0CF00400.
  EXPECT_EQ((J1939Id{3, 0xF004, 0x00, 0xFF}.pack()), 0x0CF00400u);
  EXPECT_FALSE(J1939Id::unpack(0x20000000).has_value());
}

TEST(J1939Id, RoundTripsEveryField) {
  std::mt19937 rng(1);
  for (int i = 0; i < 10000; ++i) {
    J1939Id id;
    id.priority = static_cast<std::uint8_t>(rng() % 8);
    id.source = static_cast<std::uint8_t>(rng());
    const std::uint32_t pf = rng() % 256;
    const std::uint32_t dp = rng() % 4;  // EDP and DP
    if (pf < 240) {
      id.pgn = (dp << 16) | (pf << 8);
      id.destination = static_cast<std::uint8_t>(rng());
    } else {
      id.pgn = (dp << 16) | (pf << 8) | (rng() % 256);
      id.destination = 0xFF;
    }
    ASSERT_EQ(J1939Id::unpack(id.pack()), id);
  }
}

TEST(J1939Id, NodeAddressesAreZeroTo253AndOthersAreNamed) {
  EXPECT_EQ(j1939_address(0, "host_address"), 0);
  EXPECT_EQ(j1939_address(253, "host_address"), 253);
  for (int bad : {-1, 254, 255, 256}) {  // 254 is the null address, 255 global
    try {
      (void)j1939_address(bad, "gateway_address");
      ADD_FAILURE() << bad << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()),
                "gateway_address = " + std::to_string(bad) + " is not a J1939 address (0..253)");
    }
  }
}

TEST(CommandFrames, EncodeAsDocumented) {
  Command c;
  c.drive = {127, -127, 0, 64, -1, 5, 100};
  c.counter = 9;
  c.enable = true;
  const auto frames = encode_command(c, {});
  EXPECT_EQ(frames[0].id, 0x0CEF8027u);
  // byte 0: counter 9 | enable 0x10 | frame 0
  EXPECT_EQ(frames[0].data[0], 0x19);
  EXPECT_EQ(frames[0].data[1], 0x7F);
  EXPECT_EQ(frames[0].data[2], 0x81);
  EXPECT_EQ(frames[0].data[4], 0x40);
  EXPECT_EQ(frames[0].data[5], 0xFF);
  EXPECT_EQ(frames[1].data[0], 0x59);                              // frame index 1 in bits 6-7
  EXPECT_EQ(frames[1].data[1], 100);                               // winch
  for (int k = 2; k < 7; ++k) EXPECT_EQ(frames[1].data[k], 0x80);  // not sent
  Command back;
  EXPECT_EQ(decode_command_frame(frames[0], {}, back, nullptr), 0);
  EXPECT_EQ(decode_command_frame(frames[1], {}, back, nullptr), 1);
  EXPECT_EQ(back.drive, c.drive);
  EXPECT_EQ(back.counter, 9);
  EXPECT_TRUE(back.enable);
  EXPECT_FALSE(back.stop);
}

TEST(CommandFrames, TheDocumentsWorkedExamplesByteForByte) {
  // docs/can-protocol.md, "Worked example": computed by hand (a bitwise
  // CRC in Python) over the 29-bit identifier without the EFF flag.
  Command c;
  c.drive = {64, 0, 0, 0, 0, 0, 0};
  c.counter = 5;
  c.enable = true;
  const auto frames = encode_command(c, {});
  const std::array<std::uint8_t, 8> frame0{0x15, 0x40, 0, 0, 0, 0, 0, 0x08};
  const std::array<std::uint8_t, 8> frame1{0x55, 0x00, 0x80, 0x80, 0x80, 0x80, 0x80, 0xBF};
  EXPECT_EQ(frames[0].data, frame0);
  EXPECT_EQ(frames[1].data, frame1);
  Status s;
  s.state = MachineState::kReady;
  s.echoed_counter = 5;
  const std::array<std::uint8_t, 8> status{0x01, 0x00, 0x05, 0x00, 0x00, 0xFF, 0xFF, 0x4C};
  EXPECT_EQ(encode_status(s, {}).data, status);
}

TEST(CommandFrames, EveryMalformedClassIsRejected) {
  Command c;
  const auto good = encode_command(c, {})[0];
  Command out;
  FrameError error{};
  CanMessage m = good;
  m.length = 7;
  EXPECT_FALSE(decode_command_frame(m, {}, out, &error));
  EXPECT_EQ(error, FrameError::kWrongLength);
  m = good;
  m.data[3] ^= 0x01;
  EXPECT_FALSE(decode_command_frame(m, {}, out, &error));
  EXPECT_EQ(error, FrameError::kBadCrc);
  m = good;
  m.data[2] = 0x80;  // "not sent" in a commanded slot
  m.data[7] = frame_crc(m.id, std::span(m.data).first(7));
  EXPECT_FALSE(decode_command_frame(m, {}, out, &error));
  EXPECT_EQ(error, FrameError::kInvalidValue);
  m = good;
  m.data[0] |= 0xC0;  // frame index 3
  m.data[7] = frame_crc(m.id, std::span(m.data).first(7));
  EXPECT_FALSE(decode_command_frame(m, {}, out, &error));
  EXPECT_EQ(error, FrameError::kWrongFrameIndex);
  EXPECT_FALSE(decode_command_frame(good, Addresses{0x27, 0x81}, out, &error));
  EXPECT_EQ(error, FrameError::kWrongAddress);
  m = good;
  m.id = J1939Id{3, 0xFF10, 0x80, 0xFF}.pack();
  EXPECT_FALSE(decode_command_frame(m, {}, out, &error));
  EXPECT_EQ(error, FrameError::kUnknownMessage);
}

TEST(FeedbackFrames, HandWrittenBytesDecode) {
  // Positions: slew = +1.23456 rad = 123456 counts = 0x01E240;
  // luff = -0.5 rad = -50000 counts = 0xFF3CB0 (24-bit two's complement).
  CanMessage m;
  m.id = 0x0CFF1180;
  m.data = {0x40, 0xE2, 0x01, 0xB0, 0x3C, 0xFF, 0x07, 0};
  m.data[7] = frame_crc(m.id, std::span(m.data).first(7));
  const auto p = decode_positions(m, {}, nullptr);
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(p->pgn, kPgnPositionsSlewLuff);
  EXPECT_NEAR(*p->first, 1.23456, 1e-12);
  EXPECT_NEAR(*p->second, -0.5, 1e-12);
  EXPECT_EQ(p->sequence, 7);
  // Round trip with a missing value.
  const auto crane = decode_positions(
      encode_positions(kPgnPositionsCrane, 0.25, std::nullopt, 3, {}), {}, nullptr);
  ASSERT_TRUE(crane.has_value());
  EXPECT_NEAR(*crane->first, 0.25, 1e-12);
  EXPECT_FALSE(crane->second.has_value());
  // Status.
  CanMessage s;
  s.id = 0x0CFF1080;
  s.data = {2, 0, 9, 0x05, 0x00, 0xFF, 0xFF, 0};
  s.data[7] = frame_crc(s.id, std::span(s.data).first(7));
  const auto status = decode_status(s, {}, nullptr);
  ASSERT_TRUE(status.has_value());
  EXPECT_EQ(status->state, MachineState::kEnabled);
  EXPECT_EQ(status->echoed_counter, 9);
  EXPECT_EQ(status->saturated_mask, 0x05);
  s.data[0] = 7;  // no such state
  s.data[7] = frame_crc(s.id, std::span(s.data).first(7));
  FrameError error{};
  EXPECT_FALSE(decode_status(s, {}, &error));
  EXPECT_EQ(error, FrameError::kInvalidValue);
}

}  // namespace
}  // namespace telecosim::hardware
