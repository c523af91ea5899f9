// The causality/variability/initial rules against the tables of FMI 2.0
// section 2.2.7, transcribed here independently of the implementation.
#include "telecosim/fmi2/variable.hpp"

#include <gtest/gtest.h>

#include <set>
#include <tuple>

namespace telecosim::fmi2 {
namespace {

using C = Causality;
using V = Variability;

TEST(VariableRules, CausalityVariabilityTableOfTheStandard) {
  // The seven legal columns of the standard's 5x6 table (rows = variability).
  const std::set<std::pair<C, V>> legal{{C::kParameter, V::kFixed},
                                        {C::kParameter, V::kTunable},
                                        {C::kCalculatedParameter, V::kFixed},
                                        {C::kCalculatedParameter, V::kTunable},
                                        {C::kInput, V::kDiscrete},
                                        {C::kInput, V::kContinuous},
                                        {C::kOutput, V::kConstant},
                                        {C::kOutput, V::kDiscrete},
                                        {C::kOutput, V::kContinuous},
                                        {C::kLocal, V::kConstant},
                                        {C::kLocal, V::kFixed},
                                        {C::kLocal, V::kTunable},
                                        {C::kLocal, V::kDiscrete},
                                        {C::kLocal, V::kContinuous},
                                        {C::kIndependent, V::kContinuous}};
  for (int c = 0; c < 6; ++c) {
    for (int v = 0; v < 5; ++v) {
      const auto causality = static_cast<C>(c);
      const auto variability = static_cast<V>(v);
      // Give a start exactly when the default initial needs one, so that only
      // the pair itself decides.
      const bool legal_pair = legal.contains({causality, variability});
      std::optional<Initial> initial;
      bool has_start = false;
      if (legal_pair) {
        initial = default_initial(causality, variability);
        has_start = causality == C::kInput || (initial && *initial != Initial::kCalculated);
      }
      const std::string reason =
          check_combination(VariableType::kReal, causality, variability, std::nullopt, has_start);
      EXPECT_EQ(reason.empty(), legal_pair)
          << to_string(causality) << "/" << to_string(variability) << ": " << reason;
    }
  }
}

TEST(VariableRules, DefaultInitialFollowsTheStandard) {
  EXPECT_EQ(default_initial(C::kParameter, V::kFixed), Initial::kExact);
  EXPECT_EQ(default_initial(C::kCalculatedParameter, V::kTunable), Initial::kCalculated);
  EXPECT_EQ(default_initial(C::kOutput, V::kContinuous), Initial::kCalculated);
  EXPECT_EQ(default_initial(C::kOutput, V::kConstant), Initial::kExact);
  EXPECT_EQ(default_initial(C::kLocal, V::kFixed), Initial::kCalculated);
  EXPECT_EQ(default_initial(C::kInput, V::kContinuous), std::nullopt);
  EXPECT_EQ(default_initial(C::kIndependent, V::kContinuous), std::nullopt);
}

TEST(VariableRules, InitialAndStartRules) {
  // Inputs need a start and may not carry `initial`.
  EXPECT_FALSE(
      check_combination(VariableType::kReal, C::kInput, V::kContinuous, std::nullopt, false)
          .empty());
  EXPECT_FALSE(
      check_combination(VariableType::kReal, C::kInput, V::kContinuous, Initial::kExact, true)
          .empty());
  // Parameters are exact only.
  EXPECT_FALSE(
      check_combination(VariableType::kReal, C::kParameter, V::kFixed, Initial::kApprox, true)
          .empty());
  // calculated forbids a start; exact/approx require one.
  EXPECT_FALSE(
      check_combination(VariableType::kReal, C::kOutput, V::kContinuous, Initial::kCalculated, true)
          .empty());
  EXPECT_TRUE(
      check_combination(VariableType::kReal, C::kOutput, V::kContinuous, Initial::kExact, true)
          .empty());
  EXPECT_FALSE(
      check_combination(VariableType::kReal, C::kOutput, V::kContinuous, Initial::kApprox, false)
          .empty());
  // calculatedParameter: calculated or approx, never exact.
  EXPECT_FALSE(check_combination(VariableType::kReal, C::kCalculatedParameter, V::kFixed,
                                 Initial::kExact, true)
                   .empty());
  EXPECT_TRUE(check_combination(VariableType::kReal, C::kCalculatedParameter, V::kFixed,
                                Initial::kApprox, true)
                  .empty());
  // The independent variable has no start.
  EXPECT_FALSE(
      check_combination(VariableType::kReal, C::kIndependent, V::kContinuous, std::nullopt, true)
          .empty());
  // Only Reals are continuous.
  EXPECT_FALSE(
      check_combination(VariableType::kInteger, C::kOutput, V::kContinuous, std::nullopt, false)
          .empty());
  EXPECT_TRUE(
      check_combination(VariableType::kInteger, C::kOutput, V::kDiscrete, std::nullopt, false)
          .empty());
}

TEST(VariableRules, NamesRoundTrip) {
  for (int c = 0; c < 6; ++c) {
    EXPECT_EQ(parse_causality(to_string(static_cast<C>(c))), static_cast<C>(c));
  }
  for (int v = 0; v < 5; ++v) {
    EXPECT_EQ(parse_variability(to_string(static_cast<V>(v))), static_cast<V>(v));
  }
  EXPECT_EQ(parse_causality("Input"), std::nullopt);  // case matters in XML
  EXPECT_EQ(parse_variable_type("Boolean"), VariableType::kBoolean);
  EXPECT_EQ(parse_initial("guess"), std::nullopt);
}

}  // namespace
}  // namespace telecosim::fmi2
