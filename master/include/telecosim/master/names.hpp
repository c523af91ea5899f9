#pragma once
/// @file
/// Name matching for configs: '*' patterns and "did you mean" suggestions.

#include <string>
#include <string_view>
#include <vector>

namespace telecosim::master {

/// Whether `name` matches `pattern`, where '*' matches any run of characters
/// (including dots and nothing). If it matches, `captured` receives what the
/// first '*' matched.
[[nodiscard]] bool glob_match(std::string_view pattern, std::string_view name,
                              std::string* captured = nullptr);

/// The candidate closest to `name` by edit distance, if close enough to be a
/// plausible typo (distance <= max(2, |name| / 3)); "" otherwise.
[[nodiscard]] std::string closest(std::string_view name,
                                  const std::vector<std::string>& candidates);

/// " (did you mean 'x'?)" or "".
[[nodiscard]] std::string did_you_mean(std::string_view name,
                                       const std::vector<std::string>& candidates);

}  // namespace telecosim::master
