// joint_controller.fmu and reference.fmu through their C API (the importer).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "telecosim/controller/fopid_p.hpp"
#include "telecosim/controller/pid.hpp"
#include "telecosim/fmu_import/error.hpp"
#include "telecosim/fmu_import/instance.hpp"

namespace telecosim::fmu_import {
namespace {

using ::testing::HasSubstr;

std::shared_ptr<const Fmu> controller_fmu() {
  static const auto fmu = Fmu::load(TELECOSIM_JOINT_CONTROLLER_FMU);
  return fmu;
}
std::shared_ptr<const Fmu> reference_fmu() {
  static const auto fmu = Fmu::load(TELECOSIM_REFERENCE_FMU);
  return fmu;
}

void initialise(Instance& i) {
  i.setup_experiment(0.0);
  i.enter_initialization_mode();
  i.exit_initialization_mode();
}

/// The error that leaving initialisation raises, or "" if there is none.
std::string initialisation_error(Instance& i) {
  i.setup_experiment(0.0);
  i.enter_initialization_mode();
  try {
    i.exit_initialization_mode();
  } catch (const FmiCallError& e) {
    return e.what();
  }
  return "";
}

void set_string(Instance& i, const char* name, const std::string& value) {
  i.set_string(i.value_reference(name, fmi2::VariableType::kString), value);
}

TEST(JointControllerFmu, DescriptionFollowsTheStandardAndCarriesTable1) {
  for (const auto& fmu : {controller_fmu(), reference_fmu()}) {
    const auto problems = check_model_description(fmu->description());
    EXPECT_TRUE(problems.empty()) << ::testing::PrintToString(problems);
  }
  Instance c(controller_fmu(), "c");
  initialise(c);
  EXPECT_EQ(c.get_real("pid.kp.luff"), 1.0);
  EXPECT_EQ(c.get_real("pid.ki.luff"), 3.0);
  EXPECT_EQ(c.get_real("pid.kd.luff"), 0.0737);
  EXPECT_EQ(c.get_real("fopid.kp.winch"), 5.98);
  EXPECT_EQ(c.get_real("fopid.ki.winch"), 4.38);
  EXPECT_EQ(c.get_real("fopid.kd.winch"), 0.088);
  EXPECT_EQ(c.get_real("fopid.lambda.slew"), 1.03);
  EXPECT_EQ(c.get_real("fopid.mu.slew"), 1.47);
}

/// One step of the controller FMU against the core driven by hand.
TEST(JointControllerFmu, StepsTheCoreLawWithTheCommunicationStep) {
  Instance c(controller_fmu(), "c");
  set_string(c, "algorithm", "pid");
  initialise(c);
  controller::LoopSettings s;
  s.sample_period_s = 0.02;
  controller::Pid pid(controller::PidGains{}, s);
  for (int n = 0; n < 50; ++n) {
    const double q = 0.3 * std::sin(0.2 * n);
    c.set_real("ref.luff", 0.5);
    c.set_real("q.luff", q);
    ASSERT_EQ(c.do_step(n * 0.02, 0.02), fmi2OK);
    ASSERT_NEAR(c.get_real("cmd.luff"), pid.update(0.5 - q, q), 1e-15) << n;
  }
  EXPECT_EQ(c.get_real("cmd.crane"), 0.0);  // disabled by default: held by its brake
}

TEST(JointControllerFmu, ACommunicationStepOfKSamplesRunsKUpdates) {
  Instance c(controller_fmu(), "c");
  c.set_real("sample_period_s", 0.001);
  initialise(c);
  controller::LoopSettings s;
  s.sample_period_s = 0.001;
  controller::FopidP law(controller::FopidGains{}, s);
  double expected = 0;
  for (int n = 0; n < 20; ++n) {
    const double q = 0.01 * n;
    c.set_real("ref.slew", 0.2);
    c.set_real("q.slew", q);
    ASSERT_EQ(c.do_step(n * 0.01, 0.01), fmi2OK);
    for (int k = 0; k < 10; ++k) expected = law.update(0.2 - q, q);
    ASSERT_NEAR(c.get_real("cmd.slew"), expected, 1e-13) << n;
  }
  try {
    (void)c.do_step(0.2, 0.0015);
    FAIL();
  } catch (const FmiCallError& e) {
    EXPECT_THAT(e.what(), HasSubstr("is not a whole multiple of the controller's sample period"));
  }
}

TEST(JointControllerFmu, BadParametersFailAtInitialisationWithTheReason) {
  auto expect_init_error = [](auto configure, const std::string& expected) {
    Instance c(controller_fmu(), "c");
    configure(c);
    EXPECT_THAT(initialisation_error(c), HasSubstr(expected));
  };
  expect_init_error([](Instance& c) { c.set_real("derivative_filter_time_constant_s", -0.1); },
                    "derivative_filter_time_constant_s must be >= 0 (got -0.1)");
  expect_init_error(
      [](Instance& c) {
        c.set_integer(c.value_reference("memory_length", fmi2::VariableType::kInteger), 0);
      },
      "memory_length must be >= 1");
  expect_init_error([](Instance& c) { set_string(c, "algorithm", "lqr"); },
                    "unknown algorithm 'lqr' (valid: pid, fopid_p, full_command)");
  expect_init_error([](Instance& c) { set_string(c, "fractional_method", "fft"); },
                    "unknown fractional method 'fft'");
  const auto bad = std::filesystem::temp_directory_path() / "telecosim-bad-gains.yaml";
  std::ofstream(bad) << "pid:\n  default: {kp: 1, kx: 2}\n";
  expect_init_error([&](Instance& c) { set_string(c, "gains_file", bad.string()); },
                    "telecosim-bad-gains.yaml:2: unknown key 'kx'");
  std::filesystem::remove(bad);
  expect_init_error([](Instance& c) { set_string(c, "trajectory_file", "/nope.yaml"); },
                    "/nope.yaml: no such file");
}

TEST(JointControllerFmu, AGainsFileOverridesAndIsVisible) {
  const auto file = std::filesystem::temp_directory_path() / "telecosim-gains-fmu.yaml";
  std::ofstream(file) << "algorithm: pid\npid:\n  luff: {kp: 2.5}\n";
  Instance c(controller_fmu(), "c");
  set_string(c, "gains_file", file.string());
  initialise(c);
  EXPECT_EQ(c.get_real("pid.kp.luff"), 2.5);
  EXPECT_EQ(c.get_real("pid.kp.slew"), 1.0);
  c.set_real("ref.luff", 0.1);
  ASSERT_EQ(c.do_step(0.0, 0.01), fmi2OK);
  EXPECT_NEAR(c.get_real("cmd.luff"), 2.5 * 0.1, 1e-15);  // first sample: P only
  std::filesystem::remove(file);
}

TEST(JointControllerFmu, TheActiveAlgorithmsCommandClampNarrowsTheOutputRange) {
  const auto file = std::filesystem::temp_directory_path() / "telecosim-gains-clamp.yaml";
  std::ofstream(file) << "pid:\n  slew: {kp: 10, u_max: 0.4}\n"
                         "fopid_p:\n  slew: {u_max: 0.1}\n";
  auto first_command = [&](const std::string& algorithm, double output_max) {
    Instance c(controller_fmu(), "c");
    set_string(c, "gains_file", file.string());
    set_string(c, "algorithm", algorithm);
    c.set_real("output_max.slew", output_max);
    initialise(c);
    c.set_real("ref.slew", 1.0);  // P alone would ask for 10
    EXPECT_EQ(c.do_step(0.0, 0.01), fmi2OK);
    return c.get_real("cmd.slew");
  };
  EXPECT_EQ(first_command("pid", 1.0), 0.4);
  EXPECT_EQ(first_command("pid", 0.3), 0.3);      // never wider than output_max
  EXPECT_EQ(first_command("fopid_p", 1.0), 0.1);  // each algorithm its own clamp
  // The full-command follower is the bound: the valve's whole range.
  EXPECT_EQ(first_command("full_command", 1.0), 1.0);
  std::filesystem::remove(file);

  Instance c(controller_fmu(), "c");
  c.set_real("pid.u_max.luff", 0.0);
  set_string(c, "algorithm", "pid");
  EXPECT_THAT(initialisation_error(c), HasSubstr("axis luff: u_max must be > 0 and finite (got 0"));
}

TEST(JointControllerFmu, TheIntegralDeadBandComesFromTheGainsFileAndHoldsTheIntegral) {
  const auto file = std::filesystem::temp_directory_path() / "telecosim-gains-band.yaml";
  std::ofstream(file) << "pid:\n  basket: {kp: 1, ki: 2, kd: 0, integral_dead_band: 0.02}\n";
  auto integral_after = [&](double error_rad) {
    Instance c(controller_fmu(), "c");
    set_string(c, "gains_file", file.string());
    set_string(c, "algorithm", "pid");
    initialise(c);
    EXPECT_EQ(c.get_real("pid.integral_dead_band.basket"), 0.02);  // shown as in effect
    EXPECT_EQ(c.get_real("pid.integral_dead_band.slew"), 0.0);
    c.set_real("ref.basket", error_rad);
    for (int n = 0; n < 11; ++n) EXPECT_EQ(c.do_step(n * 0.01, 0.01), fmi2OK);
    return c.get_real("i.basket");
  };
  EXPECT_EQ(integral_after(0.015), 0.0);  // inside the band
  // Outside: K_i (e - delta) over the 10 samples after the first.
  EXPECT_NEAR(integral_after(0.05), 2 * (0.05 - 0.02) * 0.1, 1e-12);
  std::filesystem::remove(file);

  Instance c(controller_fmu(), "c");
  c.set_real("fopid.integral_dead_band.fork", -1.0);  // below its min: clamped, warned
  initialise(c);
  EXPECT_EQ(c.get_real("fopid.integral_dead_band.fork"), 0.0);
}

TEST(JointControllerFmu, FlowSharingServesTheFirstRankAndLeavesTheBoundAlone) {
  auto commands = [](const std::string& algorithm, int slew_priority) {
    Instance c(controller_fmu(), "c");
    set_string(c, "algorithm", algorithm);
    c.set_real("pid.kp.slew", 10);
    c.set_real("pid.kp.luff", 10);
    c.set_real("flow_budget_m3_s", 0.004);  // 240 L/min
    c.set_integer(c.value_reference("flow_priority.slew", fmi2::VariableType::kInteger),
                  slew_priority);
    initialise(c);
    c.set_real("ref.slew", 1.0);
    c.set_real("ref.luff", 1.0);
    EXPECT_EQ(c.do_step(0.0, 0.01), fmi2OK);
    return std::pair{c.get_real("cmd.slew"), c.get_real("cmd.luff")};
  };
  // Both valves full open ask 80 + 180 L/min. Luff first: it takes its 180,
  // the slew gets the 60 left, 60/80 of its opening.
  const auto [slew, luff] = commands("pid", 2);
  EXPECT_EQ(luff, 1);
  EXPECT_NEAR(slew, 0.75, 1e-12);
  // Equal ranks: both scaled by 240/260, as the valves would share.
  const auto [slew_equal, luff_equal] = commands("pid", 1);
  EXPECT_NEAR(luff_equal, 240.0 / 260, 1e-12);
  EXPECT_NEAR(slew_equal, 240.0 / 260, 1e-12);
  // The full-command follower is the bound: every valve fully open.
  EXPECT_EQ(commands("full_command", 2), (std::pair{1.0, 1.0}));

  // The same from a gains file, and visible in the variables.
  const auto file = std::filesystem::temp_directory_path() / "telecosim-gains-flow.yaml";
  std::ofstream(file) << "algorithm: pid\npid:\n  default: {kp: 10}\n"
                         "flow_sharing:\n  budget_m3_s: 0.004\n  axes:\n    slew: {priority: 2}\n";
  Instance g(controller_fmu(), "g");
  set_string(g, "gains_file", file.string());
  initialise(g);
  EXPECT_EQ(g.get_real("flow_budget_m3_s"), 0.004);
  int slew_priority = 0;
  const fmi2ValueReference vr =
      g.value_reference("flow_priority.slew", fmi2::VariableType::kInteger);
  g.get_integers(std::span(&vr, 1), std::span(&slew_priority, 1));
  EXPECT_EQ(slew_priority, 2);
  g.set_real("ref.slew", 1.0);
  g.set_real("ref.luff", 1.0);
  ASSERT_EQ(g.do_step(0.0, 0.01), fmi2OK);
  EXPECT_EQ(g.get_real("cmd.luff"), 1);
  EXPECT_NEAR(g.get_real("cmd.slew"), 0.75, 1e-12);
  std::filesystem::remove(file);

  Instance c(controller_fmu(), "c");
  c.set_real("flow_budget_m3_s", 0.004);
  c.set_integer(c.value_reference("flow_priority.fork", fmi2::VariableType::kInteger), 0);
  EXPECT_THAT(initialisation_error(c),
              HasSubstr("flow_priority.fork must be >= 1 (1 = served first), got 0"));
}

TEST(JointControllerFmu, EstopLatchesZeroCommand) {
  Instance c(controller_fmu(), "c");
  initialise(c);
  c.set_real("ref.slew", 0.5);
  ASSERT_EQ(c.do_step(0.0, 0.01), fmi2OK);
  EXPECT_GT(c.get_real("cmd.slew"), 0.0);
  c.set_boolean(c.value_reference("estop", fmi2::VariableType::kBoolean), true);
  ASSERT_EQ(c.do_step(0.01, 0.01), fmi2OK);
  c.set_boolean(c.value_reference("estop", fmi2::VariableType::kBoolean), false);
  ASSERT_EQ(c.do_step(0.02, 0.01), fmi2OK);
  EXPECT_EQ(c.get_real("cmd.slew"), 0.0);
  EXPECT_TRUE(c.get_boolean(c.value_reference("estop_latched", fmi2::VariableType::kBoolean)));
}

TEST(JointControllerFmu, StateRoundTripReplaysBitIdentically) {
  // The reference stays within a few hundredths of q, so that the command
  // never saturates and carries the integral and fractional memory.
  auto run = [](Instance& c, double t0, int steps, double lead) {
    std::vector<double> out;
    for (int n = 0; n < steps; ++n) {
      const double t = t0 + n * 0.01;
      c.set_real("ref.luff", 0.1 * std::sin(t) + lead);
      c.set_real("q.luff", 0.1 * std::sin(t));
      EXPECT_EQ(c.do_step(t, 0.01), fmi2OK);
      out.push_back(c.get_real("cmd.luff"));
    }
    return out;
  };
  Instance a(controller_fmu(), "a");
  initialise(a);
  (void)run(a, 0.0, 30, 0.03);
  const auto bytes = a.serialize(a.get_state());
  const auto first = run(a, 0.3, 40, 0.02);
  for (double u : first) ASSERT_LT(std::abs(u), 0.9);  // unsaturated
  a.set_state(a.deserialize(bytes));
  EXPECT_EQ(run(a, 0.3, 40, 0.02), first);
  // Another instance with another history: restored, it replays the same;
  // not restored, it does not.
  Instance b(controller_fmu(), "b");
  Instance fresh(controller_fmu(), "fresh");
  for (Instance* i : {&b, &fresh}) {
    initialise(*i);
    (void)run(*i, 0.0, 30, -0.01);
  }
  b.set_state(b.deserialize(bytes));
  EXPECT_EQ(run(b, 0.3, 40, 0.02), first);
  const auto unrestored = run(fresh, 0.3, 40, 0.02);
  EXPECT_GT(std::abs(unrestored.front() - first.front()), 1e-3);
}

TEST(ReferenceFmu, SignalsAndTrajectoryFile) {
  const auto file = std::filesystem::temp_directory_path() / "telecosim-ref-traj.csv";
  std::ofstream(file) << "time_from_start_s,winch\n0,1\n2,3\n";
  Instance r(reference_fmu(), "r");
  set_string(r, "signal.luff.kind", "step");
  r.set_real("signal.luff.amplitude", 0.2);
  r.set_real("signal.luff.start_time_s", 0.5);
  set_string(r, "trajectory_file", file.string());
  set_string(r, "interpolation", "cubic");
  initialise(r);
  EXPECT_EQ(r.get_real("ref.luff"), 0.0);
  EXPECT_EQ(r.get_real("ref.winch"), 1.0);
  for (int n = 0; n < 100; ++n) ASSERT_EQ(r.do_step(n * 0.01, 0.01), fmi2OK);
  EXPECT_EQ(r.get_real("ref.luff"), 0.2);
  // Cubic with zero end velocities at s = 0.5: halfway, at 1.5 x the mean rate.
  EXPECT_NEAR(r.get_real("ref.winch"), 2.0, 1e-12);
  EXPECT_NEAR(r.get_real("refd.winch"), 1.5, 1e-12);
  std::filesystem::remove(file);
  Instance bad(reference_fmu(), "bad");
  set_string(bad, "signal.fork.kind", "square");
  bad.setup_experiment(0.0);
  bad.enter_initialization_mode();
  EXPECT_THROW(bad.exit_initialization_mode(), FmiCallError);
  EXPECT_THAT(bad.last_problem(), HasSubstr("signal.fork.kind: unknown signal kind 'square'"));
}

}  // namespace
}  // namespace telecosim::fmu_import
