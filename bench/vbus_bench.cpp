/// @file
/// Relay latency of the userspace virtual bus on loopback: two clients
/// ping-pong one frame through `VirtualBus` (served on its own thread); the
/// one-way latency is half of each round trip. Prints median and p99.

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <thread>
#include <vector>

#include "telecosim/hardware/can_channel.hpp"
#include "telecosim/hardware/virtual_bus.hpp"

int main() {
  namespace hw = telecosim::hardware;
  using Clock = std::chrono::steady_clock;
  const auto path = std::filesystem::temp_directory_path() / "telecosim-vbus-bench.sock";
  hw::VirtualBus bus(path);
  std::atomic<bool> stop{false};
  hw::CanChannel a = hw::CanChannel::connect_unix(path);
  hw::CanChannel b = hw::CanChannel::connect_unix(path);
  for (int i = 0; i < 10 && bus.clients() < 2; ++i) bus.serve_once(10);  // accept both
  std::thread server([&] { bus.run(stop, 1); });

  auto pass = [](hw::CanChannel& from, hw::CanChannel& to, const hw::CanMessage& m) {
    while (!from.write(m)) {
    }
    while (!to.wait_readable(std::chrono::milliseconds(1000))) {
    }
    while (!to.read()) {
    }
  };
  constexpr int kWarmup = 1000, kSamples = 20000;
  std::vector<double> one_way_us;
  one_way_us.reserve(kSamples);
  hw::CanMessage m;
  m.id = 0x0CEF8027;
  for (int i = 0; i < kWarmup + kSamples; ++i) {
    const auto t0 = Clock::now();
    pass(a, b, m);
    pass(b, a, m);
    const double rtt_us = std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
    if (i >= kWarmup) one_way_us.push_back(rtt_us / 2);
  }
  stop.store(true);
  server.join();
  std::sort(one_way_us.begin(), one_way_us.end());
  std::printf("vbus relay latency, one way, %d samples: median %.1f us, p99 %.1f us, max %.1f us\n",
              kSamples, one_way_us[one_way_us.size() / 2], one_way_us[one_way_us.size() * 99 / 100],
              one_way_us.back());
  std::filesystem::remove(path);
  return 0;
}
