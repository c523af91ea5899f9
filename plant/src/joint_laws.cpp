#include "telecosim/plant/joint_laws.hpp"

#include <algorithm>
#include <cmath>

namespace telecosim::plant {

double sliding_friction(const FrictionParameters& p, double v) {
  if (v == 0) return 0;
  const double sign = v > 0 ? 1.0 : -1.0;
  const double x = std::abs(v) / p.stribeck_speed;
  // exp(-x^delta); delta = 2 (Gaussian, the default) without pow. Beyond
  // x^delta = 50 the term is below half an ulp of the Coulomb effort (for
  // tau_s < 1e5 tau_c) and adding it changes nothing: skip the exp.
  const double power = p.stribeck_exponent == 2 ? x * x : std::pow(x, p.stribeck_exponent);
  const double stribeck = power > 50 ? 0.0 : std::exp(-power);
  return -(p.coulomb_effort + (p.static_effort - p.coulomb_effort) * stribeck) * sign -
         p.viscous * v;
}

ImpactVelocities restitution_impact(double v, double vm, double jl, double jm, double eps) {
  const double total = jl + jm;
  return {(v * (jl - eps * jm) + vm * jm * (1 + eps)) / total,
          (v * jl * (1 + eps) + vm * (jm - eps * jl)) / total};
}

double transmission_effort(double stiffness, double gap, double qm, double q) {
  const double twist = qm - q;
  if (std::abs(twist) <= gap) return 0;
  return stiffness * (twist - std::copysign(gap, twist));
}

double EncoderModel::read(double position) const {
  constexpr double kPi = 3.14159265358979323846;
  double q = position;
  if (single_turn) q = q - 2 * kPi * std::floor((q + kPi) / (2 * kPi));
  if (multi_turn_range > 0) q = std::clamp(q, 0.0, multi_turn_range);
  if (resolution > 0) q = resolution * std::round(q / resolution);
  return q;
}

}  // namespace telecosim::plant
