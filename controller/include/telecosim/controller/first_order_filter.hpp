#pragma once
/// @file
/// The discrete first-order low-pass of eq. 7.

namespace telecosim::controller {

/// y_n = alpha y_{n-1} + (1 - alpha) x_n, alpha = tau / (tau + h): the
/// backward-Euler discretisation of 1 / (tau s + 1). tau = 0 passes x through.
class FirstOrderFilter {
 public:
  FirstOrderFilter() = default;
  FirstOrderFilter(double time_constant_s, double sample_period_s)
      : alpha_(time_constant_s / (time_constant_s + sample_period_s)) {}

  [[nodiscard]] double update(double x) {
    output_ = alpha_ * output_ + (1.0 - alpha_) * x;
    return output_;
  }
  void reset(double y0) { output_ = y0; }
  [[nodiscard]] double output() const { return output_; }
  [[nodiscard]] double alpha() const { return alpha_; }

 private:
  double alpha_ = 0.0;
  double output_ = 0.0;
};

}  // namespace telecosim::controller
