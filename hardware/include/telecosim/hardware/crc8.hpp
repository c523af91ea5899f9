#pragma once
/// @file
/// CRC-8/SAE-J1850 (poly 0x1D, init 0xFF, no reflection, xorout 0xFF;
/// check value 0x4B over "123456789"), the automotive CRC of the command
/// frames (docs/can-protocol.md).

#include <cstdint>
#include <span>

namespace telecosim::hardware {

[[nodiscard]] std::uint8_t crc8_sae_j1850(std::span<const std::uint8_t> data);

}  // namespace telecosim::hardware
