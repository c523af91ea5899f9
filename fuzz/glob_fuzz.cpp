/// @file
/// The '*' pattern matcher of connections and records: the input is
/// "pattern\nname"; the one-pass matcher must agree with a dynamic-programming
/// matcher written here, and give the capture of the first '*' (a
/// substring of the name at the position the pattern's prefix allows).

#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "telecosim/master/names.hpp"

namespace {

/// Whether name matches pattern ('*' = any run), by the textbook table.
bool reference_match(std::string_view p, std::string_view s) {
  std::vector<std::vector<bool>> m(p.size() + 1, std::vector<bool>(s.size() + 1, false));
  m[0][0] = true;
  for (std::size_t i = 1; i <= p.size(); ++i) {
    for (std::size_t j = 0; j <= s.size(); ++j) {
      if (p[i - 1] == '*') {
        m[i][j] = m[i - 1][j] || (j > 0 && m[i][j - 1]);
      } else {
        m[i][j] = j > 0 && m[i - 1][j - 1] && p[i - 1] == s[j - 1];
      }
    }
  }
  return m[p.size()][s.size()];
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  const std::size_t newline = input.find('\n');
  if (newline == std::string_view::npos || size > 512) return 0;
  const std::string_view pattern = input.substr(0, newline);
  const std::string_view name = input.substr(newline + 1);
  std::string captured;
  const bool matched = telecosim::master::glob_match(pattern, name, &captured);
  if (matched != reference_match(pattern, name)) std::abort();
  if (matched && pattern.find('*') != std::string_view::npos) {
    const std::size_t star = pattern.find('*');
    if (name.substr(star, captured.size()) != captured) std::abort();
  }
  return 0;
}
