#include "telecosim/controller/controller_config.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

namespace telecosim::controller {
namespace {

using ::testing::HasSubstr;

std::filesystem::path write(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("telecosim-gains-" + std::to_string(::getpid()) + "-" + name);
  std::ofstream(path) << text;
  return path;
}

TEST(GainsFile, DefaultsThenAxesOverride) {
  const auto file = write("ok.yaml", R"(algorithm: pid
settings:
  anti_windup: conditional_integration
  fractional_method: oustaloup
  memory_length: 250
pid:
  luff: {kp: 2.5}
  default: {kp: 1.5, kd: 0.1}
fopid_p:
  winch: {lambda: 0.9, mu: 1.2}
)");
  ControllerConfig c;
  apply_gains_file(file, c);
  EXPECT_EQ(c.algorithm, Algorithm::kPid);
  EXPECT_EQ(c.settings.anti_windup, AntiWindup::kConditionalIntegration);
  EXPECT_EQ(c.settings.fractional.method, FractionalMethod::kOustaloup);
  EXPECT_EQ(c.settings.fractional.memory_length, 250u);
  EXPECT_EQ(c.pid[0].kp, 1.5);
  EXPECT_EQ(c.pid[1].kp, 2.5);  // axis after default, whatever the file order
  EXPECT_EQ(c.pid[1].kd, 0.1);
  EXPECT_EQ(c.pid[1].ki, 3.0);  // untouched: Table 1
  EXPECT_EQ(c.fopid[6].lambda, 0.9);
  EXPECT_EQ(c.fopid[0].lambda, 1.03);
  std::filesystem::remove(file);
}

TEST(GainsFile, CommandClampsPerAlgorithmAndAxis) {
  const auto file = write("clamp.yaml", R"(pid:
  slew: {kp: 3, u_max: 0.5}
fopid_p:
  default: {u_max: 0.8}
  luff: {u_max: 0.25}
)");
  ControllerConfig c;
  apply_gains_file(file, c);
  EXPECT_EQ(c.pid_u_max[0], 0.5);
  EXPECT_EQ(c.pid_u_max[1], 1.0);  // untouched: the valve's whole range
  EXPECT_EQ(c.fopid_u_max[0], 0.8);
  EXPECT_EQ(c.fopid_u_max[1], 0.25);
  EXPECT_EQ(c.fopid_u_max[6], 0.8);
  std::filesystem::remove(file);
}

TEST(GainsFile, IntegralDeadBandsPerAlgorithmAndAxis) {
  const auto file = write("band.yaml", R"(pid:
  basket: {integral_dead_band: 0.002}
fopid_p:
  default: {integral_dead_band: 0.001}
  fork: {integral_dead_band: 0}
)");
  ControllerConfig c;
  apply_gains_file(file, c);
  EXPECT_EQ(c.pid[4].integral_dead_band, 0.002);
  EXPECT_EQ(c.pid[0].integral_dead_band, 0.0);  // untouched: off
  EXPECT_EQ(c.pid[4].kp, 1.0);
  EXPECT_EQ(c.fopid[0].integral_dead_band, 0.001);
  EXPECT_EQ(c.fopid[3].integral_dead_band, 0.0);
  std::filesystem::remove(file);
}

TEST(GainsFile, FlowSharingSetsTheBudgetAndPerAxisRanksAndFlows) {
  const auto file = write("flow.yaml", R"(flow_sharing:
  budget_m3_s: 3.5e-3
  axes:
    luff: {priority: 5}
    default: {priority: 2}
    extension: {rated_flow_m3_s: 2.5e-3}
)");
  ControllerConfig c;
  c.flow.rated_flow_m3_s.assign(kAxisCount, 1e-3);
  apply_gains_file(file, c);
  EXPECT_EQ(c.flow.budget_m3_s, 3.5e-3);
  EXPECT_EQ(c.flow.priority, (std::vector<int>{2, 5, 2, 2, 2, 2, 2}));
  EXPECT_EQ(c.flow.rated_flow_m3_s[2], 2.5e-3);
  EXPECT_EQ(c.flow.rated_flow_m3_s[0], 1e-3);  // untouched
  std::filesystem::remove(file);
}

TEST(CommandClamp, NarrowsTheOutputRangeAndNeverWidensIt) {
  EXPECT_EQ(clamp_output_range(-1, 1, 0.5), std::pair(-0.5, 0.5));
  EXPECT_EQ(clamp_output_range(-0.2, 1, 0.5), std::pair(-0.2, 0.5));  // asymmetric valve
  EXPECT_EQ(clamp_output_range(-1, 1, 2.0), std::pair(-1.0, 1.0));
  EXPECT_THROW((void)clamp_output_range(-1, 1, 0), std::invalid_argument);
  EXPECT_THROW((void)clamp_output_range(-1, 1, -0.5), std::invalid_argument);
}

std::string error_of(const std::string& text) {
  const auto file = write("bad.yaml", text);
  ControllerConfig c;
  try {
    apply_gains_file(file, c);
  } catch (const std::runtime_error& e) {
    std::filesystem::remove(file);
    return e.what();
  }
  std::filesystem::remove(file);
  return "";
}

TEST(GainsFile, ErrorsNameTheLineAndTheValidKeys) {
  EXPECT_THAT(error_of("algorithm: lqr\n"),
              HasSubstr("bad.yaml:1: unknown algorithm 'lqr' (valid: pid, fopid_p, full_command)"));
  EXPECT_THAT(error_of("pid:\n  default: {kp: 1, kq: 2}\n"),
              HasSubstr(":2: unknown key 'kq' in pid.default (valid: integral_dead_band, kd, "
                        "ki, kp, u_max)"));
  EXPECT_THAT(error_of("fopid_p:\n  basket: {integral_dead_band: -0.001}\n"),
              HasSubstr("bad.yaml:2: 'integral_dead_band' must be >= 0 and finite"));
  EXPECT_THAT(error_of("pid:\n  boom: {kp: 1}\n"), HasSubstr(":2: unknown axis 'boom'"));
  EXPECT_THAT(error_of("settings:\n  memory_length: 0\n"), HasSubstr("memory_length must be >= 1"));
  EXPECT_THAT(error_of("fopid_p:\n  default: {kp: fast}\n"), HasSubstr("'kp' has the wrong type"));
  EXPECT_THAT(error_of("pid: [1, 2\n"), HasSubstr("bad.yaml:"));
  EXPECT_THAT(error_of("pid:\n  slew: {u_max: 0}\n"),
              HasSubstr("bad.yaml:2: 'u_max' must be > 0 and finite"));
  EXPECT_THAT(error_of("fopid_p:\n  default:\n    u_max: .nan\n"),
              HasSubstr("bad.yaml:3: 'u_max' must be > 0 and finite"));
  EXPECT_THAT(error_of("flow_sharing:\n  budget_m3_s: -1\n"),
              HasSubstr("bad.yaml:2: 'budget_m3_s' must be >= 0 (0 = off)"));
  EXPECT_THAT(error_of("flow_sharing:\n  axes:\n    fork: {priority: 0}\n"),
              HasSubstr("bad.yaml:3: 'priority' must be >= 1 (1 = served first)"));
  EXPECT_THAT(error_of("flow_sharing:\n  axes:\n    fork: {rank: 2}\n"),
              HasSubstr(":3: unknown key 'rank' in flow_sharing.axes.fork (valid: priority, "
                        "rated_flow_m3_s)"));
  EXPECT_THAT(error_of("flow_sharing:\n  pump: 1\n"),
              HasSubstr(":2: unknown key 'pump' in flow_sharing (valid: axes, budget_m3_s)"));
  ControllerConfig c;
  EXPECT_THROW(apply_gains_file("/nonexistent/gains.yaml", c), std::runtime_error);
}

}  // namespace
}  // namespace telecosim::controller
