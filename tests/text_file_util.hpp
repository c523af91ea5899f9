#pragma once
// Variants of a shipped file for tests: its text with one line replaced.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace telecosim::test {

/// The text of `file` with the first occurrence of `from` replaced by `to`;
/// the calling test fails if `from` is not there.
inline std::string with_line_replaced(const std::filesystem::path& file, const std::string& from,
                                      const std::string& to) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << file << " has no '" << from << "'";
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

}  // namespace telecosim::test
