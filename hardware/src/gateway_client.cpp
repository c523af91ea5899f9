#include "telecosim/hardware/gateway_client.hpp"

#include <algorithm>
#include <cmath>

namespace telecosim::hardware {

void GatewayClient::reject() {
  ++rejected_;
  if (++consecutive_bad_ >= config_.bad_frames_to_fault) latch(ClientFault::kBadFrames);
}

void GatewayClient::latch(ClientFault fault) {
  if (fault_ == ClientFault::kNone) fault_ = fault;
  enabled_ = false;
}

void GatewayClient::receive(const CanMessage& m) {
  if (!m.extended) return;  // CANopen traffic is not ours
  const auto id = J1939Id::unpack(m.id);
  if (!id || id->source != config_.addresses.gateway) return;  // other nodes
  FrameError error{};
  if (id->pgn == kPgnStatus) {
    const auto s = decode_status(m, config_.addresses, &error);
    if (!s) return reject();
    status_ = *s;
    has_status_ = true;
    feedback_age_us_ = 0;
    consecutive_bad_ = 0;
    if (s->state == MachineState::kFault) latch(ClientFault::kGatewayFault);
    return;
  }
  if (id->pgn == kPgnPositionsSlewLuff || id->pgn == kPgnPositionsExtensionFork ||
      id->pgn == kPgnPositionsCrane) {
    const auto p = decode_positions(m, config_.addresses, &error);
    if (!p) return reject();
    const std::size_t k = id->pgn - kPgnPositionsSlewLuff;
    if (has_position_sequence_[k] && p->sequence == last_position_sequence_[k]) {
      return reject();  // a repeated frame is stale data
    }
    has_position_sequence_[k] = true;
    last_position_sequence_[k] = p->sequence;
    consecutive_bad_ = 0;
    static constexpr std::size_t kAxes[3][2] = {{0, 1}, {2, 3}, {5, 5}};
    positions_[kAxes[k][0]] = p->first;
    if (k < 2) positions_[kAxes[k][1]] = p->second;
  }
}

void GatewayClient::set_commands(const std::array<double, kAxisCount>& commands) {
  for (std::size_t a = 0; a < kAxisCount; ++a) {
    requested_[a] = std::isfinite(commands[a]) ? std::clamp(commands[a], -1.0, 1.0) : 0.0;
  }
}

bool GatewayClient::request_enable(bool enable) {
  if (!enable) {
    enabled_ = false;
    return false;
  }
  if (enabled_) return true;
  const bool at_rest = std::all_of(requested_.begin(), requested_.end(),
                                   [](double c) { return quantise_drive(c) == 0; });
  enabled_ = at_rest && fault_ == ClientFault::kNone && comm_ok();
  return enabled_;
}

void GatewayClient::reset_fault() {
  fault_ = ClientFault::kNone;
  consecutive_bad_ = 0;
}

bool GatewayClient::comm_ok() const {
  return has_status_ && feedback_age_us_ <= config_.feedback_timeout_us &&
         fault_ == ClientFault::kNone;
}

std::vector<CanMessage> GatewayClient::process(std::uint32_t elapsed_us) {
  feedback_age_us_ += elapsed_us;
  since_command_us_ += elapsed_us;
  if (has_status_ && feedback_age_us_ > config_.feedback_timeout_us)
    latch(ClientFault::kStaleFeedback);
  if (since_command_us_ < config_.command_period_us) return {};
  since_command_us_ = 0;
  const double period_s = config_.command_period_us * 1e-6;
  const int max_step =
      config_.max_command_rate_per_s > 0
          ? std::max(
                1, static_cast<int>(std::floor(127.0 * config_.max_command_rate_per_s * period_s)))
          : 255;
  // The first cycle after enabling carries zero drive, so that the gateway
  // sees the machine enabled at rest before any motion (its own rule).
  const bool handshake = enabled_ && !sent_.enable;
  for (std::size_t a = 0; a < kAxisCount; ++a) {
    const int target = enabled_ && !handshake ? quantise_drive(requested_[a]) : 0;
    const int current = sent_.drive[a];
    sent_.drive[a] =
        static_cast<std::int8_t>(std::clamp(target, current - max_step, current + max_step));
    if (!enabled_ || handshake) sent_.drive[a] = 0;  // neutral at once when disabled or faulted
  }
  sent_.counter = static_cast<std::uint8_t>((sent_.counter + 1) & 0x0F);
  sent_.enable = enabled_;
  sent_.stop = fault_ != ClientFault::kNone;
  const auto frames = encode_command(sent_, config_.addresses);
  return {frames.begin(), frames.end()};
}

}  // namespace telecosim::hardware
