#include "telecosim/master/names.hpp"

#include <algorithm>
#include <numeric>

namespace telecosim::master {
namespace {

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
  // '*' only: the text between stars must appear in order. The first piece
  // is a prefix, the last a suffix, each middle piece is taken at its
  // leftmost place (if any placement matches, that one does): one pass
  // over the name, however many stars (backtracking was exponential).
  std::vector<std::string_view> pieces;
  for (std::size_t from = 0;;) {
    const std::size_t star = pattern.find('*', from);
    pieces.push_back(pattern.substr(from, star == std::string_view::npos ? star : star - from));
    if (star == std::string_view::npos) break;
    from = star + 1;
  }
  if (pieces.size() == 1) return pattern == name;
  const std::string_view first = pieces.front(), last = pieces.back();
  if (name.size() < first.size() + last.size() || !name.starts_with(first) || !name.ends_with(last))
    return false;
  const std::size_t end = name.size() - last.size();
  std::size_t at = first.size();
  std::size_t first_star_end =
      pieces.size() == 2 ? end : at;  // "a**b": the first '*' takes nothing
  for (std::size_t k = 1; k + 1 < pieces.size(); ++k) {
    if (pieces[k].empty()) continue;
    const std::size_t found = name.substr(0, end).find(pieces[k], at);
    if (found == std::string_view::npos) return false;
    if (k == 1) first_star_end = found;
    at = found + pieces[k].size();
  }
  if (captured != nullptr)
    *captured = std::string(name.substr(first.size(), first_star_end - first.size()));
  return true;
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
