#include "telecosim/hardware/can_channel.hpp"

#include "can_frame_conversion.hpp"

#include <fcntl.h>
#include <linux/can.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace telecosim::hardware {
namespace {

std::string errno_text() { return std::strerror(errno); }

void set_non_blocking(int fd) {
  const int flags = fcntl(fd, F_GETFL, 0);
  if (flags < 0 || fcntl(fd, F_SETFL, flags | O_NONBLOCK) < 0) {
    throw CanError("cannot make the CAN descriptor non-blocking: " + errno_text());
  }
}

}  // namespace

CanChannel CanChannel::open_socketcan(const std::string& interface) {
  const int fd = socket(PF_CAN, SOCK_RAW, CAN_RAW);
  if (fd < 0) {
    throw CanError(
        "SocketCAN is not available on this machine (socket(AF_CAN, SOCK_RAW, CAN_RAW): " +
        errno_text() +
        "); load the can and can_raw kernel modules, or use the virtual bus (unix:PATH)");
  }
  CanChannel channel(fd);
  if (interface.empty() || interface.size() >= IFNAMSIZ) {
    throw CanError("'" + interface + "' is not a valid CAN interface name");
  }
  ifreq request{};
  std::strncpy(request.ifr_name, interface.c_str(), IFNAMSIZ - 1);
  if (ioctl(fd, SIOCGIFINDEX, &request) < 0) {
    throw CanError("no CAN interface '" + interface + "' (" + errno_text() +
                   "); list them with 'ip link show type can'");
  }
  can_err_mask_t errors = CAN_ERR_BUSOFF | CAN_ERR_CRTL | CAN_ERR_PROT | CAN_ERR_TX_TIMEOUT;
  setsockopt(fd, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &errors, sizeof errors);
  sockaddr_can address{};
  address.can_family = AF_CAN;
  address.can_ifindex = request.ifr_ifindex;
  if (bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) < 0) {
    throw CanError("cannot bind to CAN interface '" + interface + "': " + errno_text());
  }
  set_non_blocking(fd);
  return channel;
}

std::pair<CanChannel, CanChannel> CanChannel::pair() {
  int fds[2];
  if (socketpair(AF_UNIX, SOCK_SEQPACKET, 0, fds) < 0) {
    throw CanError("socketpair(AF_UNIX, SOCK_SEQPACKET): " + errno_text());
  }
  CanChannel a(fds[0]);
  CanChannel b(fds[1]);
  set_non_blocking(fds[0]);
  set_non_blocking(fds[1]);
  return {std::move(a), std::move(b)};
}

CanChannel::CanChannel(int fd) : fd_(fd) {}

void CanChannel::make_non_blocking() { set_non_blocking(fd_); }

CanChannel& CanChannel::operator=(CanChannel&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) close(fd_);
    fd_ = std::exchange(other.fd_, -1);
    socketcand_ = std::move(other.socketcand_);
  }
  return *this;
}

CanChannel::~CanChannel() {
  if (fd_ >= 0) close(fd_);
}

bool CanChannel::write(const CanMessage& message) {
  if (socketcand_) return write_socketcand(message);
  const can_frame frame = to_can_frame(message);
  const ssize_t n = send(fd_, &frame, sizeof frame, MSG_NOSIGNAL);
  if (n == static_cast<ssize_t>(sizeof frame)) return true;
  if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == ENOBUFS)) return false;
  throw CanError("CAN write failed: " + (n < 0 ? errno_text() : std::string("short write")));
}

std::optional<ReceivedFrame> CanChannel::read() {
  if (socketcand_) return read_socketcand();
  can_frame frame{};
  const ssize_t n = recv(fd_, &frame, sizeof frame, MSG_DONTWAIT);
  if (n < 0) {
    if (errno == EAGAIN || errno == EWOULDBLOCK) return std::nullopt;
    throw CanError("CAN read failed: " + errno_text());
  }
  if (n == 0) throw CanError("the CAN bus peer closed the connection");
  if (n != static_cast<ssize_t>(sizeof frame) || frame.can_dlc > 8) {
    throw CanError("received " + std::to_string(n) + " bytes, not a CAN frame");
  }
  ReceivedFrame r;
  r.received_at = std::chrono::steady_clock::now();
  r.error_frame = (frame.can_id & CAN_ERR_FLAG) != 0;
  r.message = from_can_frame(frame);
  return r;
}

bool CanChannel::wait_readable(std::chrono::milliseconds timeout) const {
  if (socketcand_ && socketcand_queued()) return true;
  pollfd p{fd_, POLLIN, 0};
  const int ready = poll(&p, 1, static_cast<int>(timeout.count()));
  if (ready < 0 && errno != EINTR) throw CanError("poll on the CAN descriptor: " + errno_text());
  return ready > 0 && (p.revents & POLLIN) != 0;
}

}  // namespace telecosim::hardware
