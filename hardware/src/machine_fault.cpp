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

}  // namespace telecosim::hardware
