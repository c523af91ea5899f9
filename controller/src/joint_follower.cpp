#include "telecosim/controller/joint_follower.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace telecosim::controller {
namespace {

double update_law(AxisLaw& law, double error, double measurement) {
  return std::visit([&](auto& l) { return l.update(error, measurement); }, law);
}

const ControllerTerms& terms_of(const AxisLaw& law) {
  return std::visit([](const auto& l) -> const ControllerTerms& { return l.terms(); }, law);
}

}  // namespace

JointFollower::JointFollower(std::vector<FollowerAxis> axes, std::vector<AxisLaw> laws,
                             double sample_period_s, double point_timeout_s, FlowSharing flow)
    : axes_(std::move(axes)),
      laws_(std::move(laws)),
      sample_period_s_(sample_period_s),
      point_timeout_s_(point_timeout_s),
      flow_(std::move(flow)) {
  if (axes_.size() != laws_.size()) {
    throw std::invalid_argument("follower: " + std::to_string(axes_.size()) + " axes but " +
                                std::to_string(laws_.size()) + " control laws");
  }
  if (!(sample_period_s > 0)) throw std::invalid_argument("follower: sample period must be > 0");
  if (!(point_timeout_s > 0)) throw std::invalid_argument("follower: point timeout must be > 0");
  for (std::size_t i = 0; i < axes_.size(); ++i) {
    const FollowerAxis& a = axes_[i];
    if (!(a.output_min < a.output_max) || !(a.slew_rate_per_s >= 0) || !(a.tolerance > 0)) {
      throw std::invalid_argument("follower axis " + std::to_string(i) +
                                  ": need output_min < output_max, slew_rate_per_s >= 0 and "
                                  "tolerance > 0");
    }
  }
  const std::size_t n = axes_.size();
  if (flow_.budget_m3_s != 0 || !flow_.priority.empty()) {
    validate_flow_sharing(flow_.rated_flow_m3_s, flow_.priority, flow_.budget_m3_s);
    if (flow_.priority.size() != n) {
      throw std::invalid_argument("follower: flow sharing for " +
                                  std::to_string(flow_.priority.size()) + " axes, but " +
                                  std::to_string(n) + " axes");
    }
  }
  hold_.assign(n, 0.0);
  previous_command_.assign(n, 0.0);
  law_output_.assign(n, 0.0);
  command_.assign(n, 0.0);
  unwrapped_.assign(n, 0.0);
  previous_measured_.assign(n, 0.0);
  reference_.assign(n, 0.0);
  trajectory_column_.assign(n, -1);
}

void JointFollower::start_trajectory(const Trajectory& trajectory) {
  validate(trajectory);
  std::vector<int> columns(axes_.size(), -1);
  for (std::size_t c = 0; c < trajectory.axes.size(); ++c) {
    const auto index = axis_index(trajectory.axes[c]);
    if (!index || *index >= axes_.size()) {
      throw std::invalid_argument("trajectory axis '" + trajectory.axes[c] + "' is not controlled");
    }
    columns[*index] = static_cast<int>(c);
  }
  trajectory_ = trajectory;
  source_ = Source::kTrajectory;
  trajectory_column_ = std::move(columns);
  waypoint_ = 0;
  point_elapsed_s_ = 0;
  done_ = false;
  timed_out_ = false;
  hold_here();
}

void JointFollower::reset_laws() {
  for (AxisLaw& law : laws_) std::visit([](auto& l) { l.reset(); }, law);
  std::fill(previous_command_.begin(), previous_command_.end(), 0.0);
}

void JointFollower::hold_here() { hold_ = previous_measured_; }

void JointFollower::update(const FollowerInput& in, std::span<AxisOutput> out) {
  const std::size_t n = axes_.size();
  // Continuous measurement for derivative-on-measurement across +-pi.
  for (std::size_t i = 0; i < n; ++i) {
    const double q = in.measured[i];
    if (!started_) {
      unwrapped_[i] = q;
    } else {
      unwrapped_[i] += axes_[i].kind == AxisKind::kRevolute
                           ? shortest_angle(q - previous_measured_[i])
                           : q - previous_measured_[i];
    }
    previous_measured_[i] = q;
  }
  if (!started_) {
    started_ = true;
    hold_here();
  }

  if (in.estop) latched_ = true;
  if (latched_ && !in.estop && in.estop_reset && !previous_reset_) {
    latched_ = false;
    hold_here();
  }
  previous_reset_ = in.estop_reset;
  if (latched_ || !in.enable) {
    mode_ = latched_ ? FollowerMode::kEstopped : FollowerMode::kDisabled;
    reset_laws();
    for (std::size_t i = 0; i < n; ++i) out[i] = {};
    previous_pause_ = in.pause;
    previous_cancel_ = in.cancel;
    return;
  }

  if (in.cancel && !previous_cancel_) {
    if (source_ == Source::kTrajectory) source_ = Source::kHold;
    hold_here();
  }
  if (in.pause && !previous_pause_) hold_here();
  previous_pause_ = in.pause;
  previous_cancel_ = in.cancel;

  if (in.cancel) {
    mode_ = FollowerMode::kHolding;
    reference_ = hold_;
  } else if (in.pause) {
    mode_ = FollowerMode::kPaused;
    reference_ = hold_;
  } else if (source_ == Source::kHold) {
    mode_ = FollowerMode::kHolding;
    reference_ = hold_;
  } else if (source_ == Source::kTrajectory) {
    mode_ = FollowerMode::kFollowingTrajectory;
    const Waypoint& point = trajectory_->points[waypoint_];
    for (std::size_t i = 0; i < n; ++i) {
      const int column = trajectory_column_[i];
      reference_[i] = column >= 0 ? point.positions[static_cast<std::size_t>(column)] : hold_[i];
    }
  } else {
    mode_ = FollowerMode::kTracking;
    std::copy(in.reference.begin(), in.reference.begin() + static_cast<std::ptrdiff_t>(n),
              reference_.begin());
  }

  bool all_within = true;
  for (std::size_t i = 0; i < n; ++i) {
    const FollowerAxis& axis = axes_[i];
    if (!axis.enabled) {
      std::visit([](auto& l) { l.reset(); }, laws_[i]);
      previous_command_[i] = 0;
      command_[i] = 0;
      out[i] = {};
      continue;
    }
    const double error = axis_error(axis.kind, reference_[i], in.measured[i]);
    law_output_[i] = update_law(laws_[i], error, unwrapped_[i]);
    command_[i] = std::clamp(law_output_[i], axis.output_min, axis.output_max);
    out[i].error = error;
    if (trajectory_column_[i] >= 0 && std::abs(error) > axis.tolerance) all_within = false;
  }
  share_flow(command_, flow_.rated_flow_m3_s, flow_.priority, flow_.budget_m3_s);
  for (std::size_t i = 0; i < n; ++i) {
    const FollowerAxis& axis = axes_[i];
    if (!axis.enabled) continue;
    double u = command_[i];
    if (axis.slew_rate_per_s > 0) {
      const double step = axis.slew_rate_per_s * sample_period_s_;
      u = std::clamp(u, previous_command_[i] - step, previous_command_[i] + step);
    }
    previous_command_[i] = u;
    std::visit([u](auto& l) { l.track(u); }, laws_[i]);
    const ControllerTerms& terms = terms_of(laws_[i]);
    out[i] = {u, out[i].error, terms, terms.saturated || u != law_output_[i]};
  }

  if (mode_ == FollowerMode::kFollowingTrajectory) {
    point_elapsed_s_ += sample_period_s_;
    if (all_within) {
      point_elapsed_s_ = 0;
      if (++waypoint_ == trajectory_->points.size()) {
        // Done: keep regulating at the last point.
        hold_ = reference_;
        source_ = Source::kHold;
        done_ = true;
      }
    } else if (point_elapsed_s_ > point_timeout_s_) {
      timed_out_ = true;
      source_ = Source::kHold;
      hold_here();
    }
  }
}

void JointFollower::save_state(std::vector<double>& out) const {
  // The trajectory itself is configuration (reloaded from its file); only
  // the progress is state.
  out.insert(out.end(),
             {static_cast<double>(waypoint_), point_elapsed_s_, done_ ? 1.0 : 0.0,
              timed_out_ ? 1.0 : 0.0, static_cast<double>(source_), started_ ? 1.0 : 0.0,
              latched_ ? 1.0 : 0.0, previous_reset_ ? 1.0 : 0.0, previous_pause_ ? 1.0 : 0.0,
              previous_cancel_ ? 1.0 : 0.0, static_cast<double>(mode_)});
  for (const auto* v :
       {&hold_, &previous_command_, &unwrapped_, &previous_measured_, &reference_}) {
    out.insert(out.end(), v->begin(), v->end());
  }
  for (const AxisLaw& law : laws_) std::visit([&](const auto& l) { l.save_state(out); }, law);
}

std::size_t JointFollower::load_state(std::span<const double> in) {
  const std::size_t n = axes_.size();
  const std::size_t fixed = 11 + 5 * n;
  if (in.size() < fixed) throw std::invalid_argument("follower state is truncated");
  std::size_t k = 0;
  waypoint_ = static_cast<std::size_t>(in[k++]);
  point_elapsed_s_ = in[k++];
  done_ = in[k++] != 0;
  timed_out_ = in[k++] != 0;
  source_ = static_cast<Source>(static_cast<int>(in[k++]));
  started_ = in[k++] != 0;
  latched_ = in[k++] != 0;
  previous_reset_ = in[k++] != 0;
  previous_pause_ = in[k++] != 0;
  previous_cancel_ = in[k++] != 0;
  mode_ = static_cast<FollowerMode>(static_cast<int>(in[k++]));
  if (source_ == Source::kTrajectory && (!trajectory_ || waypoint_ >= trajectory_->points.size())) {
    throw std::invalid_argument(
        "follower state refers to a trajectory this instance does not have");
  }
  for (auto* v : {&hold_, &previous_command_, &unwrapped_, &previous_measured_, &reference_}) {
    for (double& x : *v) x = in[k++];
  }
  for (AxisLaw& law : laws_) {
    k += std::visit([&](auto& l) { return l.load_state(in.subspan(k)); }, law);
  }
  return k;
}

}  // namespace telecosim::controller
