#include "telecosim/commissioning/sampling.hpp"

#include <limits>
#include <random>
#include <utility>

namespace telecosim::commissioning {

std::vector<std::vector<double>> unit_samples(Sampling sampling, unsigned seed, int count,
                                              std::size_t dimensions) {
  std::vector<std::vector<double>> points;
  for (int k = 0; k < count; ++k) {
    std::seed_seq seq{seed, static_cast<unsigned>(k)};
    std::mt19937_64 rng(seq);
    std::vector<double>& p = points.emplace_back(dimensions);
    for (double& u : p)
      u = std::generate_canonical<double, std::numeric_limits<double>::digits>(rng);
  }
  if (sampling == Sampling::kLatinHypercube) {
    // Trial k's draw becomes its place within the stratum a permutation of
    // the trials gives it, one permutation per dimension (Fisher-Yates).
    constexpr unsigned kTag = 0x4c4853;  // "LHS": streams apart from the trials' own
    const auto K = static_cast<std::size_t>(count);
    for (std::size_t d = 0; d < dimensions; ++d) {
      std::seed_seq seq{seed, kTag, static_cast<unsigned>(d)};
      std::mt19937_64 rng(seq);
      std::vector<std::size_t> stratum(K);
      for (std::size_t i = 0; i < K; ++i) stratum[i] = i;
      for (std::size_t i = K; i > 1; --i) {
        std::swap(stratum[i - 1],
                  stratum[std::uniform_int_distribution<std::size_t>(0, i - 1)(rng)]);
      }
      for (std::size_t k = 0; k < K; ++k) {
        points[k][d] = (static_cast<double>(stratum[k]) + points[k][d]) / static_cast<double>(K);
      }
    }
  }
  return points;
}

}  // namespace telecosim::commissioning
