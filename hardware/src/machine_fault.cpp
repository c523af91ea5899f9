#include "telecosim/hardware/machine_fault.hpp"

namespace telecosim::hardware {

const char* fault_name(MachineFault fault) {
  switch (fault) {
    case MachineFault::kNone:
      return "none";
    case MachineFault::kStaleFeedback:
      return "stale feedback";
    case MachineFault::kBadFrames:
      return "repeated bad frames";
    case MachineFault::kGatewayFault:
      return "gateway fault";
    case MachineFault::kBasketEncoder:
      return "basket encoder";
    case MachineFault::kWinchEncoder:
      return "winch encoder";
    case MachineFault::kNotEnabled:
      return "gateway not enabled";
  }
  return "unknown fault";
}

std::string FaultReport::text() const {
  std::string t = fault_name(code);
  if (!detail.empty()) t += " (" + detail + ")";
  return t;
}

std::string milliseconds(std::uint32_t us) { return std::to_string((us + 500) / 1000) + " ms"; }

std::string stale_detail(const std::string& what, std::uint32_t age_us, std::uint32_t limit_us) {
  return what + " " + milliseconds(age_us) + " old, limit " + milliseconds(limit_us);
}

}  // namespace telecosim::hardware
