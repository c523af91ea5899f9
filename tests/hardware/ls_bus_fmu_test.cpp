// The FMI-LS-BUS bus terminals of telehandler_ecu.fmu and telehandler_can.fmu
// (FMI 3.0), through the raw C API: the Event Mode calls and clocks of
// direct communication, the CAN operations in Rx_Data / Tx_Data byte for
// byte, malformed operations counted, calls outside their modes refused; and
// the master's `buses:` section with its named errors.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

#include "../fmu_api/fmi3_harness.hpp"
#include "../master/master_test_util.hpp"
#include "telecosim/fmu_import/fmu.hpp"
#include "telecosim/hardware/ls_bus_can.hpp"
#include "telecosim/master/config.hpp"
#include "telecosim/master/execution.hpp"
#include "telecosim/master/system.hpp"

namespace telecosim::test {
namespace {

using Bytes = std::vector<std::uint8_t>;
using ::testing::HasSubstr;
namespace ls = hardware::ls_bus;

/// An ECU instance with Event Mode, initialised: in Event Mode.
struct Ecu {
  Fmi3Harness h{TELECOSIM_TELEHANDLER_ECU_FMI3_FMU, /*event_mode=*/true};
  fmi3ValueReference rx_data = h.vr("CAN.Rx_Data"), rx_clock = h.vr("CAN.Rx_Clock"),
                     tx_data = h.vr("CAN.Tx_Data"), tx_clock = h.vr("CAN.Tx_Clock");

  bool tx_ticked() {
    fmi3Clock c = fmi3ClockInactive;
    EXPECT_EQ(h.f().get_clock(h.instance, &tx_clock, 1, &c), fmi3OK);
    return c;
  }
  Bytes tx() {
    std::size_t size = 0;
    fmi3Binary value = nullptr;
    EXPECT_EQ(h.f().get_binary(h.instance, &tx_data, 1, &size, &value, 1), fmi3OK);
    return Bytes(value, value + size);
  }
  fmi3Status deliver(const Bytes& operations) {
    const fmi3Clock active = fmi3ClockActive;
    if (fmi3Status s = h.f().set_clock(h.instance, &rx_clock, 1, &active); s != fmi3OK) return s;
    const std::size_t size = operations.size();
    const fmi3Binary data = operations.data();
    if (fmi3Status s = h.f().set_binary(h.instance, &rx_data, 1, &size, &data, 1); s != fmi3OK)
      return s;
    return update();
  }
  fmi3Status update() {
    fmi3Boolean need = fmi3True, terminate = fmi3True, nominals = fmi3True, values = fmi3True,
                next_defined = fmi3True;
    fmi3Float64 next = -1;
    const fmi3Status s = h.f().update_discrete_states(h.instance, &need, &terminate, &nominals,
                                                      &values, &next_defined, &next);
    if (s == fmi3OK) {
      EXPECT_FALSE(need);  // one update settles what the terminal delivered
      EXPECT_FALSE(next_defined);
    }
    return s;
  }
  int integer(const char* name) {
    const fmi3ValueReference r = h.vr(name);
    fmi3Int32 v = -1;
    EXPECT_EQ(h.f().get_int32(h.instance, &r, 1, &v, 1), fmi3OK);
    return v;
  }
};

// A CANopen SYNC (COB-ID 0x080, no data) as an LS-BUS CAN Transmit,
// written from the standard's table: OP code 0x0010, length 16, ID, Ide,
// Rtr, DataLength (UInt16), no data.
const Bytes kSync{0x10, 0, 0, 0, 16, 0, 0, 0, 0x80, 0, 0, 0, 0, 0, 0, 0};

TEST(TelehandlerEcuFmu, DescribesOneLsBusCanTerminalAndItsManifest) {
  const auto fmu = fmu_import::Fmu::load(TELECOSIM_TELEHANDLER_ECU_FMI3_FMU);
  EXPECT_TRUE(fmu->description().co_simulation.has_event_mode);
  ASSERT_EQ(fmu->terminals().size(), 1u);
  const fmu_import::Terminal& t = fmu->terminals()[0];
  EXPECT_EQ(t.name, "CAN");
  EXPECT_EQ(t.kind, "org.fmi-ls-bus.network-terminal");
  EXPECT_EQ(t.matching_rule, "org.fmi-ls-bus.transceiver");
  std::vector<std::string> members;
  for (const auto& m : t.members) members.push_back(m.member_name + "=" + m.variable_name);
  EXPECT_THAT(members,
              ::testing::UnorderedElementsAre("Tx_Data=CAN.Tx_Data", "Tx_Clock=CAN.Tx_Clock",
                                              "Rx_Data=CAN.Rx_Data", "Rx_Clock=CAN.Rx_Clock"));
  std::map<std::string, std::string> type;
  for (const auto& u : fmu->description().unexchanged) type[u.name] = u.fmi3_type;
  EXPECT_EQ(type["CAN.Rx_Data"], "Binary");
  EXPECT_EQ(type["CAN.Tx_Clock"], "Clock");
  std::ifstream manifest(fmu->root() / "extra/org.fmi-standard.fmi-ls-bus/fmi-ls-manifest.xml");
  std::stringstream text;
  text << manifest.rdbuf();
  EXPECT_THAT(text.str(), HasSubstr("fmi-ls:fmi-ls-name=\"org.fmi-standard.fmi-ls-bus\""));
  EXPECT_THAT(text.str(), HasSubstr("fmi-ls:fmi-ls-version=\"1.0.0\""));
  EXPECT_THAT(text.str(), HasSubstr("isBusSimulationFMU=\"false\""));
  // fmi3LayeredStandardBusManifest.xsd (LS-BUS 1.0.0) fixes the description's text.
  EXPECT_THAT(text.str(), HasSubstr("fmi-ls:fmi-ls-description=\"Layered Standard for the "
                                    "simulation of bus communication on a Physical Signal "
                                    "Abstraction or Network Abstraction based level.\""));
  // The host's FMI 2.0 build stays without any of it.
  const auto can2 = fmu_import::Fmu::load(TELECOSIM_TELEHANDLER_CAN_FMU);
  EXPECT_TRUE(can2->terminals().empty());
  EXPECT_EQ(can2->description().find("CAN.Rx_Data"), nullptr);
  EXPECT_EQ(fmu_import::Fmu::load(TELECOSIM_TELEHANDLER_CAN_FMI3_FMU)->terminals().size(), 1u);
}

TEST(TelehandlerEcuFmu, AnnouncesItsEncodersAndAnswersASyncWithOneStep) {
  Ecu ecu;
  ecu.h.initialise();  // with eventModeUsed, initialisation ends in Event Mode
  ASSERT_TRUE(ecu.tx_ticked());
  EXPECT_FALSE(ecu.tx_ticked());  // reading the clock lowers it
  // The two encoders' CANopen boot-up heartbeats (0x700 + node 0x11 / 0x12,
  // state 0x00), each a CAN Transmit of one data byte: length 17.
  EXPECT_EQ(ecu.tx(), (Bytes{0x10, 0, 0, 0, 17, 0, 0, 0, 0x11, 0x07, 0, 0, 0, 0, 1, 0, 0x00,
                             0x10, 0, 0, 0, 17, 0, 0, 0, 0x12, 0x07, 0, 0, 0, 0, 1, 0, 0x00}));
  EXPECT_EQ(ecu.h.get("machine_time_s"), 0.0);

  ASSERT_EQ(ecu.deliver(kSync), fmi3OK);
  EXPECT_NEAR(ecu.h.get("machine_time_s"), 0.01, 1e-12);  // step_s of machine time per SYNC
  ASSERT_TRUE(ecu.tx_ticked());
  const ls::Decoded answer = ls::decode(ecu.tx());
  EXPECT_TRUE(answer.malformed.empty());
  // The gateway's feedback (J1939, extended, from 0x80) and both encoders'
  // heartbeats (pre-operational 0x7F: nobody started them).
  int from_gateway = 0;
  std::vector<std::uint32_t> heartbeats;
  for (const ls::Operation& op : answer.operations) {
    const auto& m = std::get<ls::Transmit>(op).message;
    if (m.extended && (m.id & 0xFF) == 0x80) ++from_gateway;
    if (!m.extended && (m.id & 0x780) == 0x700) {
      heartbeats.push_back(m.id);
      EXPECT_EQ(m.data[0], 0x7F);
    }
  }
  EXPECT_GT(from_gateway, 0);
  EXPECT_EQ(heartbeats, (std::vector<std::uint32_t>{0x711, 0x712}));

  // Back in Step Mode a step moves no machine time: SYNCs do.
  ASSERT_EQ(ecu.h.f().enter_step_mode(ecu.h.instance), fmi3OK);
  EXPECT_EQ(ecu.h.step(0, 0.01), fmi3OK);
  EXPECT_FALSE(ecu.h.event_handling_needed);
  EXPECT_NEAR(ecu.h.get("machine_time_s"), 0.01, 1e-12);
}

TEST(TelehandlerEcuFmu, CountsMalformedOperationsAndServesTheRest) {
  Ecu ecu;
  ecu.h.initialise();
  ASSERT_TRUE(ecu.tx_ticked());
  Bytes in{0x99, 0, 0, 0, 8, 0, 0, 0};                                    // unknown OP code
  const Bytes short_transmit{0x10, 0, 0, 0, 12, 0, 0, 0, 0x80, 0, 0, 0};  // below its 16
  in.insert(in.end(), short_transmit.begin(), short_transmit.end());
  in.insert(in.end(), kSync.begin(), kSync.end());
  ASSERT_EQ(ecu.deliver(in), fmi3OK);
  EXPECT_EQ(ecu.integer("malformed_operations"), 2);
  EXPECT_TRUE(ecu.h.logged("malformed LS-BUS operation ignored"));
  EXPECT_NEAR(ecu.h.get("machine_time_s"), 0.01, 1e-12);  // the good SYNC after them was served
  EXPECT_TRUE(ecu.tx_ticked());
}

TEST(TelehandlerEcuFmu, BusCallsOutsideTheirModesAreRefusedNamed) {
  {
    Ecu ecu;  // Rx_Data is clocked: Event Mode only
    ecu.h.initialise();
    ASSERT_EQ(ecu.h.f().enter_step_mode(ecu.h.instance), fmi3OK);
    const std::size_t size = kSync.size();
    const fmi3Binary data = kSync.data();
    EXPECT_EQ(ecu.h.f().set_binary(ecu.h.instance, &ecu.rx_data, 1, &size, &data, 1), fmi3Error);
    EXPECT_TRUE(ecu.h.logged("'CAN.Rx_Data' is clocked: set it in Event Mode, not in Step Mode"));
  }
  {
    Ecu ecu;
    ecu.h.initialise();
    ASSERT_EQ(ecu.h.f().enter_step_mode(ecu.h.instance), fmi3OK);
    fmi3Clock c = fmi3ClockInactive;
    EXPECT_EQ(ecu.h.f().get_clock(ecu.h.instance, &ecu.tx_clock, 1, &c), fmi3Error);
    EXPECT_TRUE(ecu.h.logged("fmi3GetClock: illegal call in state Step Mode"));
  }
  {
    Ecu ecu;
    ecu.h.initialise();
    const fmi3Clock active = fmi3ClockActive;
    EXPECT_EQ(ecu.h.f().set_clock(ecu.h.instance, &ecu.tx_clock, 1, &active), fmi3Error);
    EXPECT_TRUE(ecu.h.logged("'CAN.Tx_Clock' is not an input clock"));
  }
  {
    Ecu ecu;
    ecu.h.initialise();
    const std::size_t size = 1;
    const fmi3Binary data = nullptr;
    const fmi3Clock active = fmi3ClockActive;
    ASSERT_EQ(ecu.h.f().set_clock(ecu.h.instance, &ecu.rx_clock, 1, &active), fmi3OK);
    EXPECT_EQ(ecu.h.f().set_binary(ecu.h.instance, &ecu.rx_data, 1, &size, &data, 1), fmi3Error);
    EXPECT_TRUE(ecu.h.logged("'CAN.Rx_Data': value is NULL with a size of 1"));
  }
  {
    Fmi3Harness h(TELECOSIM_TELEHANDLER_ECU_FMI3_FMU);  // no Event Mode: no bus
    ASSERT_EQ(h.f().enter_initialization_mode(h.instance, fmi3False, 0, 0, fmi3False, 0), fmi3OK);
    EXPECT_EQ(h.f().exit_initialization_mode(h.instance), fmi3Error);
    EXPECT_TRUE(h.logged("the CAN bus terminal is not connected"));
  }
}

// Where each Event Mode function may be called (FMI 3.0 section 4.2, the
// Co-Simulation state machine with Event Mode): each call on a fresh
// instance brought to the state.
TEST(TelehandlerEcuFmu, EventModeFunctionsAreAcceptedExactlyInTheirStates) {
  enum State { kInstantiated, kInitialization, kEvent, kStep, kTerminated };
  Ecu ecu;
  Fmi3Harness& h = ecu.h;
  auto bring_to = [&](State s) {
    h.f().free_instance(h.instance);
    h.instance = h.make("state", h.token().c_str(), true);
    if (s == kInstantiated) return;
    ASSERT_EQ(h.f().enter_initialization_mode(h.instance, fmi3False, 0, 0, fmi3False, 0), fmi3OK);
    if (s == kInitialization) return;
    ASSERT_EQ(h.f().exit_initialization_mode(h.instance), fmi3OK);
    if (s == kEvent) return;
    ASSERT_EQ(h.f().enter_step_mode(h.instance), fmi3OK);
    if (s == kStep) return;
    ASSERT_EQ(h.f().terminate(h.instance), fmi3OK);
  };
  const std::vector<std::pair<const char*, std::function<fmi3Status()>>> calls{
      {"fmi3EnterEventMode", [&] { return h.f().enter_event_mode(h.instance); }},
      {"fmi3EnterStepMode", [&] { return h.f().enter_step_mode(h.instance); }},
      {"fmi3UpdateDiscreteStates", [&] { return ecu.update(); }},
      {"fmi3GetClock",
       [&] {
         fmi3Clock c = fmi3ClockInactive;
         return h.f().get_clock(h.instance, &ecu.tx_clock, 1, &c);
       }},
      {"fmi3SetClock",
       [&] {
         const fmi3Clock c = fmi3ClockActive;
         return h.f().set_clock(h.instance, &ecu.rx_clock, 1, &c);
       }},
      {"fmi3SetBinary",
       [&] {
         const std::size_t size = kSync.size();
         const fmi3Binary data = kSync.data();
         return h.f().set_binary(h.instance, &ecu.rx_data, 1, &size, &data, 1);
       }},
  };
  // Step Mode for entering Event Mode, Event Mode for everything else.
  for (const auto& [function, call] : calls) {
    const State allowed = std::string(function) == "fmi3EnterEventMode" ? kStep : kEvent;
    for (State s : {kInstantiated, kInitialization, kEvent, kStep, kTerminated}) {
      bring_to(s);
      EXPECT_EQ(call(), s == allowed ? fmi3OK : fmi3Error) << function << " in state " << s;
    }
  }
  // Tx_Data can be read in every state, as every variable.
  for (State s : {kInstantiated, kInitialization, kEvent, kStep, kTerminated}) {
    bring_to(s);
    std::size_t size = 1;
    fmi3Binary value = nullptr;
    EXPECT_EQ(h.f().get_binary(h.instance, &ecu.tx_data, 1, &size, &value, 1), fmi3OK) << s;
  }
}

TEST(TelehandlerCanFmu, TheLsBusTransportNeedsEventModeAndLockstep) {
  auto exit_error = [](bool event_mode, bool lockstep) {
    Fmi3Harness h(TELECOSIM_TELEHANDLER_CAN_FMI3_FMU, event_mode);
    const fmi3ValueReference bus = h.vr("bus"), lock = h.vr("lockstep");
    const fmi3String value = "ls-bus";
    const fmi3Boolean on = lockstep;
    EXPECT_EQ(h.f().set_string(h.instance, &bus, 1, &value, 1), fmi3OK);
    EXPECT_EQ(h.f().set_boolean(h.instance, &lock, 1, &on, 1), fmi3OK);
    EXPECT_EQ(h.f().enter_initialization_mode(h.instance, fmi3False, 0, 0, fmi3False, 0), fmi3OK);
    EXPECT_EQ(h.f().exit_initialization_mode(h.instance), fmi3Error);
    return h.messages.empty() ? std::string() : h.messages.back().text;
  };
  EXPECT_THAT(exit_error(false, true), HasSubstr("the CAN bus terminal is not connected"));
  EXPECT_THAT(exit_error(true, false), HasSubstr("set lockstep: true"));
}

TEST(TelehandlerCanFmu, WithoutAnEcuOnTheBusTheFirstStepNamesTheMissingFeedback) {
  // Initialised with Event Mode: the first bring-up cycle waits in Tx_Data,
  // and nothing ever answers it.
  Fmi3Harness h(TELECOSIM_TELEHANDLER_CAN_FMI3_FMU, true);
  const fmi3ValueReference bus = h.vr("bus"), lock = h.vr("lockstep");
  const fmi3String value = "ls-bus";
  const fmi3Boolean on = fmi3True;
  ASSERT_EQ(h.f().set_string(h.instance, &bus, 1, &value, 1), fmi3OK);
  ASSERT_EQ(h.f().set_boolean(h.instance, &lock, 1, &on, 1), fmi3OK);
  h.initialise();
  const fmi3ValueReference tx_clock = h.vr("CAN.Tx_Clock");
  fmi3Clock c = fmi3ClockInactive;
  ASSERT_EQ(h.f().get_clock(h.instance, &tx_clock, 1, &c), fmi3OK);
  EXPECT_TRUE(c);  // the host's first cycle, ending with a SYNC
  ASSERT_EQ(h.f().enter_step_mode(h.instance), fmi3OK);
  EXPECT_EQ(h.step(0, 0.02), fmi3Error);
  EXPECT_TRUE(h.logged("no feedback on the LS-BUS terminal during initialisation"));
}

// ---- The master's buses: ---------------------------------------------------

std::string bus_config(const std::string& can, const std::string& buses) {
  return "simulation: {stop_time_s: 0.1, step_size_s: 0.01}\n"
         "components:\n"
         "  plant: {fmu: " +
         can + ", parameters: {bus: ls-bus, lockstep: true, command_period_s: 0.01}}\n" +
         "  ecu: {fmu: " + TELECOSIM_TELEHANDLER_ECU_FMI3_FMU + "}\n" + buses;
}

std::string system_error(const std::string& text) {
  TempDir dir;
  try {
    master::System system(master::load_config(dir.write("c.yaml", text)));
  } catch (const master::ConfigError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(Buses, BadBusesAreNamedWithTheirLine) {
  EXPECT_THAT(system_error(bus_config(TELECOSIM_TELEHANDLER_CAN_FMI3_FMU,
                                      "buses:\n  - [plant.CAN, ecu.CNA]\n")),
              HasSubstr("c.yaml:6: component 'ecu' (TelehandlerEcu) has no FMI-LS-BUS bus "
                        "terminal 'CNA' (did you mean 'CAN'?)"));
  EXPECT_THAT(
      system_error(bus_config(TELECOSIM_TELEHANDLER_CAN_FMU, "buses:\n  - [plant.CAN, ecu.CAN]\n")),
      HasSubstr("component 'plant' is on a bus, but"));
  EXPECT_THAT(
      system_error(bus_config(TELECOSIM_TELEHANDLER_CAN_FMI3_FMU, "buses:\n  - [plant.CAN]\n")),
      HasSubstr("c.yaml:6: a bus is a list of at least two bus terminals"));
  EXPECT_THAT(system_error(bus_config(TELECOSIM_TELEHANDLER_CAN_FMI3_FMU,
                                      "buses:\n  - [plant.CAN, valve.CAN]\n")),
              HasSubstr("c.yaml:6: bus terminal 'valve.CAN': unknown component 'valve'"));
  EXPECT_THAT(system_error(bus_config(TELECOSIM_TELEHANDLER_CAN_FMI3_FMU,
                                      "buses:\n  - [plant.CAN, ecu.CAN]\n"
                                      "  - [ecu.CAN, plant.CAN]\n")),
              HasSubstr("c.yaml:7: bus terminal 'ecu.CAN' is already on the bus at"));
  EXPECT_THAT(system_error(
                  bus_config(TELECOSIM_TELEHANDLER_CAN_FMI3_FMU, "buses:\n  - [plant, ecu.CAN]\n")),
              HasSubstr("bus terminal 'plant' is not component.terminal"));
  // The Binary and clock members are not variables a connection can name.
  EXPECT_THAT(system_error(bus_config(TELECOSIM_TELEHANDLER_CAN_FMI3_FMU,
                                      "connections:\n  - plant.CAN.Tx_Data -> ecu.CAN.Rx_Data\n")),
              HasSubstr("between the bus terminals in buses:"));
}

TEST(Buses, AnEcuThatDoesNotAnswerTheHostStopsTheRunNamingTheMissingFeedback) {
  // The ECU answers as gateway 0x81, the host listens to 0x80: every frame
  // arrives, none is the gateway's, so bring-up never completes.
  TempDir dir;
  master::System system(master::load_config(
      dir.write("c.yaml",
                "simulation: {stop_time_s: 0.1, step_size_s: 0.01}\n"
                "components:\n"
                "  plant: {fmu: " TELECOSIM_TELEHANDLER_CAN_FMI3_FMU
                ", parameters: {bus: ls-bus, lockstep: true, command_period_s: 0.01, "
                "startup_timeout_s: 0.2}}\n"
                "  ecu: {fmu: " TELECOSIM_TELEHANDLER_ECU_FMI3_FMU
                ", parameters: {gateway_address: 129}}\n"
                "buses:\n  - [plant.CAN, ecu.CAN]\n")));
  const master::RunReport report = master::run(system);
  EXPECT_FALSE(report.ok);
  EXPECT_THAT(report.error, HasSubstr("no feedback on the LS-BUS terminal within 20 cycles"));
}

}  // namespace
}  // namespace telecosim::test
