#pragma once
/// @file
/// The joint-space follower of the paper's section 5.1 around the per-axis
/// control laws: errors per axis, waypoint following within a tolerance,
/// e-stop, pause/resume, cancel, output and slew limits.

#include <optional>
#include <span>
#include <variant>
#include <vector>

#include "telecosim/controller/axes.hpp"
#include "telecosim/controller/flow_sharing.hpp"
#include "telecosim/controller/fopid_p.hpp"
#include "telecosim/controller/full_command.hpp"
#include "telecosim/controller/pid.hpp"
#include "telecosim/controller/trajectory.hpp"

namespace telecosim::controller {

/// The control law of one axis; the follower is the same for both.
using AxisLaw = std::variant<Pid, FopidP, FullCommand>;

struct FollowerAxis {
  AxisKind kind = AxisKind::kRevolute;
  /// A disabled axis outputs exactly 0 and its law is kept reset.
  bool enabled = true;
  double output_min = -1;
  double output_max = 1;
  /// Largest |du/dt| [1/s] of the command; 0 = unlimited.
  double slew_rate_per_s = 0;
  /// |e| at or below which a waypoint counts as reached [rad or m].
  double tolerance = 0.01;
};

/// Inputs of one sample.
struct FollowerInput {
  std::span<const double> reference;  ///< used when no trajectory runs
  std::span<const double> measured;
  bool enable = true;
  bool estop = false;        ///< latches: zero command until reset
  bool estop_reset = false;  ///< rising edge clears the latch (if estop is off)
  bool pause = false;        ///< level: hold the position captured at the rising edge
  bool cancel = false;       ///< rising edge drops the trajectory; level: hold position
};

struct AxisOutput {
  double command = 0;
  double error = 0;
  ControllerTerms terms;
  bool saturated = false;  ///< by the law, the axis limits or the slew limit
};

enum class FollowerMode {
  kDisabled,
  kTracking,
  kFollowingTrajectory,
  kPaused,
  kHolding,
  kEstopped
};

/// Real-time safe after construction and start_trajectory(): update() does
/// not allocate.
class JointFollower {
 public:
  /// `flow`: the pump's share-out among the axes' commands, applied after
  /// the output limits and before the slew limits (off by default).
  /// @throws std::invalid_argument if the counts differ, h <= 0 or an axis's
  ///         limits, tolerance or flow sharing are invalid (naming the axis
  ///         index).
  JointFollower(std::vector<FollowerAxis> axes, std::vector<AxisLaw> laws, double sample_period_s,
                double point_timeout_s, FlowSharing flow = {});

  /// Follow `trajectory` point by point from the next update: the reference
  /// of each trajectory axis is the current waypoint's position; a waypoint
  /// is passed when every enabled trajectory axis is within its tolerance;
  /// axes not in the trajectory hold their position. A point not reached
  /// within point_timeout_s aborts the trajectory (point_timed_out()). After
  /// the last point, a timeout or a cancel, the follower holds position (the
  /// reference inputs are not used again).
  /// @throws std::invalid_argument for an invalid trajectory or unknown axis.
  void start_trajectory(const Trajectory& trajectory);

  /// One sample. @pre input spans and `out` have one entry per axis.
  void update(const FollowerInput& input, std::span<AxisOutput> out);

  [[nodiscard]] FollowerMode mode() const { return mode_; }
  [[nodiscard]] bool estop_latched() const { return latched_; }
  [[nodiscard]] bool trajectory_active() const { return source_ == Source::kTrajectory; }
  [[nodiscard]] std::size_t waypoint_index() const { return waypoint_; }
  [[nodiscard]] bool trajectory_done() const { return done_; }
  [[nodiscard]] bool point_timed_out() const { return timed_out_; }
  [[nodiscard]] std::size_t axis_count() const { return axes_.size(); }
  /// The laws, for changing gains between samples (not their structure).
  [[nodiscard]] std::span<AxisLaw> mutable_laws() { return laws_; }

  void save_state(std::vector<double>& out) const;
  std::size_t load_state(std::span<const double> in);

 private:
  void reset_laws();
  void hold_here();

  std::vector<FollowerAxis> axes_;
  std::vector<AxisLaw> laws_;
  double sample_period_s_;
  double point_timeout_s_;
  FlowSharing flow_;
  // Trajectory following.
  /// Where the reference comes from when neither paused nor cancelled: the
  /// inputs, the trajectory, or (after a trajectory ended, timed out or was
  /// cancelled) the held position.
  enum class Source { kInputs, kTrajectory, kHold };
  Source source_ = Source::kInputs;
  std::optional<Trajectory> trajectory_;  ///< kept after the end, for state restore
  std::vector<int> trajectory_column_;    ///< per axis: column in the trajectory or -1
  std::size_t waypoint_ = 0;
  double point_elapsed_s_ = 0;
  bool done_ = false;
  bool timed_out_ = false;
  // Per-axis memory.
  std::vector<double> hold_;
  std::vector<double> previous_command_;
  std::vector<double> law_output_;  ///< scratch of one update
  std::vector<double> command_;     ///< scratch: limited, then shared
  std::vector<double> unwrapped_;
  std::vector<double> previous_measured_;
  std::vector<double> reference_;
  bool started_ = false;
  // Discrete inputs.
  bool latched_ = false;
  bool previous_reset_ = false;
  bool previous_pause_ = false;
  bool previous_cancel_ = false;
  FollowerMode mode_ = FollowerMode::kTracking;
};

}  // namespace telecosim::controller
