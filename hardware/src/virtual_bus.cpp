#include "telecosim/hardware/virtual_bus.hpp"

#include <linux/can.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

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
  if (listener_ >= 0) close(listener_);
  std::error_code ec;
  std::filesystem::remove(path_, ec);
}

void VirtualBus::run(const std::atomic<bool>& stop, int poll_ms) {
  while (!stop.load()) serve_once(poll_ms);
}

void VirtualBus::serve_once(int timeout_ms) {
  std::vector<pollfd> fds{{listener_, POLLIN, 0}};
  for (int fd : clients_) fds.push_back({fd, POLLIN, 0});
  if (poll(fds.data(), fds.size(), timeout_ms) <= 0) return;
  if ((fds[0].revents & POLLIN) != 0) {
    const int client = accept(listener_, nullptr, nullptr);
    if (client >= 0) clients_.push_back(client);
  }
  std::uniform_real_distribution<double> chance(0.0, 1.0);
  std::vector<int> gone;
  for (std::size_t i = 1; i < fds.size(); ++i) {
    if ((fds[i].revents & (POLLIN | POLLHUP | POLLERR)) == 0) continue;
    can_frame frame{};
    const ssize_t n = recv(fds[i].fd, &frame, sizeof frame, MSG_DONTWAIT);
    if (n <= 0) {
      if (n == 0 || (errno != EAGAIN && errno != EWOULDBLOCK)) gone.push_back(fds[i].fd);
      continue;
    }
    if (n != static_cast<ssize_t>(sizeof frame)) continue;  // not a frame: not relayed
    if (chance(rng_) < faults_.drop_probability) {
      ++dropped_;
      continue;
    }
    if (chance(rng_) < faults_.corrupt_probability) {
      frame.data[rng_() % 8] ^= static_cast<std::uint8_t>(1u << (rng_() % 8));
      ++corrupted_;
    }
    for (int other : clients_) {
      if (other != fds[i].fd) send(other, &frame, sizeof frame, MSG_DONTWAIT | MSG_NOSIGNAL);
    }
    ++relayed_;
  }
  for (int fd : gone) {
    close(fd);
    clients_.erase(std::remove(clients_.begin(), clients_.end(), fd), clients_.end());
  }
}

}  // namespace telecosim::hardware
