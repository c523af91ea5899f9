/// @file
/// telehandler_can.fmu: the real machine (or the virtual ECU) over CAN,
/// behind exactly the twin's axis contract (DESIGN.md section 4) plus
/// comm_ok, fault_code and feedback ages. Swapping the plant for the
/// machine is the one config line `fmu: telehandler_can.fmu`.
///
/// Lifecycle, in the ros2_control spirit: fmi2ExitInitializationMode opens
/// the bus and requires fresh feedback from the gateway and both encoders
/// (no motion); the machine is then enabled with zero commands. Each
/// fmi2DoStep(t, H) runs H / command_period_s protocol cycles; a latched fault
/// (stale feedback, repeated bad frames, a gateway or encoder fault) sends
/// neutral with the stop bit and discards the step, so the master stops with
/// its results kept. fmi2Terminate and fmi2FreeInstance send neutral and
/// disable. The state cannot be saved or restored: a machine cannot roll back.
///
/// Timing: in lockstep (the virtual ECU) each cycle sends the commands, then
/// a CANopen SYNC, and waits (up to response_timeout_s of wall time) for the
/// ECU's answer, which ends with the winch encoder's frames; otherwise each
/// cycle lasts command_period_s of wall time. tau_ext, initial.* and
/// payload_mass_kg belong to the twin: the machine has its own.
///
/// FMI-LS-BUS (FMI 3.0 build, `bus: ls-bus`, lockstep): the frames travel as
/// LS-BUS CAN Transmit operations through the CAN Bus Terminal, connected by
/// the importer to telehandler_ecu.fmu's (direct communication). The same
/// cycles run event-driven instead of waiting: a step opens its first cycle
/// and asks for Event Mode; each complete answer delivered in Event Mode
/// closes a cycle and opens the next, the step's last one writes the
/// outputs. Bring-up runs the same way in the Event Mode after
/// initialisation. An answer missing when the instant settles counts as
/// missed at the next step; a fault found at a bus point discards the next
/// step. Malformed operations are logged and counted in rejected_frames.

#include <chrono>
#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>

#include "telecosim/contract/axis_contract.hpp"
#include "telecosim/fmu/slave.hpp"
#include "telecosim/hardware/can_channel.hpp"
#include "telecosim/hardware/j1939_id.hpp"
#include "telecosim/hardware/ls_bus_can.hpp"
#include "telecosim/hardware/telehandler_host.hpp"

namespace telecosim::fmu {
namespace {

namespace hw = telecosim::hardware;
using namespace axis_contract;
using Clock = std::chrono::steady_clock;

constexpr fmi2ValueReference kCommOk = kFirstOwnBoolean, kEnabled = kFirstOwnBoolean + 1,
                             kLockstep = kFirstOwnBoolean + 2;
constexpr fmi2ValueReference kCommandPeriod = kFirstOwnReal, kFeedbackTimeout = kFirstOwnReal + 1,
                             kResponseTimeout = kFirstOwnReal + 2,
                             kStartupTimeout = kFirstOwnReal + 3, kMaxRate = kFirstOwnReal + 4,
                             kFeedbackAge = kFirstOwnReal + 5, kEnableTimeout = kFirstOwnReal + 6;
constexpr fmi2ValueReference kFaultCode = kFirstOwnInteger, kRejected = kFirstOwnInteger + 1,
                             kBadFramesToFault = kFirstOwnInteger + 2,
                             kHostAddress = kFirstOwnInteger + 3,
                             kGatewayAddress = kFirstOwnInteger + 4,
                             kMissedAnswers = kFirstOwnInteger + 5;
constexpr fmi2ValueReference kBus = kFirstOwnString;
constexpr std::uint32_t kSyncId = 0x080;
/// The `bus` value that selects the bus terminal (FMI 3.0).
constexpr const char* kLsBus = "ls-bus";

/// The bus named by the `bus` parameter: a SocketCAN interface name,
/// `unix:PATH` (telecosim vbus) or `socketcand://HOST:PORT/BUS` (`ls-bus`
/// is the terminal, handled by the component).
hw::CanChannel open_bus(const std::string& bus) {
  if (bus.empty()) throw std::invalid_argument("parameter 'bus' is empty (can0 or unix:PATH)");
  if (bus.rfind("unix:", 0) == 0) return hw::CanChannel::connect_unix(bus.substr(5));
  if (bus.rfind("socketcand://", 0) == 0) return hw::CanChannel::connect_socketcand(bus);
  if (bus.find("://") != std::string::npos) {
    throw std::invalid_argument("parameter 'bus' = '" + bus +
                                "': unsupported scheme (can0, unix:PATH or "
                                "socketcand://HOST:PORT/BUS)");
  }
  return hw::CanChannel::open_socketcan(bus);
}

class TelehandlerCan final : public Slave {
 public:
  explicit TelehandlerCan(const SlaveContext& context) : Slave(context) {}
  ~TelehandlerCan() override { go_neutral(); }

 protected:
  void DoExitInitializationMode() override {
    const double period_s = real(kCommandPeriod);
    if (!(period_s >= 1e-3 && period_s <= 1.0)) {
      throw std::invalid_argument("command_period_s = " + std::to_string(period_s) +
                                  " is outside [0.001, 1] s");
    }
    period_us_ = static_cast<std::uint32_t>(std::lround(period_s * 1e6));
    hw::TelehandlerHostConfig config;
    config.gateway.addresses.host = hw::j1939_address(integer(kHostAddress), "host_address");
    config.gateway.addresses.gateway =
        hw::j1939_address(integer(kGatewayAddress), "gateway_address");
    config.gateway.command_period_us = period_us_;
    config.gateway.feedback_timeout_us =
        static_cast<std::uint32_t>(std::lround(real(kFeedbackTimeout) * 1e6));
    config.gateway.bad_frames_to_fault = integer(kBadFramesToFault);
    if (config.gateway.bad_frames_to_fault < 1) {
      throw std::invalid_argument(
          "bad_frames_to_fault = " + std::to_string(config.gateway.bad_frames_to_fault) +
          " must be at least 1");
    }
    config.gateway.max_command_rate_per_s = real(kMaxRate);
    const double enable_timeout_s = real(kEnableTimeout);
    if (!(enable_timeout_s >= period_s && enable_timeout_s <= 60.0)) {
      throw std::invalid_argument("enable_timeout_s = " + std::to_string(enable_timeout_s) +
                                  " is outside [command_period_s, 60] s");
    }
    config.gateway.enable_timeout_us =
        static_cast<std::uint32_t>(std::lround(enable_timeout_s * 1e6));
    config.basket.bad_frames_to_fault = config.gateway.bad_frames_to_fault;
    config.winch.bad_frames_to_fault = config.gateway.bad_frames_to_fault;
    config.missed_answers_to_fault = integer(kMissedAnswers);
    if (config.missed_answers_to_fault < 1) {
      throw std::invalid_argument(
          "missed_answers_to_fault = " + std::to_string(config.missed_answers_to_fault) +
          " must be at least 1");
    }
    ls_bus_ = string(kBus) == kLsBus;
    if (ls_bus_) {
      if (!bus_connected()) {
        throw std::runtime_error(
            "parameter 'bus' = 'ls-bus': the CAN bus terminal is not connected (FMI 2.0, or the "
            "importer did not use Event Mode); connect it to telehandler_ecu's in the config's "
            "buses: section");
      }
      if (!boolean(kLockstep)) {
        throw std::invalid_argument(
            "parameter 'bus' = 'ls-bus' runs in lockstep with the ECU: set lockstep: true");
      }
      host_ = std::make_unique<hw::TelehandlerHost>(config);
      // Bring-up as in the socket case, cycle by cycle at the bus points.
      max_bring_up_cycles_ = std::lround(real(kStartupTimeout) / period_s);
      phase_ = Phase::kBringUp;
      begin_cycle();
      flush();
      return;
    }
    try {
      channel_.emplace(open_bus(string(kBus)));
    } catch (const std::exception& e) {
      throw std::runtime_error("parameter 'bus' = '" + string(kBus) + "': " + e.what());
    }
    host_ = std::make_unique<hw::TelehandlerHost>(config);

    // Bring-up: feedback from the gateway and both encoders, a position for
    // every axis, no motion.
    const auto deadline = Clock::now() + seconds(real(kStartupTimeout));
    while (!host_->comm_ok() || !all_positions()) {
      if (host_->gateway().fault() != hw::MachineFault::kNone) {
        throw std::runtime_error("machine fault during bring-up on bus '" + string(kBus) +
                                 "', neutral sent: " + fault_text());
      }
      if (Clock::now() > deadline) {
        throw std::runtime_error("no feedback on bus '" + string(kBus) + "' within " +
                                 std::to_string(real(kStartupTimeout)) +
                                 " s (startup_timeout_s): " + fault_text() +
                                 "; is the machine (or telecosim ecu) on the bus?");
      }
      cycle();
    }
    // Enable at rest and wait for the gateway to report "enabled": an
    // interlock or a gateway that ignores the request fails here, not later
    // with a machine that never moves.
    if (!host_->gateway().request_enable(true)) {
      throw std::runtime_error("the host could not request enable: " + host_->fault_text());
    }
    while (!host_->gateway().enable_confirmed()) {
      if (host_->fault() != hw::MachineFault::kNone) {
        go_neutral();
        throw std::runtime_error("the machine did not enable on bus '" + string(kBus) +
                                 "', neutral sent: " + fault_text());
      }
      cycle();
    }
    for (std::size_t a = 0; a < kAxes.size(); ++a) previous_[a] = *host_->position(a);
    write_outputs(0.0);
  }

  StepResult DoStep(double current_time_s, double step_s) override {
    const double cycles_real = step_s * 1e6 / period_us_;
    const long cycles = std::lround(cycles_real);
    if (cycles < 1 || std::abs(cycles_real - static_cast<double>(cycles)) > 1e-9 * cycles_real) {
      throw std::invalid_argument("communication step " + std::to_string(step_s) +
                                  " s is not a whole multiple of command_period_s " +
                                  std::to_string(period_us_ * 1e-6) + " s");
    }
    std::array<double, hw::kAxisCount> commands{};
    for (std::size_t a = 0; a < kAxes.size(); ++a) commands[a] = real(at(kCmd, a));
    if (ls_bus_) return step_on_bus(current_time_s, step_s, cycles, commands);
    host_->gateway().set_commands(commands);
    for (long n = 0; n < cycles; ++n) {
      cycle();
      if (host_->fault() != hw::MachineFault::kNone) {
        go_neutral();
        write_outputs(step_s);
        return StepResult::discard(current_time_s, "machine fault, neutral sent: " + fault_text(),
                                   true);
      }
    }
    write_outputs(step_s);
    return StepResult::ok();
  }

  void DoTerminate() override {
    go_neutral();
    if (late_answers_ > 0) {
      log(fmi2OK, "logStatusWarning",
          std::to_string(late_answers_) + " lockstep answers came after response_timeout_s");
    }
  }

  void DoReset() override {
    go_neutral();
    host_.reset();
    channel_.reset();
    outbox_.clear();
    cycle_open_ = false;
    ls_bus_ = false;
    phase_ = Phase::kBringUp;
    bring_up_cycles_ = cycles_left_ = malformed_operations_ = 0;
  }

  /// LS-BUS: the frames of the ECU, each step of the protocol that they
  /// complete.
  void DoBusReceive(std::span<const std::uint8_t> operations) override {
    if (!ls_bus_ || !host_) return;
    const hw::ls_bus::Decoded decoded = hw::ls_bus::decode(operations);
    for (const std::string& reason : decoded.reasons) {
      log(fmi2Warning, "logStatusWarning", "malformed LS-BUS operation rejected: " + reason);
    }
    malformed_operations_ += static_cast<long>(decoded.malformed.size());
    for (const hw::ls_bus::Operation& op : decoded.operations) {
      if (const auto* t = std::get_if<hw::ls_bus::Transmit>(&op); t != nullptr && !t->remote) {
        host_->receive(t->message);
        note(t->message);
      }
    }
    if (cycle_open_ && answered_) {
      end_cycle();
      advance();
    }
    flush();
  }

 private:
  /// The latched fault in words, with its code: "stale feedback (status
  /// 120 ms old, limit 100 ms) [fault_code 1]".
  std::string fault_text() const {
    return host_->fault_text() + " [fault_code " +
           std::to_string(static_cast<int>(host_->fault())) + "]";
  }

  enum class Phase { kBringUp, kEnabling, kReady };

  [[nodiscard]] bool all_positions() const {
    for (std::size_t a = 0; a < kAxes.size(); ++a)
      if (!host_->position(a)) return false;
    return true;
  }

  /// LS-BUS: open the step's first cycle; the event that follows runs the
  /// rest (advance()).
  StepResult step_on_bus(double current_time_s, double step_s, long cycles,
                         const std::array<double, hw::kAxisCount>& commands) {
    if (phase_ != Phase::kReady) {
      throw std::runtime_error(
          phase_ == Phase::kBringUp
              ? "no feedback on the LS-BUS terminal during initialisation (" + fault_text() +
                    "): is it connected to telehandler_ecu's, and is the ECU answering?"
              : "the machine did not enable during initialisation: " + fault_text());
    }
    if (cycle_open_) end_cycle();  // the last step's answer never came
    if (host_->fault() != hw::MachineFault::kNone) {
      go_neutral();
      write_outputs(step_s);
      return StepResult::discard(current_time_s, "machine fault, neutral sent: " + fault_text(),
                                 true);
    }
    host_->gateway().set_commands(commands);
    step_s_ = step_s;
    cycles_left_ = cycles - 1;
    begin_cycle();
    flush();
    return StepResult::ok();
  }

  /// LS-BUS: after a cycle closed, what the protocol does next: the
  /// bring-up's checks and cycles, then the step's remaining cycles.
  void advance() {
    switch (phase_) {
      case Phase::kBringUp:
        if (host_->comm_ok() && all_positions()) {
          if (!host_->gateway().request_enable(true)) {
            throw std::runtime_error("the host could not request enable: " + host_->fault_text());
          }
          phase_ = Phase::kEnabling;
          return advance();
        }
        if (host_->gateway().fault() != hw::MachineFault::kNone) {
          throw std::runtime_error("machine fault during bring-up on the LS-BUS terminal: " +
                                   fault_text());
        }
        if (++bring_up_cycles_ > max_bring_up_cycles_) {
          throw std::runtime_error("no feedback on the LS-BUS terminal within " +
                                   std::to_string(max_bring_up_cycles_) +
                                   " cycles (startup_timeout_s): " + fault_text());
        }
        begin_cycle();
        return;
      case Phase::kEnabling:
        if (host_->gateway().enable_confirmed()) {
          phase_ = Phase::kReady;
          for (std::size_t a = 0; a < kAxes.size(); ++a) previous_[a] = *host_->position(a);
          write_outputs(0.0);
          return;
        }
        if (host_->fault() != hw::MachineFault::kNone) {
          go_neutral();
          throw std::runtime_error(
              "the machine did not enable on the LS-BUS terminal, neutral "
              "sent: " +
              fault_text());
        }
        begin_cycle();
        return;
      case Phase::kReady:
        if (host_->fault() != hw::MachineFault::kNone) {
          go_neutral();
          write_outputs(step_s_);
          return;
        }
        if (cycles_left_ > 0) {
          --cycles_left_;
          begin_cycle();
          return;
        }
        write_outputs(step_s_);
        return;
    }
  }

  /// LS-BUS: the queued frames as one Tx_Data value.
  void flush() {
    if (outbox_.empty()) return;
    bus_send(hw::ls_bus::encode(outbox_));
    outbox_.clear();
  }

  static Clock::duration seconds(double s) {
    return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
  }

  void send(const hw::CanMessage& m) {
    if (ls_bus_) {
      outbox_.emplace_back(hw::ls_bus::Transmit{m, false});
      return;
    }
    if (!channel_->write(m)) throw hw::CanError("bus '" + string(kBus) + "': send buffer full");
  }

  /// Feed what has arrived until `done()` or `deadline`.
  template <typename Done>
  void receive_until(Clock::time_point deadline, Done done) {
    while (!done()) {
      const auto left =
          std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
      if (left.count() <= 0 && !channel_->wait_readable(std::chrono::milliseconds(0))) return;
      if (!channel_->wait_readable(std::max(left, std::chrono::milliseconds(0)))) continue;
      while (std::optional<hw::ReceivedFrame> f = channel_->read()) {
        if (!f->error_frame) {
          host_->receive(f->message);
          note(f->message);
        }
        if (done()) return;
      }
    }
  }

  /// Lockstep: the ECU's answer to a SYNC ends with the winch encoder's
  /// heartbeat, followed by its position when it is operational. A complete
  /// answer is this cycle's when its status echoes the counter just sent,
  /// when it carried no valid status, or when no earlier SYNC is still
  /// unanswered; otherwise it is an earlier SYNC's, late past its time-out:
  /// taken in and waited past.
  void note(const hw::CanMessage& m) {
    const std::uint8_t winch = hw::winch_encoder_config().node_id;
    bool complete = false;
    // A boot-up heartbeat (0x00) is not part of an answer: the encoder
    // sends it once, unasked.
    if (!m.extended && m.id == 0x700u + winch && m.length >= 1 && m.data[0] != 0x00) {
      awaiting_winch_position_ = m.data[0] == 0x05;
      complete = !awaiting_winch_position_;
    } else if (!m.extended && m.id == 0x180u + winch && awaiting_winch_position_) {
      awaiting_winch_position_ = false;
      complete = true;
    }
    if (!complete) return;
    const hw::GatewayClient& g = host_->gateway();
    answered_ = g.status().echoed_counter == g.sent_counter() ||
                g.statuses_received() == statuses_at_sync_ || unanswered_syncs_ <= 1;
    if (answered_) {
      unanswered_syncs_ = 0;
    } else {
      --unanswered_syncs_;
      ++late_answers_;
    }
  }

  /// One protocol cycle of command_period_s.
  void cycle() {
    const auto start = Clock::now();
    begin_cycle();
    if (boolean(kLockstep)) {
      receive_until(start + seconds(real(kResponseTimeout)), [&] { return answered_; });
    } else {
      receive_until(start + std::chrono::microseconds(period_us_), [] { return false; });
    }
    end_cycle();
  }

  /// A cycle's frames: the host's, then (lockstep) a SYNC that asks for the answer.
  void begin_cycle() {
    for (const hw::CanMessage& m : host_->process(period_us_)) send(m);
    if (boolean(kLockstep)) {
      hw::CanMessage sync;
      sync.id = kSyncId;
      sync.extended = false;
      sync.length = 0;
      answered_ = false;
      awaiting_winch_position_ = false;
      statuses_at_sync_ = host_->gateway().statuses_received();
      ++unanswered_syncs_;
      host_->sync_sent();
      send(sync);
    }
    cycle_open_ = true;
  }

  /// The wait for a lockstep answer is over (answered or not).
  void end_cycle() {
    if (boolean(kLockstep)) host_->answer_wait_over(real(kResponseTimeout) * 1e3);
    cycle_open_ = false;
  }

  /// Neutral with the stop bit (or disabled), sent once, whatever the state.
  void go_neutral() noexcept {
    if (!host_ || (!channel_ && !ls_bus_)) return;
    try {
      host_->gateway().set_commands({});
      host_->gateway().request_enable(false);
      for (const hw::CanMessage& m : host_->process(period_us_)) {
        if (!m.extended) continue;
        if (ls_bus_) {
          outbox_.emplace_back(hw::ls_bus::Transmit{m, false});
        } else {
          (void)channel_->write(m);
        }
      }
      flush();
    } catch (const std::exception&) {
      // The bus is gone: the gateway's own timeout makes the machine neutral.
    }
  }

  void write_outputs(double step_s) {
    constexpr double kPi = 3.14159265358979323846;
    const hw::Status& status = host_->gateway().status();
    for (std::size_t a = 0; a < kAxes.size(); ++a) {
      const double q = host_->position(a).value_or(previous_[a]);
      double dq = q - previous_[a];
      if (a == hw::TelehandlerHost::kBasket) dq = std::remainder(dq, 2 * kPi);
      real(at(kQ, a)) = q;
      real(at(kQd, a)) = step_s > 0 ? dq / step_s : 0.0;
      previous_[a] = q;
      set_boolean(at(kSaturated, a), (status.saturated_mask >> a) & 1u);
      set_boolean(at(kStalled, a), (status.stalled_mask >> a) & 1u);
    }
    for (std::size_t j = 0; j < kJoints.size(); ++j) {
      // The telescope's three stages share the measured extension equally.
      const double q = real(at(kQ, kJointAxis[j]));
      real(at(kJoint, j)) = kJointAxis[j] == 2 ? q / 3.0 : q;
    }
    const bool fault = host_->fault() != hw::MachineFault::kNone;
    if (fault && !boolean(kFault)) {
      log(fmi2Warning, "logStatusWarning", "machine fault, neutral sent: " + fault_text());
    }
    set_boolean(kFault, fault);
    set_boolean(kReady, !fault && host_->gateway().enabled());
    set_boolean(kCommOk, host_->comm_ok());
    set_boolean(kEnabled, host_->gateway().enabled());
    integer(kFaultCode) = static_cast<int>(host_->fault());
    integer(kRejected) =
        static_cast<int>(host_->gateway().rejected_frames() + host_->basket().rejected_frames() +
                         host_->winch().rejected_frames() + malformed_operations_);
    real(kFeedbackAge) = host_->gateway().feedback_age_us() * 1e-6;
  }

  std::optional<hw::CanChannel> channel_;
  std::unique_ptr<hw::TelehandlerHost> host_;
  std::uint32_t period_us_ = 20'000;
  std::array<double, 7> previous_{};
  bool answered_ = false;
  long late_answers_ = 0;
  bool awaiting_winch_position_ = false;
  long statuses_at_sync_ = 0;
  long unanswered_syncs_ = 0;  ///< SYNCs sent whose answer has not come
  bool cycle_open_ = false;    ///< a cycle's frames went out, its wait is not over
  // The LS-BUS terminal (bus: ls-bus).
  bool ls_bus_ = false;
  std::vector<hw::ls_bus::Operation> outbox_;  ///< frames of the current hook
  Phase phase_ = Phase::kBringUp;
  long bring_up_cycles_ = 0;
  long max_bring_up_cycles_ = 0;
  long cycles_left_ = 0;  ///< cycles of the current step still to open
  double step_s_ = 0;
  long malformed_operations_ = 0;
};

Variable own(std::string name, fmi2ValueReference vr, VariableType type, Causality causality,
             StartValue start, std::string unit, std::string description) {
  Variable v{.name = std::move(name),
             .value_reference = vr,
             .type = type,
             .causality = causality,
             .variability =
                 causality == Causality::kParameter ? Variability::kFixed : Variability::kDiscrete,
             .start = start,
             .unit = std::move(unit),
             .description = std::move(description)};
  return v;
}

std::vector<Variable> variables() {
  std::vector<Variable> v = axis_contract::variables(
      "latched machine fault (see fault_code); neutral and stop sent until reset");
  const auto out = Causality::kOutput;
  const auto par = Causality::kParameter;
  v.push_back(boolean_output("comm_ok", kCommOk,
                             "fresh feedback from the gateway and both encoders, no fault"));
  v.push_back(boolean_output("enabled", kEnabled, "the host has the machine enabled"));
  v.push_back(own("fault_code", kFaultCode, VariableType::kInteger, out, {}, "",
                  "0 none, 1 stale feedback, 2 repeated bad frames, 3 gateway fault, "
                  "4 basket encoder, 5 winch encoder, 6 gateway not enabled "
                  "(docs/can-protocol.md)"));
  v.push_back(own("rejected_frames", kRejected, VariableType::kInteger, out, {}, "",
                  "frames rejected (CRC, counter, echo, value, length), gateway and encoders"));
  v.push_back(real_output("feedback_age_s", kFeedbackAge, "s",
                          "age of the oldest gateway feedback message (status, positions)"));
  v.push_back(string_parameter(
      "bus", kBus, "can0",
      "can0 (SocketCAN), unix:PATH (telecosim vbus) or socketcand://HOST:PORT/BUS"));
  v.push_back(own("lockstep", kLockstep, VariableType::kBoolean, par, false, "",
                  "send a CANopen SYNC per cycle and wait for its answer (telecosim ecu)"));
  v.push_back(real_parameter("command_period_s", kCommandPeriod, 0.02, "s",
                             "period of the command frames (communication steps are multiples)"));
  v.push_back(real_parameter("feedback_timeout_s", kFeedbackTimeout, 0.1, "s",
                             "feedback older than this latches a stale-feedback fault"));
  v.push_back(real_parameter("response_timeout_s", kResponseTimeout, 0.5, "s",
                             "lockstep: wall time to wait for the answer to a SYNC"));
  v.push_back(real_parameter("enable_timeout_s", kEnableTimeout, 0.2, "s",
                             "machine time for the gateway to report enabled after the request"));
  v.push_back(integer_parameter("missed_answers_to_fault", kMissedAnswers, 2,
                                "lockstep: SYNCs in a row a node leaves unanswered before the "
                                "stale fault"));
  v.push_back(real_parameter("startup_timeout_s", kStartupTimeout, 2.0, "s",
                             "wall time to wait for feedback at initialisation"));
  v.push_back(real_parameter("max_command_rate_per_s", kMaxRate, 0.0, "1/s",
                             "slew limit on each command (0 = none)"));
  v.push_back(integer_parameter("bad_frames_to_fault", kBadFramesToFault, 5,
                                "consecutive rejected frames that latch a fault"));
  v.push_back(
      integer_parameter("host_address", kHostAddress, 0x27, "J1939 source address of the host"));
  v.push_back(integer_parameter("gateway_address", kGatewayAddress, 0x80,
                                "J1939 address of the machine's gateway"));
  return v;
}

}  // namespace

const ModelInfo& model_info() {
  static const ModelInfo info(ModelDefinition{
      .model_name = "TelehandlerCan",
      .model_identifier = "telehandler_can",
      .description = "The telehandler over CAN (J1939 gateway + CANopen encoders), the twin's "
                     "interface; no state save/restore: a machine cannot roll back",
      .author = "telecosim",
      .version = "1.0",
      .capabilities = {.can_handle_variable_communication_step_size = true,
                       .can_get_and_set_fmu_state = false,
                       .can_serialize_fmu_state = false},
      .default_experiment = {.start_time_s = 0.0, .step_size_s = 0.02},
      .variables = variables(),
      .bus_terminal =
          BusTerminal{.name = "CAN", .description = "the machine's CAN bus, with bus: ls-bus"}});
  return info;
}

std::unique_ptr<Slave> create_slave(const SlaveContext& context) {
  return std::make_unique<TelehandlerCan>(context);
}

}  // namespace telecosim::fmu
