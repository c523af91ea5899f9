#pragma once
/// @file
/// Points of the unit hypercube for the tuner's randomised trials
/// (docs/tuning.md, "Robustness: randomised trials"): each trial's payload,
/// scale factors and shifts are its point mapped onto their ranges.

#include <cstddef>
#include <vector>

namespace telecosim::commissioning {

enum class Sampling {
  /// Every trial its own uniform draw.
  kIndependent,
  /// Latin hypercube: each dimension's range cut into K equal strata, one
  /// trial in each, so that a few trials still reach both ends of every
  /// range (six independent draws often leave a sixth of a range empty).
  kLatinHypercube,
};

/// `count` points of [0, 1)^dimensions; point k is trial k. Deterministic in
/// `seed` (and the standard library). Independent points do not depend on
/// `count`: the first trials of a longer run are the same.
[[nodiscard]] std::vector<std::vector<double>> unit_samples(Sampling sampling, unsigned seed,
                                                            int count, std::size_t dimensions);

/// u in [0, 1) mapped onto [low, high], as std::uniform_real_distribution
/// maps its canonical draw (the same value to the last bit).
[[nodiscard]] inline double on_range(double u, double low, double high) {
  return u * (high - low) + low;
}

}  // namespace telecosim::commissioning
