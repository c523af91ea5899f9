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
              HasSubstr(":2: unknown key 'kq' in pid.default (valid: kd, ki, kp)"));
  EXPECT_THAT(error_of("pid:\n  boom: {kp: 1}\n"), HasSubstr(":2: unknown axis 'boom'"));
  EXPECT_THAT(error_of("settings:\n  memory_length: 0\n"), HasSubstr("memory_length must be >= 1"));
  EXPECT_THAT(error_of("fopid_p:\n  default: {kp: fast}\n"), HasSubstr("'kp' has the wrong type"));
  EXPECT_THAT(error_of("pid: [1, 2\n"), HasSubstr("bad.yaml:"));
  ControllerConfig c;
  EXPECT_THROW(apply_gains_file("/nonexistent/gains.yaml", c), std::runtime_error);
}

}  // namespace
}  // namespace telecosim::controller
