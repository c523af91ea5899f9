#include "telecosim/master/comparison.hpp"

#include <algorithm>
#include <cstdio>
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

std::vector<ComparisonRow> compare(const std::vector<std::filesystem::path>& configs,
                                   const std::vector<std::string>& algorithms,
                                   const std::vector<std::string>& overrides,
                                   const std::filesystem::path& output_dir) {
  std::vector<ComparisonRow> rows;
  for (const std::filesystem::path& file : configs) {
    ComparisonRow row;
    for (const std::string& algorithm : algorithms) {
      Config config = load_config(file);
      if (config.metrics.empty()) {
        throw std::runtime_error(file.string() + ": a compared scenario needs a 'metrics' section");
      }
      for (const std::string& s : overrides) apply_override(config, s);
      apply_override(config, config.comparison.controller + ".algorithm=" + algorithm);
      config.record.file =
          std::filesystem::absolute(output_dir) / (file.stem().string() + "_" + algorithm + ".csv");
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
      row.runs.push_back(std::move(r));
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
