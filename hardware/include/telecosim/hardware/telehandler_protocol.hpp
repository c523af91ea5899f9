#pragma once
/// @file
/// The J1939 messages between telecosim and the telehandler's gateway
/// (docs/can-protocol.md is the contract; this file implements it).
///
/// Command (host -> gateway, every 20 ms): PGN 0xEF00 (proprietary A) to the
/// gateway, priority 3, two frames per cycle:
///   byte 0: bits 0-3 rolling counter, bit 4 enable, bit 5 stop,
///           bits 6-7 frame index (0 or 1)
///   bytes 1-6: int8 drive values, +-127 = +-100 % valve, -128 = not sent
///              frame 0: slew luff extension fork basket crane; frame 1: winch
///   byte 7: CRC-8/SAE-J1850 over the 29-bit identifier (no EFF flag; 4
///           bytes, little endian) and bytes 0-6
/// Status (gateway -> all, every 20 ms): PGN 0xFF10, priority 3:
///   byte 0 machine state, 1 fault code, 2 echoed command counter,
///   3 saturated bit mask (bit i = axis i), 4 stalled bit mask,
///   5-6 0xFF, 7 CRC
/// Positions (gateway -> all, every 20 ms): PGN 0xFF11 (slew, luff),
///   0xFF12 (extension, fork), 0xFF13 (crane): two signed 24-bit little-endian
///   values in units of 1e-5 rad or 1e-5 m (0x800000 = not available),
///   byte 6 the message's own sequence counter, byte 7 CRC.

#include <array>
#include <cstdint>
#include <optional>
#include <span>

#include "telecosim/contract/drive_vector.hpp"
#include "telecosim/hardware/j1939_id.hpp"

namespace telecosim::hardware {

// The drive vector's quantisation is the machine contract's (shared with the twin).
using contract::drive_fraction;
using contract::quantise_drive;

inline constexpr std::size_t kAxisCount = 7;
inline constexpr std::int8_t kDriveNotSent = -128;
inline constexpr std::uint32_t kPgnCommand = kPgnProprietaryA;
inline constexpr std::uint32_t kPgnStatus = 0xFF10;
inline constexpr std::uint32_t kPgnPositionsSlewLuff = 0xFF11;
inline constexpr std::uint32_t kPgnPositionsExtensionFork = 0xFF12;
inline constexpr std::uint32_t kPgnPositionsCrane = 0xFF13;
inline constexpr double kPositionUnit = 1e-5;  ///< rad or m per bit
inline constexpr std::int32_t kPositionNotAvailable = -0x800000;

/// A classic CAN frame as the codec sees it (the transport converts to and
/// from struct can_frame).
struct CanMessage {
  std::uint32_t id = 0;  ///< 29-bit (J1939) or 11-bit (CANopen)
  std::uint8_t length = 8;
  std::array<std::uint8_t, 8> data{};
  bool extended = true;  ///< 29-bit identifier
};

enum class MachineState : std::uint8_t { kOff = 0, kReady = 1, kEnabled = 2, kFault = 3 };

struct Command {
  std::array<std::int8_t, kAxisCount> drive{};
  std::uint8_t counter = 0;  ///< 0..15
  bool enable = false;
  bool stop = false;
};

struct Status {
  MachineState state = MachineState::kOff;
  std::uint8_t fault_code = 0;
  std::uint8_t echoed_counter = 0;
  std::uint8_t saturated_mask = 0;
  std::uint8_t stalled_mask = 0;
};

/// Why a frame was rejected (each is counted by the receivers). The codec
/// finds the first six; the receivers the last two, which need history.
enum class FrameError {
  kWrongLength,
  kBadCrc,
  kWrongFrameIndex,
  kInvalidValue,
  kUnknownMessage,
  kWrongAddress,
  kRepeatedCounter,  ///< a position frame repeating its sequence counter
  kStaleEcho,        ///< a status echoing neither of the last two command counters
};

/// "bad CRC", "wrong length", ... as the fault texts and docs say them.
[[nodiscard]] const char* frame_error_name(FrameError error);

/// Addresses on the bus.
struct Addresses {
  std::uint8_t host = 0x27;
  std::uint8_t gateway = 0x80;
};

/// The two command frames of one cycle.
[[nodiscard]] std::array<CanMessage, 2> encode_command(const Command& command, const Addresses& a);

/// One command frame into `command` (fills its half). @return the frame
/// index on success.
[[nodiscard]] std::optional<int> decode_command_frame(const CanMessage& m, const Addresses& a,
                                                      Command& command, FrameError* error);

[[nodiscard]] CanMessage encode_status(const Status& s, const Addresses& a);
[[nodiscard]] std::optional<Status> decode_status(const CanMessage& m, const Addresses& a,
                                                  FrameError* error);

/// Position frames: `pgn` is one of the three position PGNs; positions in
/// rad or m (nullopt = not available).
[[nodiscard]] CanMessage encode_positions(std::uint32_t pgn, std::optional<double> first,
                                          std::optional<double> second, std::uint8_t sequence,
                                          const Addresses& a);
struct PositionPair {
  std::uint32_t pgn = 0;
  std::optional<double> first;
  std::optional<double> second;
  std::uint8_t sequence = 0;
};
[[nodiscard]] std::optional<PositionPair> decode_positions(const CanMessage& m, const Addresses& a,
                                                           FrameError* error);

/// CRC-8 of a frame's identifier and first seven bytes (as stored in byte 7).
[[nodiscard]] std::uint8_t frame_crc(std::uint32_t id, std::span<const std::uint8_t> first_seven);

}  // namespace telecosim::hardware
