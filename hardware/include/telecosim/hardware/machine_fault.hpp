#pragma once
/// @file
/// Why the host stopped the machine: the code reported in telehandler_can's
/// `fault_code` and its name, with the detail that says which message, how
/// old or how many times (docs/can-protocol.md, "Faults").

#include <cstdint>
#include <string>

namespace telecosim::hardware {

enum class MachineFault : int {
  kNone = 0,
  kStaleFeedback = 1,  ///< gateway status or a position message too old, or unanswered SYNCs
  kBadFrames = 2,      ///< one expected message rejected too many times in a row
  kGatewayFault = 3,   ///< the gateway reports state "fault"
  kBasketEncoder = 4,  ///< basket encoder stale, rebooted or sending bad frames
  kWinchEncoder = 5,   ///< winch encoder stale, rebooted or sending bad frames
  kNotEnabled = 6,     ///< the gateway did not enable, or left "enabled" during the run
};

/// "stale feedback", "repeated bad frames", ... ("none" for kNone).
[[nodiscard]] const char* fault_name(MachineFault fault);

/// A fault and what caused it: text() is "NAME (DETAIL)", e.g.
/// "stale feedback (status 120 ms old, limit 100 ms)".
struct FaultReport {
  MachineFault code = MachineFault::kNone;
  std::string detail;
  [[nodiscard]] std::string text() const;
};

/// "WHAT 101 ms old, limit 100 ms": the detail of every stale message.
[[nodiscard]] std::string stale_detail(const std::string& what, std::uint32_t age_us,
                                       std::uint32_t limit_us);
/// Microseconds as whole milliseconds, rounded: "200 ms".
[[nodiscard]] std::string milliseconds(std::uint32_t us);

}  // namespace telecosim::hardware
