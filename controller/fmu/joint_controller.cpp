/// @file
/// joint_controller.fmu: the joint-space follower with PID or FOPID-P laws
/// on the seven axes of DESIGN.md section 4. A thin adapter: the laws, the
/// follower and the gains file live in the controller core.
///
/// Timing: outputs after fmi2DoStep(t, H) are the commands computed from the
/// inputs set before that step (the controller has no direct feedthrough).
/// The controller samples at h = sample_period_s; 0 means "the communication
/// step". A communication step H = k h (k integer) runs k updates with the
/// inputs held; any other H is rejected with fmi2Error and the two values.

#include <array>
#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <tuple>

#include "telecosim/controller/axes.hpp"
#include "telecosim/controller/controller_config.hpp"
#include "telecosim/controller/joint_follower.hpp"
#include "telecosim/fmu/slave.hpp"

namespace telecosim::fmu {
namespace {

namespace ctl = telecosim::controller;
using ctl::kAxes;
using ctl::kAxisCount;

// Real value-reference blocks; vr = block + axis index.
constexpr fmi2ValueReference kRef = 0, kQ = 10, kCmd = 20, kError = 30, kP = 40, kI = 50, kD = 60,
                             kPred = 70, kPidKp = 100, kPidKi = 110, kPidKd = 120, kFopidKp = 130,
                             kFopidKi = 140, kFopidKd = 150, kFopidLambda = 160, kFopidMu = 170,
                             kFopidKpred = 180, kPidUmax = 190, kOutputMin = 200, kOutputMax = 210,
                             kSlewRate = 220, kTolerance = 230, kFopidUmax = 240, kRatedFlow = 250,
                             kPidDeadBand = 260, kFopidDeadBand = 270;
// Real scalars.
enum : fmi2ValueReference {
  kSamplePeriod = 300,
  kFilterTimeConstant,
  kAntiWindupGain,
  kPredictionHorizon,
  kPredictionFilter,
  kOustaloupLow,
  kOustaloupHigh,
  kPointTimeout,
  kFlowBudget,
};
enum IntegerVr : fmi2ValueReference { kMemoryLength, kOustaloupOrder, kWaypointIndex };
constexpr fmi2ValueReference kFlowPriority = 10;  // integer block, + axis index

// Each valve's flow at full opening, the machine class's (docs/twin.md,
// "Hydraulic circuit": 80, 180, 120, 96, 24, 12, 40 L/min).
constexpr std::array<double, kAxisCount> kRatedFlowDefaults{
    80.0 / 60000, 180.0 / 60000, 120.0 / 60000, 96.0 / 60000,
    24.0 / 60000, 12.0 / 60000,  40.0 / 60000};
// Booleans.
constexpr fmi2ValueReference kEnable = 0, kEstop = 1, kEstopReset = 2, kPause = 3, kCancel = 4,
                             kSaturated = 10, kAxisEnabled = 20, kDerivativeOnMeasurement = 30,
                             kEstopLatched = 40, kTrajectoryDone = 41, kPointTimedOut = 42;
enum StringVr : fmi2ValueReference {
  kAlgorithm,
  kAntiWindup,
  kFractionalMethod,
  kGainsFile,
  kTrajectoryFile
};

fmi2ValueReference at(fmi2ValueReference block, std::size_t axis) {
  return block + static_cast<fmi2ValueReference>(axis);
}

std::string axis_unit(std::size_t axis) { return std::string(kAxes[axis].unit); }

class JointController final : public Slave {
 public:
  explicit JointController(const SlaveContext& context) : Slave(context) {}

 protected:
  void DoExitInitializationMode() override {
    // Build with the configured h, or a provisional 10 ms, so that every
    // parameter is checked now; the first step may rebuild with its own h.
    const double h = real(kSamplePeriod) > 0 ? real(kSamplePeriod) : 0.01;
    build(h);
    write_outputs();
  }

  StepResult DoStep(double, double step_s) override {
    if (!sample_period_fixed_) {
      const double h = real(kSamplePeriod) > 0 ? real(kSamplePeriod) : step_s;
      if (h != sample_period_s_) build(h);
      sample_period_fixed_ = true;
    }
    const double ratio = step_s / sample_period_s_;
    const double updates = std::round(ratio);
    if (updates < 1 || std::abs(ratio - updates) > 1e-9 * ratio) {
      throw std::invalid_argument("communication step " + std::to_string(step_s) +
                                  " s is not a whole multiple of the controller's sample period " +
                                  std::to_string(sample_period_s_) +
                                  " s (set sample_period_s, or step with a fixed size)");
    }
    apply_tunable_gains();
    ctl::FollowerInput in{reference_, measured_};
    for (std::size_t a = 0; a < kAxisCount; ++a) {
      reference_[a] = real(at(kRef, a));
      measured_[a] = real(at(kQ, a));
    }
    in.enable = boolean(kEnable);
    in.estop = boolean(kEstop);
    in.estop_reset = boolean(kEstopReset);
    in.pause = boolean(kPause);
    in.cancel = boolean(kCancel);
    for (int n = 0; n < static_cast<int>(updates); ++n) follower_->update(in, outputs_);
    write_outputs();
    return StepResult::ok();
  }

  void DoReset() override {
    follower_.reset();
    sample_period_fixed_ = false;
    sample_period_s_ = 0;
  }

  void DoSaveState(StateWriter& w) const override {
    w.write(sample_period_s_);
    w.write(sample_period_fixed_);
    w.write(follower_ != nullptr);
    if (follower_ == nullptr) return;
    std::vector<double> state;
    follower_->save_state(state);
    w.write_vector(state);
    w.write_vector(applied_gains_);
  }

  void DoLoadState(StateReader& r) override {
    const auto h = r.read<double>();
    const auto fixed = r.read<bool>();
    const auto built = r.read<bool>();
    if (!built) {
      DoReset();
      return;
    }
    const std::vector<double> state = r.read_vector<double>();
    build(h);  // from the restored parameters
    if (follower_->load_state(state) != state.size()) {
      throw std::runtime_error("controller state does not match its parameters");
    }
    applied_gains_ = r.read_vector<double>();
    sample_period_fixed_ = fixed;
  }

 private:
  ctl::ControllerConfig config_from_variables() {
    ctl::ControllerConfig c;
    c.algorithm = ctl::parse_algorithm(string(kAlgorithm));
    ctl::LoopSettings& s = c.settings;
    s.derivative_filter_time_constant_s = real(kFilterTimeConstant);
    s.anti_windup_gain_per_s = real(kAntiWindupGain);
    s.anti_windup = ctl::parse_anti_windup(string(kAntiWindup));
    s.derivative_on_measurement = boolean(kDerivativeOnMeasurement);
    s.prediction_horizon_s = real(kPredictionHorizon);
    s.prediction_filter_time_constant_s = real(kPredictionFilter);
    s.fractional.method = ctl::parse_fractional_method(string(kFractionalMethod));
    if (integer(kMemoryLength) < 1) {
      throw std::invalid_argument("memory_length must be >= 1 (got " +
                                  std::to_string(integer(kMemoryLength)) + ")");
    }
    s.fractional.memory_length = static_cast<std::size_t>(integer(kMemoryLength));
    s.fractional.oustaloup = {real(kOustaloupLow), real(kOustaloupHigh), integer(kOustaloupOrder)};
    for (std::size_t a = 0; a < kAxisCount; ++a) {
      c.pid[a] = {real(at(kPidKp, a)), real(at(kPidKi, a)), real(at(kPidKd, a)),
                  real(at(kPidDeadBand, a))};
      c.fopid[a] = {real(at(kFopidKp, a)),      real(at(kFopidKi, a)), real(at(kFopidKd, a)),
                    real(at(kFopidLambda, a)),  real(at(kFopidMu, a)), real(at(kFopidKpred, a)),
                    real(at(kFopidDeadBand, a))};
      c.pid_u_max[a] = real(at(kPidUmax, a));
      c.fopid_u_max[a] = real(at(kFopidUmax, a));
      c.flow.rated_flow_m3_s[a] = real(at(kRatedFlow, a));
      c.flow.priority[a] = integer(at(kFlowPriority, a));
    }
    c.flow.budget_m3_s = real(kFlowBudget);
    if (!string(kGainsFile).empty()) {
      ctl::apply_gains_file(string(kGainsFile), c);
      write_back(c);
    }
    return c;
  }

  /// Show the effective configuration (after the gains file) in the variables.
  void write_back(const ctl::ControllerConfig& c) {
    string(kAlgorithm) = std::string(ctl::to_string(c.algorithm));
    string(kAntiWindup) = std::string(ctl::to_string(c.settings.anti_windup));
    string(kFractionalMethod) = std::string(ctl::to_string(c.settings.fractional.method));
    real(kFilterTimeConstant) = c.settings.derivative_filter_time_constant_s;
    real(kAntiWindupGain) = c.settings.anti_windup_gain_per_s;
    real(kPredictionHorizon) = c.settings.prediction_horizon_s;
    real(kPredictionFilter) = c.settings.prediction_filter_time_constant_s;
    integer(kMemoryLength) = static_cast<int>(c.settings.fractional.memory_length);
    for (std::size_t a = 0; a < kAxisCount; ++a) {
      real(at(kPidKp, a)) = c.pid[a].kp;
      real(at(kPidKi, a)) = c.pid[a].ki;
      real(at(kPidKd, a)) = c.pid[a].kd;
      real(at(kFopidKp, a)) = c.fopid[a].kp;
      real(at(kFopidKi, a)) = c.fopid[a].ki;
      real(at(kFopidKd, a)) = c.fopid[a].kd;
      real(at(kFopidLambda, a)) = c.fopid[a].lambda;
      real(at(kFopidMu, a)) = c.fopid[a].mu;
      real(at(kFopidKpred, a)) = c.fopid[a].kpred;
      real(at(kPidDeadBand, a)) = c.pid[a].integral_dead_band;
      real(at(kFopidDeadBand, a)) = c.fopid[a].integral_dead_band;
      real(at(kPidUmax, a)) = c.pid_u_max[a];
      real(at(kFopidUmax, a)) = c.fopid_u_max[a];
      real(at(kRatedFlow, a)) = c.flow.rated_flow_m3_s[a];
      integer(at(kFlowPriority, a)) = c.flow.priority[a];
    }
    real(kFlowBudget) = c.flow.budget_m3_s;
  }

  /// (Re)build laws and follower for sample period h. Allocates: only called
  /// at initialisation, on the first step and on state restore.
  void build(double h) {
    ctl::ControllerConfig c = config_from_variables();
    c.settings.sample_period_s = h;
    std::vector<ctl::FollowerAxis> axes;
    std::vector<ctl::AxisLaw> laws;
    for (std::size_t a = 0; a < kAxisCount; ++a) {
      ctl::LoopSettings s = c.settings;
      s.output_min = real(at(kOutputMin, a));
      s.output_max = real(at(kOutputMax, a));
      const std::string name(kAxes[a].name);
      try {
        // The full-command follower is the bound: the valve's whole range.
        if (c.algorithm != ctl::Algorithm::kFullCommand) {
          const double u_max =
              c.algorithm == ctl::Algorithm::kPid ? c.pid_u_max[a] : c.fopid_u_max[a];
          std::tie(s.output_min, s.output_max) =
              ctl::clamp_output_range(s.output_min, s.output_max, u_max);
        }
        if (c.algorithm == ctl::Algorithm::kPid) {
          laws.emplace_back(ctl::Pid(c.pid[a], s));
        } else if (c.algorithm == ctl::Algorithm::kFullCommand) {
          // The stopped axis's band is the axis tolerance.
          laws.emplace_back(ctl::FullCommand(real(at(kTolerance, a)), s.output_min, s.output_max));
        } else {
          laws.emplace_back(ctl::FopidP(c.fopid[a], s));
        }
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument("axis " + name + ": " + e.what());
      }
      axes.push_back({kAxes[a].kind, boolean(at(kAxisEnabled, a)), s.output_min, s.output_max,
                      real(at(kSlewRate, a)), real(at(kTolerance, a))});
    }
    follower_ = std::make_unique<ctl::JointFollower>(std::move(axes), std::move(laws), h,
                                                     real(kPointTimeout), flow_sharing(c));
    if (!string(kTrajectoryFile).empty()) {
      follower_->start_trajectory(ctl::load_trajectory(string(kTrajectoryFile)));
    }
    sample_period_s_ = h;
    applied_gains_ = tunable_gains();
  }

  /// The share-out of the pump among the commands; none for the
  /// full-command follower (the bound is every valve fully open).
  static ctl::FlowSharing flow_sharing(const ctl::ControllerConfig& c) {
    const ctl::FlowSharing& f = c.flow;
    if (!(f.budget_m3_s >= 0) || !std::isfinite(f.budget_m3_s)) {
      throw std::invalid_argument("flow_budget_m3_s must be >= 0 (0 = no sharing), got " +
                                  std::to_string(f.budget_m3_s));
    }
    for (std::size_t a = 0; a < kAxisCount; ++a) {
      const std::string n(kAxes[a].name);
      if (!(f.rated_flow_m3_s[a] >= 0) || !std::isfinite(f.rated_flow_m3_s[a])) {
        throw std::invalid_argument("rated_flow_m3_s." + n + " must be >= 0, got " +
                                    std::to_string(f.rated_flow_m3_s[a]));
      }
      if (f.priority[a] < 1) {
        throw std::invalid_argument("flow_priority." + n +
                                    " must be >= 1 (1 = served first), got " +
                                    std::to_string(f.priority[a]));
      }
    }
    if (f.budget_m3_s == 0 || c.algorithm == ctl::Algorithm::kFullCommand) return {};
    return f;
  }

  [[nodiscard]] std::vector<double> tunable_gains() {
    std::vector<double> g;
    for (fmi2ValueReference block :
         {kPidKp, kPidKi, kPidKd, kFopidKp, kFopidKi, kFopidKd, kFopidKpred}) {
      for (std::size_t a = 0; a < kAxisCount; ++a) g.push_back(real(at(block, a)));
    }
    return g;
  }

  /// Tunable gains changed by the importer between steps take effect now.
  void apply_tunable_gains() {
    bool changed = false;
    std::size_t k = 0;
    for (fmi2ValueReference block :
         {kPidKp, kPidKi, kPidKd, kFopidKp, kFopidKi, kFopidKd, kFopidKpred}) {
      for (std::size_t a = 0; a < kAxisCount; ++a) {
        changed = changed || applied_gains_[k++] != real(at(block, a));
      }
    }
    if (!changed) return;
    std::size_t a = 0;
    for (ctl::AxisLaw& law : follower_->mutable_laws()) {
      if (auto* pid = std::get_if<ctl::Pid>(&law)) {
        pid->set_gains({real(at(kPidKp, a)), real(at(kPidKi, a)), real(at(kPidKd, a)),
                        pid->gains().integral_dead_band});
      } else if (auto* f = std::get_if<ctl::FopidP>(&law)) {
        f->set_gains({real(at(kFopidKp, a)), real(at(kFopidKi, a)), real(at(kFopidKd, a)),
                      f->gains().lambda, f->gains().mu, real(at(kFopidKpred, a)),
                      f->gains().integral_dead_band});
      }
      ++a;
    }
    applied_gains_ = tunable_gains();
  }

  void write_outputs() {
    for (std::size_t a = 0; a < kAxisCount; ++a) {
      const ctl::AxisOutput& o = outputs_[a];
      real(at(kCmd, a)) = o.command;
      real(at(kError, a)) = o.error;
      real(at(kP, a)) = o.terms.proportional;
      real(at(kI, a)) = o.terms.integral;
      real(at(kD, a)) = o.terms.derivative;
      real(at(kPred, a)) = o.terms.prediction;
      set_boolean(at(kSaturated, a), o.saturated);
    }
    set_boolean(kEstopLatched, follower_->estop_latched());
    set_boolean(kTrajectoryDone, follower_->trajectory_done());
    set_boolean(kPointTimedOut, follower_->point_timed_out());
    integer(kWaypointIndex) = static_cast<int>(follower_->waypoint_index());
  }

  std::unique_ptr<ctl::JointFollower> follower_;
  std::array<double, kAxisCount> reference_{};
  std::array<double, kAxisCount> measured_{};
  std::array<ctl::AxisOutput, kAxisCount> outputs_{};
  std::vector<double> applied_gains_;
  double sample_period_s_ = 0;
  bool sample_period_fixed_ = false;
};

Variable tunable(std::string name, fmi2ValueReference vr, double start, std::string unit,
                 std::string description) {
  Variable v = real_parameter(std::move(name), vr, start, std::move(unit), std::move(description),
                              Variability::kTunable);
  v.min = 0;
  return v;
}

std::vector<Variable> variables() {
  std::vector<Variable> v;
  const ctl::PidGains pid;
  const ctl::FopidGains fopid;
  const ctl::LoopSettings settings;
  for (std::size_t a = 0; a < kAxisCount; ++a) {
    const std::string n(kAxes[a].name);
    const std::string u = axis_unit(a);
    v.push_back(real_input("ref." + n, at(kRef, a), 0.0, u, "reference position"));
    v.push_back(real_input("q." + n, at(kQ, a), 0.0, u, "measured position"));
    Variable cmd = real_output("cmd." + n, at(kCmd, a), "1",
                               "drive command, -1..1 = full valve opening either way");
    v.push_back(cmd);
    v.push_back(real_output("error." + n, at(kError, a), u, "ref - q (shortest angle)"));
    v.push_back(real_output("p." + n, at(kP, a), "1", "proportional contribution"));
    v.push_back(real_output("i." + n, at(kI, a), "1", "integral contribution"));
    v.push_back(real_output("d." + n, at(kD, a), "1", "derivative contribution"));
    v.push_back(real_output("pred." + n, at(kPred, a), "1", "predictive contribution (FOPID-P)"));
    v.push_back(Variable{.name = "saturated." + n,
                         .value_reference = at(kSaturated, a),
                         .type = VariableType::kBoolean,
                         .causality = Causality::kOutput,
                         .variability = Variability::kDiscrete,
                         .description = "command limited by saturation or slew rate"});
    v.push_back(tunable("pid.kp." + n, at(kPidKp, a), pid.kp, "1", "PID K_p"));
    v.push_back(tunable("pid.ki." + n, at(kPidKi, a), pid.ki, "1", "PID K_i"));
    v.push_back(tunable("pid.kd." + n, at(kPidKd, a), pid.kd, "1", "PID K_d"));
    v.push_back(tunable("fopid.kp." + n, at(kFopidKp, a), fopid.kp, "1", "FOPID-P K_p"));
    v.push_back(tunable("fopid.ki." + n, at(kFopidKi, a), fopid.ki, "1", "FOPID-P K_i"));
    v.push_back(tunable("fopid.kd." + n, at(kFopidKd, a), fopid.kd, "1", "FOPID-P K_d"));
    v.push_back(
        tunable("fopid.kpred." + n, at(kFopidKpred, a), fopid.kpred, "1", "FOPID-P K_pred"));
    v.push_back(real_parameter("fopid.lambda." + n, at(kFopidLambda, a), fopid.lambda, "1",
                               "FOPID-P integral order (any > 0)"));
    v.push_back(real_parameter("fopid.mu." + n, at(kFopidMu, a), fopid.mu, "1",
                               "FOPID-P derivative order (any > 0)"));
    Variable pid_band = real_parameter("pid.integral_dead_band." + n, at(kPidDeadBand, a), 0.0, u,
                                       "PID integrator dead zone delta (0 = off)");
    pid_band.min = 0;
    v.push_back(pid_band);
    Variable fopid_band = real_parameter("fopid.integral_dead_band." + n, at(kFopidDeadBand, a),
                                         0.0, u, "FOPID-P integral-path dead zone delta (0 = off)");
    fopid_band.min = 0;
    v.push_back(fopid_band);
    v.push_back(real_parameter("pid.u_max." + n, at(kPidUmax, a), 1.0, "1",
                               "PID command clamp u_max (narrows output_min/max), eq. 9"));
    v.push_back(real_parameter("fopid.u_max." + n, at(kFopidUmax, a), 1.0, "1",
                               "FOPID-P command clamp u_max (narrows output_min/max), eq. 9"));
    v.push_back(real_parameter("output_min." + n, at(kOutputMin, a), -1.0, "1", "lowest command"));
    v.push_back(real_parameter("output_max." + n, at(kOutputMax, a), 1.0, "1", "highest command"));
    v.push_back(real_parameter("slew_rate_per_s." + n, at(kSlewRate, a), 0.0, "1/s",
                               "largest command rate, 0 = unlimited"));
    v.push_back(real_parameter("tolerance." + n, at(kTolerance, a), 0.01, u,
                               "waypoint acceptance tolerance"));
    v.push_back(real_parameter("rated_flow_m3_s." + n, at(kRatedFlow, a), kRatedFlowDefaults[a],
                               "m3/s", "the valve's flow at full opening, for flow sharing"));
    v.push_back(integer_parameter("flow_priority." + n, at(kFlowPriority, a), 1,
                                  "flow sharing rank: 1 = served first; equal ranks share"));
    v.push_back(Variable{.name = "enabled." + n,
                         .value_reference = at(kAxisEnabled, a),
                         .type = VariableType::kBoolean,
                         .causality = Causality::kParameter,
                         .variability = Variability::kFixed,
                         .start = kAxes[a].name != "crane",
                         .description = "controlled axis (the crane is held by its brake)"});
  }
  v.push_back(real_parameter("sample_period_s", kSamplePeriod, 0.0, "s",
                             "controller period h; 0 = the communication step"));
  v.push_back(real_parameter("derivative_filter_time_constant_s", kFilterTimeConstant,
                             settings.derivative_filter_time_constant_s, "s", "tau_f, eq. 7"));
  v.push_back(real_parameter("anti_windup_gain_per_s", kAntiWindupGain,
                             settings.anti_windup_gain_per_s, "1/s", "K_aw, eq. 10"));
  v.push_back(real_parameter("prediction_horizon_s", kPredictionHorizon,
                             settings.prediction_horizon_s, "s", "Delta, eq. 13"));
  v.push_back(real_parameter("prediction_filter_time_constant_s", kPredictionFilter,
                             settings.prediction_filter_time_constant_s, "s",
                             "roll-off of the predictive term"));
  v.push_back(real_parameter("oustaloup_band_low_rad_s", kOustaloupLow,
                             settings.fractional.oustaloup.low_rad_s, "rad/s",
                             "Oustaloup lower corner"));
  v.push_back(real_parameter("oustaloup_band_high_rad_s", kOustaloupHigh, 0.0, "rad/s",
                             "Oustaloup upper corner; 0 = 30/h"));
  v.push_back(real_parameter("point_timeout_s", kPointTimeout, 60.0, "s",
                             "time allowed to reach each waypoint"));
  v.push_back(real_parameter("flow_budget_m3_s", kFlowBudget, 0.0, "m3/s",
                             "pump flow shared out among the commands by priority; 0 = off"));
  v.push_back(integer_parameter("memory_length", kMemoryLength,
                                static_cast<int>(settings.fractional.memory_length),
                                "GL/Lubich memory N (samples)"));
  v.push_back(integer_parameter("oustaloup_order", kOustaloupOrder,
                                settings.fractional.oustaloup.order,
                                "Oustaloup N (2N+1 sections)"));
  v.push_back(Variable{.name = "waypoint_index",
                       .value_reference = kWaypointIndex,
                       .type = VariableType::kInteger,
                       .causality = Causality::kOutput,
                       .variability = Variability::kDiscrete,
                       .description = "current waypoint of the trajectory"});
  v.push_back(boolean_input("enable", kEnable, true, "false: zero command, laws reset"));
  v.push_back(boolean_input("estop", kEstop, false, "emergency stop (latched)"));
  v.push_back(boolean_input("estop_reset", kEstopReset, false, "rising edge clears the e-stop"));
  v.push_back(boolean_input("pause", kPause, false, "hold position while true"));
  v.push_back(boolean_input("cancel", kCancel, false, "drop the trajectory and hold"));
  v.push_back(Variable{.name = "derivative_on_measurement",
                       .value_reference = kDerivativeOnMeasurement,
                       .type = VariableType::kBoolean,
                       .causality = Causality::kParameter,
                       .variability = Variability::kFixed,
                       .start = false,
                       .description = "differentiate -q instead of the error"});
  v.push_back(boolean_output("estop_latched", kEstopLatched, "e-stop active"));
  v.push_back(boolean_output("trajectory_done", kTrajectoryDone, "last waypoint reached"));
  v.push_back(boolean_output("point_timed_out", kPointTimedOut, "a waypoint was not reached"));
  v.push_back(string_parameter(
      "algorithm", kAlgorithm, "fopid_p",
      "pid | fopid_p | full_command (full valve toward the set point until reached: a bound)"));
  v.push_back(string_parameter("anti_windup", kAntiWindup, "back_calculation",
                               "none | back_calculation | conditional_integration"));
  v.push_back(string_parameter("fractional_method", kFractionalMethod, "grunwald_letnikov",
                               "grunwald_letnikov | lubich2 | oustaloup"));
  v.push_back(string_parameter(
      "gains_file", kGainsFile, "",
      "YAML gains file overriding these parameters (relative: to the working directory)"));
  v.push_back(string_parameter("trajectory_file", kTrajectoryFile, "",
                               "waypoints (YAML/CSV) to follow point by point instead of ref.*"));
  return v;
}

}  // namespace

const ModelInfo& model_info() {
  static const ModelInfo info(ModelDefinition{
      .model_name = "JointController",
      .model_identifier = "joint_controller",
      .description = "PID / FOPID-P joint-space follower for the telehandler's seven axes",
      .author = "telecosim",
      .version = "1.0",
      .capabilities = {.can_handle_variable_communication_step_size = true,
                       .can_get_and_set_fmu_state = true,
                       .can_serialize_fmu_state = true},
      .default_experiment = {.start_time_s = 0.0, .step_size_s = 0.01},
      .variables = variables()});
  return info;
}

std::unique_ptr<Slave> create_slave(const SlaveContext& context) {
  return std::make_unique<JointController>(context);
}

}  // namespace telecosim::fmu
