/// @file
/// reference.fmu: per-axis set-point generator (hold, step, ramp, sine,
/// chirp) and waypoint trajectories from a YAML or CSV file, interpolated
/// linearly or by cubic Hermite segments. Outputs after fmi2DoStep(t, h) are
/// the reference at t + h; after initialisation, at the start time.

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "telecosim/controller/axes.hpp"
#include "telecosim/controller/reference_signal.hpp"
#include "telecosim/controller/trajectory.hpp"
#include "telecosim/fmu/slave.hpp"

namespace telecosim::fmu {
namespace {

namespace ctl = telecosim::controller;
using ctl::kAxes;
using ctl::kAxisCount;

constexpr fmi2ValueReference kRef = 0, kRefRate = 10, kOffset = 100, kAmplitude = 110,
                             kStartTime = 120, kDuration = 130, kFrequency = 140,
                             kEndFrequency = 150;
constexpr fmi2ValueReference kKind = 0, kTrajectoryFile = 10, kInterpolation = 11;

fmi2ValueReference at(fmi2ValueReference block, std::size_t axis) {
  return block + static_cast<fmi2ValueReference>(axis);
}

class Reference final : public Slave {
 public:
  explicit Reference(const SlaveContext& context) : Slave(context) {}

 protected:
  void DoSetupExperiment(const ExperimentSetup& setup) override {
    start_time_s_ = setup.start_time_s;
  }

  void DoExitInitializationMode() override {
    for (std::size_t a = 0; a < kAxisCount; ++a) {
      ctl::SignalSpec& s = specs_[a];
      const std::string axis(kAxes[a].name);
      try {
        s.kind = ctl::parse_signal_kind(string(at(kKind, a)));
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument("signal." + axis + ".kind: " + e.what());
      }
      s.offset = real(at(kOffset, a));
      s.amplitude = real(at(kAmplitude, a));
      s.start_time_s = real(at(kStartTime, a));
      s.duration_s = real(at(kDuration, a));
      s.frequency_hz = real(at(kFrequency, a));
      s.end_frequency_hz = real(at(kEndFrequency, a));
      if (const std::string why = s.validate(); !why.empty()) {
        throw std::invalid_argument("signal." + axis + ": " + why);
      }
    }
    interpolation_ = ctl::parse_interpolation(string(kInterpolation));
    trajectory_.reset();
    column_.fill(-1);
    if (!string(kTrajectoryFile).empty()) {
      trajectory_ = ctl::load_trajectory(string(kTrajectoryFile));
      for (std::size_t c = 0; c < trajectory_->axes.size(); ++c) {
        column_[*ctl::axis_index(trajectory_->axes[c])] = static_cast<int>(c);
      }
    }
    write(start_time_s_);
  }

  StepResult DoStep(double t, double h) override {
    write(t + h);
    return StepResult::ok();
  }

  void DoReset() override {
    trajectory_.reset();
    start_time_s_ = 0;
  }

 private:
  void write(double t) {
    for (std::size_t a = 0; a < kAxisCount; ++a) {
      // A trajectory axis is shifted by its signal offset (a whole
      // trajectory moved, e.g. to randomise the starting configuration).
      const ctl::Sample s = column_[a] >= 0
                                ? ctl::sample(*trajectory_, static_cast<std::size_t>(column_[a]),
                                              t - start_time_s_, interpolation_)
                                : ctl::evaluate(specs_[a], t);
      real(at(kRef, a)) = s.position + (column_[a] >= 0 ? specs_[a].offset : 0.0);
      real(at(kRefRate, a)) = s.velocity;
    }
  }

  std::array<ctl::SignalSpec, kAxisCount> specs_{};
  std::array<int, kAxisCount> column_{};
  std::optional<ctl::Trajectory> trajectory_;
  ctl::Interpolation interpolation_ = ctl::Interpolation::kLinear;
  double start_time_s_ = 0;
};

std::vector<Variable> variables() {
  std::vector<Variable> v;
  for (std::size_t a = 0; a < kAxisCount; ++a) {
    const std::string n(kAxes[a].name);
    const std::string u(kAxes[a].unit);
    v.push_back(real_output("ref." + n, at(kRef, a), u, "reference position"));
    v.push_back(real_output("refd." + n, at(kRefRate, a), u + "/s", "reference velocity"));
    v.push_back(string_parameter("signal." + n + ".kind", at(kKind, a), "hold",
                                 "hold | step | ramp | sine | chirp"));
    v.push_back(real_parameter(
        "signal." + n + ".offset", at(kOffset, a), 0.0, u,
        "value before the signal starts; on a trajectory axis, added to its positions"));
    v.push_back(real_parameter("signal." + n + ".amplitude", at(kAmplitude, a), 0.0, u,
                               "step height, ramp rise, sine/chirp amplitude"));
    v.push_back(real_parameter("signal." + n + ".start_time_s", at(kStartTime, a), 0.0, "s",
                               "when the step/ramp/sine/chirp starts"));
    v.push_back(real_parameter("signal." + n + ".duration_s", at(kDuration, a), 1.0, "s",
                               "ramp and chirp duration"));
    v.push_back(real_parameter("signal." + n + ".frequency_hz", at(kFrequency, a), 0.1, "Hz",
                               "sine frequency, chirp start frequency"));
    v.push_back(real_parameter("signal." + n + ".end_frequency_hz", at(kEndFrequency, a), 1.0, "Hz",
                               "chirp end frequency"));
  }
  v.push_back(string_parameter("trajectory_file", kTrajectoryFile, "",
                               "waypoints (YAML/CSV); its axes replace their signals"));
  v.push_back(string_parameter("interpolation", kInterpolation, "linear", "linear | cubic"));
  return v;
}

}  // namespace

const ModelInfo& model_info() {
  static const ModelInfo info(ModelDefinition{
      .model_name = "Reference",
      .model_identifier = "reference",
      .description = "per-axis set-points: hold, step, ramp, sine, chirp, waypoint files",
      .author = "telecosim",
      .version = "1.0",
      .capabilities = {.can_get_and_set_fmu_state = true, .can_serialize_fmu_state = true},
      .default_experiment = {.start_time_s = 0.0, .step_size_s = 0.01},
      .variables = variables()});
  return info;
}

std::unique_ptr<Slave> create_slave(const SlaveContext& context) {
  return std::make_unique<Reference>(context);
}

}  // namespace telecosim::fmu
