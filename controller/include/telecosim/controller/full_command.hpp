#pragma once
/// @file
/// The full-command follower: the valve fully open toward the set point
/// until the axis reaches it, then closed ("driven at full command toward the
/// set point and stopped there"). Not a controller to commission with: it is
/// the reference for how fast the machine can follow a scenario, the bound
/// `telecosim tune` reports tuned controllers against (docs/tuning.md).

#include <cstddef>
#include <span>
#include <vector>

#include "telecosim/controller/pid.hpp"

namespace telecosim::controller {

class FullCommand {
 public:
  /// `band` > 0: a stopped axis drives again only once |e| exceeds it
  /// (without it, the overshoot of every stop would start the next drive).
  /// @throws std::invalid_argument for band <= 0 or output limits not
  ///         enclosing 0.
  FullCommand(double band, double output_min, double output_max);

  /// One sample: output_max (e > 0) or output_min (e < 0) from when |e|
  /// exceeds the band until e changes sign (the set point is reached), else 0.
  double update(double error, double measurement);
  /// No integral to protect: the command does not depend on what was applied.
  void track(double /*applied*/) {}
  [[nodiscard]] const ControllerTerms& terms() const { return terms_; }
  void reset();
  void save_state(std::vector<double>& out) const;
  std::size_t load_state(std::span<const double> in);

 private:
  double band_;
  double output_min_;
  double output_max_;
  int direction_ = 0;  ///< +1 / -1 while driving, 0 when stopped
  ControllerTerms terms_;
};

}  // namespace telecosim::controller
