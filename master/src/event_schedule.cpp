#include "telecosim/master/event_schedule.hpp"

#include <algorithm>

namespace telecosim::master {

InputSignal::InputSignal(double base_value, const std::vector<EventConfig>& events,
                         SimDuration start, SimDuration step)
    : base_(base_value) {
  std::vector<const EventConfig*> sorted;
  for (const EventConfig& e : events) sorted.push_back(&e);
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const EventConfig* a, const EventConfig* b) { return a->time < b->time; });
  double level = base_value;
  for (const EventConfig* e : sorted) {
    switch (e->kind) {
      case EventConfig::Kind::kSet: {
        // Snap to the first communication point at or after the event.
        const auto offset = (e->time - start).count();
        const auto n = offset <= 0 ? 0 : (offset + step.count() - 1) / step.count();
        const double t = to_seconds(start + step * n);
        level_.push_back({t, level});
        level_.push_back({t, e->value});
        level = e->value;
        break;
      }
      case EventConfig::Kind::kRamp:
        level_.push_back({to_seconds(e->time), level});
        level_.push_back({to_seconds(e->time + e->duration), e->value});
        level = e->value;
        break;
      case EventConfig::Kind::kImpulse:
        pulses_.push_back({to_seconds(e->time), to_seconds(e->time + e->duration), e->value});
        break;
    }
  }
}

double InputSignal::level_integral(double a, double b) const {
  // The level is base_ before the first breakpoint, linear between
  // consecutive ones (equal times are jumps of zero width), and the last
  // value after the last one.
  double total = 0;
  const double first = level_.front().time_s;
  const double last = level_.back().time_s;
  if (a < first) total += base_ * (std::min(b, first) - a);
  for (std::size_t i = 1; i < level_.size(); ++i) {
    const Breakpoint& p = level_[i - 1];
    const Breakpoint& q = level_[i];
    const double lo = std::max(a, p.time_s);
    const double hi = std::min(b, q.time_s);
    if (hi <= lo || q.time_s <= p.time_s) continue;
    auto at = [&](double x) {
      return p.value + (q.value - p.value) * (x - p.time_s) / (q.time_s - p.time_s);
    };
    total += 0.5 * (at(lo) + at(hi)) * (hi - lo);
  }
  if (b > last) total += level_.back().value * (b - std::max(a, last));
  return total;
}

double InputSignal::step_value(double t, double h) const {
  double value = base_;
  if (!level_.empty()) {
    // Inside one linear piece the average is the midpoint value, exactly (and
    // a constant is returned as is); only a cell containing a breakpoint is
    // integrated.
    bool breakpoint_inside = false;
    for (const Breakpoint& p : level_) {
      if (p.time_s > t && p.time_s < t + h) breakpoint_inside = true;
    }
    value = breakpoint_inside ? level_integral(t, t + h) / h : level_at(t + 0.5 * h);
  }
  for (const Pulse& p : pulses_) {
    if (p.begin_s <= t && p.end_s >= t + h) {
      value += p.amplitude;  // the whole step is inside the pulse
      continue;
    }
    const double overlap = std::min(t + h, p.end_s) - std::max(t, p.begin_s);
    if (overlap > 0) value += p.amplitude * overlap / h;
  }
  return value;
}

double InputSignal::level_at(double x) const {
  if (x < level_.front().time_s) return base_;
  for (std::size_t i = 1; i < level_.size(); ++i) {
    const Breakpoint& p = level_[i - 1];
    const Breakpoint& q = level_[i];
    if (x >= p.time_s && x < q.time_s) {
      return p.value + (q.value - p.value) * (x - p.time_s) / (q.time_s - p.time_s);
    }
  }
  return level_.back().value;
}

}  // namespace telecosim::master
