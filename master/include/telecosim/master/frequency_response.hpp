#pragma once
/// @file
/// Closed-loop gain and phase from recorded signals.

#include <span>

namespace telecosim::master {

struct FrequencyPoint {
  double frequency_hz = 0;
  double gain_db = 0;    ///< 20 log10 |Y / R|
  double phase_deg = 0;  ///< arg(Y / R), in (-180, 180]
};

/// Gain and phase of `output` relative to `input` at `frequency_hz`, by
/// correlating both with e^{-j 2 pi f t} over the whole number of periods
/// that fit after `from_s` (transients before it are ignored); the
/// trapezoidal rule on the samples. Exact for sinusoids at f when the window
/// holds whole periods, and insensitive to the signals' means.
/// @throws std::invalid_argument if fewer than one period fits or sizes differ.
[[nodiscard]] FrequencyPoint estimate_frequency_response(std::span<const double> time_s,
                                                         std::span<const double> input,
                                                         std::span<const double> output,
                                                         double frequency_hz, double from_s);

}  // namespace telecosim::master
