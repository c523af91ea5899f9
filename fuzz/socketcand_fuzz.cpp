/// @file
/// socketcand text from either side: the server session (commands from a
/// client) and the client's element splitter and frame parser. Frames that
/// come out are valid CAN frames, and a frame the server sends to a raw-mode
/// client parses back to itself.

#include <cstdlib>
#include <string_view>

#include "telecosim/hardware/socketcand.hpp"

namespace {

using namespace telecosim::hardware;

void check(const CanMessage& m) {
  if (m.length > 8) std::abort();
  if (m.id > (m.extended ? 0x1FFFFFFFu : 0x7FFu)) std::abort();
}

bool same(const CanMessage& a, const CanMessage& b) {
  if (a.id != b.id || a.extended != b.extended || a.length != b.length) return false;
  for (std::size_t i = 0; i < a.length; ++i)
    if (a.data[i] != b.data[i]) return false;
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  // Server side, fed in two pieces as TCP may split it.
  SocketcandSession session;
  const std::size_t half = size / 2;
  for (std::string_view piece : {bytes.substr(0, half), bytes.substr(half)}) {
    for (const CanMessage& m : session.receive(piece).frames) {
      check(m);
      if (session.raw_mode()) {
        // What the server would send back, as the client reads it.
        SocketcandStream client;
        const auto elements = client.feed(session.frame(m, 12.5));
        if (elements.size() != 1 || elements[0].malformed) std::abort();
        const auto back = parse_socketcand_frame(elements[0].text);
        if (!back || !same(*back, m)) std::abort();
      }
    }
  }
  // Client side.
  SocketcandStream stream;
  for (const auto& element : stream.feed(bytes)) {
    if (element.malformed) continue;
    if (const auto m = parse_socketcand_frame(element.text)) check(*m);
  }
  return 0;
}
