#pragma once
/// @file
/// The server side of socketcand's raw mode for one TCP client: the ASCII
/// protocol standard CAN tools (python-can's `socketcand` interface,
/// socketcand clients) use to reach a bus over TCP. No I/O: feed the bytes a
/// client sent, send back what it returns.
///
///   server: `< hi >` on connect
///   client: `< open BUS >`      -> `< ok >` (any bus name: the vbus is one bus)
///   client: `< rawmode >`       -> `< ok >` (after open)
///   client: `< send ID LEN B0 B1 ... >` -> the frame goes on the bus
///           (ID hex, 29-bit when it has 8 digits or exceeds 0x7FF;
///           LEN 0..8 and that many hex bytes)
///   server: `< frame ID SECONDS.MICROS DATA >` for every bus frame in raw
///           mode (ID as 3 or 8 hex digits, DATA contiguous hex)
/// A malformed or unknown command gets `< error REASON >` and changes nothing.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "telecosim/hardware/telehandler_protocol.hpp"

namespace telecosim::hardware {

/// Splits a socketcand byte stream into `< ... >` elements (either side).
class SocketcandStream {
 public:
  static constexpr std::size_t kMaxElement = 128;
  struct Element {
    std::string text;  ///< between < and >, or the reason it is malformed
    bool malformed = false;
  };
  /// Feed bytes as received (elements may arrive split or several at once).
  [[nodiscard]] std::vector<Element> feed(std::string_view bytes);

 private:
  std::string pending_;
};

/// Client side: the command that sends `m`.
[[nodiscard]] std::string socketcand_send(const CanMessage& m);
/// Client side: a `frame ID SECONDS DATA` element (without < >) as a frame.
[[nodiscard]] std::optional<CanMessage> parse_socketcand_frame(std::string_view element);

class SocketcandSession {
 public:
  struct Output {
    std::string reply;               ///< to send to the client (may be empty)
    std::vector<CanMessage> frames;  ///< to put on the bus
  };

  [[nodiscard]] static std::string greeting() { return "< hi >"; }
  /// Feed bytes as received (commands may arrive split or several at once).
  [[nodiscard]] Output receive(std::string_view bytes);
  [[nodiscard]] bool raw_mode() const { return raw_mode_; }
  /// A bus frame as this client sees it ("" unless in raw mode).
  [[nodiscard]] std::string frame(const CanMessage& m, double timestamp_s) const;
  [[nodiscard]] long errors() const { return errors_; }

 private:
  void command(std::string_view text, Output& out);
  void error(const std::string& reason, Output& out);

  SocketcandStream stream_;
  bool open_ = false;
  bool raw_mode_ = false;
  long errors_ = 0;
};

}  // namespace telecosim::hardware
