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

/// The matcher as it was: recursive, leftmost-shortest for the first '*'
/// (exponential on many stars, exact on small cases): the reference.
bool reference_match(std::string_view p, std::string_view s, std::string* captured, bool first) {
  if (p.empty()) return s.empty();
  if (p.front() == '*') {
    for (std::size_t k = 0; k <= s.size(); ++k) {
      if (reference_match(p.substr(1), s.substr(k), nullptr, false)) {
        if (first && captured != nullptr) *captured = std::string(s.substr(0, k));
        return true;
      }
    }
    return false;
  }
  return !s.empty() && p.front() == s.front() &&
         reference_match(p.substr(1), s.substr(1), captured, first);
}

TEST(Names, GlobMatchingAgreesWithTheBacktrackingReferenceOnEverySmallCase) {
  // Every pattern over {a, b, *} up to 6 symbols against every name over
  // {a, b} up to 6 letters: the same answer and the same capture.
  std::vector<std::string> patterns{""}, names{""};
  for (int len = 1; len <= 6; ++len) {
    for (std::size_t n = 0, size = patterns.size(); n < size; ++n)
      if (patterns[n].size() == static_cast<std::size_t>(len - 1))
        for (char c : {'a', 'b', '*'}) patterns.push_back(patterns[n] + c);
    for (std::size_t n = 0, size = names.size(); n < size; ++n)
      if (names[n].size() == static_cast<std::size_t>(len - 1))
        for (char c : {'a', 'b'}) names.push_back(names[n] + c);
  }
  long compared = 0;
  for (const std::string& p : patterns) {
    for (const std::string& n : names) {
      std::string a = "unset", b = "unset";
      const bool ours = glob_match(p, n, &a);
      ASSERT_EQ(ours, reference_match(p, n, &b, true)) << p << " ~ " << n;
      if (ours && p.find('*') != std::string::npos) {
        ASSERT_EQ(a, b) << p << " ~ " << n;
      }
      ++compared;
    }
  }
  EXPECT_EQ(compared, 1093L * 127L);
}

TEST(Names, ManyStarsDoNotBacktrack) {
  // 30 stars against 60 letters that almost match: the reference would try
  // on the order of C(60, 30) = 1e17 splits; this returns in one pass.
  std::string pattern;
  for (int i = 0; i < 30; ++i) pattern += "*a";
  pattern += "*b";
  EXPECT_FALSE(glob_match(pattern, std::string(60, 'a')));
  EXPECT_TRUE(glob_match(pattern, std::string(60, 'a') + "b"));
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

TEST(Config, ValuesOutOfRangeAndOddYamlNameTheFileAndLine) {
  // Each of these escaped with a message naming no file, or not at all.
  EXPECT_THAT(error_of(header(1e10) + kOneLag),
              HasSubstr("c.yaml:1: 'stop_time_s': time 10000000000.000000 s is not representable"));
  EXPECT_THAT(error_of("simulation: {start_time_s: -4.5e9, stop_time_s: 4.5e9, step_size_s: 1}\n" +
                       kOneLag),
              HasSubstr("c.yaml:1: 'start_time_s': time"));  // the difference would overflow
  EXPECT_THAT(error_of(header() + kOneLag + "record: {decimation: 1e12}\n"),
              HasSubstr("c.yaml:5: decimation must be a whole number from 1 to 1e9"));
  EXPECT_THAT(error_of(header() + "components:\n  ? [a, b]\n  : {fmu: " + test::lag() + "}\n"),
              HasSubstr("c.yaml:3: YAML: bad conversion"));
  EXPECT_THAT(
      error_of("simulation: {stop_time_s: 1, step_size_s: 0.1, algorithm: rk4}\n" + kOneLag),
      HasSubstr("c.yaml:1: unknown algorithm 'rk4' (valid: gauss_seidel, jacobi)"));
  EXPECT_THAT(error_of(""), HasSubstr("c.yaml:1: empty document: the config must be a mapping"));
  EXPECT_THAT(error_of("# nothing but a comment\n"), HasSubstr("empty document"));
}

TEST(Config, IsolationIsReadAndBadValuesAreNamed) {
  TempDir dir;
  const Config c = load_config(dir.write(
      "c.yaml", header() + "components:\n  a: {fmu: " + test::lag() +
                    ", isolation: process, call_timeout_s: 2.5}\n  b: {fmu: " + test::lag() +
                    "}\n"));
  EXPECT_EQ(c.components[0].isolation, fmu_import::Isolation::kProcess);
  EXPECT_EQ(c.components[0].call_timeout_s, 2.5);
  EXPECT_EQ(c.components[1].isolation, fmu_import::Isolation::kInProcess);
  const std::string lag = "components:\n  a:\n    fmu: " + test::lag() + "\n";
  EXPECT_THAT(error_of(header() + lag + "    isolation: thread\n"),
              HasSubstr("c.yaml:5: 'isolation' must be 'in_process' or 'process', got 'thread'"));
  EXPECT_THAT(error_of(header() + lag + "    isolation: process\n    call_timeout_s: 0\n"),
              HasSubstr("c.yaml:6: 'call_timeout_s' must be in (0, 1e6] s"));
  EXPECT_THAT(error_of(header() + lag + "    call_timeout_s: 5\n"),
              HasSubstr("c.yaml:5: 'call_timeout_s' applies only with 'isolation: process'"));
}

TEST(Config, AParameterNamingAFileThatIsNotThereIsAnErrorBeforeTheRun) {
  const std::string text = header() +
                           "components:\n  r:\n    fmu: " + std::string(TELECOSIM_REFERENCE_FMU) +
                           "\n    parameters: {trajectory_file: nothere.yaml}\n";
  EXPECT_THAT(error_of(text, true), HasSubstr("c.yaml:5: r.trajectory_file: no readable file "));
}

TEST(Config, BadOverridesNameTheOverride) {
  TempDir dir;
  Config c = load_config(dir.write("c.yaml", header() + kOneLag));
  apply_override(c, "a.tau_s=abc");
  try {
    System s(c);
    ADD_FAILURE() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("--set a.tau_s=abc: 'abc' is not a valid Real for a.tau_s"));
  }
}

TEST(Config, BadFilesNameTheLine) {
  EXPECT_THAT(error_of("simulation: {stop_time_s: 1, step_size_s: 0.1\n"), HasSubstr("c.yaml:"));
  EXPECT_THAT(error_of(header() + "components:\n  a: {fmu: /no/such.fmu}\n"),
              HasSubstr("c.yaml:3: FMU file /no/such.fmu does not exist"));
  // Found by config_fuzz: a name longer than the file system allows threw
  // std::filesystem_error out of the loader instead of a ConfigError.
  const std::string long_name = "/tmp/" + std::string(300, 'x') + ".fmu";
  EXPECT_THAT(error_of(header() + "components:\n  a: {fmu: " + long_name + "}\n"),
              HasSubstr("c.yaml:3: FMU file " + long_name + " does not exist"));
  EXPECT_THAT(error_of(header(1.0, 0.0) + kOneLag), HasSubstr("c.yaml:1: step_size_s must be > 0"));
  EXPECT_THAT(
      error_of("simulation: {start_time_s: 2, stop_time_s: 1, step_size_s: 0.1}\n" + kOneLag),
      HasSubstr("stop_time_s must be after start_time_s"));
  EXPECT_THAT(error_of(header() + kOneLag + "recorder: {}\n"),
              HasSubstr("c.yaml:5: unknown key 'recorder' in the config (valid: buses, comparison, "
                        "components, connections, events, metrics, record, simulation, tuning)"));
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
