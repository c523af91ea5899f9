#pragma once
/// @file
/// The host's whole protocol stack for one telehandler: the gateway client
/// (slew, luff, extension, fork, crane and the drive vector) and the two
/// CANopen encoders (basket, winch). Frames in, frames out, no I/O and no
/// clock: telehandler_can.fmu wires it to a channel, tests to the virtual ECU.

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "telecosim/hardware/canopen_encoder.hpp"
#include "telecosim/hardware/gateway_client.hpp"

namespace telecosim::hardware {

/// Why the stack is not ok, as reported in `fault_code` (0 = none).
enum class HostFault : int {
  kNone = 0,
  kStaleFeedback = 1,  ///< gateway status or positions older than the timeout
  kBadFrames = 2,      ///< repeated rejected gateway frames
  kGatewayFault = 3,   ///< the gateway reports a fault
  kBasketEncoder = 4,  ///< basket encoder stale or not operational
  kWinchEncoder = 5,   ///< winch encoder stale or not operational
};

struct TelehandlerHostConfig {
  GatewayClientConfig gateway;
  EncoderConfig basket;
  EncoderConfig winch;
  TelehandlerHostConfig();
};

class TelehandlerHost {
 public:
  static constexpr std::size_t kBasket = 4, kWinch = 6;

  explicit TelehandlerHost(const TelehandlerHostConfig& config);

  void receive(const CanMessage& message);
  /// @return the frames due after `elapsed_us` (commands, SDO, NMT).
  [[nodiscard]] std::vector<CanMessage> process(std::uint32_t elapsed_us);

  [[nodiscard]] GatewayClient& gateway() { return gateway_; }
  [[nodiscard]] const GatewayClient& gateway() const { return gateway_; }
  [[nodiscard]] const CanopenEncoder& basket() const { return basket_; }
  [[nodiscard]] const CanopenEncoder& winch() const { return winch_; }

  /// Every axis position [rad or m] (nullopt until received).
  [[nodiscard]] std::optional<double> position(std::size_t axis) const;
  /// Gateway feedback fresh and both encoders operational.
  [[nodiscard]] bool comm_ok() const;
  /// The first reason the stack is not ok.
  [[nodiscard]] HostFault fault() const;

 private:
  GatewayClient gateway_;
  CanopenEncoder basket_;
  CanopenEncoder winch_;
};

}  // namespace telecosim::hardware
