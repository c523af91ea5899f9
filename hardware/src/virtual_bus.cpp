#include "telecosim/hardware/virtual_bus.hpp"

#include <arpa/inet.h>
#include <linux/can.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "can_frame_conversion.hpp"
#include "telecosim/hardware/can_channel.hpp"

namespace telecosim::hardware {
namespace {

sockaddr_un unix_address(const std::filesystem::path& path) {
  sockaddr_un a{};
  a.sun_family = AF_UNIX;
  const std::string s = path.string();
  if (s.size() >= sizeof a.sun_path) throw CanError("socket path too long: " + s);
  std::strncpy(a.sun_path, s.c_str(), sizeof a.sun_path - 1);
  return a;
}

}  // namespace

CanChannel CanChannel::connect_unix(const std::filesystem::path& path) {
  const int fd = socket(AF_UNIX, SOCK_SEQPACKET, 0);
  if (fd < 0)
    throw CanError("socket(AF_UNIX, SOCK_SEQPACKET): " + std::string(std::strerror(errno)));
  CanChannel channel(fd);
  const sockaddr_un a = unix_address(path);
  if (connect(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a) < 0) {
    throw CanError("cannot reach the virtual CAN bus at " + path.string() + ": " +
                   std::strerror(errno) + " (start it with 'telecosim vbus " + path.string() +
                   "')");
  }
  channel.make_non_blocking();
  return channel;
}

VirtualBus::VirtualBus(std::filesystem::path path, FaultInjection faults)
    : path_(std::move(path)), faults_(faults), rng_(faults.seed) {
  listener_ = socket(AF_UNIX, SOCK_SEQPACKET, 0);
  if (listener_ < 0)
    throw CanError("socket(AF_UNIX, SOCK_SEQPACKET): " + std::string(std::strerror(errno)));
  std::error_code ec;
  std::filesystem::remove(path_, ec);
  const sockaddr_un a = unix_address(path_);
  if (bind(listener_, reinterpret_cast<const sockaddr*>(&a), sizeof a) < 0 ||
      listen(listener_, 16) < 0) {
    const std::string why = std::strerror(errno);
    close(listener_);
    throw CanError("cannot serve a virtual CAN bus at " + path_.string() + ": " + why);
  }
}

VirtualBus::~VirtualBus() {
  for (int fd : clients_) close(fd);
  for (const TcpClient& c : tcp_clients_) close(c.fd);
  if (tcp_listener_ >= 0) close(tcp_listener_);
  if (listener_ >= 0) close(listener_);
  std::error_code ec;
  std::filesystem::remove(path_, ec);
}

void VirtualBus::run(const std::atomic<bool>& stop, int poll_ms) {
  while (!stop.load()) serve_once(poll_ms);
}

void VirtualBus::serve_socketcand(std::uint16_t port) {
  tcp_listener_ = socket(AF_INET, SOCK_STREAM, 0);
  if (tcp_listener_ < 0) throw CanError("socket(AF_INET): " + std::string(std::strerror(errno)));
  const int yes = 1;
  setsockopt(tcp_listener_, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = htons(port);
  socklen_t size = sizeof a;
  if (bind(tcp_listener_, reinterpret_cast<const sockaddr*>(&a), sizeof a) < 0 ||
      listen(tcp_listener_, 8) < 0 ||
      getsockname(tcp_listener_, reinterpret_cast<sockaddr*>(&a), &size) < 0) {
    const std::string why = std::strerror(errno);
    close(tcp_listener_);
    tcp_listener_ = -1;
    throw CanError("cannot serve socketcand on 127.0.0.1:" + std::to_string(port) + ": " + why);
  }
  tcp_port_ = ntohs(a.sin_port);
}

void VirtualBus::relay(CanMessage m, int from_fd) {
  std::uniform_real_distribution<double> chance(0.0, 1.0);
  const bool faulty = relayed_ + dropped_ >= faults_.faults_after_frames;
  if (faulty && chance(rng_) < faults_.drop_probability) {
    ++dropped_;
    return;
  }
  if (faulty && chance(rng_) < faults_.corrupt_probability) {
    m.data[rng_() % 8] ^= static_cast<std::uint8_t>(1u << (rng_() % 8));
    ++corrupted_;
  }
  const can_frame frame = to_can_frame(m);
  for (int other : clients_) {
    if (other != from_fd) send(other, &frame, sizeof frame, MSG_DONTWAIT | MSG_NOSIGNAL);
  }
  const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  for (TcpClient& c : tcp_clients_) {
    if (c.fd != from_fd) c.outgoing += c.session.frame(m, t);  // sent at the end of the pass
  }
  ++relayed_;
}

namespace {

/// Acknowledge the client's segments at once: a client that leaves Nagle's
/// algorithm on (python-can does) holds each small write until the previous
/// one is acknowledged, and a delayed ACK (40 ms on Linux) would stall every
/// lockstep cycle. Linux clears the flag as it goes: set it after each read.
constexpr std::size_t kMaxTcpBacklog = 1 << 20;

void quick_ack(int fd) {
  const int yes = 1;
  setsockopt(fd, IPPROTO_TCP, TCP_QUICKACK, &yes, sizeof yes);
}

}  // namespace

void VirtualBus::serve_tcp_client(TcpClient& client, std::vector<int>& gone) {
  char buffer[1024];
  const ssize_t n = recv(client.fd, buffer, sizeof buffer, MSG_DONTWAIT);
  if (n <= 0) {
    if (n == 0 || (errno != EAGAIN && errno != EWOULDBLOCK)) gone.push_back(client.fd);
    return;
  }
  quick_ack(client.fd);
  SocketcandSession::Output out = client.session.receive(std::string_view(buffer, n));
  client.outgoing += out.reply;
  for (const CanMessage& m : out.frames) relay(m, client.fd);
}

void VirtualBus::serve_once(int timeout_ms) {
  std::vector<pollfd> fds{{listener_, POLLIN, 0}, {tcp_listener_, POLLIN, 0}};
  for (int fd : clients_) fds.push_back({fd, POLLIN, 0});
  for (const TcpClient& c : tcp_clients_) fds.push_back({c.fd, POLLIN, 0});
  if (poll(fds.data(), fds.size(), timeout_ms) <= 0) return;
  if ((fds[0].revents & POLLIN) != 0) {
    const int client = accept(listener_, nullptr, nullptr);
    if (client >= 0) clients_.push_back(client);
  }
  if (tcp_listener_ >= 0 && (fds[1].revents & POLLIN) != 0) {
    const int client = accept(tcp_listener_, nullptr, nullptr);
    if (client >= 0) {
      const int yes = 1;  // frames go out at once (no Nagle delay)
      setsockopt(client, IPPROTO_TCP, TCP_NODELAY, &yes, sizeof yes);
      quick_ack(client);
      const std::string hi = SocketcandSession::greeting();
      send(client, hi.data(), hi.size(), MSG_NOSIGNAL);
      tcp_clients_.push_back({client, {}});
    }
  }
  std::vector<int> gone;
  const std::size_t unix_count = clients_.size();
  for (std::size_t i = 2; i < fds.size(); ++i) {
    if ((fds[i].revents & (POLLIN | POLLHUP | POLLERR)) == 0) continue;
    if (i - 2 >= unix_count) {
      for (TcpClient& c : tcp_clients_) {
        if (c.fd == fds[i].fd) serve_tcp_client(c, gone);
      }
      continue;
    }
    // Everything this client has queued, so that a burst (an ECU's answer)
    // leaves for the socketcand clients as one write.
    for (;;) {
      can_frame frame{};
      const ssize_t n = recv(fds[i].fd, &frame, sizeof frame, MSG_DONTWAIT);
      if (n <= 0) {
        if (n == 0 || (errno != EAGAIN && errno != EWOULDBLOCK)) gone.push_back(fds[i].fd);
        break;
      }
      if (n != static_cast<ssize_t>(sizeof frame) || frame.can_dlc > 8) continue;  // not a frame
      relay(from_can_frame(frame), fds[i].fd);
    }
  }
  for (TcpClient& c : tcp_clients_) {
    if (c.outgoing.empty()) continue;
    const ssize_t sent =
        send(c.fd, c.outgoing.data(), c.outgoing.size(), MSG_DONTWAIT | MSG_NOSIGNAL);
    if (sent > 0) c.outgoing.erase(0, static_cast<std::size_t>(sent));
    // What the socket did not take goes with the next pass; a client that
    // stops reading is dropped rather than buffered without bound.
    if (sent < 0 && errno != EAGAIN && errno != EWOULDBLOCK) gone.push_back(c.fd);
    if (c.outgoing.size() > kMaxTcpBacklog) gone.push_back(c.fd);
  }
  std::sort(gone.begin(), gone.end());
  gone.erase(std::unique(gone.begin(), gone.end()), gone.end());
  for (int fd : gone) {
    close(fd);
    clients_.erase(std::remove(clients_.begin(), clients_.end(), fd), clients_.end());
    std::erase_if(tcp_clients_, [fd](const TcpClient& c) { return c.fd == fd; });
  }
}

}  // namespace telecosim::hardware
