// Bad configs give a ConfigError naming the file and line.
#include "telecosim/master/config.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "master_test_util.hpp"
#include "telecosim/master/names.hpp"
#include "telecosim/master/system.hpp"

namespace telecosim::master {
namespace {

using test::TempDir;
using ::testing::HasSubstr;

std::string header(double stop = 1.0, double step = 0.1) {
  return "simulation: {stop_time_s: " + std::to_string(stop) +
         ", step_size_s: " + std::to_string(step) + "}\n";
}

std::string error_of(const std::string& text, bool build = false) {
  TempDir dir;
  const auto file = dir.write("c.yaml", text);
  try {
    const Config c = load_config(file);
    if (build) System s(c);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

const std::string kOneLag =
    "components:\n  a: {fmu: " + test::lag() + "}\n  b: {fmu: " + test::lag() + "}\n";

TEST(Names, GlobsAndSuggestions) {
  std::string captured;
  EXPECT_TRUE(glob_match("ctrl.cmd.*", "ctrl.cmd.luff", &captured));
  EXPECT_EQ(captured, "luff");
  EXPECT_FALSE(glob_match("ctrl.cmd.*", "ctrl.error.luff"));
  EXPECT_TRUE(glob_match("*.q.*", "plant.q.slew"));
  EXPECT_EQ(closest("pid.kp.lufff", {"pid.kp.luff", "pid.kd.luff"}), "pid.kp.luff");
  EXPECT_EQ(closest("zzz", {"pid.kp.luff"}), "");
}

TEST(Config, ReadsTimesAsIntegerNanosecondsAndResolvesPaths) {
  TempDir dir;
  const auto file =
      dir.write("c.yaml",
                "simulation: {start_time_s: 0.5, stop_time_s: 2, step_size_s: 0.001}\n"
                "components:\n  a: {fmu: " +
                    test::lag() +
                    "}\n"
                    "record: {file: out/r.csv}\n");
  const Config c = load_config(file);
  EXPECT_EQ(c.start_time.count(), 500'000'000);
  EXPECT_EQ(c.step_size.count(), 1'000'000);
  EXPECT_EQ(c.record.file, dir.path() / "out/r.csv");
}

TEST(Config, EnvironmentVariablesExpand) {
  ::setenv("TELECOSIM_TEST_FMU", test::lag().c_str(), 1);
  EXPECT_EQ(error_of(header() + "components:\n  a:\n    fmu: ${TELECOSIM_TEST_FMU}\n"), "");
  EXPECT_THAT(
      error_of(header() + "components:\n  a:\n    fmu: $TELECOSIM_UNSET_VARIABLE_X/x.fmu\n"),
      HasSubstr("c.yaml:4: environment variable 'TELECOSIM_UNSET_VARIABLE_X' is not set"));
}

TEST(Config, BadFilesNameTheLine) {
  EXPECT_THAT(error_of("simulation: {stop_time_s: 1, step_size_s: 0.1\n"), HasSubstr("c.yaml:"));
  EXPECT_THAT(error_of(header() + "components:\n  a: {fmu: /no/such.fmu}\n"),
              HasSubstr("c.yaml:3: FMU file /no/such.fmu does not exist"));
  EXPECT_THAT(error_of(header(1.0, 0.0) + kOneLag), HasSubstr("c.yaml:1: step_size_s must be > 0"));
  EXPECT_THAT(
      error_of("simulation: {start_time_s: 2, stop_time_s: 1, step_size_s: 0.1}\n" + kOneLag),
      HasSubstr("stop_time_s must be after start_time_s"));
  EXPECT_THAT(
      error_of(header() + kOneLag + "recorder: {}\n"),
      HasSubstr("c.yaml:5: unknown key 'recorder' in the config (valid: comparison, components, "
                "connections, events, metrics, record, simulation, tuning)"));
  EXPECT_THAT(error_of(header() + kOneLag + "connections:\n  - a.y => b.u\n"),
              HasSubstr("c.yaml:6: a connection is 'component.output -> component.input'"));
  EXPECT_THAT(error_of(header() + kOneLag + "events:\n  - {time_s: 1, set: a.u}\n"),
              HasSubstr("this event needs 'value'"));
}

TEST(System, ConnectionErrorsAreNamed) {
  const std::string base = header() + kOneLag + "connections:\n";
  EXPECT_THAT(error_of(base + "  - c.y -> b.u\n", true),
              HasSubstr("c.yaml:6: unknown component 'c' in 'c.y' (did you mean 'a'?)"));
  EXPECT_THAT(error_of(base + "  - a.yy -> b.u\n", true),
              HasSubstr("has no variable 'yy' (did you mean 'y'?)"));
  EXPECT_THAT(error_of(base + "  - a.y -> b.y\n", true),
              HasSubstr("b.y is a output, not an input"));
  EXPECT_THAT(error_of(base + "  - a.step_count -> b.u\n", true),
              HasSubstr("cannot connect a.step_count (Integer) to b.u (Real)"));
  EXPECT_THAT(error_of(base + "  - a.y -> b.u\n  - b.y -> b.u\n", true),
              HasSubstr("c.yaml:7: b.u is connected twice"));
  EXPECT_THAT(error_of(base + "  - a.nothing* -> b.*\n", true),
              HasSubstr("'a.nothing*' matches no variable"));
  EXPECT_THAT(error_of(base + "  - a.y* -> b.q*\n", true),
              HasSubstr("a.y has no counterpart b.q (the two sides match different sets)"));
  EXPECT_THAT(
      error_of(header() + kOneLag + "  c: {fmu: " + test::lag() + ", parameters: {tau_ss: 1}}\n",
               true),
      HasSubstr("(did you mean 'tau_s'?)"));
  EXPECT_THAT(error_of(header() + "components:\n  a: {fmu: " + test::lag() +
                           ", parameters: {tau_s: fast}}\n",
                       true),
              HasSubstr("c.yaml:3: 'fast' is not a valid Real for a.tau_s"));
  EXPECT_THAT(
      error_of(header() + kOneLag +
                   "connections:\n  - a.y -> b.u\nevents:\n  - {time_s: 0.5, set: b.u, value: 1}\n",
               true),
      HasSubstr("b.u is connected; an event cannot also drive it"));
}

TEST(System, PatternsExpandOverMatchingNames) {
  TempDir dir;
  const auto file = dir.write("c.yaml", header() + "components:\n  ctrl: {fmu: " +
                                            std::string(TELECOSIM_JOINT_CONTROLLER_FMU) +
                                            "}\n  ref: {fmu: " + TELECOSIM_REFERENCE_FMU +
                                            "}\nconnections:\n  - ref.ref.* -> ctrl.ref.*\n");
  const System s(load_config(file));
  ASSERT_EQ(s.connections().size(), 7u);
  EXPECT_EQ(s.connections()[1].from.name, "ref.ref.luff");
  EXPECT_EQ(s.connections()[1].to.name, "ctrl.ref.luff");
}

}  // namespace
}  // namespace telecosim::master
