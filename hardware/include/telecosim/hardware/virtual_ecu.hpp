#pragma once
/// @file
/// The virtual telehandler ECU: the Simbody twin behind the CAN protocol of
/// docs/can-protocol.md — the gateway (applies the drive vector, reports
/// state and positions) and the two CANopen encoders (basket, winch).
/// Frame in, frames out, no I/O: `telecosim ecu` wires it to a bus.
///
/// Lockstep: a CANopen SYNC (COB-ID 0x080) advances the machine by one step
/// (`step_s`) and answers with that step's feedback, so a host that sends its
/// commands, then SYNC, then waits for the feedback runs deterministically and
/// as fast as the twin computes.
///
/// Gateway rules: a command cycle is applied when both of its frames (same
/// counter) are valid; a repeated counter is stale and ignored; the machine
/// is enabled only by an enable bit while every drive value is 0; the stop bit,
/// a cleared enable bit or no valid command for `command_timeout_s` of machine
/// time close every valve (neutral) and disable.

#include <array>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "telecosim/hardware/canopen_encoder.hpp"
#include "telecosim/hardware/telehandler_protocol.hpp"
#include "telecosim/plant/twin.hpp"

namespace telecosim::hardware {

/// A load the virtual machine's crew hooks on (or takes off) at `time_s`
/// of machine time, counted from the step after the machine was first
/// enabled: in lockstep that is the master's t = 0, so a scenario's
/// payload event at T and a change here at T act on the same step.
struct PayloadChange {
  double time_s = 0;
  double mass_kg = 0;
};

struct VirtualEcuConfig {
  Addresses addresses;
  double step_s = 0.01;
  double command_timeout_s = 0.1;
  std::vector<PayloadChange> payload;  ///< in time order
  EncoderConfig basket;                ///< node 0x11, single-turn
  EncoderConfig winch;                 ///< node 0x12, multi-turn
  VirtualEcuConfig();
};

/// The twin of `urdf` with the axis parameters of `parameter_file`, at rest
/// in `pose` (slew, luff, extension, fork, basket, crane, winch).
/// @throws std::runtime_error naming the file at fault.
[[nodiscard]] std::unique_ptr<plant::Twin> load_twin(const std::filesystem::path& urdf,
                                                     const std::filesystem::path& parameter_file,
                                                     const std::array<double, kAxisCount>& pose);

class VirtualEcu {
 public:
  VirtualEcu(std::unique_ptr<plant::Twin> twin, const VirtualEcuConfig& config);

  /// Handle one frame from the bus; @return the frames to send in reply
  /// (SDO answers; the feedback of a step on SYNC).
  [[nodiscard]] std::vector<CanMessage> receive(const CanMessage& message);
  /// Advance one step and @return its feedback (status, positions, encoder
  /// heartbeats and TPDOs). Called on SYNC, or by a real-time clock.
  [[nodiscard]] std::vector<CanMessage> step();
  /// The encoders' boot-up heartbeats (sent once when the ECU starts).
  [[nodiscard]] std::vector<CanMessage> boot();

  [[nodiscard]] bool enabled() const { return enabled_; }
  [[nodiscard]] const plant::Twin& twin() const { return *twin_; }
  [[nodiscard]] long rejected_frames() const { return rejected_; }
  [[nodiscard]] long stale_cycles() const { return stale_; }
  /// Machine time since the step after the first enabling (none before).
  [[nodiscard]] std::optional<double> time_since_enabled_s() const;

 private:
  void apply(const Command& command);

  std::unique_ptr<plant::Twin> twin_;
  VirtualEcuConfig config_;
  Command pending_;
  std::array<bool, 2> have_half_{};
  std::optional<std::uint8_t> last_counter_;
  std::array<std::int8_t, kAxisCount> drive_{};
  bool enabled_ = false;
  double since_command_s_ = 0;
  std::uint8_t sequence_ = 0;
  std::array<bool, 2> encoder_operational_{};
  long rejected_ = 0;
  long stale_ = 0;
  long steps_ = 0;                     ///< steps taken
  std::optional<long> first_enabled_;  ///< the first step after enabling
  std::size_t next_payload_ = 0;       ///< the next change of config_.payload
};

/// Parse `telecosim ecu --payload`: TIME:KG[,TIME:KG...] in increasing time,
/// masses >= 0. @throws std::invalid_argument naming the entry at fault.
[[nodiscard]] std::vector<PayloadChange> parse_payload_schedule(const std::string& text);

}  // namespace telecosim::hardware
