#pragma once
/// @file
/// Client of one CANopen absolute encoder (CiA 301 + CiA 406 subset), in the
/// shape of CANopenNode's objects: construct, feed received frames, call
/// process(elapsed_us) cyclically; it returns the frames to send. No I/O,
/// no clock of its own (tests drive it with a fake clock).
///
/// Protocol (11-bit identifiers, node id n):
/// - NMT (0x000): [0x01, n] start, [0x81, n] reset node;
/// - heartbeat (0x700 + n): [state], 0x00 boot-up, 0x05 operational,
///   0x7F pre-operational;
/// - SDO (0x600 + n request, 0x580 + n response), expedited download of the
///   TPDO1 event timer (0x1800 sub 5, ms) at configuration;
/// - TPDO1 (0x180 + n): position value (object 0x6004, UNSIGNED32, little
///   endian) in counts.
/// Lifecycle: wait for boot-up or a heartbeat, configure by SDO, send NMT
/// start, then operational; a boot-up heartbeat while operational (the
/// encoder rebooted) re-runs the configuration; a heartbeat or position older
/// than the timeout is a fault (`stale`); a heartbeat or position frame
/// rejected (length, value out of range) `bad_frames_to_fault` times in a
/// row, with no valid frame of the same message between, latches `kFault`.
/// problem() says in words why the encoder is not operational.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "telecosim/hardware/telehandler_protocol.hpp"

namespace telecosim::hardware {

struct EncoderConfig {
  std::uint8_t node_id = 0x11;
  /// Counts per revolution (single-turn) or per metre (multi-turn, linear).
  double counts_per_unit = 4096.0 / 6.283185307179586;
  /// Single-turn: the raw value wraps every `counts_per_turn` counts and the
  /// position is unwrapped across it. Multi-turn: the raw counter wraps at
  /// 2^`counter_bits` and is unwrapped too.
  bool single_turn = true;
  std::uint32_t counts_per_turn = 4096;
  int counter_bits = 32;
  double offset = 0;  ///< position at raw 0 [rad or m]
  /// The first reading is placed in [first_reading_from, first_reading_from
  /// + one counter period): the joint's range (the basket's URDF ±π; the
  /// winch's counter read as signed), not [offset, offset + period).
  double first_reading_from = -3.141592653589793;
  int bad_frames_to_fault = 5;  ///< rejected frames of one message in a row that latch a fault
  std::uint16_t tpdo_period_ms = 10;
  std::uint32_t heartbeat_timeout_us = 300'000;
  std::uint32_t position_timeout_us = 100'000;
  std::uint32_t sdo_timeout_us = 100'000;
};

/// The telehandler's two added encoders (docs/can-protocol.md): the basket's
/// single-turn encoder at node 0x11, the winch's 24-bit multi-turn at 0x12
/// (1e-4 m per count).
[[nodiscard]] EncoderConfig basket_encoder_config();
[[nodiscard]] EncoderConfig winch_encoder_config();

class CanopenEncoder {
 public:
  enum class State { kWaitingForBoot, kConfiguring, kStarting, kOperational, kStale, kFault };

  explicit CanopenEncoder(const EncoderConfig& config);

  /// Feed one received frame (ignored unless it is this node's).
  void receive(const CanMessage& message);
  /// Advance by `elapsed_us`; @return the frames to send now.
  [[nodiscard]] std::vector<CanMessage> process(std::uint32_t elapsed_us);

  [[nodiscard]] State state() const { return state_; }
  [[nodiscard]] bool operational() const { return state_ == State::kOperational && has_position_; }
  /// Unwrapped position [rad or m] (nullopt before the first value).
  [[nodiscard]] std::optional<double> position() const;
  [[nodiscard]] int reconfigurations() const { return configurations_ - 1; }
  /// Why the encoder is not operational ("no boot-up or heartbeat",
  /// "position 120 ms old, limit 100 ms", "rebooted: ..."); empty when it is.
  [[nodiscard]] std::string problem() const;
  [[nodiscard]] long rejected_frames() const { return rejected_; }

  // Frames a test or the virtual ECU uses to play the encoder's side.
  [[nodiscard]] static CanMessage heartbeat(std::uint8_t node, std::uint8_t state);
  [[nodiscard]] static CanMessage tpdo_position(std::uint8_t node, std::uint32_t raw);

 private:
  void start_configuration();
  void go_stale(const char* what, std::uint32_t age_us, std::uint32_t limit_us);
  /// @return false (and counts it) when `ok` is false for the message `k`.
  bool check(bool ok, std::size_t k, FrameError error);

  EncoderConfig config_;
  State state_ = State::kWaitingForBoot;
  std::uint32_t since_heartbeat_us_ = 0;
  std::uint32_t since_position_us_ = 0;
  std::uint32_t since_request_us_ = 0;
  bool sdo_acknowledged_ = false;
  bool pending_sdo_ = false;
  bool pending_start_ = false;
  bool has_position_ = false;
  std::uint32_t last_raw_ = 0;
  double unwrapped_counts_ = 0;
  int configurations_ = 0;
  std::array<int, 2> bad_in_a_row_{};  ///< heartbeat, position
  long rejected_ = 0;
  std::string stale_reason_;
  std::string reboot_;
};

}  // namespace telecosim::hardware
