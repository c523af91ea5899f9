#pragma once
/// @file
/// The host's whole protocol stack for one telehandler: the gateway client
/// (slew, luff, extension, fork, crane and the drive vector) and the two
/// CANopen encoders (basket, winch). Frames in, frames out, no I/O and no
/// clock: telehandler_can.fmu wires it to a channel, tests to the virtual ECU.
///
/// Once every node has been up (the stack was ok once), anything that makes
/// it not ok latches a fault in the gateway client (neutral with the stop
/// bit): an encoder that goes stale, reboots or sends bad frames, and, in
/// lockstep, a node that leaves `missed_answers_to_fault` SYNCs in a row
/// unanswered.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "telecosim/hardware/canopen_encoder.hpp"
#include "telecosim/hardware/gateway_client.hpp"
#include "telecosim/hardware/machine_fault.hpp"

namespace telecosim::hardware {

struct TelehandlerHostConfig {
  GatewayClientConfig gateway;
  EncoderConfig basket;
  EncoderConfig winch;
  int missed_answers_to_fault = 2;  ///< lockstep: unanswered SYNCs in a row per node
  TelehandlerHostConfig();
};

class TelehandlerHost {
 public:
  static constexpr std::size_t kBasket = 4, kWinch = 6;

  explicit TelehandlerHost(const TelehandlerHostConfig& config);

  void receive(const CanMessage& message);
  /// @return the frames due after `elapsed_us` (commands, SDO, NMT).
  [[nodiscard]] std::vector<CanMessage> process(std::uint32_t elapsed_us);

  /// Lockstep: a SYNC has just been sent (its answer is counted from now).
  void sync_sent();
  /// Lockstep: the wait for the SYNC's answer is over (answered or timed
  /// out after `timeout_ms`); a node that sent nothing since sync_sent()
  /// missed it.
  void answer_wait_over(double timeout_ms);

  [[nodiscard]] GatewayClient& gateway() { return gateway_; }
  [[nodiscard]] const GatewayClient& gateway() const { return gateway_; }
  [[nodiscard]] const CanopenEncoder& basket() const { return basket_; }
  [[nodiscard]] const CanopenEncoder& winch() const { return winch_; }

  /// Every axis position [rad or m] (nullopt until received).
  [[nodiscard]] std::optional<double> position(std::size_t axis) const;
  /// Gateway feedback fresh and both encoders operational, no fault.
  [[nodiscard]] bool comm_ok() const;
  /// The latched fault or, before the stack was ever ok, the first reason it
  /// is not ok yet.
  [[nodiscard]] MachineFault fault() const;
  /// fault() with its detail ("stale feedback (status 120 ms old, ...)");
  /// before the stack was ok, everything it still waits for.
  [[nodiscard]] std::string fault_text() const;

 private:
  enum Node : std::size_t { kGatewayNode, kBasketNode, kWinchNode };
  void check_encoders();

  TelehandlerHostConfig config_;
  GatewayClient gateway_;
  CanopenEncoder basket_;
  CanopenEncoder winch_;
  bool armed_ = false;
  std::array<bool, 3> heard_{};
  std::array<int, 3> missed_{};
};

}  // namespace telecosim::hardware
