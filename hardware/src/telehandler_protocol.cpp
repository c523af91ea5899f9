#include "telecosim/hardware/telehandler_protocol.hpp"

#include <cmath>

#include "telecosim/hardware/crc8.hpp"

namespace telecosim::hardware {
namespace {

constexpr std::uint8_t kPriority = 3;

void seal(CanMessage& m) { m.data[7] = frame_crc(m.id, std::span(m.data).first(7)); }

bool check(const CanMessage& m, FrameError* error) {
  if (m.length != 8) {
    if (error) *error = FrameError::kWrongLength;
    return false;
  }
  if (m.data[7] != frame_crc(m.id, std::span(m.data).first(7))) {
    if (error) *error = FrameError::kBadCrc;
    return false;
  }
  return true;
}

void put_int24(std::uint8_t* p, std::int32_t v) {
  const auto u = static_cast<std::uint32_t>(v);
  p[0] = static_cast<std::uint8_t>(u & 0xFF);
  p[1] = static_cast<std::uint8_t>((u >> 8) & 0xFF);
  p[2] = static_cast<std::uint8_t>((u >> 16) & 0xFF);
}

std::int32_t get_int24(const std::uint8_t* p) {
  std::uint32_t u =
      p[0] | (static_cast<std::uint32_t>(p[1]) << 8) | (static_cast<std::uint32_t>(p[2]) << 16);
  if ((u & 0x800000) != 0) u |= 0xFF000000u;  // sign-extend
  return static_cast<std::int32_t>(u);
}

std::int32_t to_counts(std::optional<double> position) {
  if (!position || !std::isfinite(*position)) return kPositionNotAvailable;
  const double counts = std::round(*position / kPositionUnit);
  if (counts <= kPositionNotAvailable || counts > 0x7FFFFF) return kPositionNotAvailable;
  return static_cast<std::int32_t>(counts);
}

}  // namespace

const char* frame_error_name(FrameError error) {
  switch (error) {
    case FrameError::kWrongLength:
      return "wrong length";
    case FrameError::kBadCrc:
      return "bad CRC";
    case FrameError::kWrongFrameIndex:
      return "wrong frame index";
    case FrameError::kInvalidValue:
      return "invalid value";
    case FrameError::kUnknownMessage:
      return "unknown message";
    case FrameError::kWrongAddress:
      return "wrong address";
    case FrameError::kRepeatedCounter:
      return "repeated sequence counter";
    case FrameError::kStaleEcho:
      return "stale command echo";
  }
  return "unknown error";
}

std::uint8_t frame_crc(std::uint32_t id, std::span<const std::uint8_t> first_seven) {
  std::array<std::uint8_t, 11> bytes{
      static_cast<std::uint8_t>(id & 0xFF), static_cast<std::uint8_t>((id >> 8) & 0xFF),
      static_cast<std::uint8_t>((id >> 16) & 0xFF), static_cast<std::uint8_t>((id >> 24) & 0xFF)};
  for (std::size_t i = 0; i < 7 && i < first_seven.size(); ++i) bytes[4 + i] = first_seven[i];
  return crc8_sae_j1850(bytes);
}

std::array<CanMessage, 2> encode_command(const Command& c, const Addresses& a) {
  std::array<CanMessage, 2> frames{};
  const std::uint32_t id = J1939Id{kPriority, kPgnCommand, a.host, a.gateway}.pack();
  for (int f = 0; f < 2; ++f) {
    CanMessage& m = frames[static_cast<std::size_t>(f)];
    m.id = id;
    m.data[0] = static_cast<std::uint8_t>((c.counter & 0x0F) | (c.enable ? 0x10 : 0) |
                                          (c.stop ? 0x20 : 0) | (f << 6));
    for (int k = 0; k < 6; ++k) {
      const std::size_t axis = static_cast<std::size_t>(6 * f + k);
      m.data[static_cast<std::size_t>(1 + k)] =
          static_cast<std::uint8_t>(axis < kAxisCount ? c.drive[axis] : kDriveNotSent);
    }
    seal(m);
  }
  return frames;
}

std::optional<int> decode_command_frame(const CanMessage& m, const Addresses& a, Command& c,
                                        FrameError* error) {
  const auto id = J1939Id::unpack(m.id);
  if (!id || id->pgn != kPgnCommand) {
    if (error) *error = FrameError::kUnknownMessage;
    return std::nullopt;
  }
  if (id->destination != a.gateway || id->source != a.host) {
    if (error) *error = FrameError::kWrongAddress;
    return std::nullopt;
  }
  if (!check(m, error)) return std::nullopt;
  const int index = m.data[0] >> 6;
  if (index > 1) {
    if (error) *error = FrameError::kWrongFrameIndex;
    return std::nullopt;
  }
  for (int k = 0; k < 6; ++k) {
    const std::size_t axis = static_cast<std::size_t>(6 * index + k);
    const auto value = static_cast<std::int8_t>(m.data[static_cast<std::size_t>(1 + k)]);
    if (axis < kAxisCount) {
      if (value == kDriveNotSent) {
        if (error) *error = FrameError::kInvalidValue;
        return std::nullopt;
      }
      c.drive[axis] = value;
    } else if (value != kDriveNotSent) {
      if (error) *error = FrameError::kInvalidValue;
      return std::nullopt;
    }
  }
  c.counter = m.data[0] & 0x0F;
  c.enable = (m.data[0] & 0x10) != 0;
  c.stop = (m.data[0] & 0x20) != 0;
  return index;
}

CanMessage encode_status(const Status& s, const Addresses& a) {
  CanMessage m;
  m.id = J1939Id{kPriority, kPgnStatus, a.gateway, 0xFF}.pack();
  m.data = {static_cast<std::uint8_t>(s.state),
            s.fault_code,
            static_cast<std::uint8_t>(s.echoed_counter & 0x0F),
            s.saturated_mask,
            s.stalled_mask,
            0xFF,
            0xFF,
            0};
  seal(m);
  return m;
}

namespace {

/// The identifier of a valid gateway broadcast whose PGN passes `is_expected`,
/// or nullopt with the reason.
template <typename Predicate>
std::optional<J1939Id> gateway_frame(const CanMessage& m, const Addresses& a, Predicate is_expected,
                                     FrameError* error) {
  const auto id = J1939Id::unpack(m.id);
  if (!id || !is_expected(id->pgn)) {
    if (error) *error = FrameError::kUnknownMessage;
    return std::nullopt;
  }
  if (id->source != a.gateway) {
    if (error) *error = FrameError::kWrongAddress;
    return std::nullopt;
  }
  if (!check(m, error)) return std::nullopt;
  return id;
}

}  // namespace

std::optional<Status> decode_status(const CanMessage& m, const Addresses& a, FrameError* error) {
  if (!gateway_frame(
          m, a, [](std::uint32_t pgn) { return pgn == kPgnStatus; }, error)) {
    return std::nullopt;
  }
  if (m.data[0] > static_cast<std::uint8_t>(MachineState::kFault) || m.data[2] > 0x0F) {
    if (error) *error = FrameError::kInvalidValue;
    return std::nullopt;
  }
  return Status{static_cast<MachineState>(m.data[0]), m.data[1], m.data[2], m.data[3], m.data[4]};
}

CanMessage encode_positions(std::uint32_t pgn, std::optional<double> first,
                            std::optional<double> second, std::uint8_t sequence,
                            const Addresses& a) {
  CanMessage m;
  m.id = J1939Id{kPriority, pgn, a.gateway, 0xFF}.pack();
  put_int24(&m.data[0], to_counts(first));
  put_int24(&m.data[3], to_counts(second));
  m.data[6] = sequence;
  seal(m);
  return m;
}

std::optional<PositionPair> decode_positions(const CanMessage& m, const Addresses& a,
                                             FrameError* error) {
  const auto id = gateway_frame(
      m, a,
      [](std::uint32_t pgn) {
        return pgn == kPgnPositionsSlewLuff || pgn == kPgnPositionsExtensionFork ||
               pgn == kPgnPositionsCrane;
      },
      error);
  if (!id) return std::nullopt;
  PositionPair p;
  p.pgn = id->pgn;
  const std::int32_t first = get_int24(&m.data[0]);
  const std::int32_t second = get_int24(&m.data[3]);
  if (first != kPositionNotAvailable) p.first = first * kPositionUnit;
  if (second != kPositionNotAvailable) p.second = second * kPositionUnit;
  p.sequence = m.data[6];
  return p;
}

}  // namespace telecosim::hardware
