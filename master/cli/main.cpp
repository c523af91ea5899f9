/// @file
/// The `telecosim` command: run, validate, inspect, simulate, metrics.

#include <CLI/CLI.hpp>

#include <atomic>
#include <charconv>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

#include "identify_command.hpp"
#include "telecosim/fmu_import/instance.hpp"
#include "telecosim/hardware/can_channel.hpp"
#include "telecosim/hardware/virtual_bus.hpp"
#include "telecosim/hardware/virtual_ecu.hpp"
#include "telecosim/master/cluster.hpp"
#include "telecosim/master/comparison.hpp"
#include "telecosim/master/config.hpp"
#include "telecosim/master/csv_table.hpp"
#include "telecosim/master/execution.hpp"
#include "telecosim/master/frequency_response.hpp"
#include "telecosim/master/metrics.hpp"
#include "telecosim/master/single_fmu.hpp"
#include "telecosim/master/ssp.hpp"
#include "telecosim/master/system.hpp"
#include "telecosim/view/live_server.hpp"
#include "telecosim/view/page.hpp"
#include "tune_command.hpp"

namespace {

using namespace telecosim::master;
namespace fs = std::filesystem;

std::atomic<bool> g_stop{false};

extern "C" void on_signal(int) { g_stop.store(true); }

/// Ctrl-C, kill, a closed terminal or Ctrl-\\ end the current step and keep
/// the results (exit 130), instead of killing the process mid-write.
void stop_on_signals() {
  for (int s : {SIGINT, SIGTERM, SIGHUP, SIGQUIT}) std::signal(s, on_signal);
}

/// `telecosim view`: the runs' page, written next to the first run.
int view_runs(const std::vector<std::string>& results, std::string output, const std::string& urdf,
              const std::string& parameters, std::string title) {
  namespace view = telecosim::view;
  const view::Machine machine = view::machine_from_twin(urdf, parameters);
  std::vector<view::RunTable> runs;
  for (const std::string& r : results) {
    runs.push_back({fs::path(r).filename().string(), r, read_csv(r)});
  }
  if (output.empty()) output = fs::path(results[0]).replace_extension(".html").string();
  if (title.empty()) {
    for (const auto& r : runs) title += (title.empty() ? "" : " vs ") + r.name;
  }
  const std::string html = view::page(runs, machine, title);
  std::ofstream out(output, std::ios::binary);
  out << html;
  out.close();
  if (!out) throw std::runtime_error(output + ": cannot write the page");
  std::printf("%s: %zu run(s), %.1f MB\n", output.c_str(), runs.size(),
              static_cast<double>(html.size()) / 1e6);
  return 0;
}

/// `telecosim ecu`: serve the virtual ECU on a bus until Ctrl-C or until the
/// bus goes away.
int run_ecu(const std::string& bus, const std::string& urdf, const std::string& parameters,
            double step_s, bool real_time, const std::string& payload) {
  namespace hw = telecosim::hardware;
  if (bus.rfind("unix:", 0) != 0) {
    throw std::invalid_argument("--bus '" + bus + "': the virtual ECU serves unix:PATH buses");
  }
  hw::VirtualEcuConfig config;
  config.step_s = step_s;
  config.payload = hw::parse_payload_schedule(payload);
  hw::VirtualEcu ecu(hw::load_twin(urdf, parameters, {0.0, 0.3, 2.0, -0.3, 0.0, 0.0, 1.0}), config);
  hw::CanChannel channel = hw::CanChannel::connect_unix(bus.substr(5));
  stop_on_signals();
  auto send = [&](const std::vector<hw::CanMessage>& frames) {
    for (const hw::CanMessage& m : frames) {
      if (!channel.write(m)) throw hw::CanError("bus " + bus + ": send buffer full");
    }
  };
  send(ecu.boot());
  std::fprintf(stderr, "virtual ECU on %s, %s, %.3f s per step\n", bus.c_str(),
               real_time ? "real time" : "lockstep on SYNC", step_s);
  const auto period = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(step_s));
  auto next_tick = std::chrono::steady_clock::now() + period;
  while (!g_stop.load()) {
    if (channel.wait_readable(std::chrono::milliseconds(real_time ? 1 : 100))) {
      while (auto frame = channel.read()) {
        if (!frame->error_frame) send(ecu.receive(frame->message));
      }
    }
    if (real_time && std::chrono::steady_clock::now() >= next_tick) {
      send(ecu.step());
      next_tick += period;
    }
  }
  std::fprintf(stderr, "virtual ECU stopped: %ld rejected frames, %ld stale cycles\n",
               ecu.rejected_frames(), ecu.stale_cycles());
  return 0;
}

std::string format(const std::optional<double>& v) {
  if (!v) return "n/a";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", *v);
  return buffer;
}

void print_metrics(const std::string& title, const Metrics& m) {
  std::printf("%s\n", title.c_str());
  for (const auto& [name, value] : metric_rows(m)) {
    std::printf("  %-20s %s\n", name.c_str(), format(value).c_str());
  }
}

void write_metrics_json(const fs::path& file,
                        const std::vector<std::pair<std::string, Metrics>>& all) {
  std::ofstream out(file);
  out << "{\n";
  for (std::size_t i = 0; i < all.size(); ++i) {
    out << "  \"" << all[i].first << "\": {";
    const auto rows = metric_rows(all[i].second);
    for (std::size_t k = 0; k < rows.size(); ++k) {
      out << (k ? ", " : "") << "\"" << rows[k].first
          << "\": " << (rows[k].second ? format(rows[k].second) : "null");
    }
    out << "}" << (i + 1 < all.size() ? "," : "") << "\n";
  }
  out << "}\n";
}

void write_metrics_csv(const fs::path& file,
                       const std::vector<std::pair<std::string, Metrics>>& all) {
  std::ofstream out(file);
  out << "signal";
  for (const auto& [name, _] : metric_rows(Metrics{})) out << "," << name;
  out << "\n";
  for (const auto& [signal, m] : all) {
    out << signal;
    for (const auto& [_, value] : metric_rows(m)) out << "," << (value ? format(value) : "");
    out << "\n";
  }
}

/// `--live [ADDR:]PORT`: loopback unless an address is given.
std::pair<std::string, int> live_address(const std::string& text) {
  const auto colon = text.rfind(':');
  const std::string host = colon == std::string::npos ? "127.0.0.1" : text.substr(0, colon);
  const std::string port = colon == std::string::npos ? text : text.substr(colon + 1);
  int p = -1;
  const auto r = std::from_chars(port.data(), port.data() + port.size(), p);
  if (r.ec != std::errc{} || r.ptr != port.data() + port.size() || p < 0 || p > 65535 ||
      host.empty()) {
    throw std::invalid_argument("--live '" + text + "': expected [ADDR:]PORT, PORT 0..65535");
  }
  return {host, p};
}

int run_config(const std::string& path, const std::vector<std::string>& sets,
               std::optional<double> stop_time, const std::string& output,
               std::optional<double> real_time, bool validate_only, const std::string& live = "",
               bool live_wait = false) {
  // Before anything is unpacked: a signal while the FMUs load still leaves
  // through the destructors that remove them.
  stop_on_signals();
  std::unique_ptr<SspPackage> package;  // an .ssp's files, for as long as the run
  Config config = load_system_description(path, package, stop_time);
  for (const std::string& s : sets) apply_override(config, s);
  if (!output.empty()) config.record.file = fs::absolute(output);
  if (config.record.file.empty())
    config.record.file = fs::absolute(config.file.stem().string() + ".csv");
  System system(config);
  for (const std::string& w : system.warnings()) std::fprintf(stderr, "warning: %s\n", w.c_str());
  if (validate_only) {
    std::printf("%s: %zu components, %zu connections, %zu events, %zu recorded variables: OK\n",
                config.file.c_str(), system.components().size(), system.connections().size(),
                config.events.size(), system.recorded().size());
    return 0;
  }
  if (g_stop.load()) {
    std::fprintf(stderr, "interrupted while loading: nothing run\n");
    return 130;
  }
  RunOptions options;
  options.real_time_factor = real_time;
  options.stop = &g_stop;
  // The live view: served from its own threads; the run only hands it rows.
  std::unique_ptr<telecosim::view::LiveServer> viewer;
  RunOptions::RowObserver observer;
  if (!live.empty()) {
    const auto [host, port] = live_address(live);
    viewer = std::make_unique<telecosim::view::LiveServer>(
        host, port,
        telecosim::view::machine_from_twin(TELECOSIM_PLANT_RESOURCES "/telehandler.urdf",
                                           TELECOSIM_PLANT_RESOURCES "/telehandler.yaml"),
        config.file.filename().string());
    observer.columns = [&](const std::vector<std::string>& names,
                           const std::vector<std::string>& units) { viewer->begin(names, units); };
    observer.row = [&](double t, std::span<const double> values, long misses) {
      viewer->row(t, values, misses);
    };
    options.observer = &observer;
    std::fprintf(stderr, "live view on http://%s:%d/\n", host.c_str(), viewer->port());
    if (live_wait) {
      std::fprintf(stderr, "waiting for a viewer to open it\n");
      if (!viewer->wait_for_viewer(g_stop)) {
        std::fprintf(stderr, "interrupted while waiting for a viewer: nothing run\n");
        return 130;
      }
    }
  }
  // Said once the FMUs are initialised: a caller waiting to interrupt the
  // run (or to watch it) knows from this line that it steps.
  options.after_initialisation = [&](System&) {
    std::fprintf(stderr, "initialised: stepping to t = %g s\n", to_seconds(config.stop_time));
  };
  const RunReport report = run(system, options);
  for (const std::string& w : report.warnings) {
    if (std::find(system.warnings().begin(), system.warnings().end(), w) ==
        system.warnings().end()) {
      std::fprintf(stderr, "warning: %s\n", w.c_str());
    }
  }
  const double stepping_s = report.wall_time_s - report.initialisation_time_s;
  std::printf(
      "%lld steps to t = %g s in %.3f s wall (initialisation %.1f ms, then %.3f us/step), "
      "%zu rows in %s\n",
      static_cast<long long>(report.steps), report.end_time_s, report.wall_time_s,
      1e3 * report.initialisation_time_s,
      report.steps ? 1e6 * stepping_s / static_cast<double>(report.steps) : 0.0, report.rows,
      config.record.file.c_str());
  if (real_time) std::printf("deadline misses: %ld\n", report.deadline_misses);
  if (viewer) {
    // Whoever watches gets the rest of the rows and how the run ended.
    viewer->finish(report.ok, report.error);
    viewer->drain(5.0);
  }
  if (!report.ok) {
    std::fprintf(stderr, "error: %s\n", report.error.c_str());
    return 1;
  }
  if (!config.metrics.empty()) {
    const CsvTable table = read_csv(config.record.file);
    const auto all = metrics_of(table, config.metrics);
    for (const auto& [name, m] : all) print_metrics(name, m);
    fs::path json = config.record.file;
    json.replace_extension(".metrics.json");
    write_metrics_json(json, all);
  }
  if (report.interrupted) {
    std::fprintf(stderr, "interrupted: results up to t = %g s kept\n", report.last_row_time_s);
    return 130;
  }
  return 0;
}

/// An .ssp system: its components, parameters, connections and experiment.
int inspect_ssp(const std::string& path) {
  std::unique_ptr<SspPackage> package;
  const Config c = load_system_description(path, package);
  std::printf("%s: SSP system, %zu components, %zu connections, t = %g .. %g s, step %g s\n",
              path.c_str(), c.components.size(), c.connections.size(), to_seconds(c.start_time),
              to_seconds(c.stop_time), to_seconds(c.step_size));
  for (const ComponentConfig& comp : c.components) {
    std::printf("  %s: %s\n", comp.name.c_str(), comp.fmu.filename().c_str());
    for (const ParameterValue& p : comp.parameters)
      std::printf("    %s = %s  (%s)\n", p.name.c_str(), p.text.c_str(), p.origin.str().c_str());
  }
  for (const ConnectionConfig& k : c.connections)
    std::printf("  %s -> %s\n", k.from.c_str(), k.to.c_str());
  return 0;
}

int inspect(const std::string& path, telecosim::fmu_import::Isolation isolation) {
  if (fs::path(path).extension() == ".ssp") return inspect_ssp(path);
  const auto fmu = telecosim::fmu_import::Fmu::load(path, {.isolation = isolation});
  const auto& md = fmu->description();
  const auto& cs = md.co_simulation;
  std::printf("%s (%s), FMI %s Co-Simulation\n  %s %s, generated by %s\n  %s\n",
              md.model_name.c_str(), cs.model_identifier.c_str(), md.fmi_version.c_str(),
              md.fmi_major_version == 3 ? "instantiationToken" : "guid", md.guid.c_str(),
              md.generation_tool.c_str(), md.description.c_str());
  std::printf("  capabilities: variable step %s, get/set state %s, serialize state %s\n",
              cs.can_handle_variable_communication_step_size ? "yes" : "no",
              cs.can_get_and_set_fmu_state ? "yes" : "no",
              cs.can_serialize_fmu_state ? "yes" : "no");
  std::printf("  %-40s %-6s %-8s %-20s %-10s %-8s %s\n", "name", "vr", "type", "causality",
              "variab.", "unit", "start");
  for (const auto& v : md.variables) {
    // FMI 3.0 types as the FMU declares them (the master exchanges them as
    // Real, Integer, Boolean or String).
    const std::string type = v.fmi3_type.empty() ? std::string(to_string(v.type)) : v.fmi3_type;
    std::printf("  %-40s %-6u %-8s %-20s %-10s %-8s %s\n", v.name.c_str(), v.value_reference,
                type.c_str(), std::string(to_string(v.causality)).c_str(),
                std::string(to_string(v.variability)).c_str(), v.unit.c_str(),
                v.start ? v.start->c_str() : "");
  }
  // Terminals, nested ones indented (FMI 3.0 terminalsAndIcons.xml).
  auto print_terminals = [](const auto& self, const auto& terminals, int depth) -> void {
    for (const telecosim::fmu_import::Terminal& t : terminals) {
      std::printf("  %*sterminal %s (%s, %s):", 2 * depth, "", t.name.c_str(), t.kind.c_str(),
                  t.matching_rule.c_str());
      for (const auto& m : t.members) {
        std::printf(" %s=%s", m.member_name.c_str(), m.variable_name.c_str());
      }
      std::printf("\n");
      self(self, t.terminals, depth + 1);
    }
  };
  print_terminals(print_terminals, fmu->terminals(), 0);
  for (const auto& u : md.unexchanged) {
    std::printf("  %-40s %-6u %-8s not exchanged: %s\n", u.name.c_str(), u.value_reference,
                u.fmi3_type.c_str(), u.reason.c_str());
  }
  if (isolation == telecosim::fmu_import::Isolation::kProcess) {
    // The binary was never loaded here: show that it loads and instantiates.
    const telecosim::fmu_import::Instance probe(fmu, md.model_name);
    std::printf("  binary: loads and instantiates in a host process\n");
  }
  return 0;
}

/// `--isolation in_process|process`, the values of a component's `isolation`.
void add_isolation_option(CLI::App* command, telecosim::fmu_import::Isolation& isolation,
                          const std::string& help) {
  command
      ->add_option_function<std::string>(
          "--isolation",
          [&isolation](const std::string& mode) {
            isolation = mode == "process" ? telecosim::fmu_import::Isolation::kProcess
                                          : telecosim::fmu_import::Isolation::kInProcess;
          },
          help)
      ->check(CLI::IsMember({"in_process", "process"}));
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "telecosim: co-simulation of FMI 2.0 Co-Simulation FMUs (twin, controllers, hardware)"};
  app.require_subcommand(1);

  std::string config_path;
  std::vector<std::string> sets;
  std::optional<double> stop_time;
  std::string output;
  std::optional<double> real_time;
  auto* run_cmd = app.add_subcommand("run", "run a YAML-configured co-simulation (docs/config.md)");
  run_cmd->add_option("config", config_path, "the YAML config or an .ssp system")
      ->required()
      ->check(CLI::ExistingFile);
  run_cmd->add_option("--set", sets, "override a parameter: component.variable=value (repeatable)");
  run_cmd->add_option("--stop-time", stop_time, "override simulation.stop_time_s [s]");
  run_cmd->add_option("--output", output, "override record.file (CSV results)");
  run_cmd
      ->add_option("--real-time", real_time,
                   "pace steps to wall-clock time divided by FACTOR; count deadline misses")
      ->expected(0, 1)
      ->default_str("1");
  std::string live;
  run_cmd->add_option("--live", live,
                      "serve a live view of the run at [ADDR:]PORT (loopback; 0: any free port)");
  bool live_wait = false;
  run_cmd->add_flag("--live-wait", live_wait,
                    "with --live: start the run once a browser has opened the view");

  std::string validate_path;
  auto* validate_cmd =
      app.add_subcommand("validate", "check a config and its FMUs without running");
  validate_cmd->add_option("config", validate_path, "the YAML config or an .ssp system")
      ->required();

  std::string export_config, export_output;
  std::vector<std::string> export_sets;
  auto* export_cmd = app.add_subcommand(
      "export-ssp", "write a config as an SSP 1.0 archive for other co-simulation tools");
  export_cmd->add_option("config", export_config, "the YAML config")
      ->required()
      ->check(CLI::ExistingFile);
  export_cmd->add_option("-o,--output", export_output, "the .ssp to write")->required();
  export_cmd->add_option("--set", export_sets,
                         "override a parameter first: component.variable=value (repeatable)");

  std::string fmu_path;
  auto* inspect_cmd = app.add_subcommand(
      "inspect", "list an FMU's variables and capabilities, or an .ssp system's contents");
  inspect_cmd->add_option("fmu", fmu_path, ".fmu file, unpacked directory or .ssp")->required();
  auto inspect_isolation = telecosim::fmu_import::Isolation::kInProcess;
  add_isolation_option(
      inspect_cmd, inspect_isolation,
      "process: never load the binary here; instantiate it once in a host process");

  SingleFmuRun single;
  double single_start = 0, single_stop = 1, single_step = 0.01;
  std::string single_fmu, single_inputs, single_output = "simulate.csv";
  auto* sim_cmd = app.add_subcommand("simulate", "run one FMU alone with inputs from a CSV file");
  sim_cmd->add_option("fmu", single_fmu, "the FMU")->required();
  sim_cmd->add_option("--inputs", single_inputs, "CSV: a 'time' column plus input columns");
  sim_cmd->add_flag("--hold", single.hold, "hold inputs between rows instead of interpolating");
  sim_cmd->add_option("--start-time", single_start, "[s]");
  sim_cmd->add_option("--stop-time", single_stop, "[s]");
  sim_cmd->add_option("--step", single_step, "communication step [s]");
  sim_cmd->add_option("--set", single.assignments, "variable=value before initialisation");
  sim_cmd->add_option("--output", single_output, "CSV of every Real output");
  add_isolation_option(sim_cmd, single.isolation,
                       "process: run the FMU in a host process (a crash becomes an error)");
  sim_cmd
      ->add_option("--call-timeout", single.call_timeout_s,
                   "with --isolation process: longest fmi2 call [s]")
      ->check(CLI::PositiveNumber);

  std::string table_path, ref, meas, cmd, sat, json, csv;
  double band = 0.02;
  auto* metrics_cmd = app.add_subcommand("metrics", "compute tracking metrics from a results CSV");
  metrics_cmd->add_option("results", table_path, "results CSV")->required();
  metrics_cmd->add_option("--ref", ref, "reference column")->required();
  metrics_cmd->add_option("--meas", meas, "measured column")->required();
  metrics_cmd->add_option("--cmd", cmd, "command column (effort, total variation)");
  metrics_cmd->add_option("--sat", sat, "saturation flag column");
  metrics_cmd->add_option("--band", band, "settling band, fraction of the step (default 0.02)");
  metrics_cmd->add_option("--json", json, "write the metrics as JSON");
  metrics_cmd->add_option("--csv", csv, "write the metrics as CSV");

  std::vector<std::string> compare_configs;
  std::string algorithms_text = "pid,fopid_p";
  std::string output_dir = "results";
  std::vector<std::string> compare_sets;
  auto* compare_cmd = app.add_subcommand(
      "compare", "run scenarios once per controller and print a Table-2-style comparison");
  compare_cmd->add_option("configs", compare_configs, "scenario configs (with a 'metrics' section)")
      ->required();
  compare_cmd->add_option(
      "--algorithms", algorithms_text,
      "comma-separated ALGORITHM or ALGORITHM@GAINS_FILE (default pid,fopid_p)");
  compare_cmd->add_option("--set", compare_sets, "override a parameter in every run");
  compare_cmd->add_option("--output-dir", output_dir, "where the result CSVs go (default results)");
  std::vector<std::string> compare_variations;
  int compare_trials = 1;
  unsigned compare_seed = 1;
  compare_cmd->add_option("--vary", compare_variations,
                          "randomise: comp.var[,comp.var...]=LOW:HIGH, one value per trial");
  compare_cmd->add_option("--trials", compare_trials, "runs per algorithm (metrics averaged)");
  compare_cmd->add_option("--seed", compare_seed, "trial k uses seed + k (default 1)");
  int compare_jobs = 0;
  compare_cmd->add_option("--jobs", compare_jobs, "threads (default 0 = every core)");

  telecosim::cli::TuneArguments tune_args;
  auto* tune_cmd = app.add_subcommand(
      "tune", "tune the joint controller's gains on the scenarios, robust to randomised trials");
  tune_cmd->add_option("configs", tune_args.configs, "scenario configs (with a 'metrics' section)")
      ->required()
      ->check(CLI::ExistingFile);
  tune_cmd
      ->add_option("--tuning", tune_args.tuning_file,
                   "a YAML file with the 'tuning' section (instead of one in a config)")
      ->check(CLI::ExistingFile);
  tune_cmd->add_option("--algorithm", tune_args.algorithm,
                       "pid | fopid_p (default: tuning.algorithm)");
  tune_cmd->add_option("--jobs", tune_args.jobs, "threads per process (default 0 = every core)");
  tune_cmd->add_option("--seed", tune_args.seed, "optimiser seed (tuning.optimiser.seed)");
  tune_cmd->add_option("--trials", tune_args.trials, "randomised trials per candidate");
  tune_cmd->add_option("--held-out", tune_args.held_out, "held-out trials for the report");
  tune_cmd->add_option("--generations", tune_args.generations, "global search generations");
  tune_cmd->add_option("--population", tune_args.population, "global search population");
  tune_cmd->add_option("--local-evaluations", tune_args.local_evaluations, "local polish budget");
  tune_cmd->add_option("--output-dir", tune_args.output_dir,
                       "report, convergence (default results/tune)");
  tune_cmd->add_option(
      "--gains-out", tune_args.gains_out,
      "gains YAML to write or update (default <output-dir>/gains_<algorithm>.yaml)");
  tune_cmd->add_option("--set", tune_args.assignments,
                       "comp.var=value in every scenario (e.g. plant.parameter_file=twin.yaml)");
  tune_cmd->add_option("--evaluate", tune_args.evaluate,
                       "only compare ALGORITHM[@GAINS_FILE],... on the held-out trials");

  telecosim::cli::IdentifyArguments id_args;
  id_args.base = TELECOSIM_PLANT_RESOURCES "/telehandler.yaml";
  id_args.twin_fmu = TELECOSIM_FMU_DIR "/telehandler_twin.fmu";
  auto* id_cmd = app.add_subcommand(
      "identify", "identify the twin's parameters from machine logs (replayed open loop)");
  id_cmd->add_option("logs", id_args.logs, "logs to fit (results CSVs or mapped machine CSVs)")
      ->required()
      ->check(CLI::ExistingFile);
  id_cmd->add_option("--held-out", id_args.held_out, "logs only to check the result on")
      ->check(CLI::ExistingFile);
  id_cmd->add_option("--params", id_args.params,
                     "free parameters: AXIS.QUANTITY[=LOW:HIGH],*.QUANTITY,hydraulics.KEY "
                     "(default: speed, stiffnesses, friction, backlash of the excited axes)");
  id_cmd->add_option("--base", id_args.base, "prior twin parameter file (YAML)")
      ->check(CLI::ExistingFile);
  id_cmd->add_option("--twin", id_args.twin_fmu, "telehandler_twin.fmu")->check(CLI::ExistingPath);
  id_cmd->add_option("--columns", id_args.columns, "column map of a foreign log (YAML)")
      ->check(CLI::ExistingFile);
  id_cmd
      ->add_option("--excitation", id_args.excitations,
                   "the scenario of each log (logs, then held-out): checks the log's length")
      ->check(CLI::ExistingFile);
  id_cmd->add_flag("--joint", id_args.joint, "one problem for all parameters (default: per axis)");
  id_cmd->add_option("--jobs", id_args.jobs, "threads per process (default 0 = every core)");
  id_cmd->add_option("--presearch", id_args.presearch, "samples of the bounds box (default 32)");
  id_cmd->add_option("--starts", id_args.starts, "local fits from the best samples (default 2)");
  id_cmd->add_option("--iterations", id_args.iterations, "Ceres iterations per fit (default 30)");
  id_cmd->add_option("--sweeps", id_args.sweeps,
                     "sweeps over the axes, each refitting an axis with the others at their "
                     "identified values (default 2)");
  id_cmd->add_option("--max-relative-error", id_args.max_relative_error,
                     "1-sigma relative error to call a parameter identified (default 0.05)");
  id_cmd->add_option("--robust-scale", id_args.robust_scale,
                     "Huber threshold on error / range (default 0: least squares)");
  id_cmd->add_option("--horizon", id_args.horizon,
                     "fit the replay's drift over this many seconds (default 1; 0: absolute "
                     "positions)");
  id_cmd->add_option("--step", id_args.step,
                     "finite-difference step in ln(parameter) (default 0.03)");
  id_cmd->add_option("--seed", id_args.seed, "pre-search seed (default 1)");
  id_cmd->add_option("--output-dir", id_args.output_dir,
                     "report, replays (default results/identify)");
  id_cmd->add_option("--parameters-out", id_args.parameters_out,
                     "identified parameter file (default <output-dir>/twin_identified.yaml)");

  std::string fr_config, fr_parameter, fr_input, fr_output, fr_frequencies,
      fr_out = "results/bode.csv";
  double fr_settle_periods = 3, fr_periods = 4;
  auto* fr_cmd = app.add_subcommand(
      "freqresp", "closed-loop gain and phase from runs at a set of sine frequencies");
  fr_cmd->add_option("config", fr_config, "a config whose reference is a sine")->required();
  fr_cmd
      ->add_option("--frequency-parameter", fr_parameter,
                   "the sine's frequency parameter, e.g. ref.signal.luff.frequency_hz")
      ->required();
  fr_cmd->add_option("--input", fr_input, "reference variable")->required();
  fr_cmd->add_option("--output", fr_output, "measured variable")->required();
  fr_cmd->add_option("--frequencies", fr_frequencies, "comma-separated [Hz]")->required();
  fr_cmd->add_option("--algorithms", algorithms_text, "comma-separated (default pid,fopid_p)");
  fr_cmd->add_option("--settle-periods", fr_settle_periods, "periods ignored first (default 3)");
  fr_cmd->add_option("--periods", fr_periods, "periods analysed (default 4)");
  fr_cmd->add_option("--out", fr_out, "CSV: algorithm,frequency_hz,gain_db,phase_deg");

  std::string vbus_path;
  telecosim::hardware::FaultInjection vbus_faults;
  auto* vbus_cmd = app.add_subcommand(
      "vbus", "serve a userspace CAN bus on a UNIX socket (relays every frame, like vcan)");
  vbus_cmd->add_option("path", vbus_path, "socket path; clients use bus unix:PATH")->required();
  vbus_cmd->add_option("--drop", vbus_faults.drop_probability, "probability a frame is lost");
  vbus_cmd->add_option("--corrupt", vbus_faults.corrupt_probability,
                       "probability one bit of a frame is flipped");
  vbus_cmd->add_option("--seed", vbus_faults.seed, "seed of the fault injection");
  vbus_cmd
      ->add_option("--faults-after", vbus_faults.faults_after_frames,
                   "relay this many frames intact first (faults after bring-up)")
      ->check(CLI::NonNegativeNumber);
  int vbus_socketcand_port = -1;
  vbus_cmd->add_option("--socketcand", vbus_socketcand_port,
                       "also serve socketcand raw mode on 127.0.0.1:PORT (0 = any free port)");

  std::string ecu_bus;
  std::string ecu_urdf = TELECOSIM_PLANT_RESOURCES "/telehandler.urdf";
  std::string ecu_parameters = TELECOSIM_PLANT_RESOURCES "/telehandler.yaml";
  double ecu_step_s = 0.01;
  bool ecu_real_time = false;
  std::string ecu_payload;
  auto* ecu_cmd = app.add_subcommand(
      "ecu", "the virtual telehandler ECU: the twin behind the CAN protocol (lockstep on SYNC)");
  ecu_cmd->add_option("--bus", ecu_bus, "unix:PATH of a telecosim vbus")->required();
  ecu_cmd->add_option("--urdf", ecu_urdf, "URDF of the machine");
  ecu_cmd->add_option("--parameters", ecu_parameters, "axis parameters (YAML)");
  ecu_cmd->add_option("--step", ecu_step_s, "machine time per SYNC (or per real-time tick) [s]");
  ecu_cmd->add_flag("--real-time", ecu_real_time, "step on the wall clock instead of on SYNC");
  ecu_cmd->add_option("--payload", ecu_payload,
                      "loads the crew hooks on: TIME_S:MASS_KG,... in machine time from the step "
                      "after enabling (in lockstep: the master's time)");

  std::vector<std::string> view_results;
  std::string view_output, view_title;
  std::string view_urdf = TELECOSIM_PLANT_RESOURCES "/telehandler.urdf";
  std::string view_parameters = TELECOSIM_PLANT_RESOURCES "/telehandler.yaml";
  auto* view_cmd = app.add_subcommand(
      "view", "write one self-contained HTML page that replays runs in 3D with their plots");
  view_cmd->add_option("results", view_results, "results CSV (two or more: side by side)")
      ->required()
      ->check(CLI::ExistingFile);
  view_cmd->add_option("-o,--output", view_output, "the page (default: RESULTS with .html)");
  view_cmd->add_option("--urdf", view_urdf, "URDF of the machine")->check(CLI::ExistingFile);
  view_cmd->add_option("--parameters", view_parameters, "twin parameters (the panel's size)")
      ->check(CLI::ExistingFile);
  view_cmd->add_option("--title", view_title, "the page's title");

  CLI11_PARSE(app, argc, argv);
  auto split = [](const std::string& text) {
    std::vector<std::string> parts;
    std::stringstream in(text);
    std::string part;
    while (std::getline(in, part, ',')) {
      if (!part.empty()) parts.push_back(part);
    }
    return parts;
  };
  try {
    if (*run_cmd) {
      if (run_cmd->count("--real-time") && !real_time) real_time = 1.0;
      return run_config(config_path, sets, stop_time, output, real_time, false, live, live_wait);
    }
    if (*validate_cmd) return run_config(validate_path, {}, {}, "", {}, true);
    if (*export_cmd) {
      Config config = load_config(export_config);
      for (const std::string& s : export_sets) apply_override(config, s);
      write_ssp(config, export_output);
      std::printf("%s: %zu components, %zu connection patterns -> %s\n", export_config.c_str(),
                  config.components.size(), config.connections.size(), export_output.c_str());
      return 0;
    }
    if (*vbus_cmd) {
      telecosim::hardware::VirtualBus bus(vbus_path, vbus_faults);
      if (vbus_socketcand_port >= 0) {
        if (vbus_socketcand_port > 65535)
          throw std::invalid_argument("--socketcand " + std::to_string(vbus_socketcand_port) +
                                      ": not a TCP port");
        bus.serve_socketcand(static_cast<std::uint16_t>(vbus_socketcand_port));
        std::fprintf(stderr, "socketcand raw mode on 127.0.0.1:%u (bus name: any)\n",
                     bus.socketcand_port());
      }
      stop_on_signals();
      std::fprintf(stderr, "virtual CAN bus on %s (Ctrl-C to stop)\n", vbus_path.c_str());
      bus.run(g_stop);
      std::fprintf(stderr, "relayed %ld frames, dropped %ld, corrupted %ld\n", bus.relayed(),
                   bus.dropped(), bus.corrupted());
      return 0;
    }
    if (*view_cmd) {
      return view_runs(view_results, view_output, view_urdf, view_parameters, view_title);
    }
    if (*ecu_cmd)
      return run_ecu(ecu_bus, ecu_urdf, ecu_parameters, ecu_step_s, ecu_real_time, ecu_payload);
    if (*compare_cmd) {
      std::vector<fs::path> files(compare_configs.begin(), compare_configs.end());
      std::vector<Variant> variants;
      for (const std::string& v : split(algorithms_text)) variants.push_back(Variant::parse(v));
      fs::create_directories(output_dir);
      ComparisonOptions options{compare_sets, {}, compare_trials, compare_seed, compare_jobs};
      for (const std::string& v : compare_variations)
        options.variations.push_back(Variation::parse(v));
      const auto rows = compare(files, variants, options, output_dir);
      if (Cluster::get().root()) std::printf("%s", format_table(rows, variants).c_str());
      return 0;
    }
    if (*tune_cmd) {
      for (int i = 0; i < argc; ++i)
        tune_args.command_line += (i ? " " : "") + std::string(argv[i]);
      return telecosim::cli::tune_command(tune_args);
    }
    if (*id_cmd) {
      for (int i = 0; i < argc; ++i) id_args.command_line += (i ? " " : "") + std::string(argv[i]);
      return telecosim::cli::identify_command(id_args);
    }
    if (*fr_cmd) {
      const auto algorithms = split(algorithms_text);
      if (fs::path(fr_out).has_parent_path())
        fs::create_directories(fs::path(fr_out).parent_path());
      std::ofstream out(fr_out);
      out << "algorithm,frequency_hz,gain_db,phase_deg\n";
      std::printf("%-10s %12s %10s %10s\n", "algorithm", "f [Hz]", "gain [dB]", "phase [deg]");
      for (const std::string& algorithm : algorithms) {
        for (const std::string& f_text : split(fr_frequencies)) {
          const double f = std::stod(f_text);
          Config config = load_config(fr_config);
          apply_override(config, config.comparison.controller + ".algorithm=" + algorithm);
          apply_override(config, fr_parameter + "=" + f_text);
          config.stop_time = config.start_time + from_seconds((fr_settle_periods + fr_periods) / f);
          config.record.file = fs::absolute(fr_out).parent_path() /
                               ("freqresp_" + algorithm + "_" + f_text + ".csv");
          config.metrics.clear();
          config.record.variables = {fr_input, fr_output};
          System system(config);
          const RunReport report = run(system);
          if (!report.ok) throw std::runtime_error(report.error);
          const CsvTable t = read_csv(config.record.file);
          const FrequencyPoint p =
              estimate_frequency_response(t.column("time"), t.column(fr_input), t.column(fr_output),
                                          f, to_seconds(config.start_time) + fr_settle_periods / f);
          std::printf("%-10s %12g %10.2f %10.1f\n", algorithm.c_str(), f, p.gain_db, p.phase_deg);
          out << algorithm << "," << f << "," << p.gain_db << "," << p.phase_deg << "\n";
        }
      }
      std::printf("wrote %s\n", fr_out.c_str());
      return 0;
    }
    if (*inspect_cmd) return inspect(fmu_path, inspect_isolation);
    if (*sim_cmd) {
      single.fmu = single_fmu;
      single.inputs = single_inputs;
      single.output = single_output;
      single.start_time = from_seconds(single_start);
      single.stop_time = from_seconds(single_stop);
      single.step_size = from_seconds(single_step);
      if (single.step_size.count() <= 0 || single.stop_time <= single.start_time) {
        throw std::invalid_argument("need --step > 0 and --stop-time after --start-time");
      }
      const auto steps = simulate_single(single);
      std::printf("%lld steps, results in %s\n", static_cast<long long>(steps),
                  single_output.c_str());
      return 0;
    }
    if (*metrics_cmd) {
      const CsvTable table = read_csv(table_path);
      const Metrics m = metrics_of(table, MetricsConfig{.reference = ref,
                                                        .measured = meas,
                                                        .command = cmd,
                                                        .saturated = sat,
                                                        .settling_band = band});
      print_metrics(meas + " vs " + ref, m);
      if (!json.empty()) write_metrics_json(json, {{meas, m}});
      if (!csv.empty()) write_metrics_csv(csv, {{meas, m}});
      return 0;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "telecosim: %s\n", e.what());
    return 1;
  }
  return 0;
}
