/// @file
/// Overhead of the framework through the dlopen'ed C API of probe.fmu:
/// fmi2SetReal/fmi2GetReal of 1 and 32 Reals and a trivial fmi2DoStep (the
/// probe copies 32 inputs to 32 outputs and integrates one value).
/// Targets (DESIGN.md section 10): < 50 ns per single get/set, < 100 ns per
/// trivial doStep.

#include <benchmark/benchmark.h>

#include <numeric>
#include <vector>

#include "telecosim/fmu_import/instance.hpp"

namespace {

using telecosim::fmu_import::Fmu;
using telecosim::fmu_import::Instance;

struct Fixture {
  Fixture() : fmu(Fmu::load(TELECOSIM_PROBE_FMU)), instance(fmu, "bench") {
    instance.setup_experiment(0.0);
    instance.enter_initialization_mode();
    instance.exit_initialization_mode();
    std::iota(u.begin(), u.end(), 0u);
    std::iota(y.begin(), y.end(), 32u);
  }
  std::shared_ptr<const Fmu> fmu;
  Instance instance;
  std::vector<fmi2ValueReference> u = std::vector<fmi2ValueReference>(32);
  std::vector<fmi2ValueReference> y = std::vector<fmi2ValueReference>(32);
  std::vector<double> values = std::vector<double>(32, 0.5);
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

void BM_SetReal1(benchmark::State& state) {
  Fixture& f = fixture();
  const auto set = f.fmu->functions().set_real;
  fmi2Component c = f.instance.component();
  const fmi2ValueReference vr = 0;
  double v = 0.25;
  for (auto _ : state) {
    benchmark::DoNotOptimize(set(c, &vr, 1, &v));
  }
}
BENCHMARK(BM_SetReal1);

void BM_GetReal1(benchmark::State& state) {
  Fixture& f = fixture();
  const auto get = f.fmu->functions().get_real;
  fmi2Component c = f.instance.component();
  const fmi2ValueReference vr = 32;
  double v = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(get(c, &vr, 1, &v));
    benchmark::DoNotOptimize(v);
  }
}
BENCHMARK(BM_GetReal1);

void BM_SetReal32(benchmark::State& state) {
  Fixture& f = fixture();
  const auto set = f.fmu->functions().set_real;
  fmi2Component c = f.instance.component();
  for (auto _ : state) {
    benchmark::DoNotOptimize(set(c, f.u.data(), 32, f.values.data()));
  }
}
BENCHMARK(BM_SetReal32);

void BM_GetReal32(benchmark::State& state) {
  Fixture& f = fixture();
  const auto get = f.fmu->functions().get_real;
  fmi2Component c = f.instance.component();
  for (auto _ : state) {
    benchmark::DoNotOptimize(get(c, f.y.data(), 32, f.values.data()));
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_GetReal32);

/// fmi2DoStep with `instance` at time `t0`, advancing the clock by counting.
void step_loop(benchmark::State& state, const telecosim::fmu_import::Fmu& fmu, fmi2Component c,
               double t0) {
  const auto step = fmu.functions().do_step;
  const double h = 1e-3;
  long long n = 0;
  double t = t0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(step(c, t, h, fmi2True));
    ++n;
    t = t0 + static_cast<double>(n) * h;
  }
}

/// The trivial FMU: first_order_lag, whose step is one exp().
void BM_DoStepTrivial(benchmark::State& state) {
  static const auto fmu = Fmu::load(TELECOSIM_FIRST_ORDER_LAG_FMU);
  Instance lag(fmu, "lag");
  lag.setup_experiment(0.0);
  lag.enter_initialization_mode();
  lag.exit_initialization_mode();
  step_loop(state, *fmu, lag.component(), 0.0);
}
BENCHMARK(BM_DoStepTrivial);

/// The probe: copies 32 Reals, integrates one, toggles a Boolean.
void BM_DoStepProbe32(benchmark::State& state) {
  Fixture& f = fixture();
  step_loop(state, *f.fmu, f.instance.component(), f.instance.get_real("time"));
}
BENCHMARK(BM_DoStepProbe32);

}  // namespace

BENCHMARK_MAIN();
