#include "telecosim/controller/trajectory.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "telecosim/controller/reference_signal.hpp"

namespace telecosim::controller {
namespace {

using ::testing::HasSubstr;

std::filesystem::path write(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("telecosim-traj-" + std::to_string(::getpid()) + "-" + name);
  std::ofstream(path) << text;
  return path;
}

std::string load_error(const std::string& name, const std::string& text) {
  const auto path = write(name, text);
  try {
    (void)load_trajectory(path);
  } catch (const std::runtime_error& e) {
    std::filesystem::remove(path);
    return e.what();
  }
  std::filesystem::remove(path);
  return "";
}

TEST(Trajectory, ReadsYamlAndCsvAlike) {
  const auto yaml = write("a.yaml", R"(axes: [slew, winch]
points:
  - {time_from_start_s: 0, positions: [0, 1]}
  - {time_from_start_s: 2, positions: [1, 3], velocities: [0.5, 0]}
)");
  const auto csv = write("a.csv", "time_from_start_s, slew, winch\n0, 0, 1\n2, 1, 3\n");
  const Trajectory y = load_trajectory(yaml);
  const Trajectory c = load_trajectory(csv);
  EXPECT_EQ(y.axes, (std::vector<std::string>{"slew", "winch"}));
  EXPECT_EQ(c.axes, y.axes);
  ASSERT_EQ(c.points.size(), 2u);
  EXPECT_EQ(c.points[1].positions, y.points[1].positions);
  EXPECT_EQ((*y.points[1].velocities)[0], 0.5);
  std::filesystem::remove(yaml);
  std::filesystem::remove(csv);
}

TEST(Trajectory, ErrorsNameFileAndLine) {
  EXPECT_THAT(load_error("b.yaml", "axes: [slew, boom]\npoints: []\n"),
              HasSubstr("b.yaml:1: unknown axis 'boom'"));
  EXPECT_THAT(load_error("c.yaml",
                         "axes: [slew]\npoints:\n  - {time_from_start_s: 1, positions: [0]}\n  - "
                         "{time_from_start_s: 1, positions: [1]}\n"),
              HasSubstr("c.yaml:4: time_from_start_s must increase strictly"));
  EXPECT_THAT(load_error("d.csv", "time_from_start_s,luff\n0,0.1\n1,abc\n"),
              HasSubstr("d.csv:3: 'abc' is not a finite number"));
  EXPECT_THAT(load_error("e.yaml", "axes: [luff]\npoints:\n  - {time: 0, positions: [0]}\n"),
              HasSubstr("e.yaml:3: unknown key 'time'"));
  EXPECT_THAT(load_error("f.txt", "x"), HasSubstr("unknown trajectory format '.txt'"));
  EXPECT_THAT(load_error("g.yaml", "axes: [luff\n"), HasSubstr("g.yaml:"));
}

TEST(Trajectory, LinearAndCubicInterpolation) {
  const Trajectory t{{"slew"}, {{0.0, {0.0}, std::nullopt}, {2.0, {4.0}, std::nullopt}}};
  EXPECT_DOUBLE_EQ(sample(t, 0, 0.5, Interpolation::kLinear).position, 1.0);
  EXPECT_DOUBLE_EQ(sample(t, 0, 0.5, Interpolation::kLinear).velocity, 2.0);
  // Cubic with zero end velocities: q = 4 (3 s^2 - 2 s^3), s = t / 2.
  const double s = 0.25;
  EXPECT_NEAR(sample(t, 0, 0.5, Interpolation::kCubic).position, 4 * (3 * s * s - 2 * s * s * s),
              1e-15);
  EXPECT_NEAR(sample(t, 0, 0.5, Interpolation::kCubic).velocity, 4 * (6 * s - 6 * s * s) / 2,
              1e-15);
  EXPECT_NEAR(sample(t, 0, 1.0, Interpolation::kCubic).velocity, 3.0, 1e-15);  // peak 1.5 x mean
  EXPECT_EQ(sample(t, 0, -1.0, Interpolation::kCubic).position, 0.0);
  EXPECT_EQ(sample(t, 0, 9.0, Interpolation::kCubic).position, 4.0);
  // A cubic through given velocities reproduces a straight line exactly.
  const Trajectory line{{"slew"}, {{0.0, {1.0}, std::vector{2.0}}, {3.0, {7.0}, std::vector{2.0}}}};
  for (double time : {0.3, 1.1, 2.9}) {
    EXPECT_NEAR(sample(line, 0, time, Interpolation::kCubic).position, 1 + 2 * time, 1e-14);
  }
}

TEST(ReferenceSignal, ValuesAndRatesAreAnalytic) {
  EXPECT_EQ(
      evaluate({.kind = SignalKind::kStep, .offset = 1, .amplitude = 2, .start_time_s = 3}, 2.9)
          .position,
      1);
  EXPECT_EQ(
      evaluate({.kind = SignalKind::kStep, .offset = 1, .amplitude = 2, .start_time_s = 3}, 3.0)
          .position,
      3);
  const SignalSpec ramp{
      .kind = SignalKind::kRamp, .offset = 0, .amplitude = 1, .start_time_s = 1, .duration_s = 4};
  EXPECT_DOUBLE_EQ(evaluate(ramp, 2).position, 0.25);
  EXPECT_DOUBLE_EQ(evaluate(ramp, 2).velocity, 0.25);
  EXPECT_DOUBLE_EQ(evaluate(ramp, 9).position, 1);
  const SignalSpec sine{.kind = SignalKind::kSine, .amplitude = 2, .frequency_hz = 0.5};
  EXPECT_NEAR(evaluate(sine, 0.5).position, 2.0, 1e-15);
  EXPECT_NEAR(evaluate(sine, 1.0).velocity, -2 * 3.14159265358979323846, 1e-12);
  // Chirp: the rate is the derivative of the value (central difference):
  // rounding of a phase up to 40 rad over the 2e-6 span (2e-9) and the
  // truncation w^3 dt^2 / 6 (3e-10) bound the difference.
  const SignalSpec chirp{.kind = SignalKind::kChirp,
                         .amplitude = 1,
                         .duration_s = 10,
                         .frequency_hz = 0.1,
                         .end_frequency_hz = 2};
  for (double t : {0.5, 3.3, 7.7}) {
    const double d =
        (evaluate(chirp, t + 1e-6).position - evaluate(chirp, t - 1e-6).position) / 2e-6;
    EXPECT_NEAR(evaluate(chirp, t).velocity, d, 1e-8);
  }
  EXPECT_EQ(evaluate(chirp, 11).position, 0);
  const SignalSpec no_duration{.kind = SignalKind::kRamp, .duration_s = 0};
  EXPECT_FALSE(no_duration.validate().empty());
  EXPECT_THROW((void)parse_signal_kind("square"), std::invalid_argument);
}

}  // namespace
}  // namespace telecosim::controller
