#include "telecosim/master/names.hpp"

#include <algorithm>
#include <numeric>

namespace telecosim::master {
namespace {

bool match(std::string_view p, std::string_view s, std::string* captured, bool first_star) {
  if (p.empty()) return s.empty();
  if (p.front() == '*') {
    for (std::size_t k = 0; k <= s.size(); ++k) {
      if (match(p.substr(1), s.substr(k), nullptr, false)) {
        if (first_star && captured != nullptr) *captured = std::string(s.substr(0, k));
        return true;
      }
    }
    return false;
  }
  return !s.empty() && p.front() == s.front() &&
         match(p.substr(1), s.substr(1), captured, first_star);
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  std::iota(row.begin(), row.end(), 0);
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

}  // namespace

bool glob_match(std::string_view pattern, std::string_view name, std::string* captured) {
  return match(pattern, name, captured, true);
}

std::string closest(std::string_view name, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_distance = std::max<std::size_t>(2, name.size() / 3) + 1;
  for (const std::string& c : candidates) {
    const std::size_t d = edit_distance(name, c);
    if (d < best_distance) {
      best_distance = d;
      best = c;
    }
  }
  return best;
}

std::string did_you_mean(std::string_view name, const std::vector<std::string>& candidates) {
  const std::string best = closest(name, candidates);
  return best.empty() ? std::string() : " (did you mean '" + best + "'?)";
}

}  // namespace telecosim::master
