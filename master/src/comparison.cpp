#include "telecosim/master/comparison.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <sstream>
#include <stdexcept>

#include "telecosim/master/trial_engine.hpp"

namespace telecosim::master {
namespace {

std::string cell(const std::optional<double>& v, const char* format = "%.3f") {
  if (!v) return "—";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, format, *v);
  return buffer;
}

/// Metrics cross the trial engine flattened: metric_rows order, NaN = n/a.
std::vector<double> flatten(const std::vector<std::pair<std::string, Metrics>>& all) {
  std::vector<double> values;
  for (const auto& [_, m] : all) {
    for (const auto& [__, v] : metric_rows(m)) values.push_back(v.value_or(std::nan("")));
  }
  return values;
}

Metrics unflatten(const std::vector<double>& values, std::size_t entry) {
  const std::size_t per = metric_rows(Metrics{}).size();
  std::vector<std::optional<double>> rows;
  for (std::size_t k = 0; k < per; ++k) {
    const double v = values.at(entry * per + k);
    rows.push_back(std::isnan(v) ? std::nullopt : std::optional(v));
  }
  return metrics_from_rows(rows);
}

std::string file_label(std::string label) {
  std::replace(label.begin(), label.end(), '@', '_');
  return label;
}

}  // namespace

Variant Variant::parse(const std::string& text) {
  Variant v;
  const std::size_t at = text.find('@');
  v.algorithm = text.substr(0, at);
  if (v.algorithm.empty()) throw std::invalid_argument("variant '" + text + "': no algorithm");
  v.label = v.algorithm;
  if (at != std::string::npos) {
    v.gains_file = std::filesystem::absolute(text.substr(at + 1));
    if (!std::filesystem::is_regular_file(v.gains_file)) {
      throw std::invalid_argument("variant '" + text + "': no gains file " + v.gains_file.string());
    }
    v.label += "@" + v.gains_file.stem().string();
  }
  return v;
}

Variation Variation::parse(const std::string& text) {
  const std::size_t eq = text.find('=');
  const std::size_t colon = eq == std::string::npos ? std::string::npos : text.find(':', eq);
  if (colon == std::string::npos) {
    throw std::invalid_argument("--vary expects comp.var[,comp.var...]=LOW:HIGH, got '" + text +
                                "'");
  }
  Variation v;
  std::stringstream names(text.substr(0, eq));
  for (std::string name; std::getline(names, name, ',');) {
    if (!name.empty()) v.variables.push_back(name);
  }
  try {
    v.low = std::stod(text.substr(eq + 1, colon - eq - 1));
    v.high = std::stod(text.substr(colon + 1));
  } catch (const std::exception&) {
    throw std::invalid_argument("--vary: bad range in '" + text + "'");
  }
  if (v.variables.empty() || !(v.low <= v.high)) {
    throw std::invalid_argument("--vary: need variables and LOW <= HIGH in '" + text + "'");
  }
  return v;
}

std::vector<ComparisonRow> compare(const std::vector<std::filesystem::path>& configs,
                                   const std::vector<Variant>& variants,
                                   const ComparisonOptions& options,
                                   const std::filesystem::path& output_dir) {
  const int trials = std::max(1, options.trials);
  std::vector<Config> scenarios;
  std::vector<ComparisonRow> rows;
  for (const std::filesystem::path& file : configs) {
    Config config = load_config(file);
    if (config.metrics.empty()) {
      throw std::runtime_error(file.string() + ": a compared scenario needs a 'metrics' section");
    }
    for (const std::string& s : options.overrides) apply_override(config, s);
    ComparisonRow row;
    row.title = config.comparison.title;
    row.paper = config.comparison.paper;
    rows.push_back(std::move(row));
    scenarios.push_back(std::move(config));
  }
  // One trial per scenario, variant and draw; draw k is the same for every variant.
  std::vector<Trial> list;
  for (std::size_t s = 0; s < scenarios.size(); ++s) {
    const Config& config = scenarios[s];
    for (const Variant& variant : variants) {
      for (int trial = 0; trial < trials; ++trial) {
        Trial t{s, {}};
        std::mt19937 rng(options.seed + static_cast<unsigned>(trial));
        for (const Variation& v : options.variations) {
          const double value = std::uniform_real_distribution<double>(v.low, v.high)(rng);
          for (const std::string& name : v.variables) {
            t.overrides.push_back(name + "=" + std::to_string(value));
          }
        }
        const std::string& controller = config.comparison.controller;
        t.overrides.push_back(controller + ".algorithm=" + variant.algorithm);
        if (!variant.gains_file.empty()) {
          t.overrides.push_back(controller + ".gains_file=" + variant.gains_file.string());
        }
        const std::string suffix = trials > 1 ? "_" + std::to_string(trial) : "";
        t.results_file =
            std::filesystem::absolute(output_dir) /
            (config.file.stem().string() + "_" + file_label(variant.label) + suffix + ".csv");
        list.push_back(std::move(t));
      }
    }
  }
  TrialEngine engine(
      scenarios,
      [](std::size_t, const Config& config, const CsvTable& table, const RunReport& report) {
        if (!report.ok) return std::vector<double>{};
        return flatten(metrics_of(table, config.metrics));
      },
      options.jobs);
  const std::vector<TrialOutcome> outcomes = engine.run(list);

  std::size_t next = 0;
  for (std::size_t s = 0; s < scenarios.size(); ++s) {
    ComparisonRow& row = rows[s];
    for (const Variant& variant : variants) {
      ComparisonRun run{variant.label, {}, {}, 0, std::nullopt, std::nullopt, {}, {}};
      double nrmse = 0, nmae = 0;
      int normalised = 0;
      for (int trial = 0; trial < trials; ++trial, ++next) {
        const TrialOutcome& o = outcomes[next];
        if (!o.ok) {
          throw std::runtime_error(scenarios[s].file.string() + " with " + variant.label +
                                   (trials > 1 ? " (trial " + std::to_string(trial) + ")" : "") +
                                   ": " + o.error);
        }
        run.metrics.clear();
        double iae = 0;
        for (std::size_t e = 0; e < scenarios[s].metrics.size(); ++e) {
          const Metrics m = unflatten(o.values, e);
          iae += m.iae;
          if (m.nrmse_percent && m.nmae_percent) {
            nrmse += *m.nrmse_percent;
            nmae += *m.nmae_percent;
            ++normalised;
          }
          run.metrics.emplace_back(scenarios[s].metrics[e].name, m);
        }
        run.trial_iae.push_back(iae);
        run.results = list[next].results_file;
      }
      run.iae_summary = summarise(run.trial_iae);
      run.iae = run.iae_summary.mean;
      if (normalised > 0) {
        run.mean_nrmse_percent = nrmse / normalised;
        run.mean_nmae_percent = nmae / normalised;
      }
      row.runs.push_back(std::move(run));
    }
    if (trials > 1 && row.runs.size() >= 2) {
      row.test = wilcoxon_signed_rank(row.runs[0].trial_iae, row.runs[1].trial_iae);
    }
  }
  return rows;
}

std::string format_table(const std::vector<ComparisonRow>& rows,
                         const std::vector<Variant>& variants) {
  double largest = 0;
  bool trials = false;
  for (const ComparisonRow& row : rows) {
    for (const ComparisonRun& r : row.runs) largest = std::max(largest, r.iae);
    trials = trials || row.test.has_value();
  }
  std::string out =
      "normalised IAE (each divided by the largest IAE of this table), mean NRMSE / NMAE [%]\n";
  if (trials) {
    out += "mean over trials ± 95 % confidence half-width; p: Wilcoxon signed-rank, " +
           variants[0].label + " vs " +
           variants[std::min<std::size_t>(1, variants.size() - 1)].label + ", paired trials\n";
  }
  int width = trials ? 16 : 10;
  for (const Variant& v : variants) width = std::max(width, static_cast<int>(v.label.size()));
  char line[512];
  std::snprintf(line, sizeof line, "%-26s", "test");
  out += line;
  for (const Variant& v : variants) {
    std::snprintf(line, sizeof line, " %*s", width, v.label.c_str());
    out += line;
  }
  out += "   imp.(%)";
  if (trials) out += "         p";
  // The paper's values are for its Table 1 gains: columns for those only.
  for (const Variant& v : variants) {
    if (!v.gains_file.empty()) continue;
    std::snprintf(line, sizeof line, " %11s", ("paper " + v.algorithm).c_str());
    out += line;
  }
  out += " paper imp.   NRMSE per variant   NMAE per variant\n";
  for (const ComparisonRow& row : rows) {
    std::snprintf(line, sizeof line, "%-26s", row.title.c_str());
    out += line;
    for (const ComparisonRun& r : row.runs) {
      const double scale = largest > 0 ? 1 / largest : 0.0;
      if (trials) {
        char value[64];
        std::snprintf(value, sizeof value, "%.3f ± %.3f", r.iae * scale,
                      r.iae_summary.half_width * scale);
        std::snprintf(line, sizeof line, " %*s", width + 1, value);  // '±' is two bytes
      } else {
        std::snprintf(line, sizeof line, " %*.3f", width, r.iae * scale);
      }
      out += line;
    }
    std::optional<double> improvement;
    if (row.runs.size() >= 2 && row.runs[0].iae > 0) {
      improvement = 100 * (row.runs[0].iae - row.runs[1].iae) / row.runs[0].iae;
    }
    std::snprintf(line, sizeof line, " %9s", cell(improvement, "%.1f").c_str());
    out += line;
    if (trials) {
      std::snprintf(
          line, sizeof line, " %9s",
          cell(row.test ? std::optional(row.test->p_value) : std::nullopt, "%.2g").c_str());
      out += line;
    }
    std::vector<std::optional<double>> paper;
    for (const Variant& v : variants) {
      if (!v.gains_file.empty()) continue;
      const auto it = row.paper.find(v.algorithm);
      paper.push_back(it == row.paper.end() ? std::nullopt : std::optional(it->second));
      std::snprintf(line, sizeof line, " %11s", cell(paper.back()).c_str());
      out += line;
    }
    std::optional<double> paper_improvement;
    if (paper.size() >= 2 && paper[0] && paper[1] && *paper[0] > 0) {
      paper_improvement = 100 * (*paper[0] - *paper[1]) / *paper[0];
    }
    std::snprintf(line, sizeof line, " %10s  ", cell(paper_improvement, "%.1f").c_str());
    out += line;
    for (const ComparisonRun& r : row.runs) out += " " + cell(r.mean_nrmse_percent, "%.1f");
    out += "  ";
    for (const ComparisonRun& r : row.runs) out += " " + cell(r.mean_nmae_percent, "%.1f");
    out += "\n";
  }
  return out;
}

}  // namespace telecosim::master
