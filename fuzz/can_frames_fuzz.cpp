/// @file
/// Every decoder of received CAN frames: the gateway's J1939 status and
/// position frames, the command frames the ECU decodes, the CANopen encoders'
/// heartbeats, SDO answers and PDOs, all through the host's stack as the
/// hardware FMU runs it. The input is a sequence of 14-byte records: flags
/// (bit 0 extended identifier, bits 1-7 milliseconds to process before the
/// frame), identifier (4 bytes), length, 8 data bytes. Whatever arrives, the
/// stack sends only well-formed frames and a latched fault stays latched.

#include <cstdlib>
#include <cstring>

#include "telecosim/hardware/telehandler_host.hpp"
#include "telecosim/hardware/telehandler_protocol.hpp"

namespace {

using namespace telecosim::hardware;

void check_sent(const std::vector<CanMessage>& frames) {
  for (const CanMessage& m : frames) {
    if (m.length > 8) std::abort();
    if (m.id > (m.extended ? 0x1FFFFFFFu : 0x7FFu)) std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  constexpr std::size_t kRecord = 14;
  TelehandlerHost host{TelehandlerHostConfig()};
  const Addresses addresses;
  (void)host.gateway().request_enable(true);
  Command command;
  for (std::size_t at = 0; at + kRecord <= size; at += kRecord) {
    const std::uint8_t flags = data[at];
    CanMessage m;
    m.extended = (flags & 1) != 0;
    std::memcpy(&m.id, data + at + 1, sizeof m.id);
    m.id &= m.extended ? 0x1FFFFFFFu : 0x7FFu;
    m.length = static_cast<std::uint8_t>(data[at + 5] % 9);
    std::memcpy(m.data.data(), data + at + 6, 8);

    check_sent(host.process(static_cast<std::uint32_t>(flags >> 1) * 1000));
    const MachineFault before = host.gateway().fault();
    host.receive(m);
    if (before != MachineFault::kNone && host.gateway().fault() != before) std::abort();

    FrameError error{};
    (void)decode_status(m, addresses, &error);
    (void)decode_positions(m, addresses, &error);
    (void)decode_command_frame(m, addresses, command, &error);
    if ((flags & 0x80) != 0) {
      host.sync_sent();
      host.answer_wait_over(5.0);
    }
  }
  (void)host.gateway().fault_report().text();
  return 0;
}
