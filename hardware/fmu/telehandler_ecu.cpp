/// @file
/// telehandler_ecu.fmu (FMI 3.0 only): the virtual telehandler ECU — the
/// twin behind the machine's CAN protocol, the core of `telecosim ecu` —
/// on an FMI-LS-BUS CAN Bus Terminal instead of a socket. Connected to the
/// terminal of telehandler_can.fmu (bus: ls-bus), the hardware-in-the-loop
/// run is pure co-simulation: no processes, no sockets, deterministic.
///
/// Timing is the ECU's lockstep: each CANopen SYNC that arrives advances the
/// machine by step_s and answers with that step's feedback, within the same
/// event (FMI-LS-BUS direct communication, no bus timing). fmi3DoStep itself
/// moves nothing: the machine's time is the SYNCs', as with `telecosim ecu`.
///
/// Malformed LS-BUS operations (FMI-LS-BUS "Format Error") are counted in
/// malformed_operations and logged, never acted upon; CAN FD / XL frames are
/// not for this classic CAN node and are ignored.

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "telecosim/contract/axis_contract.hpp"
#include "telecosim/fmu/slave.hpp"
#include "telecosim/hardware/j1939_id.hpp"
#include "telecosim/hardware/ls_bus_can.hpp"
#include "telecosim/hardware/virtual_ecu.hpp"

namespace telecosim::fmu {
namespace {

namespace hw = telecosim::hardware;
using axis_contract::kAxes;

constexpr fmi2ValueReference kStep = 0, kCommandTimeout = 1, kMachineTime = 2, kQ = 10,
                             kInitial = 20;
constexpr fmi2ValueReference kRejected = 0, kStale = 1, kMalformed = 2, kHostAddress = 3,
                             kGatewayAddress = 4;
constexpr fmi2ValueReference kEnabled = 0;
constexpr fmi2ValueReference kPayload = 0, kUrdf = 1, kParameters = 2;

class TelehandlerEcu final : public Slave {
 public:
  explicit TelehandlerEcu(const SlaveContext& context) : Slave(context) {}

 protected:
  void DoExitInitializationMode() override {
    if (!bus_connected()) {
      throw std::runtime_error(
          "the CAN bus terminal is not connected (the importer did not use Event Mode): "
          "connect it to telehandler_can's in the config's buses: section");
    }
    hw::VirtualEcuConfig config;
    config.step_s = real(kStep);
    if (!(config.step_s >= 1e-4 && config.step_s <= 1.0)) {
      throw std::invalid_argument("step_s = " + std::to_string(config.step_s) +
                                  " is outside [0.0001, 1] s");
    }
    config.command_timeout_s = real(kCommandTimeout);
    if (!(config.command_timeout_s > 0)) {
      throw std::invalid_argument(
          "command_timeout_s = " + std::to_string(config.command_timeout_s) + " must be positive");
    }
    config.addresses.host = hw::j1939_address(integer(kHostAddress), "host_address");
    config.addresses.gateway = hw::j1939_address(integer(kGatewayAddress), "gateway_address");
    try {
      config.payload = hw::parse_payload_schedule(string(kPayload));
    } catch (const std::exception& e) {
      throw std::invalid_argument(std::string("payload_schedule: ") + e.what());
    }
    std::array<double, hw::kAxisCount> pose{};
    for (std::size_t a = 0; a < kAxes.size(); ++a) pose[a] = real(axis_contract::at(kInitial, a));
    ecu_ = std::make_unique<hw::VirtualEcu>(
        hw::load_twin(file_or_resource(kUrdf, "telehandler.urdf"),
                      file_or_resource(kParameters, "telehandler.yaml"), pose),
        config);
    send(ecu_->boot());
    write_outputs();
  }

  void DoBusReceive(std::span<const std::uint8_t> operations) override {
    const hw::ls_bus::Decoded decoded = hw::ls_bus::decode(operations);
    for (const std::string& reason : decoded.reasons) {
      log(fmi2Warning, "logStatusWarning", "malformed LS-BUS operation ignored: " + reason);
    }
    integer(kMalformed) += static_cast<int>(decoded.malformed.size());
    for (const hw::ls_bus::Operation& op : decoded.operations) {
      if (const auto* t = std::get_if<hw::ls_bus::Transmit>(&op); t != nullptr && !t->remote) {
        send(ecu_->receive(t->message));
      }
    }
    write_outputs();
  }

  StepResult DoStep(double, double) override {
    write_outputs();
    return StepResult::ok();
  }

  void DoReset() override { ecu_.reset(); }

 private:
  void send(const std::vector<hw::CanMessage>& frames) {
    if (frames.empty()) return;
    std::vector<hw::ls_bus::Operation> ops;
    ops.reserve(frames.size());
    for (const hw::CanMessage& m : frames) ops.emplace_back(hw::ls_bus::Transmit{m, false});
    bus_send(hw::ls_bus::encode(ops));
  }

  void write_outputs() {
    for (std::size_t a = 0; a < kAxes.size(); ++a) {
      real(axis_contract::at(kQ, a)) = ecu_->twin().axis_position(a);
    }
    real(kMachineTime) = ecu_->twin().state().time_s;
    set_boolean(kEnabled, ecu_->enabled());
    integer(kRejected) = static_cast<int>(ecu_->rejected_frames());
    integer(kStale) = static_cast<int>(ecu_->stale_cycles());
  }

  std::unique_ptr<hw::VirtualEcu> ecu_;
};

std::vector<Variable> variables() {
  std::vector<Variable> v;
  v.push_back(real_parameter("step_s", kStep, 0.01, "s", "machine time per CANopen SYNC"));
  v.push_back(real_parameter("command_timeout_s", kCommandTimeout, 0.1, "s",
                             "machine time without a valid command before the valves close"));
  v.push_back(real_output("machine_time_s", kMachineTime, "s",
                          "the twin's time: step_s per SYNC received"));
  for (std::size_t a = 0; a < kAxes.size(); ++a) {
    const std::string axis = kAxes[a].name;
    const char* unit = kAxes[a].revolute ? "rad" : "m";
    v.push_back(real_output("q." + axis, axis_contract::at(kQ, a), unit,
                            "the twin's true " + axis + " position (before the sensors)"));
    v.push_back(real_parameter("initial." + axis, axis_contract::at(kInitial, a),
                               axis_contract::kInitialPose[a], unit,
                               "the machine's " + axis + " position at start, at rest"));
  }
  v.push_back(boolean_output("enabled", kEnabled, "the gateway has the machine enabled"));
  auto counter = [](const char* name, fmi2ValueReference vr, const char* description) {
    return Variable{.name = name,
                    .value_reference = vr,
                    .type = VariableType::kInteger,
                    .causality = Causality::kOutput,
                    .variability = Variability::kDiscrete,
                    .description = description};
  };
  v.push_back(counter("rejected_frames", kRejected,
                      "CAN frames the gateway and the encoders rejected (CRC, length, value)"));
  v.push_back(counter("stale_cycles", kStale, "command cycles that repeated a counter"));
  v.push_back(counter("malformed_operations", kMalformed,
                      "LS-BUS operations that did not parse (wrong length, unknown OP code)"));
  v.push_back(
      integer_parameter("host_address", kHostAddress, 0x27, "J1939 source address of the host"));
  v.push_back(integer_parameter("gateway_address", kGatewayAddress, 0x80,
                                "J1939 address of the machine's gateway"));
  v.push_back(string_parameter("payload_schedule", kPayload, "",
                               "TIME:KG[,TIME:KG...]: loads hooked on after the first enabling"));
  v.push_back(string_parameter("urdf_file", kUrdf, "",
                               "URDF of the machine; empty = resources/telehandler.urdf"));
  v.push_back(string_parameter("parameter_file", kParameters, "",
                               "axis parameters (YAML); empty = resources/telehandler.yaml"));
  return v;
}

}  // namespace

const ModelInfo& model_info() {
  static const ModelInfo info(ModelDefinition{
      .model_name = "TelehandlerEcu",
      .model_identifier = "telehandler_ecu",
      .description = "The virtual telehandler ECU (the twin behind the CAN protocol) on an "
                     "FMI-LS-BUS CAN terminal; lockstep on SYNC",
      .author = "telecosim",
      .version = "1.0",
      .capabilities = {.can_handle_variable_communication_step_size = true,
                       .can_get_and_set_fmu_state = false,
                       .can_serialize_fmu_state = false},
      .default_experiment = {.start_time_s = 0.0, .step_size_s = 0.01},
      .variables = variables(),
      .bus_terminal = BusTerminal{.name = "CAN", .description = "the machine's CAN bus"}});
  return info;
}

std::unique_ptr<Slave> create_slave(const SlaveContext& context) {
  return std::make_unique<TelehandlerEcu>(context);
}

}  // namespace telecosim::fmu
