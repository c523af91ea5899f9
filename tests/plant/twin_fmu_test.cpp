// telehandler_twin.fmu through its C API.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <cstdio>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "../text_file_util.hpp"
#include "telecosim/fmu_import/error.hpp"
#include "telecosim/fmu_import/instance.hpp"

namespace telecosim::fmu_import {
namespace {

using ::testing::HasSubstr;

std::shared_ptr<const Fmu> twin_fmu() {
  static const auto fmu = Fmu::load(TELECOSIM_TELEHANDLER_TWIN_FMU);
  return fmu;
}

void initialise(Instance& i) {
  i.setup_experiment(0.0);
  i.enter_initialization_mode();
  i.exit_initialization_mode();
}

TEST(TwinFmu, DescriptionFollowsTheStandardAndTheAxisContract) {
  const auto& md = twin_fmu()->description();
  EXPECT_TRUE(check_model_description(md).empty());
  for (const char* axis : {"slew", "luff", "extension", "fork", "basket", "crane", "winch"}) {
    for (const char* prefix : {"cmd.", "q.", "qd.", "tau_ext.", "saturated.", "stalled."}) {
      EXPECT_NE(md.find(std::string(prefix) + axis), nullptr) << prefix << axis;
    }
  }
  EXPECT_NE(md.find("payload_mass_kg"), nullptr);
  EXPECT_NE(md.find("joint.cylinder_to_arm1_joint"), nullptr);
}

TEST(TwinFmu, StartsInStaticEquilibriumAndHoldsWithZeroCommands) {
  Instance twin(twin_fmu(), "twin");
  twin.set_real("initial.luff", 0.5);
  twin.set_real("payload_mass_kg", 300);
  initialise(twin);
  const double q0 = twin.get_real("q.luff");
  EXPECT_NEAR(q0, 0.5, 1e-4);  // encoder resolution
  for (int n = 0; n < 200; ++n) ASSERT_EQ(twin.do_step(n * 0.01, 0.01), fmi2OK);
  // Started in static equilibrium, the links stay stuck on their stiction:
  // not a count of motion, the joint exactly where it was set.
  EXPECT_EQ(twin.get_real("q.luff"), q0);
  EXPECT_EQ(twin.get_real("joint.cylinder_to_arm1_joint"), 0.5);
  EXPECT_TRUE(twin.get_boolean(twin.value_reference("ready", fmi2::VariableType::kBoolean)));
}

TEST(TwinFmu, ACommandMovesTheAxisTheRightWay) {
  Instance twin(twin_fmu(), "twin");
  initialise(twin);
  const double q0 = twin.get_real("q.slew");
  twin.set_real("cmd.slew", 0.5);
  for (int n = 0; n < 300; ++n) ASSERT_EQ(twin.do_step(n * 0.01, 0.01), fmi2OK);
  // Drive 64 of 127 (int8) on the slew's 0.2 rad/s valve for 3 s. The oil
  // that reaches the motor first takes up the 4 mrad backlash gap and
  // compresses the column and the transmission under the ~10 kN.m of
  // friction and damping at that speed (10e3 (1/2e7 + 1/5e7) = 0.7 mrad):
  // the slew lags the flow by less than 5 mrad, and never runs ahead of it
  // by more than an encoder count (9.6e-5 rad).
  const double speed = 64.0 / 127 * 0.2, count = 9.5873799e-5;
  EXPECT_GT(twin.get_real("q.slew"), q0 + 3 * speed - 0.005);
  EXPECT_LT(twin.get_real("q.slew"), q0 + 3 * speed + count);
  // The velocity estimate differences encoder readings 10 ms apart: one
  // count in 10 ms is its resolution.
  EXPECT_NEAR(twin.get_real("qd.slew"), speed, count / 0.01);
}

TEST(TwinFmu, StepSizeMustBeAWholeNumberOfPhysicsSteps) {
  Instance twin(twin_fmu(), "twin");
  initialise(twin);
  try {
    (void)twin.do_step(0.0, 0.003);
    FAIL();
  } catch (const FmiCallError& e) {
    EXPECT_THAT(e.what(), HasSubstr("not a whole multiple of the twin's physics step"));
  }
}

TEST(TwinFmu, SerialisedStateReplaysBitIdenticallyInAFreshInstance) {
  std::vector<fmi2Byte> bytes;
  std::vector<double> expected;
  {
    Instance twin(twin_fmu(), "a");
    initialise(twin);
    // Lowering (the over-centre valve's latched side), slewing with a panel
    // on the hook (the swing).
    twin.set_real("cmd.luff", -0.4);
    twin.set_real("cmd.extension", -0.2);
    twin.set_real("cmd.slew", 0.3);
    twin.set_real("payload_mass_kg", 400.0);
    for (int n = 0; n < 50; ++n) ASSERT_EQ(twin.do_step(n * 0.01, 0.01), fmi2OK);
    bytes = twin.serialize(twin.get_state());
    for (int n = 50; n < 120; ++n) {
      ASSERT_EQ(twin.do_step(n * 0.01, 0.01), fmi2OK);
      expected.push_back(twin.get_real("q.luff"));
      expected.push_back(twin.get_real("joint.arm_link1_to_arm2_joint"));
      expected.push_back(twin.get_real("payload_sway_across"));
    }
    EXPECT_GT(std::abs(expected.back()), 1e-3);  // it does swing
  }
  Instance fresh(twin_fmu(), "b");
  initialise(fresh);
  fresh.set_state(fresh.deserialize(bytes));
  std::vector<double> replay;
  for (int n = 50; n < 120; ++n) {
    ASSERT_EQ(fresh.do_step(n * 0.01, 0.01), fmi2OK);
    replay.push_back(fresh.get_real("q.luff"));
    replay.push_back(fresh.get_real("joint.arm_link1_to_arm2_joint"));
    replay.push_back(fresh.get_real("payload_sway_across"));
  }
  EXPECT_EQ(replay, expected);
}

TEST(TwinFmu, BadFilesAndOutOfRangeCommandsAreNamed) {
  Instance twin(twin_fmu(), "twin");
  twin.set_string(twin.value_reference("urdf_file", fmi2::VariableType::kString), "/no/such.urdf");
  twin.setup_experiment(0.0);
  twin.enter_initialization_mode();
  EXPECT_THROW(twin.exit_initialization_mode(), FmiCallError);
  EXPECT_THAT(twin.last_problem(), HasSubstr("/no/such.urdf: cannot open the URDF"));
  Instance ok(twin_fmu(), "ok");
  initialise(ok);
  ok.set_real("cmd.luff", 1.7);  // clamped with a warning
  EXPECT_THAT(ok.last_problem(), HasSubstr("variable 'cmd.luff': value 1.7 is outside [-1, 1]"));
  EXPECT_THROW(ok.set_real("cmd.luff", std::nan("")), FmiCallError);
}

TEST(TwinFmu, APhysicsStepTooLongForTheStiffestModeIsRejectedAtInitialisation) {
  // The shipped parameters with a 10 ms physics step.
  const auto path = std::filesystem::temp_directory_path() /
                    ("telecosim-coarse-" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(path) << test::with_line_replaced(TELECOSIM_TELEHANDLER_PARAMETERS,
                                                  "physics_step_s: 0.002", "physics_step_s: 0.01");
  Instance twin(twin_fmu(), "twin");
  twin.set_string(twin.value_reference("parameter_file", fmi2::VariableType::kString),
                  path.string());
  twin.setup_experiment(0.0);
  twin.enter_initialization_mode();
  EXPECT_THROW(twin.exit_initialization_mode(), FmiCallError);
  // The mode, its frequency and the step it needs.
  EXPECT_THAT(twin.last_problem(), HasSubstr("the motor side on its transmission and oil column"));
  EXPECT_THAT(twin.last_problem(), HasSubstr("needs physics_step_s below"));
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace telecosim::fmu_import
