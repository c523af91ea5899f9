/// @file
/// One lockstep cycle through `telecosim vbus`'s socketcand side, as a
/// third-party client runs it: three separate writes (two command frames and
/// the SYNC, as python-can's socketcand interface sends them, one `sendall`
/// per frame), then wait for the ECU's eight-frame answer. The ECU is a
/// unix-bus client on its own thread that answers every SYNC at once, so the
/// cycle time is the transport's. Run with the client's Nagle algorithm on
/// (python-can's default: it never sets TCP_NODELAY) and off.
///
/// Usage: socketcand_lockstep_bench [CYCLES]   (default 400)

#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "telecosim/hardware/can_channel.hpp"
#include "telecosim/hardware/socketcand.hpp"
#include "telecosim/hardware/virtual_bus.hpp"

namespace hw = telecosim::hardware;
using Clock = std::chrono::steady_clock;

namespace {

/// Until `count` occurrences of `token` have arrived on `fd`.
void read_until(int fd, std::string& pending, const std::string& token, int count) {
  char buffer[4096];
  for (int seen = 0;;) {
    for (std::size_t at; (at = pending.find(token)) != std::string::npos;) {
      pending.erase(0, at + token.size());
      if (++seen == count) return;
    }
    const ssize_t n = ::recv(fd, buffer, sizeof buffer, 0);
    if (n <= 0) {
      std::fprintf(stderr, "socketcand connection closed\n");
      std::exit(1);
    }
    pending.append(buffer, static_cast<std::size_t>(n));
  }
}

void send_text(int fd, const std::string& text) {
  (void)!::send(fd, text.data(), text.size(), MSG_NOSIGNAL);
}

std::vector<double> cycles_us(std::uint16_t port, bool nodelay, int cycles) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(port);
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
    std::perror("connect");
    std::exit(1);
  }
  const int flag = nodelay ? 1 : 0;
  ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &flag, sizeof flag);
  std::string pending;
  read_until(fd, pending, "< hi >", 1);
  send_text(fd, "< open vcan0 >");
  read_until(fd, pending, "< ok >", 1);
  send_text(fd, "< rawmode >");
  read_until(fd, pending, "< ok >", 1);

  hw::CanMessage command;
  command.id = 0x0CEF8027;
  hw::CanMessage sync;
  sync.id = 0x080;
  sync.extended = false;
  sync.length = 0;
  std::vector<double> out;
  for (int i = 0; i < cycles + 20; ++i) {
    const auto t0 = Clock::now();
    send_text(fd, hw::socketcand_send(command));
    send_text(fd, hw::socketcand_send(command));
    send_text(fd, hw::socketcand_send(sync));
    // The answer: 8 frames; the client also sees nothing of its own frames.
    read_until(fd, pending, "< frame ", 8);
    if (i >= 20)
      out.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
  }
  ::close(fd);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  const int cycles = argc > 1 ? std::atoi(argv[1]) : 400;
  const auto path = std::filesystem::temp_directory_path() /
                    ("telecosim-socketcand-bench-" + std::to_string(::getpid()) + ".sock");
  hw::VirtualBus bus(path);
  bus.serve_socketcand(0);
  hw::CanChannel ecu = hw::CanChannel::connect_unix(path);
  while (bus.clients() < 1) bus.serve_once(10);  // accepted: the ECU is on the bus
  std::atomic<bool> stop{false};
  std::thread server([&] { bus.run(stop, 5); });
  std::thread answering([&] {
    while (!stop.load()) {
      if (!ecu.wait_readable(std::chrono::milliseconds(5))) continue;
      while (const auto f = ecu.read()) {
        if (f->message.extended || f->message.id != 0x080) continue;
        hw::CanMessage m;
        for (std::uint32_t id : {0x0CFF1080u, 0x0CFF1180u, 0x0CFF1280u, 0x0CFF1380u}) {
          m.id = id;
          (void)ecu.write(m);
        }
        m.extended = false;
        for (std::uint32_t id : {0x711u, 0x191u, 0x712u, 0x192u}) {
          m.id = id;
          (void)ecu.write(m);
        }
      }
    }
  });
  std::printf("socketcand lockstep cycle (3 writes, 8-frame answer), %d cycles:\n", cycles);
  for (bool nodelay : {true, false}) {
    std::vector<double> t = cycles_us(bus.socketcand_port(), nodelay, cycles);
    std::sort(t.begin(), t.end());
    double mean = 0;
    for (double x : t) mean += x / static_cast<double>(t.size());
    std::printf("  client %-22s median %8.1f us  mean %8.1f us  p99 %8.1f us\n",
                nodelay ? "TCP_NODELAY" : "Nagle on (python-can)", t[t.size() / 2], mean,
                t[t.size() * 99 / 100]);
  }
  stop.store(true);
  answering.join();
  server.join();
  std::filesystem::remove(path);
  return 0;
}
