#include "telecosim/hardware/telehandler_host.hpp"

namespace telecosim::hardware {

TelehandlerHostConfig::TelehandlerHostConfig()
    : basket(basket_encoder_config()), winch(winch_encoder_config()) {}

TelehandlerHost::TelehandlerHost(const TelehandlerHostConfig& config)
    : gateway_(config.gateway), basket_(config.basket), winch_(config.winch) {}

void TelehandlerHost::receive(const CanMessage& message) {
  gateway_.receive(message);
  basket_.receive(message);
  winch_.receive(message);
}

std::vector<CanMessage> TelehandlerHost::process(std::uint32_t elapsed_us) {
  std::vector<CanMessage> out = gateway_.process(elapsed_us);
  for (CanopenEncoder* e : {&basket_, &winch_}) {
    for (const CanMessage& m : e->process(elapsed_us)) out.push_back(m);
  }
  return out;
}

std::optional<double> TelehandlerHost::position(std::size_t axis) const {
  if (axis == kBasket) return basket_.position();
  if (axis == kWinch) return winch_.position();
  return gateway_.position(axis);
}

bool TelehandlerHost::comm_ok() const { return fault() == HostFault::kNone; }

HostFault TelehandlerHost::fault() const {
  switch (gateway_.fault()) {
    case ClientFault::kStaleFeedback:
      return HostFault::kStaleFeedback;
    case ClientFault::kBadFrames:
      return HostFault::kBadFrames;
    case ClientFault::kGatewayFault:
      return HostFault::kGatewayFault;
    case ClientFault::kNone:
      break;
  }
  if (!gateway_.comm_ok()) return HostFault::kStaleFeedback;
  if (!basket_.operational()) return HostFault::kBasketEncoder;
  if (!winch_.operational()) return HostFault::kWinchEncoder;
  return HostFault::kNone;
}

}  // namespace telecosim::hardware
