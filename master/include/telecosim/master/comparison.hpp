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

/// Run every config once per algorithm (setting `<controller>.algorithm`),
/// writing `<output_dir>/<config stem>_<algorithm>.csv`.
/// @throws std::runtime_error naming the scenario if a run fails or a config
///         has no `metrics`.
[[nodiscard]] std::vector<ComparisonRow> compare(const std::vector<std::filesystem::path>& configs,
                                                 const std::vector<std::string>& algorithms,
                                                 const std::vector<std::string>& overrides,
                                                 const std::filesystem::path& output_dir);

/// The table: per scenario, each algorithm's IAE normalised by the largest
/// IAE of the whole table (the paper's Table 2 is normalised so: its largest
/// entry is 1.000), the improvement of the second algorithm over the first in
/// %, the mean NRMSE and NMAE, and the paper's values where given.
[[nodiscard]] std::string format_table(const std::vector<ComparisonRow>& rows,
                                       const std::vector<std::string>& algorithms);

}  // namespace telecosim::master
