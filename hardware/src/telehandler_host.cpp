#include "telecosim/hardware/telehandler_host.hpp"

#include <cmath>

namespace telecosim::hardware {
namespace {

constexpr const char* kNodeNames[] = {"the gateway", "the basket encoder", "the winch encoder"};
constexpr MachineFault kNodeFaults[] = {MachineFault::kStaleFeedback, MachineFault::kBasketEncoder,
                                        MachineFault::kWinchEncoder};

}  // namespace

TelehandlerHostConfig::TelehandlerHostConfig()
    : basket(basket_encoder_config()), winch(winch_encoder_config()) {}

TelehandlerHost::TelehandlerHost(const TelehandlerHostConfig& config)
    : config_(config), gateway_(config.gateway), basket_(config.basket), winch_(config.winch) {}

void TelehandlerHost::receive(const CanMessage& m) {
  gateway_.receive(m);
  basket_.receive(m);
  winch_.receive(m);
  if (m.extended) {
    const auto id = J1939Id::unpack(m.id);
    if (id && id->source == config_.gateway.addresses.gateway) heard_[kGatewayNode] = true;
  } else {
    const std::uint32_t node = m.id & 0x7F;
    if (m.id >= 0x080 && node == config_.basket.node_id) heard_[kBasketNode] = true;
    if (m.id >= 0x080 && node == config_.winch.node_id) heard_[kWinchNode] = true;
  }
  check_encoders();
}

std::vector<CanMessage> TelehandlerHost::process(std::uint32_t elapsed_us) {
  std::vector<CanMessage> out = gateway_.process(elapsed_us);
  for (CanopenEncoder* e : {&basket_, &winch_}) {
    for (const CanMessage& m : e->process(elapsed_us)) out.push_back(m);
  }
  check_encoders();
  return out;
}

void TelehandlerHost::check_encoders() {
  if (!armed_) {
    armed_ = comm_ok();
    return;
  }
  if (!basket_.operational())
    gateway_.latch(MachineFault::kBasketEncoder, basket_.problem());
  else if (!winch_.operational())
    gateway_.latch(MachineFault::kWinchEncoder, winch_.problem());
}

void TelehandlerHost::sync_sent() { heard_ = {}; }

void TelehandlerHost::answer_wait_over(double timeout_ms) {
  for (std::size_t n = 0; n < heard_.size(); ++n) {
    missed_[n] = heard_[n] ? 0 : missed_[n] + 1;
    if (armed_ && missed_[n] >= config_.missed_answers_to_fault) {
      gateway_.latch(kNodeFaults[n], std::string("no answer from ") + kNodeNames[n] + " to " +
                                         std::to_string(missed_[n]) + " SYNCs in a row, " +
                                         std::to_string(std::lround(timeout_ms)) +
                                         " ms each (response_timeout_s)");
    }
  }
}

std::optional<double> TelehandlerHost::position(std::size_t axis) const {
  if (axis == kBasket) return basket_.position();
  if (axis == kWinch) return winch_.position();
  return gateway_.position(axis);
}

bool TelehandlerHost::comm_ok() const {
  return gateway_.comm_ok() && basket_.operational() && winch_.operational();
}

MachineFault TelehandlerHost::fault() const {
  if (gateway_.fault() != MachineFault::kNone) return gateway_.fault();
  if (!gateway_.comm_ok()) return MachineFault::kStaleFeedback;
  if (!basket_.operational()) return MachineFault::kBasketEncoder;
  if (!winch_.operational()) return MachineFault::kWinchEncoder;
  return MachineFault::kNone;
}

std::string TelehandlerHost::fault_text() const {
  if (gateway_.fault() != MachineFault::kNone) return gateway_.fault_report().text();
  std::string waiting;
  auto add = [&](const std::string& what) { waiting += (waiting.empty() ? "" : "; ") + what; };
  if (const std::string m = gateway_.missing(); !m.empty()) add("gateway: " + m);
  if (!basket_.operational()) add("basket encoder: " + basket_.problem());
  if (!winch_.operational()) add("winch encoder: " + winch_.problem());
  return waiting.empty() ? "none" : "waiting for " + waiting;
}

}  // namespace telecosim::hardware
