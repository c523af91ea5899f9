#pragma once
/// @file
/// O(1)-per-step approximation of s^q by Oustaloup's recursive filter.

#include <complex>
#include <vector>

namespace telecosim::controller {

/// Band and order of an Oustaloup approximation.
struct OustaloupBand {
  /// Lower corner omega_b [rad/s]. Accurate from about 100 omega_b.
  double low_rad_s = 1e-4;
  /// Upper corner omega_h [rad/s]; 0 means 30 / h. Accurate up to about
  /// omega_h / 100 (and below the Nyquist frequency pi / h).
  double high_rad_s = 0;
  /// N: the filter has 2N + 1 first-order sections.
  int order = 8;

  bool operator==(const OustaloupBand&) const = default;
};

/// s^q ~= omega_h^q * prod_{k=-N}^{N} (s + omega'_k) / (s + omega_k), with
///   omega'_k = omega_b (omega_h/omega_b)^((k + N + (1 - q)/2) / (2N + 1)),
///   omega_k  = omega_b (omega_h/omega_b)^((k + N + (1 + q)/2) / (2N + 1)),
/// each section discretised by the bilinear (Tustin) transform at h.
///
/// Measured accuracy (tests/controller/oustaloup_filter_test.cpp), defaults
/// (omega_b = 1e-4, omega_h = 30/h, N = 8) at h = 1 ms, against (j omega)^q:
/// |q| <= 0.5: < 0.035 dB and < 0.3 deg; |q| = 0.9: < 0.06 dB and < 0.55 deg,
/// over 0.01-300 rad/s. Cost: 2N + 1 multiply-add triples per step.
///
/// @pre -1 < q < 1 (split off integer orders first).
class OustaloupFilter {
 public:
  /// @throws std::invalid_argument for |q| >= 1, h <= 0, a band with
  ///         low >= high, or N < 1.
  OustaloupFilter(double order, double sample_period_s, const OustaloupBand& band);

  /// Set every section to its steady state for a constant input x0.
  void reset(double x0);
  [[nodiscard]] double update(double x) {
    double y = x;
    for (Section& s : sections_) {
      const double out = s.b0 * y + s.state;
      s.state = s.b1 * y - s.a1 * out;
      y = out;
    }
    return gain_ * y;
  }

  /// Response of the discrete filter at frequency omega (z = e^{j omega h}).
  [[nodiscard]] std::complex<double> frequency_response(double omega_rad_s) const;

  [[nodiscard]] std::vector<double> states() const;
  void restore(const std::vector<double>& states);
  [[nodiscard]] std::size_t section_count() const { return sections_.size(); }

 private:
  struct Section {
    double b0, b1, a1;   ///< y_n = b0 x_n + b1 x_{n-1} - a1 y_{n-1}
    double state = 0.0;  ///< transposed direct form II
  };
  double sample_period_s_;
  double gain_;
  std::vector<Section> sections_;
};

}  // namespace telecosim::controller
