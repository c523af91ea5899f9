// The library optimisers on a quadratic bowl whose minimum is known, and the
// evaluation budget the progress line's ETA counts on.
#include "telecosim/commissioning/optimiser.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace telecosim::commissioning {
namespace {

// Minimum 0 at (0.3, 0.7), inside the unit box.
double bowl(const std::vector<double>& x) {
  return (x[0] - 0.3) * (x[0] - 0.3) + 4 * (x[1] - 0.7) * (x[1] - 0.7);
}

TEST(Optimiser, TheLocalPolishAloneFindsTheBowlsMinimumWithinItsBudget) {
  OptimiserSettings s;
  s.global = "none";
  s.local_evaluations = 200;
  int calls = 0;
  const Minimum m = minimise(
      [&](const std::vector<double>& x) {
        ++calls;
        return bowl(x);
      },
      {0.5, 0.5}, s);
  EXPECT_NEAR(m.x[0], 0.3, 1e-4);
  EXPECT_NEAR(m.x[1], 0.7, 1e-4);
  EXPECT_EQ(m.evaluations, calls);
  EXPECT_LE(calls, evaluation_budget(s));
  EXPECT_EQ(evaluation_budget(s), 1 + 200);  // the start, then the polish
}

TEST(Optimiser, AGlobalSearchUsesItsWholeBudgetAndNoMore) {
  OptimiserSettings s;
  s.generations = 6;
  s.population = 8;
  s.local = "none";
  const Minimum m = minimise(bowl, {0.5, 0.5}, s);
  EXPECT_EQ(evaluation_budget(s), 8 * 7);
  EXPECT_EQ(m.evaluations, evaluation_budget(s));
  EXPECT_LT(m.value, bowl({0.5, 0.5}));
  s.global = s.local = "none";
  EXPECT_EQ(evaluation_budget(s), 1);
  EXPECT_EQ(minimise(bowl, {0.5, 0.5}, s).evaluations, 1);
}

}  // namespace
}  // namespace telecosim::commissioning
