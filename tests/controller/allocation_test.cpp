// The control laws' update paths must not allocate (real-time safety). This
// executable replaces the global operator new to count allocations.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <new>
#include <vector>

#include "telecosim/controller/fopid_p.hpp"
#include "telecosim/controller/joint_follower.hpp"
#include "telecosim/controller/pid.hpp"

// GCC sees our operator delete free() what our operator new malloc()ed and
// warns of a mismatch that the replacement makes correct.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

namespace {
std::atomic<long> g_allocations{0};
}

void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace telecosim::controller {
namespace {

template <typename F>
long allocations_during(F&& f) {
  const long before = g_allocations.load();
  f();
  return g_allocations.load() - before;
}

TEST(RealTime, TheCounterSeesAllocations) {
  EXPECT_GT(allocations_during([] {
              auto v = std::make_unique<std::vector<double>>(100);
              EXPECT_EQ(v->size(), 100u);
            }),
            0);
}

TEST(RealTime, LawUpdatesDoNotAllocate) {
  Pid pid(PidGains{}, LoopSettings{});
  EXPECT_EQ(allocations_during([&] {
              for (int n = 0; n < 1000; ++n) (void)pid.update(std::sin(n * 0.01));
            }),
            0);
  for (auto method : {FractionalMethod::kGrunwaldLetnikov, FractionalMethod::kLubich2,
                      FractionalMethod::kOustaloup}) {
    LoopSettings s;
    s.fractional.method = method;
    FopidP f(FopidGains{}, s);
    EXPECT_EQ(allocations_during([&] {
                for (int n = 0; n < 3000; ++n) (void)f.update(std::sin(n * 0.01));
              }),
              0)
        << to_string(method);
  }
}

TEST(RealTime, FollowerUpdatesDoNotAllocate) {
  std::vector<FollowerAxis> axes(kAxisCount);
  std::vector<AxisLaw> laws;
  for (std::size_t a = 0; a < kAxisCount; ++a)
    laws.emplace_back(FopidP(FopidGains{}, LoopSettings{}));
  JointFollower follower(axes, std::move(laws), 0.01, 10.0);
  follower.start_trajectory({{"slew", "luff"}, {{1.0, {0.1, 0.2}}, {2.0, {0.3, 0.1}}}});
  std::array<double, kAxisCount> ref{};
  std::array<double, kAxisCount> q{};
  std::array<AxisOutput, kAxisCount> out{};
  EXPECT_EQ(allocations_during([&] {
              for (int n = 0; n < 2000; ++n) {
                q[0] = 0.001 * n;
                FollowerInput in{ref, q};
                in.pause = (n / 300) % 2 == 1;
                follower.update(in, out);
              }
            }),
            0);
}

}  // namespace
}  // namespace telecosim::controller
