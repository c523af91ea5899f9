#pragma once
/// @file
/// Electronic flow sharing with priorities: the controller's share-out of
/// one pump's flow among the valves it commands.
///
/// Every hydraulic function of the machine draws on one load-sensing pump
/// (docs/twin.md, "Hydraulic circuit"). When the valves together ask for more
/// than the pump gives, the post-compensated valves slow every function in
/// proportion to its demand, whatever each one's error. A mobile-machine ECU
/// can instead decide who gets the flow: it scales the commands before the
/// valves see them, so that the demand Σ|u_i|·Q_i (Q_i: the valve's flow at
/// full opening) stays within the budget B, serving the axes in priority
/// order (rank 1 first). Axes of equal rank share what is left in proportion
/// to their demand, as the valves would; those of a lower rank get what the
/// higher ranks leave. A budget of 0 turns sharing off.

#include <span>
#include <vector>

namespace telecosim::controller {

/// The follower's flow sharing: one rated flow and one priority per axis.
struct FlowSharing {
  double budget_m3_s = 0;  ///< 0 = off
  std::vector<double> rated_flow_m3_s;
  std::vector<int> priority;

  bool operator==(const FlowSharing&) const = default;
};

/// Scales `commands` in place so that Σ|u_i|·rated_flow_i <= budget, rank by
/// rank (priority 1 first). Does not allocate. A budget of 0 leaves the
/// commands as they are.
/// @pre the three spans have the same size; rated flows >= 0; priorities >= 1.
void share_flow(std::span<double> commands, std::span<const double> rated_flow_m3_s,
                std::span<const int> priority, double budget_m3_s);

/// @throws std::invalid_argument naming the first bad value: a negative or
///         non-finite budget or rated flow, or a priority below 1.
void validate_flow_sharing(std::span<const double> rated_flow_m3_s, std::span<const int> priority,
                           double budget_m3_s);

}  // namespace telecosim::controller
