// telehandler_can.fmu against a second ECU written from docs/can-protocol.md
// alone: its own CRC, identifiers, frame layouts, gateway rules and CANopen
// encoders; it shares no code with the hardware library or the virtual ECU.
// It serves the unix bus itself (one struct can_frame per SOCK_SEQPACKET
// datagram, as the document says of `telecosim vbus`), so the FMU talks to
// it directly, in lockstep, through its C API.
//
// Every fault class of the document's fault table ends with the fault's
// documented name within the documented number of cycles, and the last
// command cycle the ECU receives is neutral, disabled, with the stop bit.
#include <linux/can.h>
#include <poll.h>
#include <stdlib.h>
#include <sys/eventfd.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "telecosim/fmu_import/error.hpp"
#include "telecosim/fmu_import/instance.hpp"

namespace {

// ---- The document, section by section --------------------------------------

/// "CRC-8/SAE-J1850 (poly 0x1D, init 0xFF, xor-out 0xFF; check 0x4B)".
std::uint8_t crc8(const std::uint8_t* bytes, std::size_t n) {
  std::uint8_t crc = 0xFF;
  for (std::size_t i = 0; i < n; ++i) {
    crc ^= bytes[i];
    for (int bit = 0; bit < 8; ++bit)
      crc = static_cast<std::uint8_t>((crc & 0x80) ? (crc << 1) ^ 0x1D : crc << 1);
  }
  return static_cast<std::uint8_t>(crc ^ 0xFF);
}

/// "over the identifier (29 bits, 4 bytes little endian, without the
/// extended-frame flag) and bytes 0-6".
std::uint8_t frame_crc(std::uint32_t id29, const std::uint8_t* data) {
  std::uint8_t bytes[11] = {static_cast<std::uint8_t>(id29), static_cast<std::uint8_t>(id29 >> 8),
                            static_cast<std::uint8_t>(id29 >> 16),
                            static_cast<std::uint8_t>(id29 >> 24)};
  std::memcpy(bytes + 4, data, 7);
  return crc8(bytes, 11);
}

// Identifiers (defaults: host 0x27, gateway 0x80).
constexpr std::uint32_t kCommandId = 0x0CEF8027;
constexpr std::uint32_t kStatusId = 0x0CFF1080;
constexpr std::array<std::uint32_t, 3> kPositionIds{0x0CFF1180, 0x0CFF1280, 0x0CFF1380};
constexpr std::uint32_t kSync = 0x080;
constexpr std::uint8_t kBasketNode = 0x11, kWinchNode = 0x12;
constexpr double kPi = 3.14159265358979323846;

/// Axis speeds of the ECU's machine at full valve [rad/s or m/s]: a simple
/// integrator per axis, q += drive / 127 * speed * period.
constexpr std::array<double, 7> kSpeed{0.10, 0.08, 0.20, 0.20, 0.30, 0.20, 0.30};
constexpr double kPeriod = 0.01;  // s, the command period and the ECU's step

struct CommandCycle {
  int sync = 0;  ///< SYNCs received before this cycle
  std::uint8_t counter = 0;
  bool enable = false, stop = false;
  std::array<std::int8_t, 7> drive{};
};

/// What goes wrong, from which SYNC on (counted from the first SYNC the
/// ECU answers while enabled).
struct Injection {
  enum Kind {
    kNone,
    kSilence,          ///< no answer at all
    kBadCrc,           ///< gateway message `message` (0 status, 1-3 positions)
    kRepeatedCounter,  ///< position message `message` repeats its sequence counter
    kGatewayFault,     ///< status state 3, fault code 9
    kLeavesEnabled,    ///< an interlock: state "ready"
    kRefusesEnable,    ///< never reports "enabled"
    kEncoderReboot,    ///< encoder `message` (0 basket, 1 winch) sends a boot-up heartbeat
    kEncoderShortPdo,  ///< encoder `message` sends 3-byte position PDOs
    kEncoderSilent,    ///< encoder `message` stops answering
    kCommandsLost,     ///< the gateway no longer receives commands
  };
  Kind kind = kNone;
  int message = 0;
  int from = 20;
};

class DocumentEcu {
 public:
  DocumentEcu(std::string path, Injection injection, double basket_start = 0.0)
      : path_(std::move(path)), injection_(injection) {
    q_ = {0.0, 0.3, 2.0, -0.3, basket_start, 0.0, 1.0};
    listener_ = ::socket(AF_UNIX, SOCK_SEQPACKET, 0);
    sockaddr_un a{};
    a.sun_family = AF_UNIX;
    std::strncpy(a.sun_path, path_.c_str(), sizeof a.sun_path - 1);
    // Listening before the FMU is started: its connect cannot race us.
    if (::bind(listener_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 ||
        ::listen(listener_, 1) != 0) {
      ADD_FAILURE() << "cannot listen on " << path_ << ": " << std::strerror(errno);
    }
    stop_ = ::eventfd(0, 0);
    thread_ = std::thread([this] { serve(); });
  }
  ~DocumentEcu() {
    const std::uint64_t one = 1;
    (void)!::write(stop_, &one, sizeof one);
    thread_.join();
    for (int fd : {listener_, client_, stop_})
      if (fd >= 0) ::close(fd);
    std::filesystem::remove(path_);
  }

  /// Until the FMU has closed its end of the bus: every frame it sent has
  /// been handled (the socket delivers them in order, then the end).
  void wait_closed() const {
    std::unique_lock lock(mutex_);
    if (!closed_cv_.wait_for(lock, std::chrono::seconds(60), [&] { return closed_; }))
      ADD_FAILURE() << "the FMU never closed the bus";
  }

  std::vector<CommandCycle> cycles() const {
    std::lock_guard lock(mutex_);
    return cycles_;
  }
  std::array<double, 7> positions() const {
    std::lock_guard lock(mutex_);
    return answered_q_;
  }
  int syncs() const {
    std::lock_guard lock(mutex_);
    return syncs_;
  }
  /// The SYNC at which the injection started (-1: not yet).
  int injected_at() const {
    std::lock_guard lock(mutex_);
    return injected_at_;
  }
  int first_enabled_sync() const {
    std::lock_guard lock(mutex_);
    return first_enabled_sync_;
  }

 private:
  bool poll_in(int fd) {
    pollfd p[2] = {{fd, POLLIN, 0}, {stop_, POLLIN, 0}};
    while (::poll(p, 2, -1) < 0)
      if (errno != EINTR) return false;
    return (p[1].revents & POLLIN) == 0 && (p[0].revents & (POLLIN | POLLHUP)) != 0;
  }
  void send(std::uint32_t id, bool extended, std::initializer_list<std::uint8_t> data) {
    can_frame f{};
    f.can_id = extended ? (id | CAN_EFF_FLAG) : id;
    f.can_dlc = static_cast<std::uint8_t>(data.size());
    std::copy(data.begin(), data.end(), f.data);
    (void)!::send(client_, &f, sizeof f, 0);
  }
  void send_sealed(std::uint32_t id, std::array<std::uint8_t, 8> d) {
    d[7] = frame_crc(id, d.data());
    send(id, true, {d[0], d[1], d[2], d[3], d[4], d[5], d[6], d[7]});
  }
  bool active(Injection::Kind k) const {
    return injection_.kind == k && injected_at_ >= 0 && syncs_ >= injected_at_;
  }

  void serve() {
    if (!poll_in(listener_)) return;
    client_ = ::accept(listener_, nullptr, nullptr);
    // "The encoders' boot-up heartbeats (sent once when the ECU starts)".
    send(0x700 + kBasketNode, false, {0x00});
    send(0x700 + kWinchNode, false, {0x00});
    while (poll_in(client_)) {
      can_frame f{};
      if (::recv(client_, &f, sizeof f, 0) != sizeof f) break;  // the FMU left
      std::lock_guard lock(mutex_);
      handle(f);
    }
    std::lock_guard lock(mutex_);
    closed_ = true;
    closed_cv_.notify_all();
  }

  void handle(const can_frame& f) {
    const bool extended = (f.can_id & CAN_EFF_FLAG) != 0;
    const std::uint32_t id = f.can_id & (extended ? CAN_EFF_MASK : CAN_SFF_MASK);
    if (extended && id == kCommandId) return command_frame(f);
    if (extended) return;
    if (id == kSync) return sync();
    if (id == 0x000 && f.can_dlc == 2 && f.data[0] == 0x01) {  // NMT start
      if (f.data[1] == kBasketNode || f.data[1] == 0) operational_[0] = true;
      if (f.data[1] == kWinchNode || f.data[1] == 0) operational_[1] = true;
      return;
    }
    for (std::uint8_t node : {kBasketNode, kWinchNode}) {
      // Expedited download of 0x1800 sub 5 (2 bytes): acknowledge.
      if (id == 0x600u + node && f.can_dlc == 8 && f.data[0] == 0x2B && f.data[1] == 0x00 &&
          f.data[2] == 0x18 && f.data[3] == 0x05) {
        send(0x580u + node, false, {0x60, 0x00, 0x18, 0x05, 0, 0, 0, 0});
      }
    }
  }

  /// "Two frames per cycle, same counter": bits 0-3 counter, 4 enable,
  /// 5 stop, 6-7 frame index; int8 drives; -128 only in unused slots.
  void command_frame(const can_frame& f) {
    if (f.can_dlc != 8 || f.data[7] != frame_crc(kCommandId, f.data)) return;
    const int index = f.data[0] >> 6;
    if (index > 1) return;
    for (int k = 0; k < 6; ++k) {
      const bool commanded = 6 * index + k < 7;
      if ((f.data[1 + k] == 0x80) == commanded) return;
    }
    const std::uint8_t counter = f.data[0] & 0x0F;
    if (index == 0) {
      half_ = CommandCycle{};
      half_->counter = counter;
      half_->enable = (f.data[0] & 0x10) != 0;
      half_->stop = (f.data[0] & 0x20) != 0;
      for (int k = 0; k < 6; ++k) half_->drive[k] = static_cast<std::int8_t>(f.data[1 + k]);
      return;
    }
    if (!half_ || half_->counter != counter) return;
    CommandCycle c = *half_;
    half_.reset();
    c.drive[6] = static_cast<std::int8_t>(f.data[1]);
    c.sync = syncs_;
    cycles_.push_back(c);                          // what a listener on the bus sees
    if (active(Injection::kCommandsLost)) return;  // ... but the gateway does not
    if (last_counter_ == counter) return;          // "a repeated counter is stale"
    last_counter_ = counter;
    since_command_s_ = 0;
    const bool at_rest = std::all_of(c.drive.begin(), c.drive.end(), [](auto d) { return d == 0; });
    if (refusing() && c.enable && injected_at_ < 0) injected_at_ = syncs_ + 1;  // its answer
    if (c.stop || !c.enable) {
      enabled_ = false;
    } else if (!enabled_ && at_rest && !refusing()) {
      enabled_ = true;  // "enable accepted only with every drive value 0"
    }
    drive_ = enabled_ ? c.drive : std::array<std::int8_t, 7>{};
  }
  bool refusing() const { return injection_.kind == Injection::kRefusesEnable; }

  /// "Each CANopen SYNC advances the machine by one step and answers with
  /// that step's feedback."
  void sync() {
    ++syncs_;
    since_command_s_ += kPeriod;
    if (since_command_s_ > 0.1 + 1e-9) {  // the gateway's 100 ms watchdog
      enabled_ = false;
      drive_ = {};
    }
    if (enabled_ && first_enabled_sync_ < 0) first_enabled_sync_ = syncs_;
    if (first_enabled_sync_ >= 0 && injected_at_ < 0 && injection_.kind != Injection::kNone &&
        syncs_ >= first_enabled_sync_ + injection_.from) {
      injected_at_ = syncs_;
    }
    for (std::size_t a = 0; a < 7; ++a) q_[a] += drive_[a] / 127.0 * kSpeed[a] * kPeriod;
    if (active(Injection::kLeavesEnabled)) enabled_ = false, drive_ = {};
    if (active(Injection::kSilence)) return;

    const bool fault = active(Injection::kGatewayFault);
    std::array<std::uint8_t, 8> status{static_cast<std::uint8_t>(fault      ? 3
                                                                 : enabled_ ? 2
                                                                            : 1),
                                       static_cast<std::uint8_t>(fault ? 9 : 0),
                                       last_counter_.value_or(0),
                                       0,
                                       0,
                                       0xFF,
                                       0xFF,
                                       0};
    send_gateway(0, kStatusId, status);
    // "Two signed 24-bit little-endian values in units of 1e-5"; byte 6 the
    // message's own sequence counter.
    const std::array<std::array<int, 2>, 3> axes{{{0, 1}, {2, 3}, {5, -1}}};
    for (std::size_t k = 0; k < 3; ++k) {
      std::array<std::uint8_t, 8> d{};
      for (int v = 0; v < 2; ++v) {
        const int axis = axes[k][static_cast<std::size_t>(v)];
        const std::int32_t counts =
            axis < 0 ? -0x800000 : static_cast<std::int32_t>(std::lround(q_[axis] / 1e-5));
        const auto u = static_cast<std::uint32_t>(counts);
        for (int b = 0; b < 3; ++b) d[3 * v + b] = static_cast<std::uint8_t>(u >> (8 * b));
      }
      if (!active(Injection::kRepeatedCounter) || injection_.message != static_cast<int>(k + 1))
        ++sequence_[k];
      d[6] = sequence_[k];
      send_gateway(static_cast<int>(k + 1), kPositionIds[k], d);
    }
    for (std::size_t a = 0; a < 7; ++a) {
      answered_q_[a] =
          (a == 4 || a == 6) ? q_[a] : std::lround(q_[a] / 1e-5) * 1e-5;  // as the host reads
    }
    // Basket: 4096 counts per turn, raw 0 at 0 rad; winch: 10000 counts/m,
    // 24-bit counter. Heartbeat, then the position when operational.
    const std::array<std::uint8_t, 2> nodes{kBasketNode, kWinchNode};
    for (std::size_t e = 0; e < 2; ++e) {
      const bool mine = injection_.message == static_cast<int>(e);
      if (mine && active(Injection::kEncoderSilent)) continue;
      if (mine && active(Injection::kEncoderReboot) && syncs_ == injected_at_) {
        send(0x700u + nodes[e], false, {0x00});
        operational_[e] = false;
        continue;
      }
      send(0x700u + nodes[e], false, {static_cast<std::uint8_t>(operational_[e] ? 0x05 : 0x7F)});
      if (!operational_[e]) continue;
      const double counts = e == 0 ? std::round(q_[4] * 4096 / (2 * kPi)) : std::round(q_[6] * 1e4);
      const double modulus = e == 0 ? 4096 : 16777216.0;
      const auto raw = static_cast<std::uint32_t>(counts - modulus * std::floor(counts / modulus));
      if (e == 0) answered_q_[4] = counts / (4096 / (2 * kPi));
      if (e == 1) answered_q_[6] = counts / 1e4;
      if (mine && active(Injection::kEncoderShortPdo)) {
        send(0x180u + nodes[e], false,
             {static_cast<std::uint8_t>(raw), static_cast<std::uint8_t>(raw >> 8),
              static_cast<std::uint8_t>(raw >> 16)});
      } else {
        send(0x180u + nodes[e], false,
             {static_cast<std::uint8_t>(raw), static_cast<std::uint8_t>(raw >> 8),
              static_cast<std::uint8_t>(raw >> 16), static_cast<std::uint8_t>(raw >> 24)});
      }
    }
  }
  void send_gateway(int message, std::uint32_t id, std::array<std::uint8_t, 8> d) {
    d[7] = frame_crc(id, d.data());
    if (active(Injection::kBadCrc) && injection_.message == message) d[7] ^= 0x01;
    send(id, true, {d[0], d[1], d[2], d[3], d[4], d[5], d[6], d[7]});
  }

  std::string path_;
  Injection injection_;
  int listener_ = -1, client_ = -1, stop_ = -1;
  std::thread thread_;
  mutable std::mutex mutex_;
  mutable std::condition_variable closed_cv_;
  bool closed_ = false;
  std::array<double, 7> q_{};
  std::array<double, 7> answered_q_{};
  std::optional<CommandCycle> half_;
  std::optional<std::uint8_t> last_counter_;
  std::array<std::int8_t, 7> drive_{};
  bool enabled_ = false;
  double since_command_s_ = 0;
  std::array<std::uint8_t, 3> sequence_{};
  std::array<bool, 2> operational_{};
  std::vector<CommandCycle> cycles_;
  int syncs_ = 0;
  int first_enabled_sync_ = -1;
  int injected_at_ = -1;
};

// ---- The host under test: telehandler_can.fmu through its C API ------------

using telecosim::fmu_import::FmiCallError;
using telecosim::fmu_import::Fmu;
using telecosim::fmu_import::Instance;
constexpr const char* kAxes[] = {"slew", "luff", "extension", "fork", "basket", "crane", "winch"};

struct SocketDir {
  SocketDir() {
    char pattern[] = "/tmp/tcs-XXXXXX";
    path = ::mkdtemp(pattern);
  }
  ~SocketDir() { std::filesystem::remove_all(path); }
  std::string path;
};

std::unique_ptr<Instance> start(const std::string& socket, bool expect_ok = true) {
  static const auto fmu = Fmu::load(TELECOSIM_TELEHANDLER_CAN_FMU);
  auto i = std::make_unique<Instance>(fmu, "can");
  i->set_string(i->value_reference("bus", telecosim::fmi2::VariableType::kString),
                "unix:" + socket);
  i->set_boolean(i->value_reference("lockstep", telecosim::fmi2::VariableType::kBoolean), true);
  i->set_real("command_period_s", kPeriod);
  i->set_real("response_timeout_s", 1.0);  // generous: the ECU thread may be descheduled
  i->setup_experiment(0.0);
  i->enter_initialization_mode();
  if (expect_ok) i->exit_initialization_mode();
  return i;
}

void set_commands(Instance& i, const std::array<double, 7>& c) {
  for (std::size_t a = 0; a < 7; ++a) i.set_real(std::string("cmd.") + kAxes[a], c[a]);
}

void expect_last_cycle_neutral_stop(const DocumentEcu& ecu) {
  const auto cycles = ecu.cycles();
  ASSERT_FALSE(cycles.empty());
  const CommandCycle& last = cycles.back();
  for (std::int8_t d : last.drive) EXPECT_EQ(d, 0);
  EXPECT_FALSE(last.enable);
  EXPECT_TRUE(last.stop);
}

TEST(DocumentEcu, TheCrcIsTheDocumentedOne) {
  const std::uint8_t check[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  EXPECT_EQ(crc8(check, 9), 0x4B);
  // The worked example of the document: a status "ready", echo 5.
  const std::uint8_t status[7] = {0x01, 0x00, 0x05, 0x00, 0x00, 0xFF, 0xFF};
  EXPECT_EQ(frame_crc(kStatusId, status), 0x4C);  // by hand (0xF0 with the EFF flag)
}

TEST(DocumentEcu, BringUpAndTheStepScenarioFollowTheDocument) {
  SocketDir dir;
  DocumentEcu ecu(dir.path + "/bus", {});
  auto fmu = start(dir.path + "/bus");
  // Bring-up, as documented: no drive and no enable until every node is up,
  // then one enabled cycle at rest, acknowledged before t = 0.
  {
    const auto cycles = ecu.cycles();
    ASSERT_FALSE(cycles.empty());

    std::size_t first_enable = 0;
    while (first_enable < cycles.size() && !cycles[first_enable].enable) ++first_enable;
    ASSERT_LT(first_enable, cycles.size());
    for (const CommandCycle& c : cycles) {
      for (std::int8_t d : c.drive) EXPECT_EQ(d, 0);
      EXPECT_FALSE(c.stop);
    }
    // The documented start-up: boot-ups (answered in cycle 1), SDO in cycle
    // 2, NMT start in cycle 3 (operational in its answer), the enable at
    // rest in cycle 4, answered "enabled": t = 0 after 4 SYNCs.
    EXPECT_EQ(ecu.syncs(), 4);
    EXPECT_EQ(first_enable, 3u);
    EXPECT_EQ(cycles.size(), 4u);
    EXPECT_EQ(cycles.back().sync, ecu.syncs() - 1);
    EXPECT_EQ(ecu.first_enabled_sync(), ecu.syncs());  // answered "enabled" to its SYNC
  }
  EXPECT_TRUE(
      fmu->get_boolean(fmu->value_reference("enabled", telecosim::fmi2::VariableType::kBoolean)));
  // A step on every axis for 1 s, then rest: the drive is round(127 c) from
  // the cycle after the step, and the outputs are the ECU's positions.
  const std::array<double, 7> step{0.5, -0.3, 0.25, 0.4, -0.6, 0.2, 0.35};
  for (int n = 0; n < 150; ++n) {
    set_commands(*fmu, n < 100 ? step : std::array<double, 7>{});
    ASSERT_EQ(fmu->do_step(n * kPeriod, kPeriod), fmi2OK) << n << ": " << fmu->last_problem();
    const CommandCycle last = ecu.cycles().back();
    for (std::size_t a = 0; a < 7; ++a) {
      const int expected = n < 100 ? static_cast<int>(std::lround(127 * step[a])) : 0;
      EXPECT_EQ(last.drive[a], expected) << kAxes[a] << " " << n;
      EXPECT_NEAR(fmu->get_real(std::string("q.") + kAxes[a]), ecu.positions()[a], 1e-9)
          << kAxes[a] << " " << n;
    }
    EXPECT_TRUE(last.enable);
  }
  // 100 cycles of 10 ms at drive 64 of 127 on the 0.1 rad/s axis,
  // integrated exactly and reported to the gateway's 1e-5.
  EXPECT_NEAR(ecu.positions()[0], 64 / 127.0 * 0.10 * 1.0, 0.5e-5 + 1e-12);
  fmu->terminate();
  fmu.reset();  // fmi2FreeInstance: the FMU leaves the bus
  ecu.wait_closed();
  const CommandCycle last = ecu.cycles().back();
  for (std::int8_t d : last.drive) EXPECT_EQ(d, 0);
  EXPECT_FALSE(last.enable);
}

TEST(DocumentEcu, TheBasketReadsWhereItStandsAnywhereInItsRange) {
  for (double basket : {-3.14, -1.5, -0.05, 0.0, 0.05, 2.0, 3.14}) {
    SocketDir dir;
    DocumentEcu ecu(dir.path + "/bus", {}, basket);
    auto fmu = start(dir.path + "/bus");
    EXPECT_NEAR(fmu->get_real("q.basket"), basket, kPi / 4096 + 1e-12) << basket;
  }
}

/// A fault injected 20 SYNCs after the machine enabled, with the slew
/// driven: the FMU must discard the step with the fault's text after
/// `cycles` SYNCs (the injected one included) and send neutral with stop.
struct FaultCase {
  Injection injection;
  std::string text;  ///< the documented name and detail
  int cycles;        ///< SYNCs answered (or not) from the injection until the FMU stops
  int code;          ///< fault_code
};

void run_fault(const FaultCase& fc) {
  SCOPED_TRACE(fc.text);
  SocketDir dir;
  DocumentEcu ecu(dir.path + "/bus", fc.injection);
  auto fmu = start(dir.path + "/bus");
  set_commands(*fmu, {0.3, 0, 0, 0, 0, 0, 0});
  int n = 0;
  for (; n < 200; ++n)
    if (fmu->do_step(n * kPeriod, kPeriod) != fmi2OK) break;
  ASSERT_LT(n, 200) << "no fault";
  EXPECT_NE(fmu->last_problem().find("machine fault, neutral sent: " + fc.text), std::string::npos)
      << fmu->last_problem();
  ASSERT_GE(ecu.injected_at(), 0);
  EXPECT_EQ(ecu.syncs() - ecu.injected_at(), fc.cycles - 1) << fmu->last_problem();
  EXPECT_EQ(
      fmu->get_integer(fmu->value_reference("fault_code", telecosim::fmi2::VariableType::kInteger)),
      fc.code);
  fmu.reset();
  ecu.wait_closed();
  expect_last_cycle_neutral_stop(ecu);
}

TEST(DocumentEcu, EveryFaultClassEndsNeutralWithItsName) {
  using K = Injection;
  const std::vector<FaultCase> cases{
      {{K::kSilence}, "stale feedback (no answer from the gateway to 2 SYNCs in a row", 2, 1},
      {{K::kBadCrc, 0},
       "repeated bad frames (status rejected 5 times in a row, last: bad CRC)",
       5,
       2},
      {{K::kBadCrc, 1},
       "repeated bad frames (positions slew/luff rejected 5 times in a row, last: bad CRC)",
       5,
       2},
      {{K::kBadCrc, 2},
       "repeated bad frames (positions extension/fork rejected 5 times in a row, last: bad CRC)",
       5,
       2},
      {{K::kBadCrc, 3},
       "repeated bad frames (position crane rejected 5 times in a row, last: bad CRC)",
       5,
       2},
      {{K::kRepeatedCounter, 2},
       "repeated bad frames (positions extension/fork rejected 5 times in a row, last: "
       "repeated sequence counter)",
       5,
       2},
      {{K::kCommandsLost},
       "repeated bad frames (command echo rejected 5 times in a row, last: stale command echo)",
       7,
       2},
      {{K::kGatewayFault}, "gateway fault (the gateway reports fault code 9)", 1, 3},
      {{K::kLeavesEnabled},
       "gateway not enabled (the gateway left 'enabled': it reports 'ready')",
       1,
       6},
      {{K::kEncoderReboot, 0},
       "basket encoder (rebooted: boot-up heartbeat while operational",
       1,
       4},
      {{K::kEncoderShortPdo, 1},
       "winch encoder (position rejected 5 times in a row, last: wrong length)",
       5,
       5},
      {{K::kEncoderSilent, 0},
       "basket encoder (no answer from the basket encoder to 2 SYNCs in a row",
       2,
       4},
  };
  for (const FaultCase& c : cases) run_fault(c);
}

TEST(DocumentEcu, AGatewayThatRefusesEnableFailsInitialisation) {
  SocketDir dir;
  DocumentEcu ecu(dir.path + "/bus", {Injection::kRefusesEnable});
  auto fmu = start(dir.path + "/bus", false);
  EXPECT_THROW(fmu->exit_initialization_mode(), FmiCallError);
  EXPECT_NE(fmu->last_problem().find(
                "the machine did not enable on bus 'unix:" + dir.path +
                "/bus', neutral sent: gateway not enabled (no status reporting 'enabled' "
                "within 200 ms of the enable request; the gateway reports 'ready')"),
            std::string::npos)
      << fmu->last_problem();
  // enable_timeout_s = 0.2 s of 10 ms cycles: the 21st answer without
  // "enabled" latches.
  EXPECT_EQ(ecu.syncs() - ecu.injected_at(), 20);
  fmu.reset();
  ecu.wait_closed();
  expect_last_cycle_neutral_stop(ecu);
}

}  // namespace
