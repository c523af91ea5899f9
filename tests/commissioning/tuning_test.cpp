#include "telecosim/commissioning/tuning.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "lag_tuning_scenario.hpp"

namespace telecosim::commissioning {
namespace {

namespace fs = std::filesystem;
using namespace telecosim::test;

/// The loop by hand: ZOH lag y+ = u + (y - u) a, a = exp(-h/tau); the
/// controller's command from the inputs of the step it takes (Gauss-Seidel
/// ref, plant, ctrl); IAE by the trapezoidal rule, TV = sum |du|; both
/// divided by the normaliser max(bound IAE, error_floor T) = T.
struct LagRun {
  double iae = 0, tv = 0;
};
LagRun lag_by_hand(double kp, double tau = kTau, double step = kStep, double u_max = 1) {
  const double a = std::exp(-kH / tau);
  double y = 0, u = 0, e_previous = 0, iae = 0, tv = 0;
  const int steps = static_cast<int>(std::lround(kStop / kH));
  for (int n = 0; n < steps; ++n) {
    const double t = (n + 1) * kH;
    const double r = t >= kStepTime ? step : 0.0;
    y = u + (y - u) * a;
    const double e = r - y;
    const double u_next = std::clamp(kp * e, -u_max, u_max);
    iae += 0.5 * kH * (std::abs(e) + std::abs(e_previous));
    tv += std::abs(u_next - u);
    u = u_next;
    e_previous = e;
  }
  return {iae, tv};
}
double objective_by_hand(double kp) {
  const LagRun r = lag_by_hand(kp);
  return r.iae / kStop + kWeight * r.tv / kStop;
}

TEST(Tune, FindsTheOptimumOfAKnownLoop) {
  const fs::path file = lag_scenario("tune_lag.yaml", kTuning);
  Tuner tuner({file}, load_tuning_config(file), 1);
  ASSERT_EQ(tuner.variables(), std::vector<std::string>{"pid.kp.luff"});
  // The objective equals the hand computation at any gain...
  for (double kp : {0.5, 1.7, 2.9}) {
    EXPECT_NEAR(tuner.objective({kp}), objective_by_hand(kp), 1e-9 * objective_by_hand(kp)) << kp;
  }
  // ... and the optimiser finds its minimum (a fine scan of the hand formula).
  double best_kp = 0, best = 1e300;
  for (double kp = 0.1; kp <= 3.0; kp += 1e-4) {
    if (const double j = objective_by_hand(kp); j < best) {
      best = j;
      best_kp = kp;
    }
  }
  ASSERT_GT(best_kp, 0.5);
  ASSERT_LT(best_kp, 2.9);  // interior
  const Minimum m = tuner.optimise();
  const double kp = tuner.from_unit(m.x).at(0);
  EXPECT_NEAR(kp, best_kp, 0.01 * best_kp);
  EXPECT_NEAR(m.value, best, 1e-6 * best);

  // Determinism: the same gains and objective on two threads.
  Tuner two({file}, load_tuning_config(file), 2);
  const Minimum m2 = two.optimise();
  EXPECT_EQ(m2.x, m.x);
  EXPECT_EQ(m2.value, m.value);
  EXPECT_EQ(m2.evaluations, m.evaluations);
}

void replace(std::string& text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  ASSERT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
}

/// Two lags of different speed and step, one P gain each: luff (tau 0.4 s,
/// step 0.3) and extension (tau 0.8 s, step 0.6), both scored; `tuning` is
/// kTuning edited, on the axes [luff, extension].
fs::path two_lags(const std::string& name, std::string tuning) {
  replace(tuning, "axes: [luff]", "axes: [luff, extension]");
  const fs::path file = lag_scenario(name, tuning);
  std::ifstream in(file);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  replace(text, "order: [ref, plant, ctrl]", "order: [ref, plant, lag2, ctrl]");
  replace(text, "connections:",
          "  lag2:\n    fmu: " TELECOSIM_FIRST_ORDER_LAG_FMU
          "\n    parameters: {tau_s: 0.8}\nconnections:\n"
          "  - ref.ref.extension -> ctrl.ref.extension\n"
          "  - ctrl.cmd.extension -> lag2.u\n  - lag2.y -> ctrl.q.extension");
  replace(text, "signal.luff.start_time_s: 0.505}",
          "signal.luff.start_time_s: 0.505, signal.extension.kind: step,\n"
          "                 signal.extension.amplitude: 0.6, signal.extension.start_time_s: "
          "0.505}");
  replace(text, "pid.kd.luff: 0}", "pid.kd.luff: 0, pid.ki.extension: 0, pid.kd.extension: 0}");
  // Scored axes are named by the measured variable's last part.
  replace(text, "measured: plant.y}",
          "measured: ctrl.q.luff}\n"
          "  - {name: extension, reference: ref.ref.extension, measured: ctrl.q.extension}");
  in.close();
  std::ofstream(file) << text;
  return file;
}

/// The scenario term sums IAE over the scored axes before it normalises
/// (Table 2's sum), where the per-axis term normalises each axis.
TEST(Tune, TheScenarioTermSumsTheScoredAxesBeforeNormalising) {
  std::string tuning = kTuning;
  replace(tuning, "weights: {iae: 1,", "weights: {iae: 0.5, scenario_iae: 2,");
  const fs::path file = two_lags("tune_two_lags.yaml", tuning);
  Tuner tuner({file}, load_tuning_config(file), 1);
  ASSERT_EQ(tuner.variables(), (std::vector<std::string>{"pid.kp.luff", "pid.kp.extension"}));
  const LagRun luff = lag_by_hand(1.3), extension = lag_by_hand(0.7, 0.8, 0.6);
  // Normalisers: error_floor 1 x T per axis (the full-command IAE is smaller).
  const double expected = 0.5 * (luff.iae + extension.iae) / kStop +
                          2 * (luff.iae + extension.iae) / (2 * kStop) +
                          kWeight * (luff.tv + extension.tv) / kStop;
  EXPECT_NEAR(tuner.objective({1.3, 0.7}), expected, 1e-9 * expected);
}

/// The bound-excess hinge: per scored axis, w x max(0, IAE / bound - ratio),
/// with the ratio between the two axes' so that one pays and one does not.
TEST(Tune, TheBoundExcessTermPaysOnlyForTheAxisBeyondTheRatio) {
  const LagRun luff = lag_by_hand(1.3), extension = lag_by_hand(0.7, 0.8, 0.6);
  const double l = luff.iae / kStop, e = extension.iae / kStop;  // normaliser: error_floor x T
  ASSERT_NE(l, e);
  char ratio[32];
  std::snprintf(ratio, sizeof ratio, "%.17g", 0.5 * (l + e));
  std::string tuning = kTuning;
  replace(tuning, "weights: {iae: 1,",
          "bound_ratio: " + std::string(ratio) + "\n    weights: {iae: 0.5, bound_excess: 3,");
  const fs::path file = two_lags("tune_two_lags_excess.yaml", tuning);
  Tuner tuner({file}, load_tuning_config(file), 1);
  const double r = std::strtod(ratio, nullptr);
  const double expected =
      0.5 * (l + e) + 3 * std::abs(l - e) / 2 + kWeight * (luff.tv + extension.tv) / kStop;
  EXPECT_NEAR(3 * (std::max(0.0, l - r) + std::max(0.0, e - r)), 3 * std::abs(l - e) / 2, 1e-12);
  EXPECT_NEAR(tuner.objective({1.3, 0.7}), expected, 1e-9 * expected);
}

/// A gain free on some axes only: the others keep the baseline's value
/// (Table 1's K_p = 1) and are scored all the same.
TEST(Tune, AGainFreeOnSomeAxesLeavesTheOthersAtTheBaseline) {
  std::string tuning = kTuning;
  replace(tuning, "free: {kp: {low: 0.1, high: 3.0}}",
          "free: {kp: {low: 0.1, high: 3.0, axes: [extension]}}");
  const fs::path file = two_lags("tune_two_lags_some.yaml", tuning);
  Tuner tuner({file}, load_tuning_config(file), 1);
  ASSERT_EQ(tuner.variables(), std::vector<std::string>{"pid.kp.extension"});
  const LagRun luff = lag_by_hand(1.0), extension = lag_by_hand(0.7, 0.8, 0.6);
  const double expected =
      (luff.iae + extension.iae) / kStop + kWeight * (luff.tv + extension.tv) / kStop;
  EXPECT_NEAR(tuner.objective({0.7}), expected, 1e-9 * expected);
  EXPECT_NEAR(tuner.from_unit(tuner.to_unit({0.7})).at(0), 0.7, 1e-12);
}

/// `free_axes`: the algorithm's default free gains (docs/tuning.md), on those
/// axes only.
TEST(Tune, FreeAxesKeepTheDefaultGainsFreeOnThoseAxesOnly) {
  std::string tuning = kTuning;
  replace(tuning, "free: {kp: {low: 0.1, high: 3.0}}", "free_axes: [extension]");
  const fs::path file = two_lags("tune_two_lags_free_axes.yaml", tuning);
  const TuningConfig config = load_tuning_config(file);
  for (const auto& [gain, bounds] : default_free_gains("pid")) {
    ASSERT_TRUE(config.free.contains(gain)) << gain;
    EXPECT_EQ(config.free.at(gain).low, bounds.low) << gain;
    EXPECT_EQ(config.free.at(gain).high, bounds.high) << gain;
  }
  Tuner tuner({file}, config, 1);
  EXPECT_EQ(tuner.variables(),
            (std::vector<std::string>{"pid.kd.extension", "pid.ki.extension", "pid.kp.extension"}));
}

/// The command clamp as a free gain: the loop by hand with the clamp, and
/// the gains file carries it.
TEST(Tune, TheCommandClampIsAFreeGainTheGainsFileCarries) {
  std::string tuning = kTuning;
  replace(tuning, "free: {kp: {low: 0.1, high: 3.0}}",
          "free: {kp: {low: 0.1, high: 3.0}, u_max: {low: 0.2, high: 1, scale: linear}}");
  const fs::path file = lag_scenario("tune_lag_clamp.yaml", tuning);
  Tuner tuner({file}, load_tuning_config(file), 1);
  ASSERT_EQ(tuner.variables(), (std::vector<std::string>{"pid.kp.luff", "pid.u_max.luff"}));
  const LagRun r = lag_by_hand(2.5, kTau, kStep, 0.4);
  const double expected = r.iae / kStop + kWeight * r.tv / kStop;
  EXPECT_NEAR(tuner.objective({2.5, 0.4}), expected, 1e-9 * expected);
  const std::string yaml = tuner.gains_yaml({2.5, 0.4}, "test");
  EXPECT_NE(yaml.find("luff: {kp: 2.5, ki: 0, kd: 0, u_max: 0.4}"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("slew: {kp: 1, ki: 3, kd: 0.0737}"), std::string::npos) << yaml;
}

/// `start: pid`: the FOPID-P search starts at the PID's gains with integer
/// orders and no prediction, the same law, so it scores as the P loop by hand.
TEST(Tune, AFopidTuneStartedFromThePidScoresAsThePid) {
  std::string tuning = kTuning;
  replace(tuning, "algorithm: pid", "algorithm: fopid_p");
  replace(tuning, "  free: {kp: {low: 0.1, high: 3.0}}\n", "  start: pid\n");
  const fs::path file = lag_scenario("tune_lag_start_pid.yaml", tuning);
  {
    std::ifstream in(file);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    // A dead zone on an axis not tuned: the FOPID-P takes it from the PID.
    replace(text, "pid.ki.luff: 0",
            "pid.kp.luff: 1.7, pid.integral_dead_band.slew: 0.002, pid.ki.luff: 0");
    std::ofstream(file) << text;
  }
  Tuner tuner({file}, load_tuning_config(file), 1);
  ASSERT_EQ(tuner.variables(),
            (std::vector<std::string>{"fopid.kd.luff", "fopid.ki.luff", "fopid.kp.luff",
                                      "fopid.kpred.luff", "fopid.lambda.luff", "fopid.mu.luff"}));
  EXPECT_EQ(tuner.baseline(), (std::vector<double>{0, 0, 1.7, 0, 1, 1}));
  EXPECT_NEAR(tuner.objective(tuner.baseline()), objective_by_hand(1.7),
              1e-9 * objective_by_hand(1.7));
  // The axes not tuned are the PID too (its Table 1 defaults and dead zone),
  // and an axis without one says nothing of it.
  const std::string yaml = tuner.gains_yaml(tuner.baseline(), "test");
  EXPECT_NE(yaml.find("slew: {kp: 1, ki: 3, kd: 0.0737, lambda: 1, mu: 1, kpred: 0, "
                      "integral_dead_band: 0.002}"),
            std::string::npos)
      << yaml;
  EXPECT_NE(yaml.find("fork: {kp: 1, ki: 3, kd: 0.0737, lambda: 1, mu: 1, kpred: 0}"),
            std::string::npos)
      << yaml;
}

TEST(Tune, ACandidateWhoseRunFailsIsScoredAsALoss) {
  std::string fopid = kTuning;
  fopid.replace(fopid.find("algorithm: pid"), 14, "algorithm: fopid_p");
  fopid.replace(fopid.find("kp: {low: 0.1, high: 3.0}"), 25, "lambda: {low: 0.5, high: 1.5}");
  const fs::path file = lag_scenario("tune_lag_fail.yaml", fopid);
  Tuner tuner({file}, load_tuning_config(file), 1);
  // Integral order 0: the FOPID-P refuses it at initialisation, the run
  // fails at t = 0: failure_penalty x (2 - 0).
  EXPECT_DOUBLE_EQ(tuner.objective({0.0}), 2000.0);
  // A run that completes scores what runs score, at most: |e| <= step + 1
  // (the lag's output follows a command within +-1), |du| <= 2 per step.
  const double worst_run = kStep + 1 + kWeight * 2 / kH;
  const double working = tuner.objective({1.0});
  EXPECT_GT(working, 0.0);
  EXPECT_LT(working, worst_run);
  EXPECT_LT(worst_run, 2000.0);  // so a failure can never pass for a run
}

TEST(Tune, TheGainsFileLoadsAndReproducesTheObjective) {
  const fs::path file = lag_scenario("tune_lag_file.yaml", kTuning);
  Tuner tuner({file}, load_tuning_config(file), 1);
  const fs::path gains = fs::temp_directory_path() / "tune_lag_gains.yaml";
  std::ofstream(gains) << tuner.gains_yaml({1.234}, "test");
  const auto results = evaluate_variants(tuner, {master::Variant::parse("pid@" + gains.string())});
  const auto direct = tuner.held_out(tuner.gain_overrides({1.234}));
  ASSERT_EQ(results.at(0).runs.size(), 1u);
  for (std::size_t k = 0; k < direct[0].size(); ++k) {
    ASSERT_TRUE(results[0].runs[0][k].ok) << results[0].runs[0][k].error;
    EXPECT_DOUBLE_EQ(results[0].runs[0][k].axes[0].iae, direct[0][k].axes[0].iae);
  }
}

TEST(LimitCycle, IsWhatTheControllerSustainsBeyondTheClosedValveSway) {
  EXPECT_FALSE(limit_cycle(0.0009, 0.0, 0.001));   // below the threshold
  EXPECT_TRUE(limit_cycle(0.002, 0.0, 0.001));     // the axis is still without control
  EXPECT_FALSE(limit_cycle(0.012, 0.010, 0.001));  // the load sways it anyway
  EXPECT_TRUE(limit_cycle(0.016, 0.010, 0.001));   // the controller makes it 1.6x worse
}

/// The error for a tuning section, which must name file and line.
std::string error_of(const std::string& section) {
  const fs::path file = lag_scenario("tune_bad.yaml", section);
  try {
    (void)load_tuning_config(file);
  } catch (const master::ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST(TuningConfig, BadSectionsNameFileAndLine) {
  // The section starts on line 19 of the scenario file.
  const std::string where = (fs::temp_directory_path() / "tune_bad.yaml").string() + ":";
  EXPECT_NE(error_of("tuning:\n  free: {kq: {low: 1, high: 2}}\n")
                .find(where + "20: unknown fopid_p gain 'kq'"),
            std::string::npos)
      << error_of("tuning:\n  free: {kq: {low: 1, high: 2}}\n");
  EXPECT_NE(error_of("tuning:\n  free:\n    kp: {low: 2, high: 2}\n").find(where + "21:"),
            std::string::npos);
  EXPECT_NE(error_of("tuning:\n  free:\n    kp: {low: 3, high: 2}\n").find("low must be < high"),
            std::string::npos);
  EXPECT_NE(
      error_of("tuning:\n  free:\n    kp: {low: 0, high: 2}\n").find("log scale needs low > 0"),
      std::string::npos);
  const std::string metric = error_of("tuning:\n  objective:\n    weights: {itse: 1}\n");
  EXPECT_NE(metric.find(where + "21: unknown key 'itse'"), std::string::npos) << metric;
  EXPECT_NE(metric.find("iae"), std::string::npos);  // lists the valid ones
  EXPECT_NE(error_of("tuning:\n  algorithm: lqr\n").find(where + "20: unknown algorithm 'lqr'"),
            std::string::npos);
  EXPECT_NE(error_of("tuning:\n  randomisation: {trials: 0}\n").find(where + "20:"),
            std::string::npos);
  EXPECT_NE(error_of("tuning:\n  randomisation: {risk: worst}\n")
                .find(where + "20: unknown risk measure 'worst' (valid: mean, mean_std, cvar)"),
            std::string::npos);
  EXPECT_NE(error_of("tuning:\n  randomisation: {sampling: sobol}\n")
                .find(where + "20: unknown sampling 'sobol' (valid: independent, latin_hypercube)"),
            std::string::npos);
  EXPECT_NE(error_of("tuning:\n  optimiser: {global: simplex}\n").find("unknown global optimiser"),
            std::string::npos);
  const std::string axis =
      error_of("tuning:\n  axes: [luff]\n  free:\n    kp: {low: 1, high: 2, axes: [slew]}\n");
  EXPECT_NE(axis.find(where + "22: 'free.kp': axis 'slew' is not tuned"), std::string::npos)
      << axis;
  EXPECT_NE(error_of("tuning:\n  optimiser: {global: sade, population: 6}\n")
                .find(where + "20: sade needs a population >= 7"),
            std::string::npos);
  const std::string free_axis = error_of("tuning:\n  axes: [luff]\n  free_axes: [slew]\n");
  EXPECT_NE(free_axis.find(where + "21: 'free_axes': axis 'slew' is not tuned"), std::string::npos)
      << free_axis;
  EXPECT_NE(error_of("tuning:\n  algorithm: pid\n  start: pid\n")
                .find(where + "21: 'start: pid' is for tuning the fopid_p (this tune is pid)"),
            std::string::npos);
  EXPECT_NE(error_of("tuning:\n  start: table1\n")
                .find(where + "20: unknown start 'table1' (valid: controller, pid)"),
            std::string::npos);
  const std::string both =
      error_of("tuning:\n  free: {kp: {low: 1, high: 2}}\n  free_axes: [slew]\n");
  EXPECT_NE(both.find(where + "21: 'free_axes' is for the default free gains"), std::string::npos)
      << both;
}

}  // namespace
}  // namespace telecosim::commissioning
