#pragma once
/// @file
/// The 29-bit CAN identifier of SAE J1939: priority (3 bits), extended data
/// page (1), data page (1), PDU format PF (8), PDU specific PS (8), source
/// address SA (8). PF < 240 is PDU1: PS is the destination address and not
/// part of the PGN; PF >= 240 is PDU2 (broadcast): PS is the group extension.

#include <cstdint>
#include <optional>
#include <string>

namespace telecosim::hardware {

struct J1939Id {
  std::uint8_t priority = 6;  ///< 0 (highest) .. 7
  std::uint32_t pgn = 0;      ///< 18-bit parameter group number
  std::uint8_t source = 0;
  /// PDU1 only: destination address (0xFF = global).
  std::uint8_t destination = 0xFF;

  [[nodiscard]] bool pdu1() const { return ((pgn >> 8) & 0xFF) < 240; }
  /// The 29-bit identifier. @pre pgn < 2^18, priority < 8.
  [[nodiscard]] std::uint32_t pack() const;
  /// @return std::nullopt for identifiers above 29 bits.
  [[nodiscard]] static std::optional<J1939Id> unpack(std::uint32_t id);
  friend bool operator==(const J1939Id&, const J1939Id&) = default;
};

/// `value` as a J1939 node address (0..253: 254 is the null address, 255
/// global). @throws std::invalid_argument naming `what` otherwise.
[[nodiscard]] std::uint8_t j1939_address(int value, const std::string& what);

/// Proprietary A (PDU1, destination-specific) and the start of proprietary B
/// (PDU2, broadcast, 0xFF00 + group extension).
inline constexpr std::uint32_t kPgnProprietaryA = 0xEF00;
inline constexpr std::uint32_t kPgnProprietaryB = 0xFF00;

}  // namespace telecosim::hardware
