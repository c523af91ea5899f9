#include "telecosim/hardware/j1939_id.hpp"

#include <stdexcept>

namespace telecosim::hardware {

std::uint32_t J1939Id::pack() const {
  std::uint32_t pgn_bits = pgn & 0x3FFFF;
  if (pdu1()) pgn_bits = (pgn_bits & 0x3FF00) | destination;
  return (static_cast<std::uint32_t>(priority & 0x7) << 26) | (pgn_bits << 8) | source;
}

std::optional<J1939Id> J1939Id::unpack(std::uint32_t id) {
  if (id > 0x1FFFFFFF) return std::nullopt;
  J1939Id j;
  j.priority = static_cast<std::uint8_t>((id >> 26) & 0x7);
  j.source = static_cast<std::uint8_t>(id & 0xFF);
  const std::uint32_t pgn_bits = (id >> 8) & 0x3FFFF;
  const std::uint32_t pf = (pgn_bits >> 8) & 0xFF;
  if (pf < 240) {
    j.destination = static_cast<std::uint8_t>(pgn_bits & 0xFF);
    j.pgn = pgn_bits & 0x3FF00;
  } else {
    j.destination = 0xFF;
    j.pgn = pgn_bits;
  }
  return j;
}

std::uint8_t j1939_address(int value, const std::string& what) {
  if (value < 0 || value > 253) {
    throw std::invalid_argument(what + " = " + std::to_string(value) +
                                " is not a J1939 address (0..253)");
  }
  return static_cast<std::uint8_t>(value);
}

}  // namespace telecosim::hardware
