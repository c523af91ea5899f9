// Hardware in the loop, several processes: `telecosim vbus`, `telecosim ecu`
// (lockstep) and `telecosim run` with telehandler_can.fmu as the plant,
// against the same scenario run directly on telehandler_twin.fmu.
#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <regex>
#include <sstream>
#include <thread>

#include "../master/master_test_util.hpp"
#include "telecosim/commissioning/identification.hpp"
#include "telecosim/fmu_import/error.hpp"
#include "telecosim/fmu_import/instance.hpp"
#include "telecosim/fmu_import/model_description.hpp"
#include "telecosim/hardware/can_channel.hpp"
#include "telecosim/hardware/gateway_client.hpp"
#include "telecosim/hardware/telehandler_protocol.hpp"
#include "telecosim/master/csv_table.hpp"

namespace telecosim::hardware {
namespace {

using test::TempDir;

/// A child process, killed (if still running) when it goes out of scope.
class Process {
 public:
  explicit Process(std::vector<std::string> args, const std::string& log = "/dev/null") {
    spawn(args, log, -1);
  }
  /// A server: its stderr is read up to the line holding `ready` (it says
  /// so once it listens or is connected: explicit readiness, no polling).
  Process(std::vector<std::string> args, const std::string& log, const std::string& ready) {
    int fds[2];
    EXPECT_EQ(pipe(fds), 0);
    spawn(args, log, fds[1]);
    close(fds[1]);
    err_ = fdopen(fds[0], "r");
    char line[4096];
    while (std::fgets(line, sizeof line, err_) != nullptr) {
      said_ += line;
      if (std::string(line).find(ready) != std::string::npos) return;
    }
    ADD_FAILURE() << args[0] << " " << args[1] << " ended without saying '" << ready
                  << "': " << said_;
  }
  ~Process() {
    if (pid_ > 0) {
      kill(pid_, SIGKILL);
      (void)wait();
    }
    if (err_ != nullptr) std::fclose(err_);
  }
  void signal(int s) const { kill(pid_, s); }
  /// @return the exit status (-1 if killed by a signal).
  int wait() {
    int status = 0;
    waitpid(pid_, &status, 0);
    pid_ = -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  /// What the server said on stderr up to its readiness line.
  [[nodiscard]] const std::string& said() const { return said_; }

 private:
  void spawn(std::vector<std::string>& args, const std::string& log, int err) {
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (err >= 0) {
      posix_spawn_file_actions_adddup2(&actions, err, 2);
    } else {
      posix_spawn_file_actions_adddup2(&actions, 1, 2);
    }
    if (posix_spawn(&pid_, argv[0], &actions, nullptr, argv.data(), environ) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&actions);
  }

  pid_t pid_ = -1;
  FILE* err_ = nullptr;  ///< kept open: a server writing later must not get SIGPIPE
  std::string said_;
};

/// `telecosim vbus` on `bus` (with `options`), once it listens.
Process vbus(const std::string& bus, const std::vector<std::string>& options = {}) {
  std::vector<std::string> args{TELECOSIM_EXECUTABLE, "vbus", bus};
  args.insert(args.end(), options.begin(), options.end());
  return Process(args, "/dev/null", "virtual CAN bus on");
}

/// The socketcand port a `vbus --socketcand 0` reported.
std::string socketcand_port(const Process& vbus) {
  const std::string& said = vbus.said();
  const std::size_t at = said.find("127.0.0.1:");
  EXPECT_NE(at, std::string::npos) << said;
  return std::to_string(std::stoi(said.substr(at + 10)));
}

std::string example(const std::string& file) {
  std::ifstream in(std::string(TELECOSIM_EXAMPLES_DIR) + "/" + file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// Replace the first `from` in `s` (a test failure if there is none).
void replace_first(std::string& s, const std::string& from, const std::string& to) {
  const std::size_t at = s.find(from);
  ASSERT_NE(at, std::string::npos) << from;
  s.replace(at, from.size(), to);
}

/// examples/step_response.yaml (or, on a bus, examples/hil_step_response.yaml)
/// with this build's FMUs, absolute gains and a private results file.
std::string scenario(const TempDir& dir, const std::string& name, const std::string& bus,
                     double stop_time_s) {
  std::string s = example(bus.empty() ? "step_response.yaml" : "hil_step_response.yaml");
  const std::string fmus = std::filesystem::path(TELECOSIM_TELEHANDLER_CAN_FMU).parent_path();
  for (std::size_t at; (at = s.find("../build/default/fmus")) != std::string::npos;)
    s.replace(at, 21, fmus);
  replace_first(s, "gains_file: gains/table1.yaml",
                "gains_file: " + std::string(TELECOSIM_EXAMPLES_DIR) + "/gains/table1.yaml");
  replace_first(s,
                bus.empty() ? "../results/step_response.csv" : "../results/hil_step_response.csv",
                (dir.path() / (name + ".csv")).string());
  replace_first(s, "stop_time_s: 12", "stop_time_s: " + std::to_string(stop_time_s));
  replace_first(s, "variables: [", "variables: [plant.fault, ");
  if (!bus.empty()) {
    replace_first(s, "\"unix:/tmp/telecosim-vbus.sock\"", "\"" + bus + "\"");
    // The default response_timeout_s (0.5 s): two answers in a row that late
    // latch a fault, and an ASan ECU on a loaded machine must not be one.
    replace_first(s, "command_period_s: 0.01}", "command_period_s: 0.01, response_timeout_s: 0.5}");
  }
  return dir.write(name + ".yaml", s).string();
}

TEST(TelehandlerCanFmu, HasEveryVariableOfTheTwinUnchanged) {
  using fmu_import::read_model_description;
  const auto twin =
      read_model_description(std::string(TELECOSIM_TELEHANDLER_TWIN_DIR) + "/modelDescription.xml");
  const auto can =
      read_model_description(std::string(TELECOSIM_TELEHANDLER_CAN_DIR) + "/modelDescription.xml");
  // Every twin variable but its model files, enable_* switches and what
  // only a model can observe (the hydraulic circuit, the swinging payload).
  auto twin_only = [](const std::string& n) {
    for (const char* prefix : {"enable_", "scale.", "pump_", "flow_sharing", "load_pressure.",
                               "payload_position.", "payload_sway_", "joint.payload_swing_"}) {
      if (n.rfind(prefix, 0) == 0) return true;
    }
    return n.find("_file") != std::string::npos;
  };
  int checked = 0;
  for (const auto& v : twin.variables) {
    if (twin_only(v.name)) continue;
    const auto* c = can.find(v.name);
    ASSERT_NE(c, nullptr) << v.name;
    EXPECT_EQ(c->value_reference, v.value_reference) << v.name;
    EXPECT_EQ(c->type, v.type) << v.name;
    EXPECT_EQ(c->causality, v.causality) << v.name;
    EXPECT_EQ(c->variability, v.variability) << v.name;
    EXPECT_EQ(c->unit, v.unit) << v.name;
    EXPECT_EQ(c->min, v.min) << v.name;
    EXPECT_EQ(c->max, v.max) << v.name;
    ++checked;
  }
  EXPECT_EQ(checked, 7 * 7 + 9 + 3);  // per axis 7, joints 9, payload fault ready
  for (const char* own : {"comm_ok", "fault_code", "feedback_age_s", "bus", "lockstep"})
    EXPECT_NE(can.find(own), nullptr) << own;
  // A machine cannot roll back.
  EXPECT_FALSE(can.co_simulation.can_get_and_set_fmu_state);
  EXPECT_FALSE(can.co_simulation.can_serialize_fmu_state);
  EXPECT_TRUE(twin.co_simulation.can_get_and_set_fmu_state);
}

TEST(TelehandlerCanFmu, BadBusesGetANamedErrorAtInitialisation) {
  using fmu_import::FmiCallError;
  using fmu_import::Instance;
  const auto fmu = fmu_import::Fmu::load(TELECOSIM_TELEHANDLER_CAN_FMU);
  EXPECT_TRUE(check_model_description(fmu->description()).empty());
  TempDir dir;
  const std::vector<std::pair<std::string, std::string>> cases{
      {"", "parameter 'bus' is empty"},
      {"ftp://x", "unsupported scheme"},
      {"unix:" + (dir.path() / "none.sock").string(), "cannot reach the virtual CAN bus at"},
      {"socketcand://localhost", "is not socketcand://HOST:PORT/BUS"},
      {"can0", "can0"},  // no AF_CAN here; on a CAN kernel: no such interface
  };
  for (const auto& [bus, expected] : cases) {
    Instance i(fmu, "can");
    i.set_string(i.value_reference("bus", fmi2::VariableType::kString), bus);
    i.setup_experiment(0.0);
    i.enter_initialization_mode();
    EXPECT_THROW(i.exit_initialization_mode(), FmiCallError) << bus;
    EXPECT_NE(i.last_problem().find(expected), std::string::npos)
        << bus << ": " << i.last_problem();
  }
  // And a silent bus: no feedback within startup_timeout_s, fault code named.
  const std::string path = (dir.path() / "quiet.sock").string();
  const Process quiet = vbus(path);
  Instance i(fmu, "can");
  i.set_string(i.value_reference("bus", fmi2::VariableType::kString), "unix:" + path);
  i.set_real("startup_timeout_s", 0.2);
  i.setup_experiment(0.0);
  i.enter_initialization_mode();
  EXPECT_THROW(i.exit_initialization_mode(), FmiCallError);
  EXPECT_NE(i.last_problem().find("no feedback on bus"), std::string::npos) << i.last_problem();
}

/// examples/hil_step_response_lsbus.yaml, changed as scenario() changes the
/// socket one (the bus aside), so that the two runs can be compared.
std::string lsbus_scenario(const TempDir& dir, const std::string& name, double stop_time_s) {
  std::string s = example("hil_step_response_lsbus.yaml");
  const std::string fmus = std::filesystem::path(TELECOSIM_TELEHANDLER_CAN_FMU).parent_path();
  for (std::size_t at; (at = s.find("../build/default/fmus")) != std::string::npos;)
    s.replace(at, 21, fmus);
  replace_first(s, "gains_file: gains/table1.yaml",
                "gains_file: " + std::string(TELECOSIM_EXAMPLES_DIR) + "/gains/table1.yaml");
  replace_first(s, "../results/hil_step_response_lsbus.csv",
                (dir.path() / (name + ".csv")).string());
  replace_first(s, "stop_time_s: 12", "stop_time_s: " + std::to_string(stop_time_s));
  replace_first(s, "variables: [", "variables: [plant.fault, ");
  return dir.write(name + ".yaml", s).string();
}

/// Non-comment lines of an example.
std::vector<std::string> example_lines(const std::string& file) {
  std::vector<std::string> out;
  std::stringstream in(example(file));
  for (std::string line; std::getline(in, line);) {
    const std::size_t first = line.find_first_not_of(' ');
    if (first != std::string::npos && line[first] != '#') out.push_back(line);
  }
  return out;
}

/// The lines of `a` that `b` does not have.
std::vector<std::string> only_in(const std::vector<std::string>& a,
                                 const std::vector<std::string>& b) {
  std::vector<std::string> out;
  for (const auto& l : a)
    if (std::find(b.begin(), b.end(), l) == b.end()) out.push_back(l);
  return out;
}

TEST(HardwareInTheLoop, TheLsBusExampleSwapsTheSocketForTheEcuFmuOnABus) {
  const auto socket = example_lines("hil_step_response.yaml");
  const auto lsbus = example_lines("hil_step_response_lsbus.yaml");
  EXPECT_EQ(only_in(socket, lsbus),
            (std::vector<std::string>{
                "  order: [ref, plant, ctrl]", "    fmu: ../build/default/fmus/telehandler_can.fmu",
                "    parameters: {bus: \"unix:/tmp/telecosim-vbus.sock\", lockstep: true, "
                "command_period_s: 0.01}",
                "  file: ../results/hil_step_response.csv"}));
  EXPECT_EQ(only_in(lsbus, socket),
            (std::vector<std::string>{
                "  order: [ref, plant, ecu, ctrl]  # the bus point after ecu: ctrl sees the answer",
                "    fmu: ../build/default/fmus/fmi3/telehandler_can.fmu",
                "    parameters: {bus: ls-bus, lockstep: true, command_period_s: 0.01}",
                "  ecu:", "    fmu: ../build/default/fmus/fmi3/telehandler_ecu.fmu",
                "    parameters: {step_s: 0.01}", "buses:", "  - [plant.CAN, ecu.CAN]",
                "  file: ../results/hil_step_response_lsbus.csv"}));
}

TEST(HardwareInTheLoop, TheExampleSwapsOnlyThePlant) {
  const auto twin = example_lines("step_response.yaml");
  const auto hil = example_lines("hil_step_response.yaml");
  const std::vector<std::string> only_twin = only_in(twin, hil), only_hil = only_in(hil, twin);
  EXPECT_EQ(only_twin,
            (std::vector<std::string>{"    fmu: ../build/default/fmus/telehandler_twin.fmu",
                                      "  file: ../results/step_response.csv"}));
  ASSERT_EQ(only_hil.size(), 3u);
  EXPECT_EQ(only_hil[0], "    fmu: ../build/default/fmus/telehandler_can.fmu");
  EXPECT_EQ(only_hil[1].rfind("    parameters: {bus: ", 0), 0u);
  EXPECT_EQ(only_hil[2], "  file: ../results/hil_step_response.csv");
}

/// How closely two closed-loop runs of the step scenario must agree when
/// their sensor readings differ by the protocol's re-quantisation (see
/// below): by a tenth of the placement budget the experiments hold the
/// closed loop to (0.05 rad or m, experiments_test), as the fast twin
/// against its reference integration.
constexpr double kAgreement = 0.1 * 0.05;
const std::vector<const char*> kAgreeingColumns{
    "plant.q.slew",   "plant.q.luff",  "plant.q.extension", "plant.q.fork",
    "plant.q.basket", "plant.q.crane", "plant.q.winch"};

struct Rig {
  explicit Rig(const std::vector<std::string>& vbus_options = {}, const std::string& name = "")
      : faults_(vbus_options), dir(name) {}
  std::vector<std::string> faults_;
  TempDir dir;
  std::string bus = (dir.path() / "bus.sock").string();
  Process vbus_process = vbus(bus, faults_);
  // Connected and its encoders announced: a host started now finds it.
  Process ecu{{TELECOSIM_EXECUTABLE, "ecu", "--bus", "unix:" + bus}, "/dev/null", "virtual ECU on"};
};

TEST(HardwareInTheLoop, TheLsBusRunEqualsTheSocketRunBitForBit) {
  // The same protocol, the same lockstep, the same ECU core: only the
  // transport differs (Binary operations in Event Mode instead of frames on
  // a socket), so every recorded value is the same double.
  Rig rig;
  Process socket({TELECOSIM_EXECUTABLE, "run", scenario(rig.dir, "hil", "unix:" + rig.bus, 12)});
  const std::string log = (rig.dir.path() / "lsbus.log").string();
  Process lsbus({TELECOSIM_EXECUTABLE, "run", lsbus_scenario(rig.dir, "lsbus", 12)}, log);
  ASSERT_EQ(socket.wait(), 0);
  ASSERT_EQ(lsbus.wait(), 0) << std::ifstream(log).rdbuf();
  const master::CsvTable x = master::read_csv(rig.dir.path() / "hil.csv");
  const master::CsvTable y = master::read_csv(rig.dir.path() / "lsbus.csv");
  ASSERT_EQ(x.rows(), 1201u);
  test::expect_bit_identical(x, y, "the two runs");
  EXPECT_GT(y.column("plant.q.slew").back(), 0.15);  // it did follow the step
}

TEST(HardwareInTheLoop, StepScenarioMatchesTheTwinWithinTheProtocolResolution) {
  Rig rig;
  const std::string log = (rig.dir.path() / "hil.log").string();
  Process hil({TELECOSIM_EXECUTABLE, "run", scenario(rig.dir, "hil", "unix:" + rig.bus, 12)}, log);
  ASSERT_EQ(hil.wait(), 0) << std::ifstream(log).rdbuf();
  Process direct({TELECOSIM_EXECUTABLE, "run", scenario(rig.dir, "twin", "", 12)});
  ASSERT_EQ(direct.wait(), 0);
  const master::CsvTable h = master::read_csv(rig.dir.path() / "hil.csv");
  const master::CsvTable t = master::read_csv(rig.dir.path() / "twin.csv");
  ASSERT_EQ(h.rows(), 1201u);
  ASSERT_EQ(t.rows(), h.rows());
  // The loops see the same int8 drive and the same sensor readings, except
  // that the gateway re-quantises them to 1e-5 (<= 5e-6 rad or m). That
  // difference flips an int8 command now and then (one count = 1/127 of the
  // valve), and the loop carries the flip on by a few encoder counts:
  // measured 2e-4 rad slew, 5e-4 rad luff (the over-centre valve meters its
  // lowering), 1 mm extension, 1e-3 rad fork, 1.5e-3 rad basket (one of its
  // counts), 0 crane and winch.
  for (const char* column : kAgreeingColumns) {
    double worst = 0;
    for (std::size_t k = 0; k < h.rows(); ++k)
      worst = std::max(worst, std::abs(h.column(column)[k] - t.column(column)[k]));
    EXPECT_LE(worst, kAgreement) << column;
  }
  // And the machine really followed the step (0.2 rad on the slew).
  // (stiction leaves both about 0.03 rad short).
  EXPECT_GT(h.column("plant.q.slew").back(), 0.15);
}

TEST(HardwareInTheLoop, IdentifyRecoversTheHiddenMachineFromItsCanLog) {
  // The commissioning workflow's first two steps on one axis
  // (scripts/commission.sh does all seven): the crane's excitation through
  // telehandler_can.fmu to an ECU whose twin loads the hidden
  // virtual_machine.yaml (every axis's valve flow, stiffness and Coulomb
  // friction moved by 15-30 %), then identify from that CAN log and the
  // default twin. Under the sanitizers: the speed from the first 8 s.
  namespace cm = telecosim::commissioning;
  const bool short_run = std::getenv("TELECOSIM_SHORT_TESTS") != nullptr;
  const std::string hidden =
      std::string(TELECOSIM_EXAMPLES_DIR) + "/identification/virtual_machine.yaml";
  TempDir dir("identify");
  const std::string bus = (dir.path() / "bus.sock").string();
  Process bus_process = vbus(bus);
  Process ecu({TELECOSIM_EXECUTABLE, "ecu", "--bus", "unix:" + bus, "--parameters", hidden},
              "/dev/null", "virtual ECU on");
  std::string s = example("identification/crane.yaml");
  const std::string fmus = std::filesystem::path(TELECOSIM_TELEHANDLER_CAN_FMU).parent_path();
  for (std::size_t at; (at = s.find("../../build/default/fmus")) != std::string::npos;)
    s.replace(at, 24, fmus);
  replace_first(s, "telehandler_twin.fmu",
                "telehandler_can.fmu\n    parameters: {bus: \"unix:" + bus +
                    "\", lockstep: true, command_period_s: 0.01, "
                    "response_timeout_s: 0.5}");
  const std::string examples = std::string(TELECOSIM_EXAMPLES_DIR) + "/identification/";
  replace_first(s, "trajectory_file: crane_trajectory.yaml",
                "trajectory_file: " + examples + "crane_trajectory.yaml");
  replace_first(s, "gains_file: gains.yaml", "gains_file: " + examples + "gains.yaml");
  replace_first(s, "../../results/identification/crane.csv", (dir.path() / "crane.csv").string());
  if (short_run) replace_first(s, "stop_time_s: 94", "stop_time_s: 8");
  // The virtual machine carries no panel here (as in commission.sh).
  const std::size_t events = s.find("events:"), record = s.find("record:");
  ASSERT_LT(events, record);
  s.erase(events, record - events);
  const std::string log = (dir.path() / "run.log").string();
  Process run({TELECOSIM_EXECUTABLE, "run", dir.write("crane_can.yaml", s).string()}, log);
  ASSERT_EQ(run.wait(), 0) << std::ifstream(log).rdbuf();

  const cm::TwinParameterFile base(TELECOSIM_TELEHANDLER_PARAMETERS);
  const std::string spec =
      short_run ? "crane.valve_flow" : "crane.valve_flow,crane.stiffness,crane.coulomb_friction";
  // The hidden values: the same names read from the machine's file.
  const auto truth = cm::TwinParameterFile(hidden).parse_spec(spec);
  cm::IdentificationOptions options;
  options.twin_fmu = TELECOSIM_TELEHANDLER_TWIN_FMU;
  options.jobs = 2;
  options.presearch = short_run ? 0 : 32;
  options.starts = short_run ? 1 : 2;
  options.max_iterations = short_run ? 5 : 30;
  cm::Identifier identifier(base, base.parse_spec(spec),
                            {cm::read_machine_log(dir.path() / "crane.csv")}, {}, options);
  const cm::IdentificationResult r = identifier.run();
  ASSERT_EQ(r.parameters.size(), truth.size());
  for (std::size_t i = 0; i < truth.size(); ++i) {
    const auto& p = r.parameters[i];
    ASSERT_EQ(p.parameter.name, truth[i].name);
    ASSERT_NE(truth[i].prior, p.parameter.prior) << p.parameter.name << " is not hidden";
    // Every one identified (docs/identification.md), each within 3 sigma
    // of the machine's value and within the 5 % a user asks for.
    EXPECT_TRUE(p.identified) << p.parameter.name << ": " << p.note;
    const double error = std::abs(std::log(p.value / truth[i].prior));
    EXPECT_LE(error, 3 * p.relative_error) << p.parameter.name;
    EXPECT_LE(error, 0.05) << p.parameter.name;
  }
}

TEST(HardwareInTheLoop, APausedEcuStallsTheLockstepRunWithoutChangingIt) {
  // The lockstep host waits for each answer, up to response_timeout_s: an ECU
  // stopped for a second as soon as the run steps (as a loaded machine or a
  // debugger would stop it) delays the run and changes none of its results.
  // Here the timeout is 5 s; with the default 0.5 s, two answers in a row that
  // late are a fault by design (a machine silent for a second is one).
  auto config = [](const Rig& rig) {
    const std::string file = scenario(rig.dir, "hil", "unix:" + rig.bus, 12);
    std::stringstream text;
    text << std::ifstream(file).rdbuf();
    std::string s = text.str();
    const std::size_t at = s.find("response_timeout_s: 0.5");
    EXPECT_NE(at, std::string::npos);
    s.replace(at, 23, "response_timeout_s: 5");
    std::ofstream(file) << s;
    return file;
  };
  Rig steady, paused;
  Process a({TELECOSIM_EXECUTABLE, "run", config(steady)});
  ASSERT_EQ(a.wait(), 0);
  const std::string log = (paused.dir.path() / "hil.log").string();
  Process b({TELECOSIM_EXECUTABLE, "run", config(paused)}, log, "initialised: stepping");
  paused.ecu.signal(SIGSTOP);
  std::this_thread::sleep_for(std::chrono::seconds(1));  // the pause itself
  paused.ecu.signal(SIGCONT);
  ASSERT_EQ(b.wait(), 0) << b.said();
  const master::CsvTable x = master::read_csv(steady.dir.path() / "hil.csv");
  const master::CsvTable y = master::read_csv(paused.dir.path() / "hil.csv");
  ASSERT_EQ(x.rows(), 1201u);
  test::expect_bit_identical(x, y, "the two runs");
}

TEST(HardwareInTheLoop, AKilledEcuFaultsCommandsNeutralAndKeepsTheResults) {
  Rig rig;
  // A listener on the bus, as a CAN tool would be, reading all along (a
  // client that does not read loses frames when its buffer fills).
  CanChannel listener = CanChannel::connect_unix(rig.bus);
  std::mutex mutex;
  std::condition_variable seen;
  bool done = false;
  std::optional<Command> last;
  int moving_cycles = 0;  // command cycles with drive on some axis
  bool stopped = false;   // a cycle neutral, disabled, with the stop bit
  std::thread listen([&] {
    const Addresses addresses;
    Command half;
    for (;;) {
      {
        const std::lock_guard lock(mutex);
        if (done) return;
      }
      if (!listener.wait_readable(std::chrono::milliseconds(50))) continue;
      while (std::optional<ReceivedFrame> f = listener.read()) {
        FrameError error{};
        if (decode_command_frame(f->message, addresses, half, &error) != 1) continue;
        const std::lock_guard lock(mutex);
        last = half;
        bool drive = false;
        for (std::int8_t d : half.drive) drive = drive || d != 0;
        moving_cycles += drive ? 1 : 0;
        stopped = stopped || (!drive && !half.enable && half.stop);
        seen.notify_all();
      }
    }
  });
  // Ends the listener however the test ends.
  struct Joiner {
    std::mutex& mutex;
    bool& done;
    std::thread& thread;
    ~Joiner() {
      {
        const std::lock_guard lock(mutex);
        done = true;
      }
      thread.join();
    }
  } joiner{mutex, done, listen};
  const std::string config = scenario(rig.dir, "hil", "unix:" + rig.bus, 1e4);
  const auto csv = rig.dir.path() / "hil.csv";
  const std::string log = (rig.dir.path() / "hil.log").string();
  Process hil({TELECOSIM_EXECUTABLE, "run", config}, log);
  {
    // Killed while the machine moves: once 50 cycles with drive went by.
    std::unique_lock lock(mutex);
    ASSERT_TRUE(seen.wait_for(lock, std::chrono::minutes(2), [&] { return moving_cycles >= 50; }))
        << "the run never drove the machine";
  }
  rig.ecu.signal(SIGKILL);
  EXPECT_EQ(hil.wait(), 1);  // the master stops with an error, cleanly
  {
    // Its last frames may still be on their way through the bus.
    std::unique_lock lock(mutex);
    EXPECT_TRUE(seen.wait_for(lock, std::chrono::minutes(1), [&] { return stopped; }))
        << "no neutral cycle with the stop bit reached the bus";
  }
  std::stringstream output;
  output << std::ifstream(log).rdbuf();
  // Silence from every node; the first to miss two SYNCs in a row is named:
  // the gateway, or an encoder whose frames the ECU had not sent yet when it
  // died mid-answer.
  EXPECT_TRUE(std::regex_search(
      output.str(),
      std::regex("machine fault, neutral sent: (stale feedback|basket encoder|winch encoder) "
                 "\\(no answer from the (gateway|basket encoder|winch encoder) to 2 SYNCs in a "
                 "row, 500 ms each \\(response_timeout_s\\)\\) \\[fault_code [145]\\]")))
      << output.str();
  const master::CsvTable t = master::read_csv(csv);  // whole rows only
  EXPECT_GT(t.rows(), 50u);

  // The last command cycle on the bus is neutral and disabled, with the stop
  // bit of a latched fault.
  const std::lock_guard lock(mutex);
  ASSERT_TRUE(last.has_value());
  for (std::int8_t d : last->drive) EXPECT_EQ(d, 0);
  EXPECT_FALSE(last->enable);
  EXPECT_TRUE(last->stop);
}

/// A run on a bus that starts losing or damaging frames once the machine is
/// up (200 frames: bring-up takes about 50) stops with `fault` named, after
/// stepping, its results kept up to the fault. The same rig without faults
/// runs through: the fault is the bus's doing.
void expect_fault_stop(const std::vector<std::string>& faults, const std::string& fault) {
  std::vector<std::string> options = faults;
  options.insert(options.end(), {"--faults-after", "200", "--seed", "3"});
  Rig rig(options);
  const std::string log = (rig.dir.path() / "hil.log").string();
  Process hil({TELECOSIM_EXECUTABLE, "run", scenario(rig.dir, "hil", "unix:" + rig.bus, 30)}, log);
  EXPECT_EQ(hil.wait(), 1);
  std::stringstream output;
  output << std::ifstream(log).rdbuf();
  EXPECT_THAT(output.str(), ::testing::HasSubstr("initialised: stepping"));
  EXPECT_TRUE(std::regex_search(output.str(), std::regex("machine fault, neutral sent: " + fault)))
      << output.str();
  const master::CsvTable t = master::read_csv(rig.dir.path() / "hil.csv");
  EXPECT_GT(t.rows(), 10u);  // 200 frames are 16 or more cycles of 10 ms

  Rig clean;
  Process ok({TELECOSIM_EXECUTABLE, "run", scenario(clean.dir, "hil", "unix:" + clean.bus, 1)});
  EXPECT_EQ(ok.wait(), 0);
}

TEST(HardwareInTheLoop, CorruptedFramesLatchAFault) {
  // A flipped bit never passes the CRC: five of one message in a row latch.
  expect_fault_stop({"--corrupt", "0.3"},
                    "repeated bad frames \\((status|positions? [a-z/]+|the command echo) rejected "
                    "5 times in a row, last: bad CRC\\) \\[fault_code 2\\]|"
                    "(basket|winch) encoder .*\\[fault_code [45]\\]");
}

TEST(HardwareInTheLoop, DroppedFramesLatchAFault) {
  // Lost answers: a node that misses two SYNCs in a row, or a message that
  // goes stale.
  expect_fault_stop(
      {"--drop", "0.5"},
      "(stale feedback|basket encoder|winch encoder) \\(.*\\) \\[fault_code [145]\\]");
}

TEST(HardwareInTheLoop, ThroughSocketcandTheRunIsTheSameAsThroughTheUnixBus) {
  Rig local;
  Rig remote({"--socketcand", "0"}, "-remote");  // any free port, reported
  const std::string port = socketcand_port(remote.vbus_process);
  Process a({TELECOSIM_EXECUTABLE, "run", scenario(local.dir, "hil", "unix:" + local.bus, 4)});
  const std::string log = (remote.dir.path() / "hil.log").string();
  Process b({TELECOSIM_EXECUTABLE, "run",
             scenario(remote.dir, "hil", "socketcand://127.0.0.1:" + port + "/can0", 4)},
            log);
  ASSERT_EQ(a.wait(), 0);
  ASSERT_EQ(b.wait(), 0) << std::ifstream(log).rdbuf();
  const master::CsvTable x = master::read_csv(local.dir.path() / "hil.csv");
  const master::CsvTable y = master::read_csv(remote.dir.path() / "hil.csv");
  ASSERT_EQ(x.rows(), 401u);
  ASSERT_EQ(y.rows(), x.rows());
  // Both transports carry the frames intact; the runs differ only by how
  // many bring-up cycles (machine at rest) passed before the ECU answered,
  // so they agree as the twin comparison must.
  for (const char* column : kAgreeingColumns) {
    double worst = 0;
    for (std::size_t k = 0; k < x.rows(); ++k)
      worst = std::max(worst, std::abs(x.column(column)[k] - y.column(column)[k]));
    EXPECT_LE(worst, kAgreement) << column;
  }
}

TEST(Socketcand, PythonCanSeesTheCommandFramesAndItsFramesReachTheHost) {
  TempDir dir;
  const std::string bus = (dir.path() / "bus.sock").string();
  const Process bus_process = vbus(bus, {"--socketcand", "0"});
  const std::string port = socketcand_port(bus_process);
  CanChannel host = CanChannel::connect_unix(bus);
  const std::string decoded = (dir.path() / "decoded.txt").string();
  const std::string log = (dir.path() / "peer.log").string();
  Process peer({"/usr/bin/python3", TELECOSIM_SOCKETCAND_PEER, port, "6", decoded}, log);

  // The component's codec sends command cycles; its gateway client listens.
  GatewayClient client{GatewayClientConfig{}};
  Command c;
  c.drive = {10, -20, 30, -40, 50, 0, 127};
  c.enable = true;
  std::vector<Command> sent;
  bool got_status = false;
  // Until python answers: its interpreter and python-can take seconds to
  // start on a loaded machine, so the bound is generous (a minute).
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  for (int cycle = 0; !got_status && std::chrono::steady_clock::now() < deadline; ++cycle) {
    c.counter = static_cast<std::uint8_t>(cycle & 0x0F);
    for (const CanMessage& m : encode_command(c, {})) ASSERT_TRUE(host.write(m));
    sent.push_back(c);
    if (host.wait_readable(std::chrono::milliseconds(20))) {
      while (std::optional<ReceivedFrame> f = host.read()) {
        client.receive(f->message);
        got_status = client.status().state == MachineState::kEnabled;
      }
    }
  }
  EXPECT_EQ(peer.wait(), 0) << std::ifstream(log).rdbuf();
  // The injected status, decoded by our client: every field as python wrote it.
  ASSERT_TRUE(got_status);
  EXPECT_EQ(client.status().fault_code, 7);
  EXPECT_EQ(client.status().echoed_counter, 9);
  EXPECT_EQ(client.status().saturated_mask, 0x05);
  EXPECT_EQ(client.status().stalled_mask, 0x02);
  EXPECT_EQ(client.rejected_frames(), 0);

  // What python decoded (per docs/can-protocol.md, its own CRC) is what we
  // sent: frame 0 of each cycle carries the first six axes.
  std::ifstream in(decoded);
  int counter = 0, enable = 0, stop = 0, index = 0, lines = 0;
  while (in >> counter >> enable >> stop >> index) {
    std::array<int, 6> d{};
    for (int& v : d) in >> v;
    ++lines;
    EXPECT_EQ(enable, 1);
    EXPECT_EQ(stop, 0);
    if (index == 0) {
      for (std::size_t a = 0; a < 6; ++a) EXPECT_EQ(d[a], c.drive[a]) << a;
    } else {
      EXPECT_EQ(index, 1);
      EXPECT_EQ(d[0], 127);  // winch
    }
  }
  EXPECT_EQ(lines, 6);
}

}  // namespace
}  // namespace telecosim::hardware
