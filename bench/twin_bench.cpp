/// @file
/// The twin alone, moving on all axes with every non-linearity on: cost per
/// communication step and real-time factor at 100 Hz (2 ms physics) and
/// 1 kHz (1 ms physics), the cost of each non-linearity (switched off one at
/// a time), and peak memory over a long run. Median of 11 runs.
/// Target (DESIGN.md section 10): >= 100x real time at a 100 Hz step.

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>

#include "telecosim/plant/twin.hpp"

namespace {

using namespace telecosim::plant;

TwinParameters parameters(const RobotDescription& r) {
  return load_twin_parameters(TELECOSIM_TELEHANDLER_PARAMETERS, [&](const std::string& joint) {
    return r.joints[*r.find_joint(joint)].type != JointType::kPrismatic;
  });
}

/// Microseconds per communication step of `comm_s`, moving every axis.
double run(const RobotDescription& robot, TwinParameters p, double comm_s, double seconds) {
  Twin twin(robot, p);
  twin.set_configuration({0, 0.5, 3, -0.5, 0, 0, 2}, 300);
  const long per_step = std::lround(comm_s / p.physics_step_s);
  const long steps = std::lround(seconds / comm_s);
  const auto t0 = std::chrono::steady_clock::now();
  for (long k = 0; k < steps; ++k) {
    for (std::size_t a = 0; a < kTwinAxes; ++a) {
      twin.set_command(
          a, 0.6 * std::sin(0.7 * static_cast<double>(k) * comm_s + static_cast<double>(a)));
    }
    twin.advance(per_step);
  }
  const auto t1 = std::chrono::steady_clock::now();
  return std::chrono::duration<double, std::micro>(t1 - t0).count() / static_cast<double>(steps);
}

/// Median of 11 runs: each is short (10 s simulated, while every axis
/// still moves inside its range), so the machine's noise needs many.
double median(const std::function<double()>& f) {
  std::vector<double> v;
  for (int i = 0; i < 11; ++i) v.push_back(f());
  std::sort(v.begin(), v.end());
  return v[5];
}

/// Resident memory now [KiB] (/proc/self/statm: pages).
long resident_kib() {
  long pages = 0, resident = 0;
  if (std::FILE* f = std::fopen("/proc/self/statm", "r")) {
    if (std::fscanf(f, "%ld %ld", &pages, &resident) != 2) resident = 0;
    std::fclose(f);
  }
  return resident * 4;
}

/// n twins in one process, stepped in turn (parallel trials on one core):
/// memory each and microseconds per twin and communication step.
void many(const RobotDescription& robot, const TwinParameters& p, int n) {
  const long before = resident_kib();
  std::vector<std::unique_ptr<Twin>> twins;
  for (int i = 0; i < n; ++i) {
    twins.push_back(std::make_unique<Twin>(robot, p));
    twins.back()->set_configuration({0, 0.5, 3, -0.5, 0, 0, 2}, 300);
  }
  const long after = resident_kib();
  const long steps = 1000;
  const auto t0 = std::chrono::steady_clock::now();
  for (long k = 0; k < steps; ++k) {
    for (auto& twin : twins) {
      for (std::size_t a = 0; a < kTwinAxes; ++a) {
        twin->set_command(
            a, 0.6 * std::sin(0.7 * static_cast<double>(k) * 0.01 + static_cast<double>(a)));
      }
      twin->advance(5);
    }
  }
  const auto t1 = std::chrono::steady_clock::now();
  const double us =
      std::chrono::duration<double, std::micro>(t1 - t0).count() / static_cast<double>(steps * n);
  std::printf("%2d twins in one process: %.0f KiB each, %.1f us per twin and 100 Hz step\n", n,
              static_cast<double>(after - before) / n, us);
}

}  // namespace

int main() {
  const RobotDescription robot = load_urdf(TELECOSIM_TELEHANDLER_URDF);
  const TwinParameters base = parameters(robot);
  const double us100 = median([&] { return run(robot, base, 0.01, 10.0); });
  std::printf("100 Hz step (2 ms physics): %.1f us/step, %.0fx real time\n", us100, 1e4 / us100);
  TwinParameters fine = base;
  fine.physics_step_s = 1e-3;
  const double us1k = median([&] { return run(robot, fine, 0.001, 5.0); });
  std::printf("1 kHz step (1 ms physics):  %.1f us/step, %.1fx real time\n", us1k, 1e3 / us1k);
  std::printf("cost of each non-linearity at 100 Hz (time with it minus time without):\n");
  const std::vector<std::pair<const char*, std::function<void(AxisParameters&)>>> switches{
      {"friction + stiction", [](AxisParameters& a) { a.friction = false; }},
      {"backlash", [](AxisParameters& a) { a.backlash = false; }},
      {"compliance", [](AxisParameters& a) { a.compliance = a.backlash = false; }},
      {"rate limit", [](AxisParameters& a) { a.max_effort_rate = 0; }},
  };
  for (const auto& [name, off] : switches) {
    TwinParameters p = base;
    for (AxisParameters& a : p.axes) off(a);
    const double without = median([&] { return run(robot, p, 0.01, 10.0); });
    std::printf("  %-20s %+6.1f us/step\n", name, us100 - without);
  }
  for (int n : {1, 64}) many(robot, base, n);
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const long before = usage.ru_maxrss;
  (void)run(robot, base, 0.01, 600.0);  // 10 simulated minutes
  getrusage(RUSAGE_SELF, &usage);
  std::printf("peak RSS: %ld KiB before, %ld KiB after 600 s simulated\n", before, usage.ru_maxrss);
  return 0;
}
