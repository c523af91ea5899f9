/// @file
/// The master's cost per communication step: a trivial FMU (first_order_lag)
/// with CSV recording of 3 variables, then chains of 1..64 components with
/// one connection each to show the scaling, and a long run's peak memory.
/// Usage: master_bench [long_run_steps]  (default 10^7)
/// Target (DESIGN.md section 10): < 0.5 us per step for the trivial case.

#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "telecosim/master/execution.hpp"

namespace {

using namespace telecosim::master;
namespace fs = std::filesystem;

fs::path write_config(const fs::path& dir, int components, long long steps, bool record) {
  std::string text = "simulation: {stop_time_s: " + std::to_string(steps * 1e-3) +
                     ", step_size_s: 0.001}\ncomponents:\n";
  for (int i = 0; i < components; ++i) {
    text += "  c" + std::to_string(i) + ": {fmu: " + std::string(TELECOSIM_FIRST_ORDER_LAG_FMU) +
            (i == 0 ? ", parameters: {u: 1}" : "") + "}\n";
  }
  if (components > 1) {
    text += "connections:\n";
    for (int i = 1; i < components; ++i) {
      text += "  - c" + std::to_string(i - 1) + ".y -> c" + std::to_string(i) + ".u\n";
    }
  }
  if (record)
    text += "record: {file: " + (dir / "bench.csv").string() +
            ", variables: [c0.y, c0.u, c0.step_count]}\n";
  const fs::path file = dir / "bench.yaml";
  std::ofstream(file) << text;
  return file;
}

double us_per_step(const fs::path& dir, int components, long long steps, bool record) {
  System system(load_config(write_config(dir, components, steps, record)));
  const RunReport r = run(system);
  if (!r.ok) {
    std::fprintf(stderr, "bench run failed: %s\n", r.error.c_str());
    std::exit(1);
  }
  return 1e6 * r.wall_time_s / static_cast<double>(r.steps);
}

long peak_rss_kib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;
}

}  // namespace

int main(int argc, char** argv) {
  const long long long_steps = argc > 1 ? std::atoll(argv[1]) : 10'000'000;
  const fs::path dir =
      fs::temp_directory_path() / ("telecosim-master-bench-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::printf("trivial FMU, CSV of 3 variables, 10^6 steps (median of 5):\n");
  std::vector<double> runs;
  for (int k = 0; k < 5; ++k) runs.push_back(us_per_step(dir, 1, 1'000'000, true));
  std::sort(runs.begin(), runs.end());
  std::printf("  %.3f us/step (min %.3f, max %.3f)\n", runs[2], runs[0], runs[4]);
  std::printf("  without recording: %.3f us/step\n", us_per_step(dir, 1, 1'000'000, false));
  std::printf("scaling, chain of N components (N - 1 connections), 10^5 steps, no recording:\n");
  for (int n : {1, 2, 4, 8, 16, 32, 64}) {
    const double us = us_per_step(dir, n, 100'000, false);
    std::printf("  N = %2d: %8.3f us/step, %.3f us per component-step\n", n, us, us / n);
  }
  const long before = peak_rss_kib();
  const double us = us_per_step(dir, 1, long_steps / 10, true);
  const long after_short = peak_rss_kib();
  (void)us_per_step(dir, 1, long_steps, true);
  const long after_long = peak_rss_kib();
  std::printf(
      "peak RSS: %ld KiB before, %ld KiB after %lld steps, %ld KiB after %lld steps "
      "(%.3f us/step)\n",
      before, after_short, long_steps / 10, after_long, long_steps, us);
  fs::remove_all(dir);
  return 0;
}
