#pragma once
/// @file
/// What `telecosim tune` optimises, and how: the `tuning:` section of a
/// scenario config (docs/config.md, docs/tuning.md), with defaults for every
/// key so that a scenario without the section can be tuned.

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "telecosim/commissioning/sampling.hpp"
#include "telecosim/master/config.hpp"

namespace telecosim::commissioning {

/// Bounds of one free gain; log-scale gains are searched in log10.
struct GainBounds {
  double low = 0;
  double high = 0;
  bool log = true;
  /// The tuned axes on which the gain is free (empty: every one); on the
  /// others it keeps the baseline's value, and those axes are still scored.
  std::vector<std::string> axes;
};

/// Per-axis terms of the objective, each dimensionless (docs/tuning.md):
/// IAE / max(IAE of the full-command follower, error_floor x duration),
/// overshoot / 100 %, settling time / duration, command total variation per
/// second, saturated fraction, limit-cycle amplitude / its threshold; and
/// per scenario, the IAE summed over its scored axes / the same sum of the
/// full-command follower (Table 2's IAE: the metre axes weigh as they do there);
/// per scored axis, how far its IAE / bound IAE exceeds bound_ratio (a hinge,
/// 0 below it: the held-out verdict's "within 1.5x of the bound").
struct ObjectiveWeights {
  double iae = 1;
  double overshoot = 0;
  double settling_time = 0;
  double total_variation = 0.02;  ///< per second: a valve chattering ±1 at 50 Hz costs 4
  double saturated_fraction = 0;
  double limit_cycle = 2;
  double scenario_iae = 0;
  double bound_excess = 0;
};

enum class Risk { kMean, kMeanPlusStd, kCvar };

/// A uniformly drawn value added to the configured value of every named
/// variable (e.g. the twin's `initial.luff` and the reference's
/// `signal.luff.offset`: the whole scenario moved to another configuration).
struct Shift {
  std::vector<std::string> variables;
  double low = 0;
  double high = 0;
  master::Origin origin;
};

/// A uniformly drawn value set on every named variable.
struct Draw {
  std::vector<std::string> variables;
  double low = 0;
  double high = 0;
  master::Origin origin;
};

struct Randomisation {
  int trials = 4;  ///< K draws per candidate (the same K for every candidate)
  unsigned seed = 1;
  /// How the training trials' draws are placed (the held-out ones are
  /// always independent).
  Sampling sampling = Sampling::kIndependent;
  std::vector<Draw> draws;    ///< default: plant.payload_mass_kg in [0, 1000]
  std::vector<Shift> shifts;  ///< default: luff and extension moved by +-0.05 rad / +-0.5 m
  /// Relative spread of the twin's scale.<name> factors: uniform in
  /// [1 - x, 1 + x]. Default friction 0.3, backlash 0.5, stiffness 0.2,
  /// valve_flow 0.1.
  std::map<std::string, double> scales;
  Risk risk = Risk::kCvar;
  double risk_k = 1;         ///< mean + k std
  double cvar_alpha = 0.25;  ///< mean of the worst ceil(alpha K) trials
};

struct OptimiserSettings {
  std::string global = "cmaes";  ///< pagmo2: cmaes | xnes | pso | sade | none
  int generations = 40;
  int population = 12;
  double sigma = 0.15;           ///< CMA-ES / xNES initial step, fraction of each range
  std::string local = "bobyqa";  ///< NLopt: bobyqa | sbplx | cobyla | neldermead | none
  int local_evaluations = 120;
  unsigned seed = 1;
};

struct TuningConfig {
  std::filesystem::path file;  ///< where the section was read (empty: defaults)
  std::string controller = "ctrl";
  std::string plant = "plant";
  std::string algorithm = "fopid_p";  ///< pid | fopid_p
  std::vector<std::string> axes;      ///< default: every axis the controller enables
  /// Free gains (kp, ki, kd, u_max; FOPID-P also lambda, mu, kpred) ->
  /// bounds, per tuned axis. Default per algorithm (docs/tuning.md);
  /// `free_axes` keeps the default gains free on those axes only.
  std::map<std::string, GainBounds> free;
  /// FOPID-P only: every axis starts as the controller's PID (its K_p, K_i,
  /// K_d and u_max with lambda = mu = 1 and K_pred = 0, the same law;
  /// docs/controllers.md), so that a FOPID-P tune goes on from where a PID
  /// tune ended. The gains not free stay the PID's.
  bool start_from_pid = false;
  ObjectiveWeights weights;
  double hold_window_s = 3;             ///< the final window in which a limit cycle is measured
  double limit_cycle_threshold = 1e-3;  ///< rad or m: RMS about the mean that counts as sustained
  double error_floor = 1e-3;            ///< rad or m, normalises an axis that holds still
  double bound_band = 5e-3;  ///< rad or m: the full-command follower drives again beyond it
  double bound_ratio = 1.5;  ///< IAE / bound IAE above which bound_excess counts
  /// Held-out runs hold on this long past their stop time before the
  /// limit-cycle window: a slow settling, or a swinging load's sway that
  /// dies out, is not a sustained cycle; a cycle that builds up slowly is.
  double sustain_s = 30;
  /// Training runs hold on this long past their stop time, the hold window
  /// at the end: an axis that starts to oscillate after the scenario loses.
  double hold_on_s = 5;
  double failure_penalty = 1000;  ///< per scenario whose run fails or faults
  Randomisation randomisation;
  OptimiserSettings optimiser;
  int held_out_trials = 20;
  unsigned held_out_seed = 1001;
  /// "component.variable=value" set in every scenario (`tune --set`), e.g.
  /// the identified twin's parameter_file.
  std::vector<std::string> overrides;
};

/// Defaults for `algorithm`: the free gains and their bounds.
[[nodiscard]] std::map<std::string, GainBounds> default_free_gains(const std::string& algorithm);

/// The smallest population the global optimiser accepts (pagmo2's own
/// limits: 7 for SADE, 5 for the others).
[[nodiscard]] int minimum_population(const std::string& global);

/// The `tuning:` section of `file` (defaults where absent; `algorithm`
/// replaces the section's own when given).
/// @throws master::ConfigError naming file and line: unknown keys (listing
///   the valid ones), an unknown gain, algorithm, risk measure, optimiser or
///   metric weight, empty or reversed bounds, log bounds <= 0, a free gain's
///   axis that is not tuned, trials < 1.
[[nodiscard]] TuningConfig load_tuning_config(const std::filesystem::path& file,
                                              const std::optional<std::string>& algorithm = {});

/// The controller variable of a gain on an axis: pid.kp.luff, fopid.lambda.slew.
[[nodiscard]] std::string gain_variable(const std::string& algorithm, const std::string& gain,
                                        const std::string& axis);

}  // namespace telecosim::commissioning
