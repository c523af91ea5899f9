#include "telecosim/hardware/canopen_encoder.hpp"

#include "telecosim/hardware/machine_fault.hpp"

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
  c.first_reading_from = -std::ldexp(1.0, c.counter_bits - 1) / c.counts_per_unit;  // signed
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

bool CanopenEncoder::check(bool ok, std::size_t k, FrameError error) {
  if (ok) {
    bad_in_a_row_[k] = 0;
    return true;
  }
  ++rejected_;
  if (++bad_in_a_row_[k] >= config_.bad_frames_to_fault && state_ != State::kFault) {
    state_ = State::kFault;
    stale_reason_ = std::string(k == 0 ? "heartbeat" : "position") + " rejected " +
                    std::to_string(bad_in_a_row_[k]) +
                    " times in a row, last: " + frame_error_name(error);
  }
  return false;
}

void CanopenEncoder::go_stale(const char* what, std::uint32_t age_us, std::uint32_t limit_us) {
  state_ = State::kStale;
  stale_reason_ = stale_detail(what, age_us, limit_us);
}

void CanopenEncoder::receive(const CanMessage& m) {
  if (m.extended || state_ == State::kFault) return;
  const std::uint8_t n = config_.node_id;
  if (m.id == 0x700u + n) {
    const std::uint8_t nmt = m.length >= 1 ? m.data[0] : 0xFF;
    if (!check(m.length >= 1 && (nmt == 0x00 || nmt == 0x04 || nmt == 0x05 || nmt == 0x7F), 0,
               m.length >= 1 ? FrameError::kInvalidValue : FrameError::kWrongLength)) {
      return;
    }
    since_heartbeat_us_ = 0;
    if (nmt == 0x00) {
      if (state_ == State::kOperational) reboot_ = "rebooted: boot-up heartbeat while operational";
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
  if (m.id == 0x180u + n) {
    if (m.length < 4) {
      (void)check(false, 1, FrameError::kWrongLength);
      return;
    }
    const std::uint32_t raw = m.data[0] | (static_cast<std::uint32_t>(m.data[1]) << 8) |
                              (static_cast<std::uint32_t>(m.data[2]) << 16) |
                              (static_cast<std::uint32_t>(m.data[3]) << 24);
    const double modulus = config_.single_turn ? static_cast<double>(config_.counts_per_turn)
                                               : std::ldexp(1.0, config_.counter_bits);
    const double value = static_cast<double>(raw);
    if (!check(value < modulus, 1, FrameError::kInvalidValue)) return;
    if (!has_position_) {
      // The one reading of this value's class (value + k * modulus) inside
      // the joint's range.
      const double lowest = (config_.first_reading_from - config_.offset) * config_.counts_per_unit;
      unwrapped_counts_ = value + modulus * std::ceil((lowest - value) / modulus);
    } else {
      // Unwrap by the shortest step across the counter's boundary.
      double step = value - static_cast<double>(last_raw_);
      if (step > modulus / 2) step -= modulus;
      if (step < -modulus / 2) step += modulus;
      unwrapped_counts_ += step;
    }
    last_raw_ = raw;
    has_position_ = true;
    since_position_us_ = 0;
  }
}

std::string CanopenEncoder::problem() const {
  std::string p;
  switch (state_) {
    case State::kWaitingForBoot:
      p = "no boot-up or heartbeat";
      break;
    case State::kConfiguring:
      p = "configuring: SDO download of 0x1800 sub 5 unanswered";
      break;
    case State::kStarting:
      p = "NMT start sent, not operational yet";
      break;
    case State::kOperational:
      if (!has_position_) p = "operational, no position yet";
      break;
    case State::kStale:
    case State::kFault:
      p = stale_reason_;
      break;
  }
  if (!reboot_.empty() && !p.empty()) p = reboot_ + "; " + p;
  return p;
}

std::vector<CanMessage> CanopenEncoder::process(std::uint32_t elapsed_us) {
  std::vector<CanMessage> out;
  since_heartbeat_us_ += elapsed_us;
  since_position_us_ += elapsed_us;
  since_request_us_ += elapsed_us;
  const std::uint8_t n = config_.node_id;
  if (state_ != State::kWaitingForBoot && state_ != State::kStale && state_ != State::kFault &&
      since_heartbeat_us_ > config_.heartbeat_timeout_us) {
    go_stale("heartbeat", since_heartbeat_us_, config_.heartbeat_timeout_us);
  }
  if (state_ == State::kOperational && since_position_us_ > config_.position_timeout_us) {
    go_stale("position", since_position_us_, config_.position_timeout_us);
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
