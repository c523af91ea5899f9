#pragma once
/// @file
/// The transport seam: a CAN channel on a file descriptor that carries
/// `struct can_frame` (classic CAN, 29-bit identifiers), non-blocking and
/// poll-driven. The same read/write code serves a SocketCAN CAN_RAW socket,
/// one end of a socketpair(AF_UNIX, SOCK_SEQPACKET) (tests) and a client of
/// the userspace virtual bus (one frame per datagram in every case).

#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "telecosim/hardware/telehandler_protocol.hpp"

namespace telecosim::hardware {

/// Opening or using a bus failed; the message says how and what to do.
class CanError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ReceivedFrame {
  CanMessage message;
  bool error_frame = false;  ///< a controller error frame (bus-off, ...)
  std::chrono::steady_clock::time_point received_at;
};

/// Owns its descriptor. Move-only: a bus endpoint has one owner.
class CanChannel {
 public:
  /// A SocketCAN CAN_RAW socket bound to `interface` (can0, vcan0), with an
  /// error mask for bus-off, controller and protocol errors.
  /// @throws CanError if the kernel has no CAN support (naming the errno and
  ///         the alternative unix:PATH), or the interface does not exist.
  [[nodiscard]] static CanChannel open_socketcan(const std::string& interface);
  /// Two connected ends of an AF_UNIX SOCK_SEQPACKET pair.
  [[nodiscard]] static std::pair<CanChannel, CanChannel> pair();
  /// A client of the virtual bus served at `path` (VirtualBus).
  /// @throws CanError naming the path and how to start the bus.
  [[nodiscard]] static CanChannel connect_unix(const std::filesystem::path& path);

  /// A remote bus through a socketcand server (its raw mode), as a laptop
  /// reaches the machine's on-board computer; `telecosim vbus --socketcand`
  /// serves one too. `url` is socketcand://HOST:PORT/BUS.
  /// @throws CanError naming the url and what failed (connect, handshake).
  [[nodiscard]] static CanChannel connect_socketcand(const std::string& url);

  explicit CanChannel(int fd);
  CanChannel(CanChannel&& other) noexcept
      : fd_(std::exchange(other.fd_, -1)), socketcand_(std::move(other.socketcand_)) {}
  CanChannel& operator=(CanChannel&& other) noexcept;
  CanChannel(const CanChannel&) = delete;
  CanChannel& operator=(const CanChannel&) = delete;
  ~CanChannel();

  /// Send one frame (extended identifier). @return false if the socket
  /// buffer is full (nothing sent). @throws CanError on other failures.
  bool write(const CanMessage& message);
  /// Receive one frame if one is waiting. @throws CanError on failures and
  /// on datagrams that are not a whole struct can_frame.
  [[nodiscard]] std::optional<ReceivedFrame> read();
  /// Wait up to `timeout` for a frame to read. @return whether one is there.
  [[nodiscard]] bool wait_readable(std::chrono::milliseconds timeout) const;
  [[nodiscard]] int fd() const { return fd_; }

 private:
  void make_non_blocking();
  struct Socketcand;
  [[nodiscard]] std::optional<ReceivedFrame> read_socketcand();
  bool write_socketcand(const CanMessage& message);
  [[nodiscard]] bool socketcand_queued() const;

  int fd_ = -1;
  std::shared_ptr<Socketcand> socketcand_;  ///< set for a socketcand connection
};

}  // namespace telecosim::hardware
