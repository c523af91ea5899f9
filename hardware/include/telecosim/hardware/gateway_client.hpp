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
/// drive (the gateway's own enable rule). A latched fault sends neutral with
/// the stop bit until an explicit reset_fault(); disabling sends neutral.
///
/// What latches (each with a FaultReport naming the message and the numbers):
/// - stale feedback: the status or any of the three position messages older
///   than the feedback timeout (once it has been received);
/// - repeated bad frames: one expected message (the status, each position
///   message, the command echo in the status) rejected `bad_frames_to_fault`
///   times in a row, i.e. with no valid frame *of that message* in between
///   (valid frames of other messages do not reset its count);
/// - gateway fault: the status reports state "fault";
/// - gateway not enabled: no status reporting "enabled" within the enable
///   timeout of an enable request, or a status without "enabled" after one.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "telecosim/hardware/machine_fault.hpp"
#include "telecosim/hardware/telehandler_protocol.hpp"

namespace telecosim::hardware {

struct GatewayClientConfig {
  Addresses addresses;
  std::uint32_t command_period_us = 20'000;
  std::uint32_t feedback_timeout_us = 100'000;
  std::uint32_t enable_timeout_us = 200'000;  ///< enable request -> status "enabled"
  int bad_frames_to_fault = 5;  ///< rejected frames of one message in a row that latch a fault
  double max_command_rate_per_s = 0;  ///< slew limit on each command (0 = none)
};

/// The gateway's messages the host expects, in the order of `kGatewayMessages`.
enum class GatewayMessage : std::size_t {
  kStatus,
  kPositionsSlewLuff,
  kPositionsExtensionFork,
  kPositionsCrane,
  kCommandEcho,  ///< the echoed counter carried by the status
};
inline constexpr std::size_t kGatewayMessages = 5;
/// "status", "positions slew/luff", ... as the fault texts say them.
[[nodiscard]] const char* message_name(GatewayMessage message);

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
  /// Latch `fault` (the first latched fault is kept): neutral with the stop
  /// bit from the next cycle on. The host stack latches encoder faults here.
  void latch(MachineFault fault, std::string detail);
  void reset_fault();

  [[nodiscard]] bool enabled() const { return enabled_; }
  /// The gateway has reported "enabled" since the last enable request.
  [[nodiscard]] bool enable_confirmed() const { return enabled_ && confirmed_; }
  [[nodiscard]] MachineFault fault() const { return fault_.code; }
  [[nodiscard]] const FaultReport& fault_report() const { return fault_; }
  /// Fresh status and positions received, no fault.
  [[nodiscard]] bool comm_ok() const;
  /// What comm_ok() still waits for ("status, positions crane"), empty when ok.
  [[nodiscard]] std::string missing() const;
  [[nodiscard]] const Status& status() const { return status_; }
  /// Position of an OEM-instrumented axis (slew, luff, extension, fork, crane).
  [[nodiscard]] std::optional<double> position(std::size_t axis) const { return positions_[axis]; }
  /// Age of the oldest feedback message (status or positions).
  [[nodiscard]] std::uint32_t feedback_age_us() const;
  [[nodiscard]] long rejected_frames() const { return rejected_; }
  /// Valid status frames received so far.
  [[nodiscard]] long statuses_received() const { return statuses_; }
  /// The rolling counter of the last command frames (0..15).
  [[nodiscard]] std::uint8_t sent_counter() const { return sent_.counter; }
  /// The drive vector as sent in the last command frames.
  [[nodiscard]] const std::array<std::int8_t, kAxisCount>& sent_drive() const {
    return sent_.drive;
  }

 private:
  struct Expected {
    bool seen = false;
    std::uint32_t age_us = 0;
    int bad_in_a_row = 0;
    std::optional<std::uint8_t> sequence;
  };
  Expected& expected(GatewayMessage m) { return expected_[static_cast<std::size_t>(m)]; }
  void accept(GatewayMessage m);
  void reject(GatewayMessage m, FrameError error);
  void receive_status(const CanMessage& m);

  GatewayClientConfig config_;
  std::array<double, kAxisCount> requested_{};
  Command sent_;
  bool sent_any_ = false;
  std::uint8_t previous_counter_ = 0;
  std::array<std::optional<double>, kAxisCount> positions_{};
  std::array<Expected, kGatewayMessages> expected_{};
  Status status_;
  bool enabled_ = false;
  bool confirmed_ = false;
  std::uint32_t since_enable_us_ = 0;
  FaultReport fault_;
  std::uint32_t since_command_us_ = 0;
  long rejected_ = 0;
  long statuses_ = 0;
};

}  // namespace telecosim::hardware
