#include "telecosim/plant/hydraulics.hpp"

#include <algorithm>
#include <cmath>

namespace telecosim::plant {

SupplyState share_flow(const PumpParameters& pump, const FlowDemand* demands, std::size_t count) {
  double highest = 0;
  double total = 0;
  bool open = false;
  for (std::size_t i = 0; i < count; ++i) {
    const FlowDemand& d = demands[i];
    if (d.flow_m3_s <= 0) continue;
    open = true;
    highest = std::max(highest, d.load_pressure_Pa);
    total += d.flow_m3_s;
  }
  SupplyState s;
  if (!open) {
    s.pump_pressure_Pa = pump.margin_pressure_Pa;  // stand-by
    return s;
  }
  s.pump_pressure_Pa = std::min(highest + pump.margin_pressure_Pa, pump.relief_pressure_Pa);
  const double available = std::min(pump.max_flow_m3_s, pump.power_limit_W / s.pump_pressure_Pa);
  s.sharing = total > available ? available / total : 1.0;
  s.pump_flow_m3_s = s.sharing * total;
  return s;
}

double ActuatorParameters::cylinder_length(double q) const {
  const double a = base_pin_distance_m, b = rod_pin_distance_m;
  return std::sqrt(a * a + b * b - 2 * a * b * std::cos(angle_at_zero_rad + q));
}

double ActuatorParameters::lever_arm(double q) const {
  if (!pin_triangle) return 1.0 / motion_ratio;
  const double a = base_pin_distance_m, b = rod_pin_distance_m;
  return a * b * std::sin(angle_at_zero_rad + q) / cylinder_length(q);
}

double ActuatorParameters::displacement(double q, int dir) const {
  if (kind == Kind::kMotor) return motor_displacement;
  return (dir >= 0 ? bore_area_m2 : annulus_area_m2) * lever_arm(q);
}

ActuatorParameters::Displacements ActuatorParameters::displacements(double q) const {
  if (kind == Kind::kMotor) return {motor_displacement, motor_displacement};
  const double arm = lever_arm(q);
  return {bore_area_m2 * arm, annulus_area_m2 * arm};
}

EffortStep step_effort(double effort, int dir, double flow_speed, double actuator_speed,
                       double stiffness, double h, double relief_effort, double rate_limit,
                       double port_positive, double port_negative) {
  double next = 0;
  bool at_relief = false;
  if (dir == 0) {
    next = effort - h * stiffness * actuator_speed;
  } else {
    // Along the direction of motion: sigma = dir tau.
    const double d = dir > 0 ? 1.0 : -1.0;
    const double sigma = d * effort;
    const double with_flow = sigma + h * stiffness * (flow_speed - d * actuator_speed);
    const double without_flow = sigma - h * stiffness * d * actuator_speed;
    double s = with_flow;
    if (with_flow > relief_effort) {
      s = std::max(relief_effort, without_flow);
      at_relief = true;
    }
    next = d * s;
  }
  if (rate_limit > 0) next = effort + std::clamp(next - effort, -h * rate_limit, h * rate_limit);
  const bool at_port = next >= port_positive || next <= -port_negative;
  next = std::clamp(next, -port_negative, port_positive);
  return {next, at_relief || at_port};
}

double load_pressure(const PumpParameters& pump, double effort, int dir, double displacement) {
  const double pushing = (dir > 0 ? effort : -effort) / displacement;
  return pushing > pump.overrunning_pressure_Pa ? pushing : pump.overrunning_pressure_Pa;
}

}  // namespace telecosim::plant
