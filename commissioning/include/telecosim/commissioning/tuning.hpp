#pragma once
/// @file
/// `telecosim tune`: robust tuning of the joint controller's gains on the
/// twin. Each candidate is scored over the same K randomised trials of every
/// scenario (common random numbers: payload, configuration, the twin's
/// friction, backlash, stiffness and valve flow), by a risk measure of a
/// per-trial objective built from the master's metrics (docs/tuning.md).
/// The result is checked on held-out trials the optimiser never saw.

#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "telecosim/commissioning/optimiser.hpp"
#include "telecosim/commissioning/tuning_config.hpp"
#include "telecosim/master/comparison.hpp"
#include "telecosim/master/statistics.hpp"
#include "telecosim/master/trial_engine.hpp"

namespace telecosim::commissioning {

/// One draw of the randomisation: what it sets, per scenario.
using DrawOverrides = std::vector<std::vector<std::string>>;  ///< [scenario] -> overrides

/// Per tuned axis and run, the numbers the objective and the report need.
struct AxisOutcome {
  double iae = 0;
  double overshoot_percent = 0;  ///< 0 when the axis has no step
  double settling_time_s = 0;    ///< 0 when the axis has no step
  double total_variation = 0;
  double saturated_fraction = 0;
  double limit_cycle_rms = 0;  ///< RMS of q about its mean over the final hold window
};

struct RunOutcome {
  bool ok = false;
  std::string error;
  double end_time_s = 0;
  std::vector<AxisOutcome> axes;  ///< per tuned axis
};

class Tuner {
 public:
  /// Loads the scenarios, reads the controller's effective gains (after its
  /// gains file) as the baseline, draws the training and held-out trials and
  /// runs the full-command follower on all of them (the physical bound).
  /// @throws master::ConfigError / std::runtime_error naming the scenario.
  Tuner(const std::vector<std::filesystem::path>& scenarios, TuningConfig config, int jobs = 0);

  /// The free gains as controller variables (e.g. "fopid.kp.luff"), in the
  /// order of the decision vector.
  [[nodiscard]] const std::vector<std::string>& variables() const { return variables_; }
  [[nodiscard]] const std::vector<double>& baseline() const { return baseline_; }
  /// To and from the optimiser's unit box (log10 for log-scale gains).
  [[nodiscard]] std::vector<double> to_unit(const std::vector<double>& gains) const;
  [[nodiscard]] std::vector<double> from_unit(const std::vector<double>& unit) const;

  /// The risk measure over the training trials of `gains` (free gains in
  /// variables() order).
  [[nodiscard]] double objective(const std::vector<double>& gains);
  /// The per-trial objective of each training trial.
  [[nodiscard]] std::vector<double> trial_objectives(const std::vector<double>& gains);

  /// Runs the optimiser; `progress` gets each evaluation.
  [[nodiscard]] Minimum optimise(const std::function<void(const Evaluation&)>& progress = {});

  /// Runs of `overrides` (on top of each held-out draw) on every held-out
  /// trial: [scenario][trial]. Each holds on `sustain_s` past its stop time:
  /// the metrics are those of the scenario, the hold-window RMS is taken at
  /// the end (what is still oscillating then is sustained).
  [[nodiscard]] std::vector<std::vector<RunOutcome>> held_out(
      const std::vector<std::string>& overrides);
  /// The full-command follower on the held-out trials: [scenario][trial].
  [[nodiscard]] const std::vector<std::vector<RunOutcome>>& held_out_bound() const {
    return held_out_bound_;
  }

  /// Overrides that set the controller to `gains` (gains_file cleared, every
  /// other setting kept as the baseline had it).
  [[nodiscard]] std::vector<std::string> gain_overrides(const std::vector<double>& gains) const;
  /// The gains YAML that joint_controller.fmu loads as gains_file: every
  /// axis's gains of the algorithm (tuned ones from `gains`).
  [[nodiscard]] std::string gains_yaml(const std::vector<double>& gains,
                                       const std::string& header) const;
  /// The gains file's flow_sharing section, if the controller shares its
  /// pump flow (flow_budget_m3_s set); "" otherwise.
  [[nodiscard]] std::string flow_sharing_yaml() const;
  /// The controller's value of a parameter where it differs from the FMU's
  /// start value (nullptr where it does not, or there is no such parameter).
  [[nodiscard]] const std::string* changed_setting(const std::string& name) const;

  [[nodiscard]] const TuningConfig& config() const { return config_; }
  [[nodiscard]] const std::vector<master::Config>& scenarios() const { return engine_.scenarios(); }
  [[nodiscard]] master::TrialEngine& engine() { return engine_; }
  /// Per scenario, the indices (into config().axes) of its `metrics` axes.
  [[nodiscard]] const std::vector<std::vector<std::size_t>>& scored_axes() const {
    return scored_axes_;
  }

 private:
  /// Every scenario on every draw with `overrides` on top: [scenario][draw];
  /// each run holding on `hold_on_s` past its stop time (metrics up to it).
  [[nodiscard]] std::vector<std::vector<RunOutcome>> run_draws(
      const std::vector<DrawOverrides>& draws, const std::vector<std::string>& overrides,
      double hold_on_s = 0);
  [[nodiscard]] double trial_objective(std::size_t draw,
                                       const std::vector<std::vector<RunOutcome>>& runs) const;

  TuningConfig config_;
  master::TrialEngine engine_;
  std::vector<GainBounds> bounds_;  ///< of each free variable
  std::vector<std::string> variables_;
  std::vector<double> baseline_;
  std::map<std::string, std::string>
      controller_settings_;                               ///< every controller parameter, read back
  std::map<std::string, std::string> controller_starts_;  ///< their start values
  std::vector<std::string> bound_overrides_;
  std::vector<DrawOverrides> training_;  ///< [draw][scenario] -> overrides
  std::vector<DrawOverrides> testing_;
  std::vector<std::vector<RunOutcome>> training_bound_;  ///< [scenario][draw]
  std::vector<std::vector<RunOutcome>> held_out_bound_;
  std::vector<std::vector<std::size_t>> scored_axes_;
};

/// Held-out comparison of controller variants (e.g. Table 1 vs tuned), per
/// scenario: the summed IAE of its metrics axes per trial, mean ± 95 % CI,
/// the Wilcoxon signed-rank p-value of each variant against the first, the
/// full-command bound, per-axis IAE / bound, and the largest hold-window RMS
/// of each tuned axis, flagged where it is a limit cycle (limit_cycle()).
struct VariantResult {
  std::string label;
  std::vector<std::vector<RunOutcome>> runs;  ///< [scenario][trial]
  /// The same trials with one axis's valve held closed (its control
  /// disabled, the others as the variant): how much that axis oscillates
  /// without its controller, [scenario][trial][axis].
  std::vector<std::vector<std::vector<double>>> closed_valve_rms;
};

/// A sustained limit cycle: the hold-window RMS above the threshold and
/// above 1.5 x what the axis does with its valve closed (a payload swinging
/// on a compliant joint oscillates without any controller; that is not one).
[[nodiscard]] bool limit_cycle(double rms, double closed_valve_rms, double threshold);

[[nodiscard]] std::string held_out_report(Tuner& tuner, const std::vector<VariantResult>& variants,
                                          bool markdown);

/// Evaluate variants (ALGORITHM or ALGORITHM@GAINS_FILE) on the held-out trials.
[[nodiscard]] std::vector<VariantResult> evaluate_variants(
    Tuner& tuner, const std::vector<master::Variant>& variants);

}  // namespace telecosim::commissioning
