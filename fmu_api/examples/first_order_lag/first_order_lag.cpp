/// @file
/// first_order_lag.fmu: the smallest useful telecosim component, and the
/// worked example of docs/architecture.md.
///
/// Model: tau * dy/dt + y = gain * u, with u held constant over a
/// communication step (zero-order hold). The step is the exact solution of
/// that ODE, y(t+h) = gain*u + (y(t) - gain*u) * exp(-h/tau), so the FMU
/// reproduces the analytic response to any piecewise-constant input to
/// rounding error, whatever the step size.

#include <cmath>
#include <memory>

#include "telecosim/fmu/slave.hpp"

namespace telecosim::fmu {
namespace {

enum RealVr : fmi2ValueReference { kU, kY, kTau, kGain, kY0 };
enum IntegerVr : fmi2ValueReference { kStepCount };

class FirstOrderLag final : public Slave {
 public:
  explicit FirstOrderLag(const SlaveContext& context) : Slave(context) {}

 protected:
  void DoExitInitializationMode() override { real(kY) = real(kY0); }

  StepResult DoStep(double, double step_size_s) override {
    const double target = real(kGain) * real(kU);
    real(kY) = target + (real(kY) - target) * std::exp(-step_size_s / real(kTau));
    ++integer(kStepCount);
    return StepResult::ok();
  }

  void DoReset() override {}  // all state is in the variables
};

}  // namespace

const ModelInfo& model_info() {
  static const ModelInfo info(ModelDefinition{
      .model_name = "FirstOrderLag",
      .model_identifier = "first_order_lag",
      .description = "tau*dy/dt + y = gain*u with zero-order-hold input, stepped exactly",
      .author = "telecosim",
      .version = "1.0",
      .capabilities = {.can_handle_variable_communication_step_size = true,
                       .can_get_and_set_fmu_state = true,
                       .can_serialize_fmu_state = true},
      .default_experiment = {.start_time_s = 0.0, .stop_time_s = 5.0, .step_size_s = 0.01},
      .variables = {
          real_input("u", kU, 0.0, "1", "input, held over each communication step"),
          real_output("y", kY, "1", "output"),
          [] {
            Variable tau = real_parameter("tau_s", kTau, 1.0, "s", "time constant");
            tau.min = 1e-9;
            return tau;
          }(),
          real_parameter("gain", kGain, 1.0, "1", "static gain", Variability::kTunable),
          real_parameter("y0", kY0, 0.0, "1", "output at the start time"),
          Variable{.name = "step_count",
                   .value_reference = kStepCount,
                   .type = VariableType::kInteger,
                   .causality = Causality::kOutput,
                   .variability = Variability::kDiscrete,
                   .initial = Initial::kExact,
                   .start = 0,
                   .description = "communication steps taken since initialisation"},
      }});
  return info;
}

std::unique_ptr<Slave> create_slave(const SlaveContext& context) {
  return std::make_unique<FirstOrderLag>(context);
}

}  // namespace telecosim::fmu
