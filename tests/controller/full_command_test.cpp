#include "telecosim/controller/full_command.hpp"

#include <gtest/gtest.h>

namespace telecosim::controller {
namespace {

TEST(FullCommand, FullValveTowardTheSetPointStopsWhereItIsReached) {
  FullCommand law(0.01, -1, 1);
  // An axis moving 0.004 per sample at full command toward a set point at 0.35.
  double q = 0;
  int driving = 0;
  for (int n = 0; n < 200; ++n) {
    const double u = law.update(0.35 - q, q);
    if (u != 0) ++driving;
    q += 0.004 * u;
  }
  EXPECT_EQ(driving, 88);        // q = 0, 0.004, ..., 0.348 drive; at 0.352 it has crossed
  EXPECT_NEAR(q, 0.352, 1e-12);  // and stays there: within the band
  // Pushed 0.02 past the set point (beyond the band): full command back, stop at the crossing.
  EXPECT_EQ(law.update(0.35 - 0.37, 0.37), -1.0);
  // Saved while driving back: a restored law keeps driving inside the band,
  // where a fresh one (which never crossed it) stays still.
  std::vector<double> state;
  law.save_state(state);
  EXPECT_EQ(law.update(0.35 - 0.351, 0.351), -1.0);
  EXPECT_EQ(law.update(0.35 - 0.349, 0.349), 0.0);
  EXPECT_EQ(law.update(0.005, 0.345), 0.0);
  FullCommand copy(0.01, -1, 1);
  FullCommand fresh(0.01, -1, 1);
  EXPECT_EQ(copy.load_state(state), 1u);
  EXPECT_EQ(copy.update(0.35 - 0.351, 0.351), -1.0);
  EXPECT_EQ(fresh.update(0.35 - 0.351, 0.351), 0.0);
  EXPECT_THROW(FullCommand(0, -1, 1), std::invalid_argument);
  EXPECT_THROW(FullCommand(0.01, 0.2, 1), std::invalid_argument);
}

}  // namespace
}  // namespace telecosim::controller
