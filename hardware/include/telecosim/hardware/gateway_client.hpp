#pragma once
/// @file
/// The host side of the gateway protocol (docs/can-protocol.md) with its
/// safety rules, CANopenNode-style: feed received frames, call
/// process(elapsed_us) cyclically, send what it returns. No I/O and no clock
/// of its own: tests drive it with a fake clock.
///
/// Safety (DESIGN.md section 7): commands are clamped to [-1, 1], quantised
/// to the int8 drive vector and slew-limited; the machine is enabled only
/// while every command is zero at the moment of the request (enabling can
/// never start a motion), and the first cycle after enabling carries zero
/// drive (the gateway's own enable rule); a latched fault (stale feedback, repeated bad
/// frames, a gateway fault) sends neutral with the stop bit until an
/// explicit reset_fault(); disabling sends neutral.

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "telecosim/hardware/telehandler_protocol.hpp"

namespace telecosim::hardware {

struct GatewayClientConfig {
  Addresses addresses;
  std::uint32_t command_period_us = 20'000;
  std::uint32_t feedback_timeout_us = 100'000;
  int bad_frames_to_fault = 5;        ///< consecutive rejected frames that latch a fault
  double max_command_rate_per_s = 0;  ///< slew limit on each command (0 = none)
};

enum class ClientFault : std::uint8_t {
  kNone = 0,
  kStaleFeedback = 1,
  kBadFrames = 2,
  kGatewayFault = 3,
};

class GatewayClient {
 public:
  explicit GatewayClient(const GatewayClientConfig& config) : config_(config) {}

  void receive(const CanMessage& message);
  /// @return the command frames due now (two per command period).
  [[nodiscard]] std::vector<CanMessage> process(std::uint32_t elapsed_us);

  /// Commands in [-1, 1] (non-finite values count as 0 and as a rejected input).
  void set_commands(const std::array<double, kAxisCount>& commands);
  /// @return whether the machine is (or stays) enabled: an enable request
  ///         with a non-zero command is refused.
  bool request_enable(bool enable);
  void reset_fault();

  [[nodiscard]] bool enabled() const { return enabled_; }
  [[nodiscard]] ClientFault fault() const { return fault_; }
  /// Fresh status and positions received, no fault.
  [[nodiscard]] bool comm_ok() const;
  [[nodiscard]] const Status& status() const { return status_; }
  /// Position of an OEM-instrumented axis (slew, luff, extension, fork, crane).
  [[nodiscard]] std::optional<double> position(std::size_t axis) const { return positions_[axis]; }
  [[nodiscard]] std::uint32_t feedback_age_us() const { return feedback_age_us_; }
  [[nodiscard]] long rejected_frames() const { return rejected_; }
  /// The rolling counter of the last command frames (0..15).
  [[nodiscard]] std::uint8_t sent_counter() const { return sent_.counter; }
  /// The drive vector as sent in the last command frames.
  [[nodiscard]] const std::array<std::int8_t, kAxisCount>& sent_drive() const {
    return sent_.drive;
  }

 private:
  void reject();
  void latch(ClientFault fault);

  GatewayClientConfig config_;
  std::array<double, kAxisCount> requested_{};
  Command sent_;
  std::array<std::optional<double>, kAxisCount> positions_{};
  Status status_;
  bool has_status_ = false;
  bool enabled_ = false;
  ClientFault fault_ = ClientFault::kNone;
  std::uint32_t feedback_age_us_ = 0;
  std::uint32_t since_command_us_ = 0;
  std::uint8_t last_position_sequence_[3] = {0, 0, 0};
  bool has_position_sequence_[3] = {false, false, false};
  int consecutive_bad_ = 0;
  long rejected_ = 0;
};

}  // namespace telecosim::hardware
