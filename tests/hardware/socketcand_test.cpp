// socketcand raw mode, server side, against hand-written protocol lines.
#include "telecosim/hardware/socketcand.hpp"

#include <gtest/gtest.h>

namespace telecosim::hardware {
namespace {

SocketcandSession raw_session() {
  SocketcandSession s;
  EXPECT_EQ(s.receive("< open can0 >").reply, "< ok >");
  EXPECT_EQ(s.receive("< rawmode >").reply, "< ok >");
  return s;
}

TEST(Socketcand, HandshakeThenSendPutsFramesOnTheBus) {
  SocketcandSession s = raw_session();
  EXPECT_TRUE(s.raw_mode());
  // python-can writes bytes unpadded; an 8-digit (or > 0x7FF) id is 29-bit.
  const auto out = s.receive("< send CEF8027 3 1 a ff >< send 080 0 >");
  ASSERT_EQ(out.frames.size(), 2u);
  EXPECT_TRUE(out.frames[0].extended);
  EXPECT_EQ(out.frames[0].id, 0x0CEF8027u);
  EXPECT_EQ(out.frames[0].length, 3);
  EXPECT_EQ(out.frames[0].data[0], 0x01);
  EXPECT_EQ(out.frames[0].data[1], 0x0A);
  EXPECT_EQ(out.frames[0].data[2], 0xFF);
  EXPECT_FALSE(out.frames[1].extended);
  EXPECT_EQ(out.frames[1].id, 0x080u);
  EXPECT_EQ(out.frames[1].length, 0);
  EXPECT_EQ(s.errors(), 0);
}

TEST(Socketcand, CommandsSplitAcrossReadsAreReassembled) {
  SocketcandSession s = raw_session();
  EXPECT_TRUE(s.receive("< send 12").frames.empty());
  const auto out = s.receive("3 2 de ad >");
  ASSERT_EQ(out.frames.size(), 1u);
  EXPECT_EQ(out.frames[0].id, 0x123u);
  EXPECT_EQ(out.frames[0].data[1], 0xAD);
}

TEST(Socketcand, FramesAreFormattedForTheClient) {
  SocketcandSession s;
  CanMessage m;
  m.id = 0x0CEF8027;
  m.length = 2;
  m.data[0] = 0x0A;
  m.data[1] = 0xB0;
  EXPECT_EQ(s.frame(m, 1.5), "");  // not in raw mode yet
  s = raw_session();
  EXPECT_EQ(s.frame(m, 12.25), "< frame 0CEF8027 12.250000 0AB0 >");
  m.extended = false;
  m.id = 0x711;
  m.length = 1;
  EXPECT_EQ(s.frame(m, 0.000001), "< frame 711 0.000001 0A >");
}

TEST(Socketcand, MalformedCommandsGetAnErrorAndChangeNothing) {
  SocketcandSession s;
  EXPECT_EQ(s.receive("< send 123 0 >").reply.rfind("< error ", 0), 0u);  // before rawmode
  EXPECT_EQ(s.receive("< rawmode >").reply.rfind("< error ", 0), 0u);     // before open
  s = raw_session();
  for (const char* bad : {"< send 123 9 1 2 3 4 5 6 7 8 9 >", "< send 123 2 1 >",
                          "< send xyz 1 1 >", "< send 123 1 100 >", "< send 123456789 0 >",
                          "< frobnicate >", "< >", "garbage >", "< send 800 1 zz >"}) {
    const auto out = s.receive(bad);
    EXPECT_TRUE(out.frames.empty()) << bad;
    EXPECT_EQ(out.reply.rfind("< error ", 0), 0u) << bad << " -> " << out.reply;
  }
  // An unterminated flood is dropped with an error, and the session recovers.
  EXPECT_EQ(s.receive(std::string(200, 'a').insert(0, "< ")).reply.rfind("< error ", 0), 0u);
  EXPECT_EQ(s.receive("< send 7FF 0 >").frames.size(), 1u);
  EXPECT_TRUE(s.raw_mode());
}

}  // namespace
}  // namespace telecosim::hardware
