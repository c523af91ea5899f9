#pragma once
/// @file
/// A userspace CAN bus: a UNIX SOCK_SEQPACKET hub that relays every frame
/// (one struct can_frame per datagram) from a client to every other client,
/// the way vcan does between sockets, with optional fault injection. Lets
/// several processes (the hardware component, the virtual ECU, tools) share
/// a bus on a kernel without CAN. Clients are CanChannel::connect_unix().

#include <atomic>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "telecosim/hardware/socketcand.hpp"

namespace telecosim::hardware {

struct FaultInjection {
  double drop_probability = 0;     ///< a relayed frame is lost
  double corrupt_probability = 0;  ///< one data byte of a relayed frame is flipped
  /// Frames relayed intact before the faults begin: a bus that degrades once
  /// the machine is up, rather than during its bring-up.
  long faults_after_frames = 0;
  std::uint32_t seed = 1;
};

class VirtualBus {
 public:
  /// Listen on `path` (an existing socket file is replaced).
  /// @throws CanError naming the path.
  explicit VirtualBus(std::filesystem::path path, FaultInjection faults = {});
  VirtualBus(const VirtualBus&) = delete;
  VirtualBus& operator=(const VirtualBus&) = delete;
  ~VirtualBus();

  /// Also serve socketcand's raw mode on 127.0.0.1:`port` (0 = any free
  /// port), so that CAN tools can watch and inject frames.
  /// @throws CanError naming the port.
  void serve_socketcand(std::uint16_t port);
  [[nodiscard]] std::uint16_t socketcand_port() const { return tcp_port_; }

  /// Serve until `stop` is set (checked every `poll_ms`).
  void run(const std::atomic<bool>& stop, int poll_ms = 50);
  /// Accept and relay what is pending, waiting at most `timeout_ms`.
  void serve_once(int timeout_ms);

  [[nodiscard]] std::size_t clients() const { return clients_.size(); }
  [[nodiscard]] long relayed() const { return relayed_; }
  [[nodiscard]] long dropped() const { return dropped_; }
  [[nodiscard]] long corrupted() const { return corrupted_; }

 private:
  std::filesystem::path path_;
  FaultInjection faults_;
  std::mt19937 rng_;
  int listener_ = -1;
  std::vector<int> clients_;
  struct TcpClient {
    int fd;
    SocketcandSession session;
    std::string outgoing;  ///< replies and frames of this pass, written at its end
  };
  int tcp_listener_ = -1;
  std::uint16_t tcp_port_ = 0;
  std::vector<TcpClient> tcp_clients_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();

  void relay(CanMessage m, int from_fd);
  void serve_tcp_client(TcpClient& client, std::vector<int>& gone);
  long relayed_ = 0;
  long dropped_ = 0;
  long corrupted_ = 0;
};

}  // namespace telecosim::hardware
