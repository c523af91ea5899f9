#pragma once
/// @file
/// The timed changes of inputs (config `events`), as the value each input
/// holds over each communication step.

#include <vector>

#include "telecosim/master/config.hpp"

namespace telecosim::master {

/// The signal of one input: a piecewise-linear level (set, ramp) plus
/// rectangular pulses (impulse).
///
/// Semantics, per communication step [t, t + h):
/// - set: a step to `value` at the first communication point at or after
///   its time (so a set at t = 1.0 applies from the step that starts at 1.0);
/// - ramp: linear from the level at its start to `to` over `duration_s`;
/// - impulse: adds `amplitude` over [time_s, time_s + width_s).
/// The input holds the exact average of that signal over the step, so the
/// area under ramps and impulses is exact whatever the step size.
class InputSignal {
 public:
  InputSignal(double base_value, const std::vector<EventConfig>& events, SimDuration start,
              SimDuration step);
  /// The value to hold over [t, t + h). Times in seconds.
  [[nodiscard]] double step_value(double t, double h) const;

 private:
  struct Breakpoint {
    double time_s;
    double value;
  };
  struct Pulse {
    double begin_s;
    double end_s;
    double amplitude;
  };
  [[nodiscard]] double level_integral(double a, double b) const;
  [[nodiscard]] double level_at(double t) const;

  double base_;
  std::vector<Breakpoint> level_;  ///< sorted by time; equal times are jumps
  std::vector<Pulse> pulses_;
};

}  // namespace telecosim::master
