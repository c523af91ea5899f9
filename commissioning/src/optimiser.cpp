#include "telecosim/commissioning/optimiser.hpp"

#include <nlopt.hpp>
#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/algorithms/pso.hpp>
#include <pagmo/algorithms/sade.hpp>
#include <pagmo/algorithms/xnes.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

namespace telecosim::commissioning {
namespace {

/// Every call goes through here: counts, keeps the best, reports progress.
struct Recorder {
  const Objective* objective = nullptr;
  const std::function<void(const Evaluation&)>* progress = nullptr;
  Minimum result;
  int phase = 0;

  double operator()(const std::vector<double>& x) {
    double value = (*objective)(x);
    if (!std::isfinite(value)) value = std::numeric_limits<double>::max();
    if (result.x.empty() || value < result.value) {
      result.x = x;
      result.value = value;
    }
    Evaluation e{result.evaluations++, phase, value, result.value};
    result.history.push_back(e);
    if (*progress) (*progress)(e);
    return value;
  }
};

/// The pagmo user-defined problem: [0, 1]^n, one objective.
struct UnitBoxProblem {
  Recorder* recorder = nullptr;
  std::size_t dimension = 0;
  [[nodiscard]] pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    return {(*recorder)(x)};
  }
  [[nodiscard]] std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return {pagmo::vector_double(dimension, 0.0), pagmo::vector_double(dimension, 1.0)};
  }
};

pagmo::algorithm global_algorithm(const OptimiserSettings& s) {
  const auto generations = static_cast<unsigned>(s.generations);
  if (s.global == "cmaes") {
    return pagmo::algorithm(
        pagmo::cmaes(generations, -1, -1, -1, -1, s.sigma, 1e-9, 1e-9, false, true, s.seed));
  }
  if (s.global == "xnes") {
    return pagmo::algorithm(
        pagmo::xnes(generations, -1, -1, -1, s.sigma, 1e-9, 1e-9, false, true, s.seed));
  }
  if (s.global == "pso") {
    return pagmo::algorithm(
        pagmo::pso(generations, 0.7298, 2.05, 2.05, 0.5, 5u, 2u, 4u, false, s.seed));
  }
  if (s.global == "sade") {
    return pagmo::algorithm(pagmo::sade(generations, 2u, 1u, 1e-9, 1e-9, false, s.seed));
  }
  throw std::invalid_argument("unknown global optimiser '" + s.global +
                              "' (valid: cmaes, xnes, pso, sade, none)");
}

nlopt::algorithm local_algorithm(const std::string& name) {
  if (name == "bobyqa") return nlopt::LN_BOBYQA;
  if (name == "sbplx") return nlopt::LN_SBPLX;
  if (name == "cobyla") return nlopt::LN_COBYLA;
  if (name == "neldermead") return nlopt::LN_NELDERMEAD;
  throw std::invalid_argument("unknown local optimiser '" + name +
                              "' (valid: bobyqa, sbplx, cobyla, neldermead, none)");
}

}  // namespace

int evaluation_budget(const OptimiserSettings& settings) {
  const int global =
      settings.global != "none" ? settings.population * (settings.generations + 1) : 1;
  return global + (settings.local != "none" ? settings.local_evaluations : 0);
}

Minimum minimise(const Objective& objective, const std::vector<double>& start,
                 const OptimiserSettings& settings,
                 const std::function<void(const Evaluation&)>& progress) {
  for (double v : start) {
    if (!(v >= 0 && v <= 1)) throw std::invalid_argument("optimiser start outside [0, 1]^n");
  }
  Recorder recorder{&objective, &progress, {}, 0};
  const std::size_t n = start.size();
  if (settings.global != "none") {
    pagmo::algorithm algorithm = global_algorithm(settings);
    const pagmo::problem problem{UnitBoxProblem{&recorder, n}};
    // The start and population - 1 points drawn around it (seeded).
    pagmo::population population(problem, 0u, settings.seed);
    population.push_back(start);
    std::mt19937_64 rng(settings.seed);
    std::normal_distribution<double> normal(0.0, settings.sigma);
    for (int i = 1; i < settings.population; ++i) {
      std::vector<double> x(n);
      for (std::size_t k = 0; k < n; ++k) x[k] = std::clamp(start[k] + normal(rng), 0.0, 1.0);
      population.push_back(x);
    }
    (void)algorithm.evolve(population);
  } else {
    (void)recorder(start);
  }
  if (settings.local != "none" && settings.local_evaluations > 0) {
    recorder.phase = 1;
    nlopt::opt opt(local_algorithm(settings.local), static_cast<unsigned>(n));
    opt.set_lower_bounds(std::vector<double>(n, 0.0));
    opt.set_upper_bounds(std::vector<double>(n, 1.0));
    opt.set_maxeval(settings.local_evaluations);
    opt.set_initial_step(std::vector<double>(n, 0.05));
    opt.set_xtol_abs(1e-5);
    opt.set_min_objective([](const std::vector<double>& x, std::vector<double>&,
                             void* data) { return (*static_cast<Recorder*>(data))(x); },
                          &recorder);
    std::vector<double> x = recorder.result.x;
    double value = 0;
    try {
      (void)opt.optimize(x, value);
    } catch (const nlopt::roundoff_limited&) {
      // The best point evaluated so far stands.
    } catch (const nlopt::forced_stop&) {
    }
  }
  return recorder.result;
}

}  // namespace telecosim::commissioning
