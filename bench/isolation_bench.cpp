/// @file
/// What process isolation adds per component-step: a step as the master does
/// it (fmi2SetReal of every Real input, fmi2DoStep, fmi2GetReal of every Real
/// output and fmi2GetBoolean of every Boolean one), in-process and under
/// Isolation::kProcess, for the twin (15 Real inputs, 40 Real and 16 Boolean
/// outputs) and for a trivial FMU (first_order_lag: one input, one output).
/// The added cost is the difference of the two. Target: <= 3 us.

#include <benchmark/benchmark.h>

#include <vector>

#include "telecosim/fmu_import/instance.hpp"

namespace {

using telecosim::fmu_import::Fmu;
using telecosim::fmu_import::Instance;
using telecosim::fmu_import::Isolation;

struct Component {
  Component(const char* path, Isolation isolation)
      : fmu(Fmu::load(path, {.isolation = isolation})), instance(fmu, "bench") {
    using telecosim::fmi2::Causality;
    using telecosim::fmi2::VariableType;
    for (const auto& v : fmu->description().variables) {
      if (v.type == VariableType::kBoolean && v.causality == Causality::kOutput)
        flags.push_back(v.value_reference);
      if (v.type != VariableType::kReal) continue;
      if (v.causality == Causality::kInput) inputs.push_back(v.value_reference);
      if (v.causality == Causality::kOutput) outputs.push_back(v.value_reference);
    }
    instance.setup_experiment(0.0);
    instance.enter_initialization_mode();
    instance.exit_initialization_mode();
    in.assign(inputs.size(), 0.0);
    out.assign(outputs.size(), 0.0);
    flag_values.assign(flags.size(), fmi2False);
  }
  std::shared_ptr<const Fmu> fmu;
  Instance instance;
  std::vector<fmi2ValueReference> inputs, outputs, flags;
  std::vector<double> in, out;
  std::vector<fmi2Boolean> flag_values;
};

void component_step(benchmark::State& state, const char* path, Isolation isolation, double h) {
  Component c(path, isolation);
  double t = 0;
  for (auto _ : state) {
    c.instance.set_reals(c.inputs, c.in);
    benchmark::DoNotOptimize(c.instance.do_step(t, h));
    c.instance.get_reals(c.outputs, c.out);
    if (!c.flags.empty()) c.instance.get_booleans(c.flags, c.flag_values);
    benchmark::DoNotOptimize(c.out.data());
    t += h;
  }
  state.counters["values"] =
      static_cast<double>(c.inputs.size() + c.outputs.size() + c.flags.size());
}

// The examples' communication step (five of the twin's physics steps).
constexpr double kStep = 0.01;

void BM_TrivialStepInProcess(benchmark::State& s) {
  component_step(s, TELECOSIM_FIRST_ORDER_LAG_FMU, Isolation::kInProcess, kStep);
}
void BM_TrivialStepIsolated(benchmark::State& s) {
  component_step(s, TELECOSIM_FIRST_ORDER_LAG_FMU, Isolation::kProcess, kStep);
}
void BM_TwinStepInProcess(benchmark::State& s) {
  component_step(s, TELECOSIM_TELEHANDLER_TWIN_FMU, Isolation::kInProcess, kStep);
}
void BM_TwinStepIsolated(benchmark::State& s) {
  component_step(s, TELECOSIM_TELEHANDLER_TWIN_FMU, Isolation::kProcess, kStep);
}
BENCHMARK(BM_TrivialStepInProcess);
BENCHMARK(BM_TrivialStepIsolated);
// The twin's step varies with its state and this machine with its neighbours:
// run with --benchmark_repetitions=10 --benchmark_enable_random_interleaving=true
// and compare medians.
BENCHMARK(BM_TwinStepInProcess)->MinTime(1);
BENCHMARK(BM_TwinStepIsolated)->MinTime(1);

}  // namespace

BENCHMARK_MAIN();
