#pragma once
/// @file
/// Runs scenarios once per controller algorithm and tabulates the results
/// (`telecosim compare`), in the form of the paper's Table 2.

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "telecosim/master/metrics.hpp"

namespace telecosim::master {

struct ComparisonRun {
  std::string algorithm;
  std::filesystem::path results;
  std::vector<std::pair<std::string, Metrics>> metrics;  ///< per metrics entry
  double iae = 0;  ///< summed over the scenario's metrics entries
  std::optional<double> mean_nrmse_percent;
  std::optional<double> mean_nmae_percent;
};

struct ComparisonRow {
  std::string title;
  std::vector<ComparisonRun> runs;  ///< one per algorithm, in the order given
  std::map<std::string, double> paper;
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
  unsigned seed = 1;  ///< trial k uses seed + k, the same for every algorithm
};

/// Run every config once per algorithm and trial (setting
/// `<controller>.algorithm`), writing `<output_dir>/<stem>_<algorithm>.csv`
/// (`_<trial>` appended when trials > 1); metrics are averaged over trials.
/// @throws std::runtime_error naming the scenario if a run fails or a config
///         has no `metrics`.
[[nodiscard]] std::vector<ComparisonRow> compare(const std::vector<std::filesystem::path>& configs,
                                                 const std::vector<std::string>& algorithms,
                                                 const ComparisonOptions& options,
                                                 const std::filesystem::path& output_dir);

/// The table: per scenario, each algorithm's IAE normalised by the largest
/// IAE of the whole table (the paper's Table 2 is normalised so: its largest
/// entry is 1.000), the improvement of the second algorithm over the first in
/// %, the mean NRMSE and NMAE, and the paper's values where given.
[[nodiscard]] std::string format_table(const std::vector<ComparisonRow>& rows,
                                       const std::vector<std::string>& algorithms);

}  // namespace telecosim::master
