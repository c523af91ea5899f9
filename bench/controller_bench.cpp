/// @file
/// Per-axis update cost of the control laws (one call = one axis, one
/// sample). Targets (DESIGN.md section 10): PID and O(1) FOPID-P < 100 ns;
/// FOPID-P with full-memory GL N = 10^4 < 5 us.

#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "telecosim/controller/fopid_p.hpp"
#include "telecosim/controller/pid.hpp"

namespace {

using namespace telecosim::controller;

/// A changing error signal, precomputed so that only update() is timed.
const std::vector<double>& errors() {
  static const std::vector<double> e = [] {
    std::vector<double> v(4096);
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = 0.1 * std::sin(0.01 * static_cast<double>(i));
    return v;
  }();
  return e;
}

template <typename Law>
void run(benchmark::State& state, Law& law) {
  const std::vector<double>& e = errors();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(law.update(e[i]));
    i = (i + 1) & 4095;
  }
}

void BM_Pid(benchmark::State& state) {
  Pid law(PidGains{}, LoopSettings{});
  run(state, law);
}
BENCHMARK(BM_Pid);

void BM_FopidP(benchmark::State& state, FractionalMethod method) {
  LoopSettings s;
  s.fractional.method = method;
  s.fractional.memory_length = static_cast<std::size_t>(state.range(0));
  FopidP law(FopidGains{}, s);
  run(state, law);
}
BENCHMARK_CAPTURE(BM_FopidP, grunwald_letnikov, FractionalMethod::kGrunwaldLetnikov)
    ->Arg(1000)
    ->Arg(10000);
BENCHMARK_CAPTURE(BM_FopidP, lubich2, FractionalMethod::kLubich2)->Arg(1000)->Arg(10000);
BENCHMARK_CAPTURE(BM_FopidP, oustaloup, FractionalMethod::kOustaloup)->Arg(1);

}  // namespace

BENCHMARK_MAIN();
