#include "telecosim/master/comparison.hpp"

#include <gtest/gtest.h>

#include <cstdio>

namespace telecosim::master {
namespace {

TEST(Variation, ParsesVariablesAndRange) {
  const Variation v = Variation::parse("plant.initial.luff,ref.signal.luff.offset=0.15:0.9");
  ASSERT_EQ(v.variables.size(), 2u);
  EXPECT_EQ(v.variables[0], "plant.initial.luff");
  EXPECT_EQ(v.variables[1], "ref.signal.luff.offset");
  EXPECT_EQ(v.low, 0.15);
  EXPECT_EQ(v.high, 0.9);
  EXPECT_THROW((void)Variation::parse("plant.initial.luff"), std::invalid_argument);
  EXPECT_THROW((void)Variation::parse("a.b=1"), std::invalid_argument);
  EXPECT_THROW((void)Variation::parse("a.b=x:2"), std::invalid_argument);
  EXPECT_THROW((void)Variation::parse("a.b=2:1"), std::invalid_argument);
  EXPECT_THROW((void)Variation::parse("=0:1"), std::invalid_argument);
}

TEST(ComparisonTable, NormalisesByTheLargestIaeAndComputesTheImprovement) {
  std::vector<ComparisonRow> rows(2);
  rows[0].title = "a";
  rows[0].runs = {{.label = "pid", .iae = 2.0}, {.label = "fopid_p", .iae = 1.0}};
  rows[0].paper = {{"pid", 0.795}, {"fopid_p", 0.573}};
  rows[1].title = "b";
  rows[1].runs = {
      {.label = "pid", .iae = 4.0, .mean_nrmse_percent = 10.0, .mean_nmae_percent = 5.0},
      {.label = "fopid_p", .iae = 3.0, .mean_nrmse_percent = 8.0, .mean_nmae_percent = 4.0}};
  const std::string t = format_table(rows, {Variant::parse("pid"), Variant::parse("fopid_p")});
  EXPECT_NE(t.find("0.500      0.250      50.0       0.795       0.573       27.9"),
            std::string::npos)
      << t;
  EXPECT_NE(t.find("1.000      0.750      25.0"), std::string::npos) << t;
}

TEST(ComparisonTable, WithTrialsShowsTheConfidenceHalfWidthAndThePairedTest) {
  std::vector<ComparisonRow> rows(1);
  rows[0].title = "a";
  const std::vector<double> pid{2.0, 2.2, 1.8, 2.1}, fopid{1.0, 1.1, 0.9, 1.2};
  rows[0].runs = {
      {.label = "pid", .iae = 2.025, .trial_iae = pid, .iae_summary = summarise(pid)},
      {.label = "fopid_p@tuned", .iae = 1.05, .trial_iae = fopid, .iae_summary = summarise(fopid)}};
  rows[0].test = wilcoxon_signed_rank(pid, fopid);
  const std::string t = format_table(
      rows, {Variant::parse("pid"), Variant{"fopid_p@tuned", "fopid_p", "tuned.yaml"}});
  // 0.5 x the half-width of pid normalised by 2.025; every difference
  // positive with n = 4: exact p = 2/16.
  char expected[64];
  std::snprintf(expected, sizeof expected, "1.000 ± %.3f", summarise(pid).half_width / 2.025);
  EXPECT_NE(t.find(expected), std::string::npos) << t;
  EXPECT_NE(t.find("0.12"), std::string::npos) << t;
  EXPECT_NE(t.find("pid vs fopid_p@tuned"), std::string::npos) << t;
  EXPECT_THROW((void)Variant::parse("pid@/no/such/gains.yaml"), std::invalid_argument);
}

}  // namespace
}  // namespace telecosim::master
