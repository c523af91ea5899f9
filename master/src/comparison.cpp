#include "telecosim/master/comparison.hpp"

#include <algorithm>
#include <cstdio>
#include <random>
#include <sstream>
#include <stdexcept>

#include "telecosim/master/csv_table.hpp"
#include "telecosim/master/execution.hpp"

namespace telecosim::master {
namespace {

std::string cell(const std::optional<double>& v, const char* format = "%.3f") {
  if (!v) return "—";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, format, *v);
  return buffer;
}

}  // namespace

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

namespace {

/// One run of one scenario with one algorithm.
ComparisonRun run_once(const std::filesystem::path& file, const std::string& algorithm,
                       const ComparisonOptions& options, int trial,
                       const std::filesystem::path& output_dir, ComparisonRow& row) {
  Config config = load_config(file);
  if (config.metrics.empty()) {
    throw std::runtime_error(file.string() + ": a compared scenario needs a 'metrics' section");
  }
  for (const std::string& s : options.overrides) apply_override(config, s);
  std::mt19937 rng(options.seed + static_cast<unsigned>(trial));
  for (const Variation& v : options.variations) {
    const double value = std::uniform_real_distribution<double>(v.low, v.high)(rng);
    for (const std::string& name : v.variables) {
      apply_override(config, name + "=" + std::to_string(value));
    }
  }
  apply_override(config, config.comparison.controller + ".algorithm=" + algorithm);
  const std::string suffix = options.trials > 1 ? "_" + std::to_string(trial) : "";
  config.record.file = std::filesystem::absolute(output_dir) /
                       (file.stem().string() + "_" + algorithm + suffix + ".csv");
  row.title = config.comparison.title;
  row.paper = config.comparison.paper;
  System system(config);
  const RunReport report = run(system);
  if (!report.ok) {
    throw std::runtime_error(file.string() + " with " + algorithm + ": " + report.error);
  }
  ComparisonRun r{algorithm, config.record.file, {}, 0, std::nullopt, std::nullopt};
  const CsvTable table = read_csv(config.record.file);
  double nrmse = 0, nmae = 0;
  int normalised = 0;
  for (const MetricsConfig& m : config.metrics) {
    MetricsInput in;
    in.time_s = table.column("time");
    in.reference = table.column(m.reference);
    in.measured = table.column(m.measured);
    if (!m.command.empty()) in.command = table.column(m.command);
    if (!m.saturated.empty()) in.saturated = table.column(m.saturated);
    in.settling_band = m.settling_band;
    const Metrics metrics = compute_metrics(in);
    r.iae += metrics.iae;
    if (metrics.nrmse_percent && metrics.nmae_percent) {
      nrmse += *metrics.nrmse_percent;
      nmae += *metrics.nmae_percent;
      ++normalised;
    }
    r.metrics.emplace_back(m.name, metrics);
  }
  if (normalised > 0) {
    r.mean_nrmse_percent = nrmse / normalised;
    r.mean_nmae_percent = nmae / normalised;
  }
  return r;
}

}  // namespace

std::vector<ComparisonRow> compare(const std::vector<std::filesystem::path>& configs,
                                   const std::vector<std::string>& algorithms,
                                   const ComparisonOptions& options,
                                   const std::filesystem::path& output_dir) {
  const int trials = std::max(1, options.trials);
  std::vector<ComparisonRow> rows;
  for (const std::filesystem::path& file : configs) {
    ComparisonRow row;
    for (const std::string& algorithm : algorithms) {
      // Averages over the trials; the last trial's per-axis metrics are kept.
      ComparisonRun mean{algorithm, {}, {}, 0, std::nullopt, std::nullopt};
      double nrmse = 0, nmae = 0;
      int normalised = 0;
      for (int trial = 0; trial < trials; ++trial) {
        ComparisonRun r = run_once(file, algorithm, options, trial, output_dir, row);
        mean.iae += r.iae / trials;
        if (r.mean_nrmse_percent && r.mean_nmae_percent) {
          nrmse += *r.mean_nrmse_percent;
          nmae += *r.mean_nmae_percent;
          ++normalised;
        }
        mean.results = r.results;
        mean.metrics = std::move(r.metrics);
      }
      if (normalised > 0) {
        mean.mean_nrmse_percent = nrmse / normalised;
        mean.mean_nmae_percent = nmae / normalised;
      }
      row.runs.push_back(std::move(mean));
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

std::string format_table(const std::vector<ComparisonRow>& rows,
                         const std::vector<std::string>& algorithms) {
  double largest = 0;
  for (const ComparisonRow& row : rows) {
    for (const ComparisonRun& r : row.runs) largest = std::max(largest, r.iae);
  }
  std::string out =
      "normalised IAE (each divided by the largest IAE of this table), mean NRMSE / NMAE [%]\n";
  char line[512];
  std::snprintf(line, sizeof line, "%-26s", "test");
  out += line;
  for (const std::string& a : algorithms) {
    std::snprintf(line, sizeof line, " %10s", a.c_str());
    out += line;
  }
  out += "   imp.(%)";
  for (const std::string& a : algorithms) {
    std::snprintf(line, sizeof line, " %11s", ("paper " + a).c_str());
    out += line;
  }
  out += " paper imp.   NRMSE per algorithm   NMAE per algorithm\n";
  for (const ComparisonRow& row : rows) {
    std::snprintf(line, sizeof line, "%-26s", row.title.c_str());
    out += line;
    for (const ComparisonRun& r : row.runs) {
      std::snprintf(line, sizeof line, " %10.3f", largest > 0 ? r.iae / largest : 0.0);
      out += line;
    }
    std::optional<double> improvement;
    if (row.runs.size() >= 2 && row.runs[0].iae > 0) {
      improvement = 100 * (row.runs[0].iae - row.runs[1].iae) / row.runs[0].iae;
    }
    std::snprintf(line, sizeof line, " %9s", cell(improvement, "%.1f").c_str());
    out += line;
    std::vector<std::optional<double>> paper;
    for (const std::string& a : algorithms) {
      const auto it = row.paper.find(a);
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
