#include "telecosim/controller/flow_sharing.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace telecosim::controller {
namespace {

using ::testing::HasSubstr;

double demand(const std::array<double, 3>& u, const std::array<double, 3>& q) {
  double d = 0;
  for (std::size_t i = 0; i < u.size(); ++i) d += std::abs(u[i]) * q[i];
  return d;
}

TEST(FlowSharing, WithinTheBudgetOrOffTheCommandsAreUntouched) {
  const std::array<double, 3> q{2, 3, 1};
  const std::array<int, 3> rank{1, 2, 2};
  std::array<double, 3> u{1, -1, 0.5};  // demand 5.5
  share_flow(u, q, rank, 5.5);
  EXPECT_EQ(u, (std::array<double, 3>{1, -1, 0.5}));
  share_flow(u, q, rank, 0);  // off
  EXPECT_EQ(u, (std::array<double, 3>{1, -1, 0.5}));
}

TEST(FlowSharing, TheFirstRankIsServedAndTheNextSharesWhatIsLeftInProportion) {
  const std::array<double, 3> q{2, 3, 1};
  std::array<double, 3> u{1, -1, 0.5};
  share_flow(u, q, std::array<int, 3>{1, 2, 2}, 4);
  // Rank 1 takes 2 of 4; rank 2 asks 3.5 for the 2 left: scale 4/7, sign kept.
  EXPECT_EQ(u[0], 1);
  EXPECT_NEAR(u[1], -4.0 / 7, 1e-15);
  EXPECT_NEAR(u[2], 2.0 / 7, 1e-15);
  EXPECT_NEAR(demand(u, q), 4, 1e-15);  // the whole budget, no more
}

TEST(FlowSharing, ARankThatFillsTheBudgetLeavesNothingToTheRanksBelow) {
  const std::array<double, 3> q{2, 3, 1};
  std::array<double, 3> u{1, -1, 0.5};
  // Ranks need not be consecutive; equal ranks share like the valves would.
  share_flow(u, q, std::array<int, 3>{3, 3, 7}, 3);
  EXPECT_NEAR(u[0], 0.6, 1e-15);
  EXPECT_NEAR(u[1], -0.6, 1e-15);
  EXPECT_EQ(u[2], 0);
}

TEST(FlowSharing, BadSettingsNameTheValue) {
  const std::array<double, 2> q{1, 1};
  auto message = [](auto f) {
    try {
      f();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_THAT(message([&] {
                validate_flow_sharing(q, std::array<int, 2>{1, 1}, -1);
              }),
              HasSubstr("flow budget must be >= 0"));
  EXPECT_THAT(message([&] {
                validate_flow_sharing(q, std::array<int, 2>{1, 0}, 1);
              }),
              HasSubstr("axis 1: flow priority must be >= 1"));
  const std::array<double, 2> nan{1, std::numeric_limits<double>::quiet_NaN()};
  EXPECT_THAT(message([&] {
                validate_flow_sharing(nan, std::array<int, 2>{1, 1}, 1);
              }),
              HasSubstr("axis 1: rated flow must be >= 0"));
  EXPECT_THAT(message([&] { validate_flow_sharing(q, std::array<int, 1>{1}, 1); }),
              HasSubstr("2 rated flows but 1 priorities"));
}

}  // namespace
}  // namespace telecosim::controller
