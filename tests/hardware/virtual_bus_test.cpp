// The virtual bus relays every frame to every other client, like vcan.
#include "telecosim/hardware/virtual_bus.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include "telecosim/hardware/can_channel.hpp"

namespace telecosim::hardware {
namespace {

std::filesystem::path socket_path(const char* name) {
  return std::filesystem::temp_directory_path() /
         ("telecosim-vbus-" + std::to_string(::getpid()) + "-" + name);
}

/// Serve until `client` has a frame to read (or give up).
std::optional<ReceivedFrame> relay_to(VirtualBus& bus, CanChannel& client) {
  for (int i = 0; i < 50; ++i) {
    bus.serve_once(10);
    if (auto f = client.read()) return f;
  }
  return std::nullopt;
}

TEST(VirtualBus, RelaysToEveryOtherClient) {
  VirtualBus bus(socket_path("relay"));
  CanChannel a = CanChannel::connect_unix(socket_path("relay"));
  CanChannel b = CanChannel::connect_unix(socket_path("relay"));
  CanChannel c = CanChannel::connect_unix(socket_path("relay"));
  for (int i = 0; i < 10 && bus.clients() < 3; ++i) bus.serve_once(10);
  ASSERT_EQ(bus.clients(), 3u);
  const CanMessage m = encode_status(Status{MachineState::kReady}, {});
  ASSERT_TRUE(a.write(m));
  const auto at_b = relay_to(bus, b);
  const auto at_c = relay_to(bus, c);
  ASSERT_TRUE(at_b.has_value());
  ASSERT_TRUE(at_c.has_value());
  EXPECT_EQ(at_b->message.data, m.data);
  EXPECT_EQ(at_c->message.id, m.id);
  bus.serve_once(10);
  EXPECT_FALSE(a.read().has_value());  // not echoed to the sender
  EXPECT_EQ(bus.relayed(), 1);
}

TEST(VirtualBus, InjectsDropsAndCorruptionThatReceiversDetect) {
  FaultInjection faults;
  faults.corrupt_probability = 1.0;
  VirtualBus bus(socket_path("faults"), faults);
  CanChannel a = CanChannel::connect_unix(socket_path("faults"));
  CanChannel b = CanChannel::connect_unix(socket_path("faults"));
  for (int i = 0; i < 10 && bus.clients() < 2; ++i) bus.serve_once(10);
  ASSERT_TRUE(a.write(encode_status(Status{}, {})));
  const auto got = relay_to(bus, b);
  ASSERT_TRUE(got.has_value());
  FrameError error{};
  EXPECT_FALSE(decode_status(got->message, {}, &error).has_value());
  EXPECT_EQ(error, FrameError::kBadCrc);  // a flipped bit never passes the CRC
  EXPECT_EQ(bus.corrupted(), 1);
}

TEST(VirtualBus, FaultsBeginAfterTheFramesAskedFor) {
  FaultInjection faults;
  faults.drop_probability = 1.0;
  faults.faults_after_frames = 3;
  VirtualBus bus(socket_path("later"), faults);
  CanChannel a = CanChannel::connect_unix(socket_path("later"));
  CanChannel b = CanChannel::connect_unix(socket_path("later"));
  for (int i = 0; i < 10 && bus.clients() < 2; ++i) bus.serve_once(10);
  for (int k = 0; k < 3; ++k) {
    ASSERT_TRUE(a.write(encode_status(Status{}, {})));
    EXPECT_TRUE(relay_to(bus, b).has_value()) << k;
  }
  ASSERT_TRUE(a.write(encode_status(Status{}, {})));
  for (int i = 0; i < 100 && bus.dropped() == 0; ++i) bus.serve_once(10);
  EXPECT_EQ(bus.dropped(), 1);  // the fourth is lost
  EXPECT_EQ(bus.relayed(), 3);
}

TEST(VirtualBus, AMissingBusIsAClearError) {
  try {
    (void)CanChannel::connect_unix(socket_path("nobody"));
    FAIL();
  } catch (const CanError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("start it with 'telecosim vbus"));
  }
}

}  // namespace
}  // namespace telecosim::hardware
