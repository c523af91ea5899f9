// The telecosim executable end to end: exit codes, messages, files, signals.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <thread>

#include "lag_tuning_scenario.hpp"
#include "master_test_util.hpp"
#include "telecosim/master/csv_table.hpp"

extern char** environ;

namespace telecosim::master {
namespace {

using test::TempDir;
using ::testing::HasSubstr;
using ::testing::Not;

struct Result {
  int exit_code;
  std::string output;
};

/// Run telecosim with `args`, capturing stdout and stderr together.
Result telecosim(const std::vector<std::string>& args, const TempDir& dir) {
  const auto log = dir.path() / "out.txt";
  std::string command = std::string(TELECOSIM_EXECUTABLE);
  for (const std::string& a : args) command += " '" + a + "'";
  command += " > '" + log.string() + "' 2>&1";
  const int status = std::system(command.c_str());
  std::ifstream in(log);
  return {WEXITSTATUS(status), std::string((std::istreambuf_iterator<char>(in)), {})};
}

std::string lag_config(double stop, const std::string& extra = "") {
  return "simulation: {stop_time_s: " + std::to_string(stop) +
         ", step_size_s: 0.001}\n"
         "components:\n  a:\n    fmu: " +
         test::lag() +
         "\n    parameters: {u: 1}\n"
         "record: {file: r.csv, variables: [a.y, a.u, a.step_count]}\n" +
         extra;
}

TEST(Cli, RunsAConfigAndPrintsMetrics) {
  TempDir dir;
  const auto config =
      dir.write("c.yaml", lag_config(2.0, "metrics:\n  - {reference: a.u, measured: a.y}\n"));
  const Result r = telecosim({"run", config.string(), "--set", "a.tau_s=0.2"}, dir);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("2000 steps to t = 2 s"));
  EXPECT_THAT(r.output, HasSubstr("steady_state_error"));
  const CsvTable t = read_csv(dir.path() / "r.csv");
  EXPECT_NEAR(t.column("a.y").back(), 1 - std::exp(-2.0 / 0.2), 1e-12);  // the --set took effect
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "r.metrics.json"));
}

TEST(Cli, BadConfigsExitNonZeroNamingFileAndLineWithoutAResultsFile) {
  TempDir dir;
  const auto config = dir.write("bad.yaml", lag_config(1.0, "connections:\n  - a.yy -> a.u\n"));
  const Result r = telecosim({"run", config.string()}, dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(
      r.output,
      HasSubstr(
          "bad.yaml:8: component 'a' (FirstOrderLag) has no variable 'yy' (did you mean 'y'?)"));
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "r.csv"));
  const Result v = telecosim({"validate", config.string()}, dir);
  EXPECT_EQ(v.exit_code, 1);
  const Result missing = telecosim({"run", (dir.path() / "nope.yaml").string()}, dir);
  EXPECT_NE(missing.exit_code, 0);
}

/// `telecosim ARGS` with stderr on a pipe, read up to the line saying the
/// run steps (explicit readiness: no sleeping, no polling files).
struct Spawned {
  pid_t pid = 0;
  FILE* err = nullptr;
  std::string log;
  Spawned(std::vector<std::string> args) {
    args.insert(args.begin(), TELECOSIM_EXECUTABLE);
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    int fds[2];
    EXPECT_EQ(pipe(fds), 0);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_adddup2(&actions, fds[1], 2);
    posix_spawn_file_actions_addclose(&actions, fds[0]);
    EXPECT_EQ(posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ), 0);
    posix_spawn_file_actions_destroy(&actions);
    close(fds[1]);
    err = fdopen(fds[0], "r");
  }
  /// Read stderr until a line containing `text` (false at its end).
  bool until(const std::string& text) {
    char line[4096];
    while (std::fgets(line, sizeof line, err) != nullptr) {
      log += line;
      if (std::string(line).find(text) != std::string::npos) return true;
    }
    return false;
  }
  /// The exit code (-1 if killed by a signal), the rest of stderr read.
  int wait() {
    (void)until("\x01never");
    std::fclose(err);
    int status = 0;
    waitpid(pid, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
};

TEST(Cli, SignalsEndTheRunWithEveryCompletedStepKept) {
  // SIGINT, SIGTERM, SIGHUP, SIGQUIT alike: the step ends, the CSV is whole,
  // exit 130, and the message gives the last row's time exactly (with
  // decimation the last step's time is usually later).
  for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGQUIT}) {
    SCOPED_TRACE(sig);
    TempDir dir;
    const auto config = dir.write(
        "long.yaml",
        lag_config(1e6).replace(lag_config(1e6).find("record: {"), 9, "record: {decimation: 7, "));
    const std::string out = (dir.path() / "r.csv").string();
    Spawned run({"run", config.string(), "--output", out});
    ASSERT_TRUE(run.until("initialised: stepping")) << run.log;
    kill(run.pid, sig);
    EXPECT_EQ(run.wait(), 130) << run.log;
    const CsvTable t = read_csv(out);  // throws on a torn row
    ASSERT_GE(t.rows(), 1u);           // the signal may come before the first step: the initial row
    // Rows are every 7th step: the step count output says so.
    const auto& steps = t.column("a.step_count");
    for (std::size_t k = 0; k < steps.size(); ++k) ASSERT_EQ(steps[k], 7.0 * k);
    char expected[64];
    std::snprintf(expected, sizeof expected, "results up to t = %g s kept",
                  t.column("time").back());
    EXPECT_THAT(run.log, HasSubstr(expected));
  }
}

TEST(Cli, RealTimePacingWakesForASignal) {
  // One step of 1 ms paced at 1e-7 x real time lasts 10^4 s: only a pacing
  // that wakes for the signal ends this test (else ctest's time-out does).
  TempDir dir;
  const auto config = dir.write("slow.yaml", lag_config(1.0));
  Spawned run(
      {"run", config.string(), "--output", (dir.path() / "r.csv").string(), "--real-time", "1e-7"});
  ASSERT_TRUE(run.until("initialised: stepping")) << run.log;
  kill(run.pid, SIGINT);
  EXPECT_EQ(run.wait(), 130) << run.log;
}

TEST(Cli, ExportsAnSspAndRunsItWithTheSameResults) {
  TempDir dir;
  const auto config = dir.write("c.yaml", lag_config(1.0));
  const std::string ssp = (dir.path() / "lag.ssp").string();
  Result r = telecosim({"export-ssp", config.string(), "-o", ssp, "--set", "a.tau_s=0.25"}, dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = telecosim({"inspect", ssp}, dir);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("SSP system, 1 components, 0 connections, t = 0 .. 1 s"));
  EXPECT_THAT(r.output, HasSubstr("tau_s = 0.25  (" + ssp + "/resources/a.ssv:"));
  r = telecosim({"validate", ssp}, dir);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  // The record file of the annotation, relative to the .ssp: r.csv next to it.
  r = telecosim({"run", ssp, "--stop-time", "0.5"}, dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const CsvTable t = read_csv(dir.path() / "r.csv");
  EXPECT_EQ(t.rows(), 501u);
  EXPECT_NEAR(t.column("a.y").back(), 1 - std::exp(-0.5 / 0.25), 1e-12);  // the exported --set
  r = telecosim({"run", (dir.path() / "missing.ssp").string()}, dir);
  EXPECT_NE(r.exit_code, 0);
}

TEST(Cli, AResultsFileTheDiskRefusesStopsTheRunWithAnError) {
  // /dev/full: every write fails with ENOSPC, as on a full disk.
  TempDir dir;
  const auto config = dir.write("c.yaml", lag_config(0.5));
  Result r = telecosim({"run", config.string(), "--output", "/dev/full"}, dir);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_THAT(r.output, HasSubstr("/dev/full: cannot write the results: No space left on device"));
  r = telecosim(
      {"simulate", TELECOSIM_FIRST_ORDER_LAG_FMU, "--stop-time", "0.5", "--output", "/dev/full"},
      dir);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_THAT(r.output, HasSubstr("/dev/full: cannot write the results: No space left on device"));
}

TEST(Cli, AnIsolatedComponentThatCrashesEndsTheRunWithANamedErrorAndItsResultsKept) {
  // c_oscillator_hostile misbehaves in the step at t = 0.5 s, beside a lag
  // FMU in-process: the run stops there with exit 1, the CSV keeps the 51
  // rows up to t = 0.5 s, which still follow x = cos(2t). The 5 s timeout
  // leaves room for a loaded machine starting the host under ASan.
  const std::pair<int, const char*> faults[] = {
      {1, "was killed by signal 11 (SIGSEGV: Segmentation fault) during fmi2DoStep"},
      {2, "was killed by signal 6 (SIGABRT: Aborted) during fmi2DoStep"},
      {3, "was killed by signal 8 (SIGFPE: Floating point exception) during fmi2DoStep"},
      {4, "fmi2DoStep of 'osc' did not return within 5 s (call_timeout_s)"},
      {5, "exited with status 3 during fmi2DoStep"}};
  for (const auto& [fault, what] : faults) {
    SCOPED_TRACE(fault);
    TempDir dir;
    const auto config =
        dir.write("hostile.yaml",
                  "simulation: {stop_time_s: 1, step_size_s: 0.01}\n"
                  "components:\n"
                  "  osc:\n"
                  "    fmu: " TELECOSIM_C_OSCILLATOR_HOSTILE_FMU
                  "\n"
                  "    isolation: process\n"
                  "    call_timeout_s: 5\n"
                  "    parameters: {fault: " +
                      std::to_string(fault) +
                      ", fault_time: 0.5}\n"
                      "  a:\n    fmu: " +
                      test::lag() + "\nrecord: {file: r.csv, variables: [osc.x, a.y]}\n");
    const Result r = telecosim({"run", config.string()}, dir);
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_THAT(r.output, HasSubstr("error: at t = 0.500000 s: fmi2DoStep of 'osc' "
                                    "(HostileOscillator) returned fmi2Fatal: "));
    EXPECT_THAT(r.output, HasSubstr(what));
    const CsvTable t = read_csv(dir.path() / "r.csv");
    ASSERT_EQ(t.rows(), 51u);
    for (std::size_t k = 0; k < t.rows(); ++k)
      ASSERT_NEAR(t.column("osc.x")[k], std::cos(2 * t.column("time")[k]), 1e-12) << k;
  }
  // In-process, the same FMU would take telecosim down with it; an FMU whose
  // binary aborts as it loads is named at instantiation.
  TempDir dir;
  const auto config = dir.write("abort.yaml",
                                "simulation: {stop_time_s: 1, step_size_s: 0.01}\ncomponents:\n"
                                "  osc: {fmu: " TELECOSIM_C_OSCILLATOR_ABORT_WHEN_LOADED_FMU
                                ", isolation: process}\n");
  for (const char* verb : {"run", "validate"}) {
    const Result r = telecosim({verb, config.string()}, dir);
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_THAT(r.output, HasSubstr("abort.yaml:3: component 'osc': "));
    EXPECT_THAT(r.output, HasSubstr("was killed by signal 6 (SIGABRT: Aborted) during "
                                    "fmi2Instantiate"));
  }
  const Result inspected = telecosim(
      {"inspect", "--isolation", "process", TELECOSIM_C_OSCILLATOR_ABORT_WHEN_LOADED_FMU}, dir);
  EXPECT_EQ(inspected.exit_code, 1);
  EXPECT_THAT(inspected.output, HasSubstr("fault_time"));  // the description is still listed
  EXPECT_THAT(inspected.output, HasSubstr("(SIGABRT: Aborted) during fmi2Instantiate"));
  const Result simulated =
      telecosim({"simulate", TELECOSIM_C_OSCILLATOR_HOSTILE_FMU, "--isolation", "process", "--set",
                 "fault=1", "--set", "fault_time=0.3", "--output", (dir.path() / "s.csv").string()},
                dir);
  EXPECT_EQ(simulated.exit_code, 1);
  EXPECT_THAT(simulated.output, HasSubstr("(SIGSEGV: Segmentation fault) during fmi2DoStep"));
  EXPECT_EQ(read_csv(dir.path() / "s.csv").rows(), 31u);
}

TEST(Cli, InspectListsVariables) {
  TempDir dir;
  const Result r = telecosim({"inspect", TELECOSIM_FIRST_ORDER_LAG_FMU}, dir);
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_THAT(r.output, HasSubstr("FirstOrderLag (first_order_lag)"));
  EXPECT_THAT(r.output, HasSubstr("tau_s"));
  EXPECT_THAT(r.output, HasSubstr("get/set state yes"));
}

TEST(Cli, SimulatesOneFmuFromAnInputCsv) {
  TempDir dir;
  const auto inputs = dir.write("in.csv", "time,u\n0,0\n1,2\n3,2\n");
  const auto out = dir.path() / "sim.csv";
  const Result r = telecosim(
      {"simulate", TELECOSIM_FIRST_ORDER_LAG_FMU, "--inputs", inputs.string(), "--hold",
       "--stop-time", "3", "--step", "0.01", "--set", "tau_s=0.5", "--output", out.string()},
      dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const CsvTable t = read_csv(out);
  // u = 2 from t = 1 (held): y(3) = 2 (1 - e^{-2/0.5}).
  EXPECT_NEAR(t.column("y").back(), 2 * (1 - std::exp(-2.0 / 0.5)), 1e-9);
  const auto bad = dir.write("bad.csv", "time,uu\n0,0\n");
  const Result e =
      telecosim({"simulate", TELECOSIM_FIRST_ORDER_LAG_FMU, "--inputs", bad.string()}, dir);
  EXPECT_EQ(e.exit_code, 1);
  EXPECT_THAT(e.output,
              HasSubstr("column 'uu' is not a Real input of FirstOrderLag (did you mean 'u'?)"));
}

TEST(Cli, BadInputsCsvsAreNamedByFileLineAndColumn) {
  TempDir dir;
  const std::vector<std::pair<std::string, std::string>> cases{
      {"time,u\n", "in.csv: no data rows after the header"},  // crashed before
      {"time,u\n0,0\n1,x\n", "in.csv:3: column 'u': 'x' is not a number"},
      {"time,u\n0,0\n1\n", "in.csv:3: expected 2 values"},
      {"time,u\n0,0\n1,2,3\n", "in.csv:3: more than the 2 values of the header"},
      {"time,u\n0,0\n1,nan\n", "in.csv:3: column 'u' is not a finite number"},
      {"time,u\n0,0\n2,1\n1,1\n",
       "in.csv:4: time 1.000000 s does not come after the previous row's 2.000000 s"},
      {"time,u\n0,0\n0,1\n", "in.csv:3: time 0.000000 s does not come after"},
      {"t,u\n0,0\n", "in.csv:1: no 'time' column"},
  };
  for (const auto& [text, message] : cases) {
    const auto inputs = dir.write("in.csv", text);
    const Result r = telecosim({"simulate", TELECOSIM_FIRST_ORDER_LAG_FMU, "--inputs",
                                inputs.string(), "--stop-time", "1"},
                               dir);
    EXPECT_EQ(r.exit_code, 1) << text << r.output;
    EXPECT_THAT(r.output, HasSubstr(message)) << text;
  }
}

TEST(Cli, MetricsVerbReadsAResultsFile) {
  TempDir dir;
  const auto results =
      dir.write("res.csv", "time [s],r [rad],y [rad]\n0,0,0\n1,1,0\n2,1,1\n3,1,1\n");
  const auto json = dir.path() / "m.json";
  const Result r = telecosim(
      {"metrics", results.string(), "--ref", "r", "--meas", "y [rad]", "--json", json.string()},
      dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("iae"));
  std::ifstream in(json);
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  EXPECT_THAT(text, HasSubstr("\"iae\": 1"));  // trapezoids: 0.5 + 0.5 + 0
  const Result e = telecosim({"metrics", results.string(), "--ref", "rr", "--meas", "y"}, dir);
  EXPECT_EQ(e.exit_code, 1);
  EXPECT_THAT(e.output, HasSubstr("no column 'rr' (did you mean 'r'?)"));
}

/// The tuned gains (the gains file without its comment lines) and the
/// objective line of a `tune` run.
std::string tuned(const Result& r, const std::filesystem::path& gains) {
  std::ifstream in(gains);
  std::string out;
  for (std::string line; std::getline(in, line);) {
    if (!line.starts_with("#")) out += line + "\n";
  }
  const std::size_t at = r.output.find("gains: objective");
  return out + (at == std::string::npos ? "no objective"
                                        : r.output.substr(at, r.output.find('(', at) - at));
}

TEST(Cli, TuneGivesTheSameGainsOnOneThreadTwoThreadsAndTwoMpiRanks) {
  TempDir dir;
  const auto config = test::lag_scenario("cli_tune_lag.yaml", test::kTuning);
  auto tune = [&](const std::string& prefix, const std::string& jobs, const std::string& name) {
    const auto gains = dir.path() / (name + ".yaml");
    const auto log = dir.path() / (name + ".txt");
    const std::string command = prefix + " " + TELECOSIM_EXECUTABLE + " tune '" + config.string() +
                                "' --jobs " + jobs + " --output-dir '" +
                                (dir.path() / name).string() + "' --gains-out '" + gains.string() +
                                "' > '" + log.string() + "' 2>&1";
    const int status = std::system(command.c_str());
    std::ifstream in(log);
    const Result r{WEXITSTATUS(status), std::string((std::istreambuf_iterator<char>(in)), {})};
    EXPECT_EQ(r.exit_code, 0) << command << "\n" << r.output;
    return tuned(r, gains);
  };
  const std::string one = tune("", "1", "one");
  EXPECT_THAT(one, HasSubstr("pid:\n  slew:"));
  EXPECT_EQ(tune("", "2", "two"), one);
  // Open MPI refuses root unless told; CI runs as root on 2 cores, shared
  // with other tests: waiting ranks yield instead of spinning. Open MPI
  // leaks its own plugins' memory at exit: no leak check for its ranks
  // (every other run of the binary keeps it).
  EXPECT_EQ(tune("OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 "
                 "ASAN_OPTIONS=${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0 mpirun -n 2 "
                 "--oversubscribe --mca mpi_yield_when_idle 1",
                 "1", "mpi"),
            one);
}

/// `--tuning FILE` reads the section from its own file: the same gains as
/// with the section in the scenario; never both.
TEST(Cli, TuneTakesTheTuningSectionFromItsOwnFile) {
  TempDir dir;
  const auto with_section = test::lag_scenario("cli_tune_with.yaml", test::kTuning);
  const auto without = test::lag_scenario("cli_tune_without.yaml", "");
  const auto section = dir.write("tuning.yaml", test::kTuning);
  auto gains = [&](const std::vector<std::string>& args, const std::string& name) {
    std::vector<std::string> all{"tune"};
    all.insert(all.end(), args.begin(), args.end());
    const auto file = dir.path() / (name + ".yaml");
    for (const std::string a : {"--jobs", "1", "--output-dir"}) all.push_back(a);
    all.push_back((dir.path() / name).string());
    all.push_back("--gains-out");
    all.push_back(file.string());
    const Result r = telecosim(all, dir);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return tuned(r, file);
  };
  const std::string in_scenario = gains({with_section.string()}, "in_scenario");
  EXPECT_THAT(in_scenario, HasSubstr("gains: objective"));
  EXPECT_EQ(gains({"--tuning", section.string(), without.string()}, "own_file"), in_scenario);

  const Result both = telecosim({"tune", "--tuning", section.string(), with_section.string()}, dir);
  EXPECT_EQ(both.exit_code, 1);
  EXPECT_THAT(both.output, HasSubstr("have a 'tuning' section; keep one"));
  const auto empty = dir.write("empty.yaml", "free: {}\n");
  const Result none = telecosim({"tune", "--tuning", empty.string(), without.string()}, dir);
  EXPECT_EQ(none.exit_code, 1);
  EXPECT_THAT(none.output, HasSubstr("empty.yaml: no 'tuning' section (--tuning)"));
  // pagmo2's CMA-ES needs 5 individuals: refused before any run, naming the option.
  const Result small = telecosim({"tune", with_section.string(), "--population", "2"}, dir);
  EXPECT_EQ(small.exit_code, 1);
  EXPECT_THAT(small.output, HasSubstr("--population 2: cmaes needs at least 5"));
}

/// The cells of the held-out report's row of `scenario` (report_pid.md).
std::vector<std::string> report_row(const std::filesystem::path& report,
                                    const std::string& scenario) {
  std::ifstream in(report);
  for (std::string line; std::getline(in, line);) {
    if (!line.starts_with("| " + scenario + " |")) continue;
    std::vector<std::string> cells;
    std::stringstream s(line.substr(2));
    for (std::string cell; std::getline(s, cell, '|');) cells.push_back(cell);
    return cells;
  }
  return {};
}

/// A re-tune on top of the gains file it writes (some axes again) keeps the
/// record of how the gains it started from were made and adds its own, and
/// its report's baseline is the gains it started from; a tune from the
/// scenario's own gains into that file starts the record anew.
/// `tune config` on one thread into dir/out and `gains`, with `extra`
/// arguments; the gains file it wrote.
std::string tuned_gains_text(const TempDir& dir, const std::filesystem::path& config,
                             const std::filesystem::path& gains,
                             const std::vector<std::string>& extra) {
  std::vector<std::string> args{"tune",        config.string(), "--jobs",
                                "1",           "--output-dir",  (dir.path() / "out").string(),
                                "--gains-out", gains.string()};
  args.insert(args.end(), extra.begin(), extra.end());
  const Result r = telecosim(args, dir);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(gains);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

TEST(Cli, ARetuneOnTopOfItsGainsFileKeepsTheFirstTunesRecord) {
  TempDir dir;
  // Scored axes are named by the measured variable's last part.
  const auto config = test::lag_scenario("cli_tune_on_top.yaml", "");
  {
    std::ifstream in(config);
    std::string text((std::istreambuf_iterator<char>(in)), {});
    text.replace(text.find("measured: plant.y}"), 18, "measured: ctrl.q.luff}");
    std::ofstream(config) << text;
  }
  // The re-tune weighs the command's total variation less: other gains.
  const auto tuning = dir.write("tuning.yaml", test::kTuning);
  std::string lighter = test::kTuning;
  lighter.replace(lighter.find("total_variation: 0.3"), 20, "total_variation: 0.1");
  const auto retuning = dir.write("retuning.yaml", lighter);
  const auto gains = dir.path() / "gains.yaml";
  const auto report = dir.path() / "out" / "report_pid.md";
  auto tune = [&](const std::vector<std::string>& extra) {
    return tuned_gains_text(dir, config, gains, extra);
  };
  const std::string first = tune({"--tuning", tuning.string()});
  const auto first_row = report_row(report, "cli_tune_on_top");
  ASSERT_EQ(first_row.size(), 5u) << first;  // scenario, bound, baseline, tuned, p
  const std::string record = first.substr(0, first.find("pid:"));
  ASSERT_THAT(record, HasSubstr("# Tuned pid gains"));

  const std::string on_top =
      tune({"--tuning", retuning.string(), "--set", "ctrl.gains_file=" + gains.string()});
  ASSERT_TRUE(on_top.starts_with(record)) << on_top;
  const std::string added = on_top.substr(record.size());
  EXPECT_TRUE(added.starts_with("# then re-tuned on top of them by:\n#   ")) << on_top;
  EXPECT_THAT(added.substr(0, added.find("pid:")), HasSubstr("retuning.yaml"));
  EXPECT_EQ(added.find("pid:"), added.rfind("pid:"));  // one section
  const auto on_top_row = report_row(report, "cli_tune_on_top");
  ASSERT_EQ(on_top_row.size(), 5u);
  EXPECT_EQ(on_top_row[2], first_row[3]);  // the first tune's gains, not the rewritten file's
  EXPECT_NE(on_top_row[3], on_top_row[2]);

  EXPECT_EQ(tune({"--tuning", tuning.string()}), first);
}

/// A FOPID-P tune that starts as the PID (start: pid) into the PID's gains
/// file adds a record of its own and its report's baseline is that PID: the
/// same IAE as the PID's tuned gains in the PID's own report.
TEST(Cli, AFopidTuneFromThePidRecordsItAndComparesAgainstThePid) {
  TempDir dir;
  const auto config = test::lag_scenario("cli_tune_from_pid.yaml", "");
  const auto tuning = dir.write("tuning.yaml", test::kTuning);
  std::string from_pid = test::kTuning;
  from_pid.replace(from_pid.find("algorithm: pid"), 14, "algorithm: fopid_p\n  start: pid");
  from_pid.replace(from_pid.find("kp: {low: 0.1, high: 3.0}"), 25,
                   "kp: {low: 0.1, high: 3.0}, kpred: {low: 0, high: 1, scale: linear}");
  const auto fopid_tuning = dir.write("fopid_tuning.yaml", from_pid);
  const auto gains = dir.path() / "gains.yaml";
  const std::string pid = tuned_gains_text(dir, config, gains, {"--tuning", tuning.string()});
  const auto pid_row = report_row(dir.path() / "out" / "report_pid.md", "cli_tune_from_pid");
  const std::string both = tuned_gains_text(
      dir, config, gains,
      {"--tuning", fopid_tuning.string(), "--set", "ctrl.gains_file=" + gains.string()});
  ASSERT_TRUE(both.starts_with(pid)) << both;
  const std::string added = both.substr(pid.size());
  EXPECT_TRUE(added.starts_with(
      "# Tuned fopid_p gains (telecosim tune; docs/tuning.md), starting as the pid gains, "
      "produced by:\n#   "))
      << added;
  const auto row = report_row(dir.path() / "out" / "report_fopid_p.md", "cli_tune_from_pid");
  ASSERT_EQ(row.size(), 5u);
  ASSERT_EQ(pid_row.size(), 5u);
  EXPECT_EQ(row[2], pid_row[3]);  // pid@baseline: the PID's tuned gains
  const std::string report = [&] {
    std::ifstream in(dir.path() / "out" / "report_fopid_p.md");
    return std::string((std::istreambuf_iterator<char>(in)), {});
  }();
  EXPECT_THAT(report, HasSubstr("pid@baseline"));
}

TEST(Cli, ATuneWithFlowSharingWritesItIntoTheGainsFileAndARetuneKeepsIt) {
  TempDir dir;
  const auto config = test::lag_scenario("cli_tune_flow.yaml", "");
  const auto tuning = dir.write("tuning.yaml", test::kTuning);
  const auto gains = dir.path() / "gains.yaml";
  auto tune = [&](std::vector<std::string> extra) {
    extra.insert(extra.begin(), {"--tuning", tuning.string()});
    return tuned_gains_text(dir, config, gains, extra);
  };
  const std::string section =
      "flow_sharing:\n  budget_m3_s: 0.004\n  axes:\n    luff: {priority: 3, rated_flow_m3_s: "
      "0.001}\n";
  const std::string first =
      tune({"--set", "ctrl.flow_budget_m3_s=0.004", "--set", "ctrl.flow_priority.luff=3", "--set",
            "ctrl.rated_flow_m3_s.luff=1e-3"});
  EXPECT_THAT(first, HasSubstr(section));
  // On top of that file, without --set: the file's sharing is the controller's.
  const std::string on_top = tune({"--set", "ctrl.gains_file=" + gains.string()});
  EXPECT_THAT(on_top, HasSubstr(section));
  EXPECT_EQ(on_top.find("flow_sharing:"), on_top.rfind("flow_sharing:"));
  // A section written by hand, in another order and number format, that sets
  // the controller alike stays as written.
  const std::string by_hand =
      "# the pump\nflow_sharing: {axes: {luff: {rated_flow_m3_s: 1.0e-3, priority: 3}}, "
      "budget_m3_s: 4e-3}\n";
  std::ofstream(gains) << "pid:\n  luff: {kp: 1}\n" << by_hand;
  const std::string kept = tune({"--set", "ctrl.gains_file=" + gains.string()});
  EXPECT_THAT(kept, HasSubstr(by_hand));
  EXPECT_EQ(kept.find("flow_sharing"), kept.rfind("flow_sharing"));
  // Into a file whose sharing differs: refused, the file left as it was.
  const auto other = dir.path() / "other.yaml";
  const std::string different = "flow_sharing: {budget_m3_s: 5e-3}\n";
  std::ofstream(other) << different;
  const Result refused =
      telecosim({"tune", config.string(), "--tuning", tuning.string(), "--jobs", "1",
                 "--output-dir", (dir.path() / "out").string(), "--gains-out", other.string(),
                 "--set", "ctrl.gains_file=" + gains.string()},
                dir);
  EXPECT_NE(refused.exit_code, 0);
  EXPECT_THAT(refused.output, HasSubstr("the gains file already has different 'flow_sharing'"));
  std::ifstream in(other);
  EXPECT_EQ(std::string((std::istreambuf_iterator<char>(in)), {}), different);
  // Without sharing the file says nothing of it.
  std::filesystem::remove(gains);
  EXPECT_THAT(tune({}), Not(HasSubstr("flow_sharing")));
}

}  // namespace
}  // namespace telecosim::master
