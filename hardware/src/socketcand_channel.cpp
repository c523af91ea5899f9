// CanChannel over a socketcand server's raw mode (TCP, ASCII).
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <deque>

#include "telecosim/hardware/can_channel.hpp"
#include "telecosim/hardware/socketcand.hpp"

namespace telecosim::hardware {

struct CanChannel::Socketcand {
  std::string url;
  SocketcandStream stream;
  std::deque<CanMessage> frames;
};

namespace {

/// Read until an element arrives (2 s at most); frames that came in the
/// same read after it are queued, not lost.
std::string expect_element(int fd, SocketcandStream& stream, std::deque<CanMessage>& frames,
                           const std::string& url, const std::string& what) {
  char buffer[256];
  while (true) {
    pollfd p{fd, POLLIN, 0};
    if (poll(&p, 1, 2000) <= 0) throw CanError(url + ": no " + what + " from the server in 2 s");
    const ssize_t n = recv(fd, buffer, sizeof buffer, 0);
    if (n <= 0)
      throw CanError(url + ": the server closed the connection (waiting for " + what + ")");
    const auto elements = stream.feed(std::string_view(buffer, static_cast<std::size_t>(n)));
    if (elements.empty()) continue;
    const auto& first = elements.front();
    if (first.malformed || first.text.find("error") != std::string::npos)
      throw CanError(url + ": server answered '" + first.text + "' instead of " + what);
    for (std::size_t k = 1; k < elements.size(); ++k) {
      if (auto m = parse_socketcand_frame(elements[k].text)) frames.push_back(*m);
    }
    return first.text;
  }
}

void send_all(int fd, const std::string& text, const std::string& url) {
  std::size_t sent = 0;
  while (sent < text.size()) {
    const ssize_t n = send(fd, text.data() + sent, text.size() - sent, MSG_NOSIGNAL);
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
      pollfd p{fd, POLLOUT, 0};
      (void)poll(&p, 1, 100);
      continue;
    }
    if (n < 0) throw CanError(url + ": send failed: " + std::strerror(errno));
    sent += static_cast<std::size_t>(n);
  }
}

}  // namespace

CanChannel CanChannel::connect_socketcand(const std::string& url) {
  constexpr std::string_view kScheme = "socketcand://";
  const std::size_t colon = url.find(':', kScheme.size());
  const std::size_t slash = url.find('/', kScheme.size());
  if (url.rfind(kScheme, 0) != 0 || colon == std::string::npos || slash == std::string::npos ||
      slash < colon || slash + 1 >= url.size()) {
    throw CanError("'" + url + "' is not socketcand://HOST:PORT/BUS");
  }
  const std::string host = url.substr(kScheme.size(), colon - kScheme.size());
  const std::string port = url.substr(colon + 1, slash - colon - 1);
  const std::string bus = url.substr(slash + 1);
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  if (const int rc = getaddrinfo(host.c_str(), port.c_str(), &hints, &found); rc != 0)
    throw CanError(url + ": cannot resolve " + host + ":" + port + ": " + gai_strerror(rc));
  int fd = -1;
  std::string why = "no address";
  for (addrinfo* a = found; a != nullptr && fd < 0; a = a->ai_next) {
    fd = socket(a->ai_family, a->ai_socktype, a->ai_protocol);
    if (fd >= 0 && connect(fd, a->ai_addr, a->ai_addrlen) < 0) {
      why = std::strerror(errno);
      ::close(fd);
      fd = -1;
    }
  }
  freeaddrinfo(found);
  if (fd < 0) throw CanError(url + ": cannot connect: " + why);
  const int yes = 1;  // one frame per segment, now: Nagle would hold frames back by up to 40 ms
  setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &yes, sizeof yes);
  CanChannel channel(fd);
  channel.socketcand_ = std::make_shared<Socketcand>();
  channel.socketcand_->url = url;
  SocketcandStream& stream = channel.socketcand_->stream;
  std::deque<CanMessage>& frames = channel.socketcand_->frames;
  if (expect_element(fd, stream, frames, url, "'< hi >'") != " hi ")
    throw CanError(url + ": not a socketcand server (no '< hi >')");
  send_all(fd, "< open " + bus + " >", url);
  (void)expect_element(fd, stream, frames, url, "'< ok >' to open " + bus);
  send_all(fd, "< rawmode >", url);
  (void)expect_element(fd, stream, frames, url, "'< ok >' to rawmode");
  channel.make_non_blocking();
  return channel;
}

bool CanChannel::socketcand_queued() const { return !socketcand_->frames.empty(); }

bool CanChannel::write_socketcand(const CanMessage& message) {
  send_all(fd_, socketcand_send(message), socketcand_->url);
  return true;
}

std::optional<ReceivedFrame> CanChannel::read_socketcand() {
  Socketcand& s = *socketcand_;
  if (s.frames.empty()) {
    char buffer[4096];
    const ssize_t n = recv(fd_, buffer, sizeof buffer, MSG_DONTWAIT);
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) return std::nullopt;
    if (n < 0) throw CanError(s.url + ": read failed: " + std::strerror(errno));
    if (n == 0) throw CanError(s.url + ": the socketcand server closed the connection");
    for (const auto& e : s.stream.feed(std::string_view(buffer, static_cast<std::size_t>(n)))) {
      if (e.malformed) throw CanError(s.url + ": malformed socketcand data: " + e.text);
      if (std::optional<CanMessage> m = parse_socketcand_frame(e.text)) {
        s.frames.push_back(*m);
      } else if (e.text.find("error") != std::string::npos) {
        throw CanError(s.url + ": server error:" + e.text);
      }  // other elements (ok, echo) carry no frame
    }
    if (s.frames.empty()) return std::nullopt;
  }
  ReceivedFrame r;
  r.received_at = std::chrono::steady_clock::now();
  r.message = s.frames.front();
  s.frames.pop_front();
  return r;
}

}  // namespace telecosim::hardware
