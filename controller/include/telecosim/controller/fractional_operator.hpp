#pragma once
/// @file
/// A discrete fractional operator of real order q by one of three methods.

#include <complex>
#include <cstddef>
#include <span>
#include <string_view>
#include <variant>
#include <vector>

#include "telecosim/controller/convolution_operator.hpp"
#include "telecosim/controller/oustaloup_filter.hpp"

namespace telecosim::controller {

/// How a fractional operator is discretised.
enum class FractionalMethod {
  kGrunwaldLetnikov,  ///< full memory N, first order in h
  kLubich2,           ///< full memory N, second order in h for smooth signals
  kOustaloup,         ///< O(1) recursive filter on a frequency band
};

[[nodiscard]] std::string_view to_string(FractionalMethod method);
/// @throws std::invalid_argument listing the valid names.
[[nodiscard]] FractionalMethod parse_fractional_method(std::string_view name);

/// Settings shared by all fractional operators of a controller.
struct FractionalSettings {
  FractionalMethod method = FractionalMethod::kGrunwaldLetnikov;
  /// N: samples of history of the convolution methods (weights w_0..w_N).
  std::size_t memory_length = 1000;
  OustaloupBand oustaloup;

  bool operator==(const FractionalSettings&) const = default;
};

/// y = D^q x (q > 0), I^-q x (q < 0) or x (q = 0).
/// @pre for kOustaloup, |q| < 1 (callers split off integer orders).
class FractionalOperator {
 public:
  /// @throws std::invalid_argument naming the bad setting.
  FractionalOperator(double order, double sample_period_s, const FractionalSettings& settings);

  /// Pre-fill the memory with x0: the input is taken as constant before start.
  void reset(double x0);
  [[nodiscard]] double update(double x);
  [[nodiscard]] std::complex<double> frequency_response(double omega_rad_s) const;
  [[nodiscard]] double order() const { return order_; }

  /// Append the internal state / read it back (for FMU state capture).
  void save_state(std::vector<double>& out) const;
  /// @return the number of values consumed. @throws std::invalid_argument
  std::size_t load_state(std::span<const double> in);

 private:
  double order_;
  std::variant<std::monostate, ConvolutionOperator, OustaloupFilter> impl_;
};

}  // namespace telecosim::controller
