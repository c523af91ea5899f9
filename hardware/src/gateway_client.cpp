#include "telecosim/hardware/gateway_client.hpp"

#include <algorithm>
#include <cmath>

namespace telecosim::hardware {
namespace {

constexpr std::array<GatewayMessage, 3> kPositionMessages{GatewayMessage::kPositionsSlewLuff,
                                                          GatewayMessage::kPositionsExtensionFork,
                                                          GatewayMessage::kPositionsCrane};

const char* state_name(MachineState s) {
  switch (s) {
    case MachineState::kOff:
      return "off";
    case MachineState::kReady:
      return "ready";
    case MachineState::kEnabled:
      return "enabled";
    case MachineState::kFault:
      return "fault";
  }
  return "unknown";
}

}  // namespace

const char* message_name(GatewayMessage message) {
  switch (message) {
    case GatewayMessage::kStatus:
      return "status";
    case GatewayMessage::kPositionsSlewLuff:
      return "positions slew/luff";
    case GatewayMessage::kPositionsExtensionFork:
      return "positions extension/fork";
    case GatewayMessage::kPositionsCrane:
      return "position crane";
    case GatewayMessage::kCommandEcho:
      return "command echo";
  }
  return "unknown message";
}

void GatewayClient::accept(GatewayMessage m) {
  Expected& e = expected(m);
  e.seen = true;
  e.age_us = 0;
  e.bad_in_a_row = 0;
}

void GatewayClient::reject(GatewayMessage m, FrameError error) {
  ++rejected_;
  Expected& e = expected(m);
  if (++e.bad_in_a_row >= config_.bad_frames_to_fault) {
    latch(MachineFault::kBadFrames, std::string(message_name(m)) + " rejected " +
                                        std::to_string(e.bad_in_a_row) +
                                        " times in a row, last: " + frame_error_name(error));
  }
}

void GatewayClient::latch(MachineFault fault, std::string detail) {
  if (fault_.code == MachineFault::kNone) fault_ = {fault, std::move(detail)};
  enabled_ = false;
  confirmed_ = false;
}

void GatewayClient::receive_status(const CanMessage& m) {
  FrameError error{};
  const auto s = decode_status(m, config_.addresses, &error);
  if (!s) return reject(GatewayMessage::kStatus, error);
  status_ = *s;
  ++statuses_;
  accept(GatewayMessage::kStatus);
  // The echo says whether the gateway takes our commands: while we drive,
  // it must be the counter just sent or the one before (a status may leave
  // the gateway before our latest command reaches it).
  if (sent_any_ && sent_.enable) {
    if (s->echoed_counter == sent_.counter || s->echoed_counter == previous_counter_) {
      accept(GatewayMessage::kCommandEcho);
    } else {
      reject(GatewayMessage::kCommandEcho, FrameError::kStaleEcho);
    }
  }
  if (s->state == MachineState::kFault) {
    latch(MachineFault::kGatewayFault,
          "the gateway reports fault code " + std::to_string(s->fault_code));
  } else if (enabled_ && s->state == MachineState::kEnabled) {
    confirmed_ = true;
  } else if (enabled_ && confirmed_) {
    latch(MachineFault::kNotEnabled,
          std::string("the gateway left 'enabled': it reports '") + state_name(s->state) + "'");
  }
}

void GatewayClient::receive(const CanMessage& m) {
  if (!m.extended) return;  // CANopen traffic is not ours
  const auto id = J1939Id::unpack(m.id);
  if (!id || id->source != config_.addresses.gateway) return;  // other nodes
  if (id->pgn == kPgnStatus) return receive_status(m);
  if (id->pgn < kPgnPositionsSlewLuff || id->pgn > kPgnPositionsCrane) return;  // other PGNs
  const std::size_t k = id->pgn - kPgnPositionsSlewLuff;
  const GatewayMessage message = kPositionMessages[k];
  FrameError error{};
  const auto p = decode_positions(m, config_.addresses, &error);
  if (!p) return reject(message, error);
  Expected& e = expected(message);
  if (e.sequence == p->sequence) return reject(message, FrameError::kRepeatedCounter);
  e.sequence = p->sequence;
  accept(message);
  static constexpr std::size_t kAxes[3][2] = {{0, 1}, {2, 3}, {5, 5}};
  positions_[kAxes[k][0]] = p->first;
  if (k < 2) positions_[kAxes[k][1]] = p->second;
}

void GatewayClient::set_commands(const std::array<double, kAxisCount>& commands) {
  for (std::size_t a = 0; a < kAxisCount; ++a) {
    requested_[a] = std::isfinite(commands[a]) ? std::clamp(commands[a], -1.0, 1.0) : 0.0;
  }
}

bool GatewayClient::request_enable(bool enable) {
  if (!enable) {
    enabled_ = false;
    confirmed_ = false;
    return false;
  }
  if (enabled_) return true;
  const bool at_rest = std::all_of(requested_.begin(), requested_.end(),
                                   [](double c) { return quantise_drive(c) == 0; });
  enabled_ = at_rest && fault_.code == MachineFault::kNone && comm_ok();
  confirmed_ = false;
  since_enable_us_ = 0;
  return enabled_;
}

void GatewayClient::reset_fault() {
  fault_ = {};
  for (Expected& e : expected_) e.bad_in_a_row = 0;
}

bool GatewayClient::comm_ok() const {
  return fault_.code == MachineFault::kNone && missing().empty();
}

std::string GatewayClient::missing() const {
  std::string m;
  for (std::size_t k = 0; k < static_cast<std::size_t>(GatewayMessage::kCommandEcho); ++k) {
    const Expected& e = expected_[k];
    if (e.seen && e.age_us <= config_.feedback_timeout_us) continue;
    if (!m.empty()) m += ", ";
    m += message_name(static_cast<GatewayMessage>(k));
  }
  return m;
}

std::uint32_t GatewayClient::feedback_age_us() const {
  std::uint32_t age = 0;
  for (std::size_t k = 0; k < static_cast<std::size_t>(GatewayMessage::kCommandEcho); ++k)
    age = std::max(age, expected_[k].age_us);
  return age;
}

std::vector<CanMessage> GatewayClient::process(std::uint32_t elapsed_us) {
  for (std::size_t k = 0; k < static_cast<std::size_t>(GatewayMessage::kCommandEcho); ++k) {
    Expected& e = expected_[k];
    e.age_us += elapsed_us;
    if (e.seen && e.age_us > config_.feedback_timeout_us) {
      latch(MachineFault::kStaleFeedback, stale_detail(message_name(static_cast<GatewayMessage>(k)),
                                                       e.age_us, config_.feedback_timeout_us));
    }
  }
  if (enabled_ && !confirmed_) {
    since_enable_us_ += elapsed_us;
    if (since_enable_us_ > config_.enable_timeout_us) {
      latch(MachineFault::kNotEnabled,
            "no status reporting 'enabled' within " + milliseconds(config_.enable_timeout_us) +
                " of the enable request; the gateway reports '" + state_name(status_.state) + "'");
    }
  }
  since_command_us_ += elapsed_us;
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
  previous_counter_ = sent_.counter;
  sent_.counter = static_cast<std::uint8_t>((sent_.counter + 1) & 0x0F);
  sent_.enable = enabled_;
  sent_.stop = fault_.code != MachineFault::kNone;
  sent_any_ = true;
  const auto frames = encode_command(sent_, config_.addresses);
  return {frames.begin(), frames.end()};
}

}  // namespace telecosim::hardware
