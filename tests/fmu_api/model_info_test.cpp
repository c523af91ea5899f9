#include "telecosim/fmu/model_info.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <regex>

namespace telecosim::fmu {
namespace {

using ::testing::HasSubstr;

ModelDefinition minimal() {
  return {.model_name = "M",
          .model_identifier = "m",
          .variables = {real_input("u", 0, 0.0, "1", ""), real_output("y", 1, "1", "")}};
}

std::string error_of(ModelDefinition d) {
  try {
    ModelInfo info(std::move(d));
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(ModelInfo, AcceptsAValidTableAndBuildsLookups) {
  ModelDefinition d = minimal();
  d.variables.push_back(integer_parameter("n", 0, 3, ""));
  const ModelInfo info(d);
  EXPECT_EQ(info.index_of(VariableType::kReal, 1), 1);
  EXPECT_EQ(info.index_of(VariableType::kInteger, 0), 2);
  EXPECT_EQ(info.index_of(VariableType::kInteger, 1), -1);
  EXPECT_EQ(info.index_of(VariableType::kReal, 12345), -1);
  EXPECT_EQ(info.slot_of(2), 0u);  // first Integer
  EXPECT_EQ(info.count(VariableType::kReal), 2u);
}

TEST(ModelInfo, GuidIsAUuidAndFollowsTheTable) {
  const ModelInfo a(minimal());
  EXPECT_TRUE(std::regex_match(
      a.guid(), std::regex(R"(\{[0-9a-f]{8}-[0-9a-f]{4}-[0-9a-f]{4}-[0-9a-f]{4}-[0-9a-f]{12}\})")))
      << a.guid();
  EXPECT_EQ(ModelInfo(minimal()).guid(), a.guid());  // deterministic
  ModelDefinition changed = minimal();
  changed.variables[1].unit = "m";
  EXPECT_NE(ModelInfo(changed).guid(), a.guid());
}

TEST(ModelInfo, RejectsDuplicateNamesAndReferences) {
  ModelDefinition d = minimal();
  d.variables.push_back(real_output("y", 2, "1", ""));
  d.variables.push_back(real_output("z", 0, "1", ""));
  const std::string e = error_of(d);
  EXPECT_THAT(e, HasSubstr("variable 'y': duplicate name"));
  EXPECT_THAT(e, HasSubstr("variable 'z': Real value reference 0 is already used by 'u'"));
}

TEST(ModelInfo, SameReferenceInAnotherTypeIsLegal) {
  ModelDefinition d = minimal();
  d.variables.push_back(integer_parameter("n", 0, 1, ""));
  EXPECT_EQ(error_of(d), "");
}

TEST(ModelInfo, RejectsIllegalCombinationsAndStarts) {
  ModelDefinition d = minimal();
  d.variables.push_back(Variable{.name = "bad_input",
                                 .value_reference = 5,
                                 .causality = Causality::kInput,
                                 .variability = Variability::kFixed,
                                 .start = 1.0});
  d.variables.push_back(Variable{.name = "typed",
                                 .value_reference = 6,
                                 .type = VariableType::kInteger,
                                 .causality = Causality::kParameter,
                                 .variability = Variability::kFixed,
                                 .start = 1.5});
  Variable range = real_parameter("range", 7, 5.0, "m", "");
  range.min = 0;
  range.max = 1;
  d.variables.push_back(range);
  Variable inverted = real_parameter("inverted", 8, 0.5, "m", "");
  inverted.min = 1;
  inverted.max = 0;
  d.variables.push_back(inverted);
  d.model_identifier = "not an identifier";
  const std::string e = error_of(d);
  EXPECT_THAT(e, HasSubstr("variable 'bad_input': causality=\"input\" with variability=\"fixed\""));
  EXPECT_THAT(e, HasSubstr("variable 'typed': start value is not of type Integer"));
  EXPECT_THAT(e, HasSubstr("variable 'range': start 5 is outside [min, max]"));
  EXPECT_THAT(e, HasSubstr("variable 'inverted': min 1 > max 0"));
  EXPECT_THAT(e, HasSubstr("modelIdentifier 'not an identifier' is not a C identifier"));
}

TEST(ModelInfo, RejectsNonFiniteStart) {
  ModelDefinition d = minimal();
  d.variables[0].start = std::nan("");
  EXPECT_THAT(error_of(d), HasSubstr("variable 'u': start value is not finite"));
}

}  // namespace
}  // namespace telecosim::fmu
