#include "telecosim/master/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace telecosim::master {
namespace {

/// Time at which the straight line between samples k-1 and k reaches level.
double crossing(std::span<const double> t, std::span<const double> y, std::size_t k, double level) {
  const double dy = y[k] - y[k - 1];
  if (dy == 0) return t[k];
  return t[k - 1] + (level - y[k - 1]) / dy * (t[k] - t[k - 1]);
}

}  // namespace

Metrics compute_metrics(const MetricsInput& in) {
  const std::size_t n = in.time_s.size();
  if (n < 2 || in.reference.size() != n || in.measured.size() != n ||
      (!in.command.empty() && in.command.size() != n) ||
      (!in.saturated.empty() && in.saturated.size() != n)) {
    throw std::invalid_argument("metrics need at least 2 samples and equally long signals");
  }
  for (std::size_t k = 1; k < n; ++k) {
    if (!(in.time_s[k] > in.time_s[k - 1])) throw std::invalid_argument("time must increase");
  }
  const auto& t = in.time_s;
  const auto& r = in.reference;
  const auto& y = in.measured;
  Metrics m;

  // Step detection.
  std::size_t step = n;
  for (std::size_t k = 1; k < n; ++k) {
    if (r[k] != r[0]) {
      step = k;
      break;
    }
  }
  const double t_step = step < n ? t[step] : t[0];
  const double duration = t[n - 1] - t[0];
  double sum_e2 = 0;
  double sum_abs = 0;
  for (std::size_t k = 1; k < n; ++k) {
    const double dt = t[k] - t[k - 1];
    const double e0 = r[k - 1] - y[k - 1];
    const double e1 = r[k] - y[k];
    m.iae += 0.5 * (std::abs(e0) + std::abs(e1)) * dt;
    m.ise += 0.5 * (e0 * e0 + e1 * e1) * dt;
    m.itae += 0.5 * ((t[k - 1] - t_step) * std::abs(e0) + (t[k] - t_step) * std::abs(e1)) * dt;
    sum_e2 += 0.5 * (e0 * e0 + e1 * e1) * dt;
    sum_abs += 0.5 * (std::abs(e0) + std::abs(e1)) * dt;
  }
  for (std::size_t k = 0; k < n; ++k) m.peak_error = std::max(m.peak_error, std::abs(r[k] - y[k]));
  m.rmse = std::sqrt(sum_e2 / duration);
  m.mae = sum_abs / duration;
  const auto [rmin, rmax] = std::minmax_element(r.begin(), r.end());
  if (*rmax > *rmin) {
    m.nrmse_percent = 100 * m.rmse / (*rmax - *rmin);
    m.nmae_percent = 100 * m.mae / (*rmax - *rmin);
  }
  const std::size_t tail = std::max<std::size_t>(1, n / 20);
  double tail_sum = 0;
  for (std::size_t k = n - tail; k < n; ++k) tail_sum += r[k] - y[k];
  m.steady_state_error = tail_sum / static_cast<double>(tail);

  if (step < n) {
    const double y0 = y[step - 1];
    const double rf = r[n - 1];
    const double delta = rf - y0;
    if (delta != 0) {
      const double sign = delta > 0 ? 1 : -1;
      std::optional<double> t10;
      std::optional<double> t90;
      double peak = 0;
      for (std::size_t k = step; k < n; ++k) {
        const double progress = (y[k] - y0) / delta;
        const double before = (y[k - 1] - y0) / delta;
        if (!t10 && progress >= 0.1 && before < 0.1) t10 = crossing(t, y, k, y0 + 0.1 * delta);
        if (!t90 && progress >= 0.9 && before < 0.9) t90 = crossing(t, y, k, y0 + 0.9 * delta);
        peak = std::max(peak, sign * (y[k] - rf) / std::abs(delta));
      }
      if (t10 && t90) m.rise_time_s = *t90 - *t10;
      m.overshoot_percent = 100 * peak;
      const double band = in.settling_band * std::abs(delta);
      double settled = t_step;
      for (std::size_t k = n - 1; k >= step; --k) {
        if (std::abs(y[k] - rf) > band) {
          // Exit from the band between samples k and k+1.
          if (k + 1 < n) {
            const double level = rf + (y[k] > rf ? band : -band);
            settled = crossing(t, y, k + 1, level);
          } else {
            settled = t[k];
          }
          break;
        }
        if (k == step) break;
      }
      m.settling_time_s = settled - t_step;
    }
  }

  if (!in.command.empty()) {
    double effort = 0;
    double variation = 0;
    for (std::size_t k = 1; k < n; ++k) {
      const double dt = t[k] - t[k - 1];
      effort += 0.5 * (in.command[k - 1] * in.command[k - 1] + in.command[k] * in.command[k]) * dt;
      variation += std::abs(in.command[k] - in.command[k - 1]);
    }
    m.control_effort = effort;
    m.total_variation = variation;
  }
  if (!in.saturated.empty()) {
    double time_saturated = 0;
    for (std::size_t k = 1; k < n; ++k) {
      if (in.saturated[k - 1] != 0) time_saturated += t[k] - t[k - 1];
    }
    m.saturated_fraction = time_saturated / duration;
  }
  return m;
}

std::vector<std::pair<std::string, std::optional<double>>> metric_rows(const Metrics& m) {
  return {{"rise_time_s", m.rise_time_s},
          {"overshoot_percent", m.overshoot_percent},
          {"settling_time_s", m.settling_time_s},
          {"steady_state_error", m.steady_state_error},
          {"iae", m.iae},
          {"ise", m.ise},
          {"itae", m.itae},
          {"rmse", m.rmse},
          {"nrmse_percent", m.nrmse_percent},
          {"mae", m.mae},
          {"nmae_percent", m.nmae_percent},
          {"peak_error", m.peak_error},
          {"control_effort", m.control_effort},
          {"total_variation", m.total_variation},
          {"saturated_fraction", m.saturated_fraction}};
}

Metrics metrics_from_rows(std::span<const std::optional<double>> v) {
  if (v.size() != metric_rows(Metrics{}).size()) {
    throw std::invalid_argument("metrics_from_rows: " + std::to_string(v.size()) + " values");
  }
  auto real = [&](std::size_t k) {
    if (!v[k])
      throw std::invalid_argument("metrics_from_rows: value " + std::to_string(k) + " missing");
    return *v[k];
  };
  // The order of metric_rows above.
  Metrics m;
  m.rise_time_s = v[0];
  m.overshoot_percent = v[1];
  m.settling_time_s = v[2];
  m.steady_state_error = real(3);
  m.iae = real(4);
  m.ise = real(5);
  m.itae = real(6);
  m.rmse = real(7);
  m.nrmse_percent = v[8];
  m.mae = real(9);
  m.nmae_percent = v[10];
  m.peak_error = real(11);
  m.control_effort = v[12];
  m.total_variation = v[13];
  m.saturated_fraction = v[14];
  return m;
}

Metrics metrics_of(const CsvTable& table, const MetricsConfig& entry) {
  MetricsInput in;
  in.time_s = table.column("time");
  in.reference = table.column(entry.reference);
  in.measured = table.column(entry.measured);
  if (!entry.command.empty()) in.command = table.column(entry.command);
  if (!entry.saturated.empty()) in.saturated = table.column(entry.saturated);
  in.settling_band = entry.settling_band;
  return compute_metrics(in);
}

std::vector<std::pair<std::string, Metrics>> metrics_of(const CsvTable& table,
                                                        const std::vector<MetricsConfig>& entries) {
  std::vector<std::pair<std::string, Metrics>> all;
  for (const MetricsConfig& m : entries) all.emplace_back(m.name, metrics_of(table, m));
  return all;
}

}  // namespace telecosim::master
