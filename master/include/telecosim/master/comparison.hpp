#pragma once
/// @file
/// Runs scenarios once per controller variant and tabulates the results
/// (`telecosim compare`), in the form of the paper's Table 2; with several
/// randomised trials, the mean and its 95 % confidence interval, and a
/// paired Wilcoxon signed-rank test between the first two variants.

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "telecosim/master/metrics.hpp"
#include "telecosim/master/statistics.hpp"

namespace telecosim::master {

/// One controller to compare: `ALGORITHM` or `ALGORITHM@GAINS_FILE` (the
/// gains file replaces the scenario's `gains_file`; the label is
/// "ALGORITHM@STEM").
struct Variant {
  std::string label;
  std::string algorithm;
  std::filesystem::path gains_file;  ///< empty: the scenario's own
  /// @throws std::invalid_argument for an empty algorithm or a missing gains file.
  [[nodiscard]] static Variant parse(const std::string& text);
};

struct ComparisonRun {
  std::string label;
  std::filesystem::path results;                         ///< of the last trial
  std::vector<std::pair<std::string, Metrics>> metrics;  ///< per entry, of the last trial
  double iae = 0;  ///< summed over the scenario's metrics entries, mean over trials
  std::optional<double> mean_nrmse_percent;
  std::optional<double> mean_nmae_percent;
  std::vector<double> trial_iae;  ///< per trial, in trial order
  Summary iae_summary;            ///< of trial_iae
};

struct ComparisonRow {
  std::string title;
  std::vector<ComparisonRun> runs;  ///< one per variant, in the order given
  std::map<std::string, double> paper;
  /// Paired test of the first two variants' trial IAEs (two or more trials).
  std::optional<SignedRankTest> test;
};

/// Randomised initial conditions: every named variable (e.g. the plant's
/// initial position and the reference's offset of one axis) gets the same
/// value, drawn uniformly from [low, high] for each trial.
/// Parsed from "comp.var,comp.var=LOW:HIGH".
struct Variation {
  std::vector<std::string> variables;
  double low = 0;
  double high = 0;
  /// @throws std::invalid_argument for a malformed specification.
  [[nodiscard]] static Variation parse(const std::string& text);
};

struct ComparisonOptions {
  std::vector<std::string> overrides;
  std::vector<Variation> variations;
  int trials = 1;
  unsigned seed = 1;  ///< trial k uses seed + k, the same for every variant
  int jobs = 0;       ///< threads (0 = every core); trials also spread over MPI ranks
};

/// Run every config once per variant and trial (setting
/// `<controller>.algorithm` and, if given, `<controller>.gains_file`),
/// writing `<output_dir>/<stem>_<label>.csv` (`_<trial>` appended when
/// trials > 1, '@' in labels written as '_'); metrics are averaged over trials.
/// @throws std::runtime_error naming the scenario if a run fails or a config
///         has no `metrics`.
[[nodiscard]] std::vector<ComparisonRow> compare(const std::vector<std::filesystem::path>& configs,
                                                 const std::vector<Variant>& variants,
                                                 const ComparisonOptions& options,
                                                 const std::filesystem::path& output_dir);

/// The table: per scenario, each variant's IAE normalised by the largest
/// IAE of the whole table (the paper's Table 2 is normalised so: its largest
/// entry is 1.000), the improvement of the second variant over the first in
/// %, the mean NRMSE and NMAE, and the paper's values where given. With
/// trials, each IAE carries its 95 % confidence half-width and the row the
/// signed-rank p-value.
[[nodiscard]] std::string format_table(const std::vector<ComparisonRow>& rows,
                                       const std::vector<Variant>& variants);

}  // namespace telecosim::master
