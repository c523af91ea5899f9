#pragma once
/// @file
/// Numbers written to files that are read back (gains, twin parameters).

#include <charconv>
#include <string>

namespace telecosim::commissioning {

/// Shortest text that reads back as exactly `value` (a file holds exactly
/// the numbers that were evaluated).
[[nodiscard]] inline std::string exact_number(double value) {
  char buffer[40];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, value).ptr;
  return std::string(buffer, end);
}

}  // namespace telecosim::commissioning
