#pragma once
/// @file
/// Bound-constrained minimisation with library optimisers: a global search
/// (pagmo2: CMA-ES, xNES, PSO, SADE) then a local polish (NLopt: BOBYQA,
/// Sbplx, COBYLA, Nelder-Mead), on the unit box [0, 1]^n. Seeded and
/// sequential in its calls to the objective, so the same seed and the same
/// objective give the same result (parallelism lives inside the objective).

#include <functional>
#include <vector>

#include "telecosim/commissioning/tuning_config.hpp"

namespace telecosim::commissioning {

struct Evaluation {
  int index = 0;  ///< 0-based count of objective calls
  int phase = 0;  ///< 0 = global, 1 = local
  double value = 0;
  double best = 0;  ///< best so far
};

struct Minimum {
  std::vector<double> x;  ///< in [0, 1]^n
  double value = 0;
  int evaluations = 0;
  std::vector<Evaluation> history;
};

using Objective = std::function<double(const std::vector<double>& x)>;

/// Minimise `objective` over [0, 1]^n from `start` (one member of the first
/// population; the local polish starts from the global search's best). The
/// result is the best point evaluated. `progress` is called after every
/// evaluation.
/// @throws std::invalid_argument for an unknown optimiser name or a start
///         outside the box.
[[nodiscard]] Minimum minimise(const Objective& objective, const std::vector<double>& start,
                               const OptimiserSettings& settings,
                               const std::function<void(const Evaluation&)>& progress = {});

/// The most objective calls minimise() makes with `settings`: the global
/// search's population x (generations + 1), or the start alone without one,
/// plus the local polish's evaluations.
[[nodiscard]] int evaluation_budget(const OptimiserSettings& settings);

}  // namespace telecosim::commissioning
