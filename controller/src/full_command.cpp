#include "telecosim/controller/full_command.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace telecosim::controller {

FullCommand::FullCommand(double band, double output_min, double output_max)
    : band_(band), output_min_(output_min), output_max_(output_max) {
  if (!(std::isfinite(band) && band > 0)) {
    throw std::invalid_argument("full-command band must be finite and > 0 (got " +
                                std::to_string(band) + ")");
  }
  if (!(output_min <= 0 && output_max >= 0)) {
    throw std::invalid_argument("full-command output limits must enclose 0");
  }
}

double FullCommand::update(double error, double) {
  if (direction_ != 0 && error * direction_ <= 0) direction_ = 0;  // reached: stop
  if (direction_ == 0 && std::abs(error) > band_) direction_ = error > 0 ? 1 : -1;
  const double u = direction_ > 0 ? output_max_ : direction_ < 0 ? output_min_ : 0.0;
  terms_ = {};
  terms_.proportional = u;
  terms_.unsaturated = u;
  terms_.output = u;
  terms_.saturated = direction_ != 0;
  return u;
}

void FullCommand::reset() {
  direction_ = 0;
  terms_ = {};
}

void FullCommand::save_state(std::vector<double>& out) const {
  out.push_back(static_cast<double>(direction_));
}

std::size_t FullCommand::load_state(std::span<const double> in) {
  if (in.empty()) throw std::invalid_argument("full-command state: no values");
  direction_ = static_cast<int>(in[0]);
  terms_ = {};
  return 1;
}

}  // namespace telecosim::controller
