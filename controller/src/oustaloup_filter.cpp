#include "telecosim/controller/oustaloup_filter.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace telecosim::controller {

OustaloupFilter::OustaloupFilter(double q, double h, const OustaloupBand& band)
    : sample_period_s_(h) {
  if (!(std::abs(q) < 1)) {
    throw std::invalid_argument("Oustaloup filter order must be in (-1, 1), got " +
                                std::to_string(q));
  }
  if (!(h > 0) || !std::isfinite(h)) throw std::invalid_argument("sample period must be > 0");
  const double low = band.low_rad_s;
  const double high = band.high_rad_s > 0 ? band.high_rad_s : 30.0 / h;
  if (!(low > 0) || !(high > low)) {
    throw std::invalid_argument("Oustaloup band must satisfy 0 < low < high, got [" +
                                std::to_string(low) + ", " + std::to_string(high) + "] rad/s");
  }
  if (band.order < 1) {
    throw std::invalid_argument("Oustaloup order N must be >= 1, got " +
                                std::to_string(band.order));
  }
  const int n = band.order;
  const double sections = 2.0 * n + 1.0;
  const double c = 2.0 / h;  // Tustin: s = c (1 - z^-1) / (1 + z^-1)
  gain_ = std::pow(high, q);
  for (int k = -n; k <= n; ++k) {
    const double zero = low * std::pow(high / low, (k + n + 0.5 * (1 - q)) / sections);
    const double pole = low * std::pow(high / low, (k + n + 0.5 * (1 + q)) / sections);
    // (s + zero) / (s + pole) -> ((c + zero) + (zero - c) z^-1) / ((c + pole) + (pole - c) z^-1)
    sections_.push_back(
        {(c + zero) / (c + pole), (zero - c) / (c + pole), (pole - c) / (c + pole), 0.0});
  }
}

void OustaloupFilter::reset(double x0) {
  double x = x0;
  for (Section& s : sections_) {
    const double y = (s.b0 + s.b1) / (1 + s.a1) * x;  // DC gain of the section
    s.state = y - s.b0 * x;
    x = y;
  }
}

std::complex<double> OustaloupFilter::frequency_response(double omega_rad_s) const {
  const std::complex<double> zi = std::polar(1.0, -omega_rad_s * sample_period_s_);
  std::complex<double> h = gain_;
  for (const Section& s : sections_) h *= (s.b0 + s.b1 * zi) / (1.0 + s.a1 * zi);
  return h;
}

std::vector<double> OustaloupFilter::states() const {
  std::vector<double> out;
  for (const Section& s : sections_) out.push_back(s.state);
  return out;
}

void OustaloupFilter::restore(const std::vector<double>& states) {
  if (states.size() != sections_.size()) {
    throw std::invalid_argument("Oustaloup filter state does not match its order");
  }
  for (std::size_t i = 0; i < states.size(); ++i) sections_[i].state = states[i];
}

}  // namespace telecosim::controller
