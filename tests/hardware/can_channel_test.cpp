#include "telecosim/hardware/can_channel.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace telecosim::hardware {
namespace {

TEST(CanChannel, SocketPairCarriesWholeFrames) {
  auto [a, b] = CanChannel::pair();
  EXPECT_FALSE(b.read().has_value());  // non-blocking: nothing yet
  Command c;
  c.drive = {1, 2, 3, 4, 5, 6, 7};
  for (const CanMessage& m : encode_command(c, {})) ASSERT_TRUE(a.write(m));
  ASSERT_TRUE(b.wait_readable(std::chrono::milliseconds(100)));
  Command back;
  for (int i = 0; i < 2; ++i) {
    const auto r = b.read();
    ASSERT_TRUE(r.has_value());
    EXPECT_FALSE(r->error_frame);
    EXPECT_EQ(r->message.id, 0x0CEF8027u);
    EXPECT_EQ(decode_command_frame(r->message, {}, back, nullptr), i);
  }
  EXPECT_EQ(back.drive, c.drive);
}

TEST(CanChannel, APeerThatClosesIsAnError) {
  auto [a, b] = CanChannel::pair();
  { CanChannel gone = std::move(a); }
  EXPECT_THROW((void)b.read(), CanError);
}

TEST(CanChannel, SocketCanFailsWithAClearMessage) {
  // Here the kernel has no CAN (EAFNOSUPPORT); elsewhere the interface is missing.
  try {
    (void)CanChannel::open_socketcan("telecosim_no_such_can9");
    FAIL();
  } catch (const CanError& e) {
    const std::string what = e.what();
    EXPECT_TRUE(what.find("SocketCAN is not available") != std::string::npos ||
                what.find("no CAN interface 'telecosim_no_such_can9'") != std::string::npos)
        << what;
  }
  EXPECT_THROW((void)CanChannel::open_socketcan("a_name_that_is_far_too_long_for_linux"), CanError);
}

}  // namespace
}  // namespace telecosim::hardware
