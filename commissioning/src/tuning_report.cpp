#include <algorithm>
#include <cmath>
#include <cstdio>

#include "telecosim/commissioning/tuning.hpp"

namespace telecosim::commissioning {
namespace {

std::string format(const char* f, double a, double b = 0) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, f, a, b);
  return buffer;
}

/// Summed IAE of a scenario's scored axes, per trial (failed runs: NaN).
std::vector<double> scored_iae(const std::vector<RunOutcome>& runs,
                               const std::vector<std::size_t>& axes) {
  std::vector<double> out;
  for (const RunOutcome& r : runs) {
    double sum = 0;
    for (std::size_t a : axes) sum += r.axes[a].iae;
    out.push_back(r.ok ? sum : std::nan(""));
  }
  return out;
}

double mean_of(const std::vector<RunOutcome>& runs, std::size_t axis) {
  double sum = 0;
  for (const RunOutcome& r : runs) sum += r.axes[axis].iae;
  return runs.empty() ? 0 : sum / static_cast<double>(runs.size());
}

}  // namespace

bool limit_cycle(double rms, double closed_valve_rms, double threshold) {
  return rms > threshold && rms > 1.5 * closed_valve_rms;
}

std::vector<VariantResult> evaluate_variants(Tuner& tuner,
                                             const std::vector<master::Variant>& variants) {
  std::vector<VariantResult> results;
  const std::string& controller = tuner.config().controller;
  for (const master::Variant& v : variants) {
    std::vector<std::string> overrides{controller + ".algorithm=" + v.algorithm};
    if (!v.gains_file.empty())
      overrides.push_back(controller + ".gains_file=" + v.gains_file.string());
    VariantResult r{v.label, tuner.held_out(overrides), {}};
    const auto& axes = tuner.config().axes;
    r.closed_valve_rms.assign(
        r.runs.size(), std::vector<std::vector<double>>(tuner.config().held_out_trials,
                                                        std::vector<double>(axes.size(), 0.0)));
    for (std::size_t a = 0; a < axes.size(); ++a) {
      std::vector<std::string> closed = overrides;
      closed.push_back(controller + ".enabled." + axes[a] + "=false");
      const auto runs = tuner.held_out(closed);
      for (std::size_t s = 0; s < runs.size(); ++s) {
        for (std::size_t k = 0; k < runs[s].size(); ++k) {
          r.closed_valve_rms[s][k][a] = runs[s][k].axes[a].limit_cycle_rms;
        }
      }
    }
    results.push_back(std::move(r));
  }
  return results;
}

std::string held_out_report(Tuner& tuner, const std::vector<VariantResult>& variants,
                            bool markdown) {
  const TuningConfig& c = tuner.config();
  std::string out;
  const std::string sep = markdown ? " | " : "  ";
  auto row = [&](const std::vector<std::string>& cells) {
    std::string line = markdown ? "| " : "";
    for (std::size_t i = 0; i < cells.size(); ++i) {
      char buffer[128];
      std::snprintf(buffer, sizeof buffer, markdown ? "%s" : (i == 0 ? "%-24s" : "%20s"),
                    cells[i].c_str());
      line += (i ? sep : "") + std::string(buffer);
    }
    out += line + (markdown ? " |\n" : "\n");
  };
  out += "Held-out trials: " + std::to_string(c.held_out_trials) + " (seed " +
         std::to_string(c.held_out_seed) + ", never seen by the optimiser).\n";
  out +=
      "IAE summed over each scenario's metrics axes: mean ± 95 % CI; p = Wilcoxon signed-rank "
      "against " +
      variants[0].label + " (paired trials).\n";
  out += "bound = the full-command follower (full valve toward the set point, stopped there).\n\n";
  std::vector<std::string> header{"scenario", "bound"};
  for (const VariantResult& v : variants) header.push_back(v.label);
  for (std::size_t i = 1; i < variants.size(); ++i) header.push_back("p " + variants[i].label);
  row(header);
  if (markdown) row(std::vector<std::string>(header.size(), "---"));
  const auto& scenarios = tuner.scenarios();
  for (std::size_t s = 0; s < scenarios.size(); ++s) {
    const auto& axes = tuner.scored_axes()[s];
    std::vector<std::string> cells{scenarios[s].comparison.title};
    const auto bound = scored_iae(tuner.held_out_bound()[s], axes);
    std::vector<double> finite_bound;
    for (double b : bound) {
      if (std::isfinite(b)) finite_bound.push_back(b);
    }
    cells.push_back(finite_bound.empty() ? "failed"
                                         : format("%.4g", master::summarise(finite_bound).mean));
    std::vector<std::vector<double>> iae;
    for (const VariantResult& v : variants) {
      iae.push_back(scored_iae(v.runs[s], axes));
      const auto failed = std::count_if(iae.back().begin(), iae.back().end(),
                                        [](double x) { return !std::isfinite(x); });
      if (failed > 0) {
        cells.push_back(std::to_string(failed) + " failed");
        continue;
      }
      const master::Summary m = master::summarise(iae.back());
      cells.push_back(format("%.4g ± %.2g", m.mean, m.half_width));
    }
    for (std::size_t i = 1; i < variants.size(); ++i) {
      const bool finite =
          std::all_of(iae[i].begin(), iae[i].end(), [](double x) { return std::isfinite(x); }) &&
          std::all_of(iae[0].begin(), iae[0].end(), [](double x) { return std::isfinite(x); });
      cells.push_back(finite ? format("%.2g", master::wilcoxon_signed_rank(iae[0], iae[i]).p_value)
                             : "—");
    }
    row(cells);
  }
  out +=
      "\nPer axis: mean IAE / mean bound IAE; the largest RMS of q about its mean over the "
      "final " +
      format("%g", c.hold_window_s) +
      " s of any trial, and in brackets the same "
      "with that axis's valve closed; LC = a sustained limit cycle (RMS > " +
      format("%g", c.limit_cycle_threshold) +
      " and > 1.5 x the closed-valve RMS of the "
      "same trial).\n\n";
  std::vector<std::string> axis_header{"scenario / axis"};
  for (const VariantResult& v : variants) {
    axis_header.push_back(v.label + " IAE/bound");
    axis_header.push_back(v.label + " LC RMS");
  }
  row(axis_header);
  if (markdown) row(std::vector<std::string>(axis_header.size(), "---"));
  for (std::size_t s = 0; s < scenarios.size(); ++s) {
    for (std::size_t a = 0; a < c.axes.size(); ++a) {
      const bool scored = std::find(tuner.scored_axes()[s].begin(), tuner.scored_axes()[s].end(),
                                    a) != tuner.scored_axes()[s].end();
      std::vector<std::string> cells{scenarios[s].comparison.title + " / " + c.axes[a]};
      const double bound = mean_of(tuner.held_out_bound()[s], a);
      for (const VariantResult& v : variants) {
        cells.push_back(scored && bound > 0 ? format("%.2f", mean_of(v.runs[s], a) / bound) : "—");
        double worst = 0, worst_closed = 0;
        bool cycling = false;
        for (std::size_t k = 0; k < v.runs[s].size(); ++k) {
          const double rms = v.runs[s][k].axes[a].limit_cycle_rms;
          const double closed = v.closed_valve_rms.empty() ? 0.0 : v.closed_valve_rms[s][k][a];
          worst = std::max(worst, rms);
          worst_closed = std::max(worst_closed, closed);
          cycling = cycling || limit_cycle(rms, closed, c.limit_cycle_threshold);
        }
        cells.push_back(format("%.2g", worst) + " (" + format("%.2g", worst_closed) + ")" +
                        (cycling ? " LC" : ""));
      }
      row(cells);
    }
  }
  return out;
}

}  // namespace telecosim::commissioning
