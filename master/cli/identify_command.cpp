#include "identify_command.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>

#include "telecosim/commissioning/identification.hpp"
#include "telecosim/master/cluster.hpp"
#include "telecosim/master/config.hpp"
#include "telecosim/master/csv_recorder.hpp"

namespace telecosim::cli {
namespace {

namespace fs = std::filesystem;
namespace cm = telecosim::commissioning;
using controller::kAxes;

/// Logged, prior and identified positions of each excited axis, for figures.
void write_replays(const cm::Identifier& identifier, const cm::IdentificationResult& result,
                   const cm::MachineLog& log, const fs::path& file) {
  std::vector<double> prior;
  for (const auto& p : identifier.parameters()) prior.push_back(p.prior);
  const cm::Replay before = identifier.replay(log, prior);
  const cm::Replay after = identifier.replay(log, result.values);
  const auto axes = cm::excited_axes(log);
  std::vector<master::CsvRecorder::Column> columns;
  for (std::size_t a : axes) {
    const std::string axis(kAxes[a].name), unit(kAxes[a].unit);
    columns.push_back({"logged." + axis, unit});
    columns.push_back({"prior." + axis, unit});
    columns.push_back({"identified." + axis, unit});
  }
  master::CsvRecorder out(file, columns);
  std::vector<double> row(columns.size());
  for (std::size_t k = 0; k < log.rows(); ++k) {
    for (std::size_t i = 0; i < axes.size(); ++i) {
      row[3 * i] = log.q[axes[i]][k];
      row[3 * i + 1] = before.q[axes[i]][k];
      row[3 * i + 2] = after.q[axes[i]][k];
    }
    out.write_row(log.time_s[k], row);
  }
  out.close();
}

}  // namespace

int identify_command(const IdentifyArguments& args) {
  const master::Cluster& cluster = master::Cluster::get();
  const std::size_t logs = args.logs.size() + args.held_out.size();
  if (!args.excitations.empty() && args.excitations.size() != logs) {
    throw std::invalid_argument("--excitation: give one scenario per log (" + std::to_string(logs) +
                                " logs, " + std::to_string(args.excitations.size()) +
                                " scenarios)");
  }
  const cm::ColumnMap map =
      args.columns.empty() ? cm::ColumnMap{} : cm::load_column_map(args.columns);
  auto read = [&](const std::string& file, std::size_t index) {
    std::optional<double> duration;
    if (!args.excitations.empty()) {
      const master::Config c = master::load_config(args.excitations[index]);
      duration = master::to_seconds(c.stop_time - c.start_time);
    }
    return cm::read_machine_log(file, map, duration);
  };
  std::vector<cm::MachineLog> fitting, held_out;
  for (std::size_t i = 0; i < args.logs.size(); ++i) fitting.push_back(read(args.logs[i], i));
  for (std::size_t i = 0; i < args.held_out.size(); ++i) {
    held_out.push_back(read(args.held_out[i], args.logs.size() + i));
  }

  cm::TwinParameterFile base(args.base);
  std::vector<cm::FreeParameter> parameters;
  if (args.params.empty()) {
    std::set<std::size_t> excited;
    for (const auto& l : fitting) {
      for (std::size_t a : cm::excited_axes(l)) excited.insert(a);
    }
    for (const auto& p : base.parse_spec(kDefaultIdentifySpec)) {
      if (p.axis && excited.contains(*p.axis)) parameters.push_back(p);
    }
    if (parameters.empty()) {
      throw std::invalid_argument("no log commands an axis (|cmd| > 0.05): nothing to identify");
    }
  } else {
    parameters = base.parse_spec(args.params);
  }

  cm::IdentificationOptions options;
  options.twin_fmu = args.twin_fmu;
  options.jobs = args.jobs;
  options.joint = args.joint;
  if (args.presearch) options.presearch = *args.presearch;
  if (args.starts) options.starts = *args.starts;
  if (args.iterations) options.max_iterations = *args.iterations;
  if (args.sweeps) options.sweeps = *args.sweeps;
  if (args.max_relative_error) options.max_relative_error = *args.max_relative_error;
  if (args.robust_scale) options.robust_scale = *args.robust_scale;
  if (args.horizon) options.horizon_s = *args.horizon;
  if (args.step) options.step = *args.step;
  if (args.seed) options.seed = *args.seed;
  if (cluster.root()) {
    options.progress = [](const std::string& line) {
      std::printf("identify: %s\n", line.c_str());
      std::fflush(stdout);
    };
  }
  cm::Identifier identifier(std::move(base), std::move(parameters), std::move(fitting),
                            std::move(held_out), options);
  const cm::IdentificationResult result = identifier.run();
  if (!cluster.root()) return 0;

  const fs::path dir = args.output_dir;
  fs::create_directories(dir);
  const fs::path out =
      args.parameters_out.empty() ? dir / "twin_identified.yaml" : fs::path(args.parameters_out);
  if (out.has_parent_path()) fs::create_directories(out.parent_path());
  {
    std::ofstream f(out);
    f << "# Identified by: " << args.command_line << "\n"
      << "# (report: " << (dir / "identification.md").string() << ")\n"
      << identifier.base().text_with(identifier.parameters(), result.values);
    if (!f) throw std::runtime_error(out.string() + ": cannot write");
  }
  {
    std::ofstream f(dir / "identification.md");
    f << cm::identification_report(identifier, result, args.command_line);
  }
  for (const auto* set : {&identifier.fitting(), &identifier.held_out()}) {
    for (const auto& log : *set) {
      write_replays(identifier, result, log, dir / ("replay_" + log.file.stem().string() + ".csv"));
    }
  }
  std::printf("\n%-28s %12s %12s %8s  %s\n", "parameter", "prior", "identified", "±1σ", "");
  for (const auto& p : result.parameters) {
    std::printf("%-28s %12.5g %12.5g %7.2f%%  %s\n", p.parameter.name.c_str(), p.parameter.prior,
                p.value, 100 * p.relative_error,
                p.identified ? p.note.c_str() : ("not identified: " + p.note).c_str());
  }
  std::printf("\n%-32s %-10s %-9s %12s %12s\n", "log", "axis", "set", "NRMSE prior", "identified");
  for (const auto& f : result.fits) {
    std::printf("%-32s %-10s %-9s %12.4g %12.4g\n", f.log.filename().string().c_str(),
                std::string(kAxes[f.axis].name).c_str(), f.held_out ? "held out" : "fitting",
                f.nrmse_before, f.nrmse_after);
  }
  std::printf("\n%zu replays in %.1f s; wrote %s, %s\n", result.replays, result.wall_s,
              out.string().c_str(), (dir / "identification.md").string().c_str());
  return 0;
}

}  // namespace telecosim::cli
