#pragma once
/// @file
/// Full-memory discrete fractional operator: a finite convolution with
/// Grunwald-Letnikov or Lubich weights over the last N+1 samples.

#include <complex>
#include <cstddef>
#include <vector>

namespace telecosim::controller {

/// y_n = h^-q * sum_{k=0}^{N} w_k x_{n-k}, with w the weights of
/// fractional_weights.hpp and N the memory length.
///
/// Real-time safe: memory is allocated in the constructor; update() does a
/// contiguous dot product over a mirrored ring buffer (each sample is stored
/// twice so that the last N+1 samples are always contiguous), no allocation.
/// Truncation: the weights of a derivative (q > 0) decay like k^(-q-1), so a
/// finite N is benign; those of an integral (q < 0) decay like k^(-1-q) and
/// their sum diverges: a truncated fractional integral has a finite DC gain
/// and no integral action. The FOPID-P therefore never relies on it for
/// integral action (see fopid_p.hpp).
class ConvolutionOperator {
 public:
  enum class Weights { kGrunwaldLetnikov, kLubich2 };

  /// @param order q (any real; 0 is the identity).
  /// @param sample_period_s h > 0.
  /// @param memory_length N >= 1.
  /// @throws std::invalid_argument naming the bad value.
  ConvolutionOperator(double order, double sample_period_s, std::size_t memory_length,
                      Weights weights);

  /// Pre-fill the history with `x0`, as if the input had always been x0.
  void reset(double x0);
  /// Push x_n and return y_n.
  [[nodiscard]] double update(double x);

  /// Response of the operator (finite memory included) to e^{j omega t}
  /// sampled at h: h^-q * sum_k w_k e^{-j omega h k}.
  [[nodiscard]] std::complex<double> frequency_response(double omega_rad_s) const;

  [[nodiscard]] std::size_t memory_length() const { return weights_.size() - 1; }
  /// The raw history (for FMU state capture): position, then buffer.
  [[nodiscard]] const std::vector<double>& buffer() const { return buffer_; }
  [[nodiscard]] std::size_t position() const { return position_; }
  void restore(std::vector<double> buffer, std::size_t position);

 private:
  double sample_period_s_;
  std::vector<double> weights_;  ///< h^-q * w_k, k = 0..N
  std::vector<double> buffer_;   ///< 2 (N+1) samples, mirrored
  std::size_t position_ = 0;     ///< newest sample at buffer_[position_]
};

}  // namespace telecosim::controller
