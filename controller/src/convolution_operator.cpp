#include "telecosim/controller/convolution_operator.hpp"

#include <Eigen/Core>
#include <cmath>
#include <stdexcept>
#include <string>

#include "telecosim/controller/fractional_weights.hpp"

namespace telecosim::controller {

ConvolutionOperator::ConvolutionOperator(double order, double sample_period_s,
                                         std::size_t memory_length, Weights weights)
    : sample_period_s_(sample_period_s) {
  if (!std::isfinite(order)) throw std::invalid_argument("fractional order must be finite");
  if (!(sample_period_s > 0) || !std::isfinite(sample_period_s)) {
    throw std::invalid_argument("sample period must be > 0, got " +
                                std::to_string(sample_period_s));
  }
  if (memory_length == 0) {
    throw std::invalid_argument("memory length N must be at least 1");
  }
  const std::size_t n = memory_length + 1;
  weights_ = weights == Weights::kGrunwaldLetnikov ? grunwald_letnikov_weights(order, n)
                                                   : lubich2_weights(order, n);
  const double scale = std::pow(sample_period_s, -order);
  for (double& w : weights_) w *= scale;
  buffer_.assign(2 * n, 0.0);
}

void ConvolutionOperator::reset(double x0) {
  std::fill(buffer_.begin(), buffer_.end(), x0);
  position_ = 0;
}

double ConvolutionOperator::update(double x) {
  const std::size_t n = weights_.size();
  // Newest first: move the window one slot back (wrapping) and write x twice.
  position_ = position_ == 0 ? n - 1 : position_ - 1;
  buffer_[position_] = x;
  buffer_[position_ + n] = x;
  const Eigen::Map<const Eigen::VectorXd> w(weights_.data(), static_cast<Eigen::Index>(n));
  const Eigen::Map<const Eigen::VectorXd> history(buffer_.data() + position_,
                                                  static_cast<Eigen::Index>(n));
  return w.dot(history);
}

std::complex<double> ConvolutionOperator::frequency_response(double omega_rad_s) const {
  std::complex<double> sum = 0;
  const std::complex<double> step = std::polar(1.0, -omega_rad_s * sample_period_s_);
  std::complex<double> z = 1;
  for (double w : weights_) {
    sum += w * z;
    z *= step;
  }
  return sum;
}

void ConvolutionOperator::restore(std::vector<double> buffer, std::size_t position) {
  if (buffer.size() != buffer_.size() || position >= weights_.size()) {
    throw std::invalid_argument("fractional operator history does not match its memory length");
  }
  buffer_ = std::move(buffer);
  position_ = position;
}

}  // namespace telecosim::controller
