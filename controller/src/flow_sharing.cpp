#include "telecosim/controller/flow_sharing.hpp"

#include <climits>
#include <cmath>
#include <stdexcept>
#include <string>

namespace telecosim::controller {

void share_flow(std::span<double> commands, std::span<const double> rated_flow_m3_s,
                std::span<const int> priority, double budget_m3_s) {
  if (budget_m3_s <= 0) return;
  const std::size_t n = commands.size();
  double left = budget_m3_s;
  // Ranks in increasing order, without sorting (a handful of axes).
  for (int rank = 0;;) {
    int next = INT_MAX;
    for (std::size_t i = 0; i < n; ++i) {
      if (priority[i] > rank && priority[i] < next) next = priority[i];
    }
    if (next == INT_MAX) return;
    rank = next;
    double demand = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (priority[i] == rank) demand += std::abs(commands[i]) * rated_flow_m3_s[i];
    }
    if (demand <= left) {
      left -= demand;
      continue;
    }
    const double scale = left / demand;
    for (std::size_t i = 0; i < n; ++i) {
      if (priority[i] == rank) commands[i] *= scale;
    }
    left = 0;
  }
}

void validate_flow_sharing(std::span<const double> rated_flow_m3_s, std::span<const int> priority,
                           double budget_m3_s) {
  if (!(budget_m3_s >= 0) || !std::isfinite(budget_m3_s)) {
    throw std::invalid_argument("flow budget must be >= 0 m3/s (0 = no sharing), got " +
                                std::to_string(budget_m3_s));
  }
  if (rated_flow_m3_s.size() != priority.size()) {
    throw std::invalid_argument("flow sharing: " + std::to_string(rated_flow_m3_s.size()) +
                                " rated flows but " + std::to_string(priority.size()) +
                                " priorities");
  }
  for (std::size_t i = 0; i < priority.size(); ++i) {
    if (!(rated_flow_m3_s[i] >= 0) || !std::isfinite(rated_flow_m3_s[i])) {
      throw std::invalid_argument("axis " + std::to_string(i) +
                                  ": rated flow must be >= 0 m3/s, got " +
                                  std::to_string(rated_flow_m3_s[i]));
    }
    if (priority[i] < 1) {
      throw std::invalid_argument("axis " + std::to_string(i) +
                                  ": flow priority must be >= 1 (1 = served first), got " +
                                  std::to_string(priority[i]));
    }
  }
}

}  // namespace telecosim::controller
