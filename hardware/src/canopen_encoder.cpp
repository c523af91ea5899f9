#include "telecosim/hardware/canopen_encoder.hpp"

#include <algorithm>
#include <cmath>

namespace telecosim::hardware {
namespace {

CanMessage standard(std::uint32_t id, std::initializer_list<std::uint8_t> bytes) {
  CanMessage m;
  m.id = id;
  m.extended = false;
  m.length = static_cast<std::uint8_t>(bytes.size());
  std::copy(bytes.begin(), bytes.end(), m.data.begin());
  return m;
}

}  // namespace

EncoderConfig basket_encoder_config() {
  EncoderConfig c;
  c.node_id = 0x11;
  return c;
}

EncoderConfig winch_encoder_config() {
  EncoderConfig c;
  c.node_id = 0x12;
  c.single_turn = false;
  c.counter_bits = 24;
  c.counts_per_unit = 10000;
  return c;
}

CanopenEncoder::CanopenEncoder(const EncoderConfig& config) : config_(config) {}

CanMessage CanopenEncoder::heartbeat(std::uint8_t node, std::uint8_t state) {
  return standard(0x700u + node, {state});
}

CanMessage CanopenEncoder::tpdo_position(std::uint8_t node, std::uint32_t raw) {
  return standard(0x180u + node, {static_cast<std::uint8_t>(raw & 0xFF),
                                  static_cast<std::uint8_t>((raw >> 8) & 0xFF),
                                  static_cast<std::uint8_t>((raw >> 16) & 0xFF),
                                  static_cast<std::uint8_t>((raw >> 24) & 0xFF)});
}

void CanopenEncoder::start_configuration() {
  state_ = State::kConfiguring;
  pending_sdo_ = true;
  sdo_acknowledged_ = false;
  since_request_us_ = 0;
  has_position_ = false;
  ++configurations_;
}

void CanopenEncoder::receive(const CanMessage& m) {
  if (m.extended) return;
  const std::uint8_t n = config_.node_id;
  if (m.id == 0x700u + n && m.length >= 1) {
    since_heartbeat_us_ = 0;
    const std::uint8_t nmt = m.data[0];
    if (nmt == 0x00) {
      start_configuration();  // boot-up: (re)configure
    } else if (state_ == State::kWaitingForBoot || state_ == State::kStale) {
      start_configuration();
    } else if (state_ == State::kStarting && nmt == 0x05) {
      state_ = State::kOperational;
    } else if (state_ == State::kStarting && nmt == 0x7F) {
      pending_start_ = true;  // still pre-operational: the NMT start was lost, send it again
    }
    return;
  }
  if (m.id == 0x580u + n && m.length == 8 && state_ == State::kConfiguring) {
    if (m.data[0] == 0x60 && m.data[1] == 0x00 && m.data[2] == 0x18 && m.data[3] == 0x05) {
      sdo_acknowledged_ = true;
      pending_start_ = true;
      state_ = State::kStarting;
    }
    return;
  }
  if (m.id == 0x180u + n && m.length >= 4) {
    const std::uint32_t raw = m.data[0] | (static_cast<std::uint32_t>(m.data[1]) << 8) |
                              (static_cast<std::uint32_t>(m.data[2]) << 16) |
                              (static_cast<std::uint32_t>(m.data[3]) << 24);
    const double modulus = config_.single_turn ? static_cast<double>(config_.counts_per_turn)
                                               : std::ldexp(1.0, config_.counter_bits);
    const double value = std::fmod(static_cast<double>(raw), modulus);
    if (!has_position_) {
      unwrapped_counts_ = value;
    } else {
      // Unwrap by the shortest step across the counter's boundary.
      double step = value - std::fmod(static_cast<double>(last_raw_), modulus);
      if (step > modulus / 2) step -= modulus;
      if (step < -modulus / 2) step += modulus;
      unwrapped_counts_ += step;
    }
    last_raw_ = raw;
    has_position_ = true;
    since_position_us_ = 0;
  }
}

std::vector<CanMessage> CanopenEncoder::process(std::uint32_t elapsed_us) {
  std::vector<CanMessage> out;
  since_heartbeat_us_ += elapsed_us;
  since_position_us_ += elapsed_us;
  since_request_us_ += elapsed_us;
  const std::uint8_t n = config_.node_id;
  if (state_ != State::kWaitingForBoot && state_ != State::kStale &&
      since_heartbeat_us_ > config_.heartbeat_timeout_us) {
    state_ = State::kStale;
  }
  if (state_ == State::kOperational && since_position_us_ > config_.position_timeout_us) {
    state_ = State::kStale;
  }
  if (state_ == State::kConfiguring) {
    if (pending_sdo_ || since_request_us_ > config_.sdo_timeout_us) {
      // Expedited download of 2 bytes: TPDO1 event timer (0x1800 sub 5).
      out.push_back(standard(
          0x600u + n,
          {0x2B, 0x00, 0x18, 0x05, static_cast<std::uint8_t>(config_.tpdo_period_ms & 0xFF),
           static_cast<std::uint8_t>(config_.tpdo_period_ms >> 8), 0, 0}));
      pending_sdo_ = false;
      since_request_us_ = 0;
    }
  }
  if (pending_start_) {
    out.push_back(standard(0x000, {0x01, n}));  // NMT start
    pending_start_ = false;
  }
  return out;
}

std::optional<double> CanopenEncoder::position() const {
  if (!has_position_) return std::nullopt;
  double q = config_.offset + unwrapped_counts_ / config_.counts_per_unit;
  return q;
}

}  // namespace telecosim::hardware
