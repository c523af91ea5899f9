#pragma once
/// @file
/// Tracking and step-response metrics of sampled signals (pure functions).

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "telecosim/master/config.hpp"
#include "telecosim/master/csv_table.hpp"

namespace telecosim::master {

struct MetricsInput {
  std::span<const double> time_s;
  std::span<const double> reference;
  std::span<const double> measured;
  std::span<const double> command;    ///< optional (empty)
  std::span<const double> saturated;  ///< optional (empty); nonzero = saturated
  double settling_band = 0.02;        ///< fraction of the step size
};

/// Definitions (e = reference - measured; integrals by the trapezoidal rule
/// over the whole record; "step" = the first change of the reference, from
/// y0 = measured at that instant to the final reference r_f, Delta = r_f - y0):
/// - rise time: between the crossings of y0 + 0.1 Delta and y0 + 0.9 Delta
///   (linear interpolation between samples);
/// - overshoot: max of (y - r_f) / Delta after the step, in %, >= 0;
/// - settling time: from the step to the last exit from |y - r_f| <= band |Delta|;
/// - steady-state error: mean e over the last 5 % of the record;
/// - IAE = int |e|, ISE = int e^2, ITAE = int (t - t_step) |e|;
/// - RMSE = sqrt(mean e^2) and MAE = mean |e| (time-weighted); NRMSE and NMAE
///   divide them by the range of the reference (max - min) and are in %;
/// - peak error = max |e|;
/// - control effort = int u^2, total variation = sum |u_{k+1} - u_k|;
/// - saturated fraction = time-weighted share of samples flagged saturated.
/// Step metrics are nullopt when the reference never changes; normalised
/// ones when its range is 0.
struct Metrics {
  std::optional<double> rise_time_s;
  std::optional<double> overshoot_percent;
  std::optional<double> settling_time_s;
  double steady_state_error = 0;
  double iae = 0;
  double ise = 0;
  double itae = 0;
  double rmse = 0;
  double mae = 0;
  std::optional<double> nrmse_percent;
  std::optional<double> nmae_percent;
  double peak_error = 0;
  std::optional<double> control_effort;
  std::optional<double> total_variation;
  std::optional<double> saturated_fraction;
};

/// @throws std::invalid_argument if the spans differ in length, have fewer
///         than 2 samples, or time does not increase.
[[nodiscard]] Metrics compute_metrics(const MetricsInput& in);

/// Name/value pairs in a fixed order (n/a as nullopt), for tables and files.
[[nodiscard]] std::vector<std::pair<std::string, std::optional<double>>> metric_rows(
    const Metrics& m);

/// The inverse of metric_rows (its values, in its order).
/// @throws std::invalid_argument for the wrong count or a missing value
///         that is never n/a.
[[nodiscard]] Metrics metrics_from_rows(std::span<const std::optional<double>> values);

/// The metrics of one `metrics` entry over a results table (its reference,
/// measured, command and saturated columns).
/// @throws std::invalid_argument naming a missing column.
[[nodiscard]] Metrics metrics_of(const CsvTable& table, const MetricsConfig& entry);

/// Every entry of a config's `metrics` section, in order, by name.
[[nodiscard]] std::vector<std::pair<std::string, Metrics>> metrics_of(
    const CsvTable& table, const std::vector<MetricsConfig>& entries);

}  // namespace telecosim::master
