/// @file
/// Trials per second of a scenario on the trial engine (what `tune`,
/// `compare --trials` and `identify` spend their time on), on 1 and 2
/// threads, or under `mpirun -n R` on the ranks (--jobs per rank).
///   build/default/bench/trial_bench [CONFIG] [--trials N] [--jobs J]
///   mpirun -n 2 build/default/bench/trial_bench --jobs 1

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "telecosim/master/cluster.hpp"
#include "telecosim/master/metrics.hpp"
#include "telecosim/master/trial_engine.hpp"

using namespace telecosim::master;

namespace {

double trials_per_second(const Config& scenario, int jobs, int trials) {
  TrialEngine engine(
      {scenario},
      [](std::size_t, const Config& c, const CsvTable& t, const RunReport&) {
        double iae = 0;
        for (const auto& [_, m] : metrics_of(t, c.metrics)) iae += m.iae;
        return std::vector<double>{iae};
      },
      jobs);
  std::vector<Trial> list;
  for (int i = 0; i < trials; ++i) {
    list.push_back({0, {"plant.payload_mass_kg=" + std::to_string(1000.0 * i / trials)}, {}});
  }
  // Unpack the FMUs outside the timing, on every rank and thread.
  (void)engine.run(std::vector<Trial>(static_cast<std::size_t>(engine.workers()), list.front()));
  const auto start = std::chrono::steady_clock::now();
  const auto outcomes = engine.run(list);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (const TrialOutcome& o : outcomes) {
    if (!o.ok) std::fprintf(stderr, "trial failed: %s\n", o.error.c_str());
  }
  return trials / s;
}

}  // namespace

int main(int argc, char** argv) {
  std::string config = TELECOSIM_STEP_RESPONSE;
  int trials = 48, jobs = 0;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--trials") && i + 1 < argc) {
      trials = std::stoi(argv[++i]);
    } else if (!std::strcmp(argv[i], "--jobs") && i + 1 < argc) {
      jobs = std::stoi(argv[++i]);
    } else {
      config = argv[i];
    }
  }
  const Config scenario = load_config(config);
  const Cluster& cluster = Cluster::get();
  if (cluster.size() > 1 || jobs > 0) {
    const int j = jobs > 0 ? jobs : 1;
    const double rate = trials_per_second(scenario, j, trials);
    if (cluster.root()) {
      std::printf("%s: %d ranks x %d threads: %.1f trials/s\n", config.c_str(), cluster.size(), j,
                  rate);
    }
    return 0;
  }
  double one = 0;
  for (int j : {1, 2}) {
    // Median of three.
    std::vector<double> rates;
    for (int k = 0; k < 3; ++k) rates.push_back(trials_per_second(scenario, j, trials));
    std::sort(rates.begin(), rates.end());
    if (j == 1) one = rates[1];
    std::printf("%s: %d thread%s: %.1f trials/s (parallel efficiency %.0f %%)\n", config.c_str(), j,
                j > 1 ? "s" : "", rates[1], 100 * rates[1] / (j * one));
  }
  return 0;
}
