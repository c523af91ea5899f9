// The FMI 3.0 build of the framework's components, called through its raw C
// API (the table the importer resolves with dlsym) and through the importer:
// the FMI 3.0 Co-Simulation state machine and error discipline as the
// standard states them (sections 2.3, 4.2), the value-reference scheme, and
// the same numbers as the FMI 2.0 build and as the first-order lag's exact
// solution.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include "fmi3_harness.hpp"
#include "telecosim/fmu/model_info.hpp"
#include "telecosim/fmu_import/error.hpp"
#include "telecosim/fmu_import/fmu.hpp"
#include "telecosim/fmu_import/instance.hpp"

namespace telecosim::test {
namespace {

using fmu_import::Fmu;
using fmu_import::Instance;
using ::testing::HasSubstr;

TEST(Fmi3Description, HasTimeAtZeroAndEveryTableVariableAtItsPositionPlusOne) {
  const auto fmi2 = Fmu::load(TELECOSIM_PROBE_FMU);
  const auto fmi3 = Fmu::load(TELECOSIM_PROBE_FMI3_FMU);
  const auto& md2 = fmi2->description();
  const auto& md3 = fmi3->description();
  EXPECT_EQ(md3.fmi_version, "3.0");
  EXPECT_EQ(md3.guid, md2.guid);  // one table, one token
  ASSERT_EQ(md3.variables.size(), md2.variables.size() + 1);
  EXPECT_EQ(md3.variables[0].name, "time");
  EXPECT_EQ(md3.variables[0].value_reference, 0u);
  EXPECT_EQ(md3.variables[0].causality, fmi2::Causality::kIndependent);
  const char* kType[] = {"Float64", "Int32", "Boolean", "String"};
  for (std::size_t i = 0; i < md2.variables.size(); ++i) {
    const auto& a = md2.variables[i];
    const auto& b = md3.variables[i + 1];
    EXPECT_EQ(b.name, a.name);
    EXPECT_EQ(b.value_reference, i + 1) << a.name;
    EXPECT_EQ(b.type, a.type) << a.name;
    EXPECT_EQ(b.fmi3_type, kType[static_cast<int>(a.type)]) << a.name;
    EXPECT_EQ(b.causality, a.causality) << a.name;
    EXPECT_EQ(b.variability, a.variability) << a.name;
    EXPECT_EQ(b.start, a.start) << a.name;
    EXPECT_EQ(b.min, a.min) << a.name;
    EXPECT_EQ(b.max, a.max) << a.name;
  }
  EXPECT_TRUE(md3.unexchanged.empty());
  EXPECT_EQ(md3.outputs.size(), md2.outputs.size());
  EXPECT_TRUE(check_model_description(md3).empty());
}

TEST(Fmi3Description, TheNameTimeIsRefusedInAVariableTable) {
  fmu::ModelDefinition d;
  d.model_name = "m";
  d.model_identifier = "m";
  d.variables.push_back(fmu::real_output("time", 0, "s", "clashes with FMI 3.0's"));
  try {
    fmu::ModelInfo info(d);
    FAIL() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("FMI 3.0 independent variable"));
  }
}

TEST(Fmi3Instantiate, RefusesAWrongTokenEventModeAndOtherInterfaceTypes) {
  Fmi3Harness h(TELECOSIM_PROBE_FMI3_FMU);
  EXPECT_EQ(h.make("x", "{not-the-token}"), nullptr);
  EXPECT_TRUE(h.logged("instantiationToken mismatch"));
  EXPECT_EQ(h.make("x", h.token().c_str(), /*event_mode=*/true), nullptr);
  EXPECT_TRUE(h.logged("hasEventMode=\"false\""));
  EXPECT_EQ(h.make("", h.token().c_str()), nullptr);
  EXPECT_TRUE(h.logged("instanceName is NULL or empty"));
}

TEST(Fmi3Instantiate, TheComponentReceivesTheResourcePath) {
  Fmi3Harness h(TELECOSIM_PROBE_FMI3_FMU);
  const fmi3ValueReference vr = h.vr("resource_directory");
  fmi3String dir = nullptr;
  ASSERT_EQ(h.f().get_string(h.instance, &vr, 1, &dir, 1), fmi3OK);
  EXPECT_THAT(std::string(dir), HasSubstr("resources"));
}

// FMI 3.0 section 2.3.1: a call not allowed in the current state returns
// fmi3Error; an fmi3Error moves the instance to Terminated, where getters,
// reset and the FMU state functions remain.
TEST(Fmi3StateMachine, AnIllegalCallIsAnErrorThatTerminates) {
  Fmi3Harness h(TELECOSIM_PROBE_FMI3_FMU);
  EXPECT_EQ(h.step(0, 0.1), fmi3Error);  // Instantiated: no fmi3DoStep
  EXPECT_TRUE(h.logged("fmi3DoStep: illegal call in state Instantiated"));
  EXPECT_EQ(h.f().exit_initialization_mode(h.instance), fmi3Error);  // Terminated now
  EXPECT_TRUE(h.logged("illegal call in state Terminated"));
  EXPECT_DOUBLE_EQ(h.get("fixed_param"), 3.0);  // getters remain
  EXPECT_EQ(h.f().reset(h.instance), fmi3OK);
  h.initialise();
  EXPECT_EQ(h.step(0, 0.1), fmi3OK);
}

TEST(Fmi3StateMachine, ModesFollowTheStandardWithoutEventMode) {
  Fmi3Harness h(TELECOSIM_PROBE_FMI3_FMU);
  const auto& f = h.f();
  EXPECT_EQ(f.enter_initialization_mode(h.instance, fmi3False, 0, 2.0, fmi3True, 1.0), fmi3Error);
  EXPECT_TRUE(h.logged("fmi3EnterInitializationMode: stopTime 1 is before startTime 2"));
  ASSERT_EQ(f.reset(h.instance), fmi3OK);
  EXPECT_EQ(f.enter_initialization_mode(h.instance, fmi3False, 0, 0.0, fmi3False, 0), fmi3OK);
  EXPECT_EQ(f.terminate(h.instance), fmi3Error);  // not from Initialization Mode
  ASSERT_EQ(f.reset(h.instance), fmi3OK);
  h.initialise();
  // Straight into Step Mode: Event Mode is not there to be entered or left.
  EXPECT_EQ(f.enter_step_mode(h.instance), fmi3Error);
  ASSERT_EQ(f.reset(h.instance), fmi3OK);
  h.initialise();
  EXPECT_EQ(f.enter_event_mode(h.instance), fmi3Error);
  EXPECT_TRUE(h.logged("the instance was created with eventModeUsed = false"));
  ASSERT_EQ(f.reset(h.instance), fmi3OK);
  h.initialise();
  EXPECT_EQ(h.step(0, 0.5), fmi3OK);
  EXPECT_EQ(h.last_successful_time, 0.5);
  EXPECT_EQ(h.step(0.25, 0.5), fmi3Error);  // not the communication point reached
  EXPECT_TRUE(h.logged("expected currentCommunicationPoint = 0.5, got 0.25"));
  ASSERT_EQ(f.reset(h.instance), fmi3OK);
  h.initialise(1.0);
  EXPECT_EQ(h.step(0, 2.0), fmi3Error);
  EXPECT_TRUE(h.logged("passes stopTime 1"));
  ASSERT_EQ(f.reset(h.instance), fmi3OK);
  h.initialise();
  EXPECT_EQ(f.terminate(h.instance), fmi3OK);
  EXPECT_EQ(h.step(0, 0.1), fmi3Error);
}

// Every function in every state an FMI 3.0 CS instance without Event Mode
// can be in, transcribed from the standard's per-state lists of allowed
// calls (FMI 3.0 section 4.2.x), independently of the masks in
// fmi3_functions.cpp. "Step Mode after a discard" is Step Mode in which the
// component refuses further steps.
enum class S3 { kInstantiated, kInitializationMode, kStepMode, kDiscarded, kTerminated };

const char* name(S3 s) {
  switch (s) {
    case S3::kInstantiated:
      return "Instantiated";
    case S3::kInitializationMode:
      return "Initialization Mode";
    case S3::kStepMode:
      return "Step Mode";
    case S3::kDiscarded:
      return "Step Mode after a discarded step";
    case S3::kTerminated:
      return "Terminated";
  }
  return "";
}

void enter(Fmi3Harness& h, S3 s) {
  if (s == S3::kInstantiated) return;
  ASSERT_EQ(h.f().enter_initialization_mode(h.instance, fmi3False, 0, 0.0, fmi3False, 0), fmi3OK);
  if (s == S3::kInitializationMode) return;
  ASSERT_EQ(h.f().exit_initialization_mode(h.instance), fmi3OK);
  if (s == S3::kStepMode) return;
  if (s == S3::kDiscarded) {
    const fmi3ValueReference vr = h.vr("request_discard");
    const fmi3Boolean yes = fmi3True;
    ASSERT_EQ(h.f().set_boolean(h.instance, &vr, 1, &yes, 1), fmi3OK);
    ASSERT_EQ(h.step(0.0, 0.1), fmi3Discard);
    return;
  }
  ASSERT_EQ(h.f().terminate(h.instance), fmi3OK);
}

struct Call3 {
  const char* function;
  std::function<fmi3Status(Fmi3Harness&)> invoke;
  std::set<S3> allowed;
};

std::vector<Call3> calls3() {
  const std::set<S3> all{S3::kInstantiated, S3::kInitializationMode, S3::kStepMode, S3::kDiscarded,
                         S3::kTerminated};
  return {
      {"fmi3SetDebugLogging",
       [](Fmi3Harness& h) { return h.f().set_debug_logging(h.instance, fmi3True, 0, nullptr); },
       all},
      {"fmi3EnterInitializationMode",
       [](Fmi3Harness& h) {
         return h.f().enter_initialization_mode(h.instance, fmi3False, 0, 0.0, fmi3False, 0);
       },
       {S3::kInstantiated}},
      {"fmi3ExitInitializationMode",
       [](Fmi3Harness& h) { return h.f().exit_initialization_mode(h.instance); },
       {S3::kInitializationMode}},
      {"fmi3Terminate",
       [](Fmi3Harness& h) { return h.f().terminate(h.instance); },
       {S3::kStepMode, S3::kDiscarded}},
      {"fmi3Reset", [](Fmi3Harness& h) { return h.f().reset(h.instance); }, all},
      {"fmi3GetFloat64",
       [](Fmi3Harness& h) {
         const fmi3ValueReference vr = h.vr("y.0");
         double v = 0;
         return h.f().get_float64(h.instance, &vr, 1, &v, 1);
       },
       all},
      {"fmi3SetFloat64",
       [](Fmi3Harness& h) {
         const fmi3ValueReference vr = h.vr("u.0");
         const double v = 1;
         return h.f().set_float64(h.instance, &vr, 1, &v, 1);
       },
       {S3::kInstantiated, S3::kInitializationMode, S3::kStepMode}},
      {"fmi3GetFMUState",
       [](Fmi3Harness& h) {
         fmi3FMUState state = nullptr;
         const fmi3Status st = h.f().get_fmu_state(h.instance, &state);
         if (state != nullptr) h.f().free_fmu_state(h.instance, &state);
         return st;
       },
       all},
      {"fmi3DoStep", [](Fmi3Harness& h) { return h.step(0.0, 0.1); }, {S3::kStepMode}},
      // Event Mode exists only with eventModeUsed, which this FMU (no bus
      // terminal) refuses.
      {"fmi3EnterEventMode", [](Fmi3Harness& h) { return h.f().enter_event_mode(h.instance); }, {}},
      {"fmi3EnterStepMode", [](Fmi3Harness& h) { return h.f().enter_step_mode(h.instance); }, {}},
  };
}

class Fmi3StateTable : public ::testing::TestWithParam<S3> {};

TEST_P(Fmi3StateTable, EachFunctionGivesTheStandardsAnswer) {
  const S3 state = GetParam();
  for (const Call3& call : calls3()) {
    Fmi3Harness h(TELECOSIM_PROBE_FMI3_FMU);
    enter(h, state);
    h.messages.clear();
    const fmi3Status got = call.invoke(h);
    if (call.allowed.contains(state)) {
      EXPECT_EQ(got, fmi3OK) << call.function << " in " << name(state);
    } else {
      EXPECT_EQ(got, fmi3Error) << call.function << " in " << name(state);
      EXPECT_FALSE(h.messages.empty()) << call.function << " in " << name(state);
      if (std::string_view(call.function) != "fmi3EnterEventMode" || state != S3::kStepMode) {
        EXPECT_TRUE(h.logged(std::string(call.function) + ": illegal call in state " + name(state)))
            << call.function << " in " << name(state);
      }
      // An error terminates (FMI 3.0 section 2.3.1): stepping is refused afterwards.
      EXPECT_EQ(h.step(0.0, 0.1), fmi3Error);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(AllStates, Fmi3StateTable,
                         ::testing::Values(S3::kInstantiated, S3::kInitializationMode,
                                           S3::kStepMode, S3::kDiscarded, S3::kTerminated),
                         [](const auto& info) {
                           std::string n = name(info.param);
                           std::erase_if(n, [](char c) { return !std::isalnum(c); });
                           return n;
                         });

TEST(Fmi3Values, TimeIsValueReferenceZeroAndCannotBeSet) {
  Fmi3Harness h(TELECOSIM_PROBE_FMI3_FMU);
  h.initialise();
  ASSERT_EQ(h.step(0, 0.25), fmi3OK);
  ASSERT_EQ(h.step(0.25, 0.25), fmi3OK);
  const fmi3ValueReference zero = fmu::kFmi3TimeValueReference;
  double t = -1;
  ASSERT_EQ(h.f().get_float64(h.instance, &zero, 1, &t, 1), fmi3OK);
  EXPECT_EQ(t, 0.5);
  EXPECT_DOUBLE_EQ(h.get("step_end_time"), 0.5);
  ASSERT_EQ(h.f().reset(h.instance), fmi3OK);
  const double x = 1;
  EXPECT_EQ(h.f().set_float64(h.instance, &zero, 1, &x, 1), fmi3Error);
  EXPECT_TRUE(h.logged("the independent variable 'time' cannot be set"));
}

TEST(Fmi3Values, BadValuesAreNamedAndNeverStored) {
  Fmi3Harness h(TELECOSIM_PROBE_FMI3_FMU);
  const auto& f = h.f();
  const fmi3ValueReference cmd = h.vr("cmd");
  const double nan = std::numeric_limits<double>::quiet_NaN(), big = 7, ok = 0.5;
  EXPECT_EQ(f.set_float64(h.instance, &cmd, 1, &ok, 1), fmi3OK);
  EXPECT_EQ(f.set_float64(h.instance, &cmd, 1, &nan, 1), fmi3Error);
  EXPECT_TRUE(h.logged("variable 'cmd': value nan rejected (not finite)"));
  ASSERT_EQ(f.reset(h.instance), fmi3OK);
  EXPECT_EQ(f.set_float64(h.instance, &cmd, 1, &big, 1), fmi3Warning);
  EXPECT_TRUE(h.logged("variable 'cmd': value 7 is outside [-1, 1], clamped to 1"));
  EXPECT_DOUBLE_EQ(h.get("cmd"), 1.0);
  // A value reference of another type, a count that is not one per variable.
  const fmi3ValueReference count = h.vr("count");
  double d = 0;
  EXPECT_EQ(f.get_float64(h.instance, &count, 1, &d, 1), fmi3Error);
  EXPECT_TRUE(h.logged("is the Int32 variable 'count'"));
  ASSERT_EQ(f.reset(h.instance), fmi3OK);
  double two[2] = {0, 0};
  EXPECT_EQ(f.get_float64(h.instance, &cmd, 1, two, 2), fmi3Error);
  EXPECT_TRUE(h.logged("nValues = 2 for 1 scalar variables"));
  ASSERT_EQ(f.reset(h.instance), fmi3OK);
  const fmi3ValueReference nowhere = 100000;
  EXPECT_EQ(f.get_float64(h.instance, &nowhere, 1, &d, 1), fmi3Error);
  // A type the table has none of: any value reference is unknown, none is fine.
  ASSERT_EQ(f.reset(h.instance), fmi3OK);
  fmi3UInt64 u = 0;
  EXPECT_EQ(f.get_uint64(h.instance, &cmd, 0, &u, 0), fmi3OK);
  EXPECT_EQ(f.get_uint64(h.instance, &cmd, 1, &u, 1), fmi3Error);
  // The fixed parameter after initialisation (FMI 3.0 2.3.x "what may be set when").
  ASSERT_EQ(f.reset(h.instance), fmi3OK);
  h.initialise();
  const fmi3ValueReference fixed = h.vr("fixed_param");
  EXPECT_EQ(f.set_float64(h.instance, &fixed, 1, &ok, 1), fmi3Error);
  EXPECT_TRUE(
      h.logged("variable 'fixed_param' (causality=parameter, variability=fixed) cannot "
               "be set in state Step Mode"));
}

TEST(Fmi3Values, BooleansIntegersAndStringsRoundTrip) {
  Fmi3Harness h(TELECOSIM_PROBE_FMI3_FMU);
  const auto& f = h.f();
  const fmi3ValueReference limit = h.vr("int_limit"), label = h.vr("label");
  const fmi3Int32 seven = 7;
  ASSERT_EQ(f.set_int32(h.instance, &limit, 1, &seven, 1), fmi3OK);
  fmi3String text = "hello";
  ASSERT_EQ(f.set_string(h.instance, &label, 1, &text, 1), fmi3OK);
  h.initialise();
  const fmi3ValueReference flag = h.vr("flag");
  for (int k = 0; k < 3; ++k) {
    ASSERT_EQ(h.step(k * 0.1, 0.1), fmi3OK);
    fmi3Boolean b = fmi3False;
    ASSERT_EQ(f.get_boolean(h.instance, &flag, 1, &b, 1), fmi3OK);
    EXPECT_EQ(b, k % 2 == 0);  // toggles every step from false
  }
  fmi3Int32 n = 0;
  ASSERT_EQ(f.get_int32(h.instance, &limit, 1, &n, 1), fmi3OK);
  EXPECT_EQ(n, 7);
  fmi3String back = nullptr;
  ASSERT_EQ(f.get_string(h.instance, &label, 1, &back, 1), fmi3OK);
  EXPECT_STREQ(back, "hello");
}

TEST(Fmi3Step, ADiscardGivesTheLastSuccessfulTimeAndStopsStepping) {
  Fmi3Harness h(TELECOSIM_PROBE_FMI3_FMU);
  const auto& f = h.f();
  h.initialise();
  ASSERT_EQ(h.step(0, 0.2), fmi3OK);
  fmi3FMUState saved = nullptr;
  ASSERT_EQ(f.get_fmu_state(h.instance, &saved), fmi3OK);
  const fmi3ValueReference discard = h.vr("request_discard");
  const fmi3Boolean yes = fmi3True, no = fmi3False;
  ASSERT_EQ(f.set_boolean(h.instance, &discard, 1, &yes, 1), fmi3OK);
  EXPECT_EQ(h.step(0.2, 0.2), fmi3Discard);
  EXPECT_DOUBLE_EQ(h.last_successful_time, 0.3);  // the probe computes half the step
  EXPECT_EQ(h.step(0.2, 0.2), fmi3Error);
  EXPECT_TRUE(h.logged("after a discarded step"));
  // The saved state brings it back to Step Mode at 0.2.
  ASSERT_EQ(f.set_fmu_state(h.instance, saved), fmi3OK);
  ASSERT_EQ(f.set_boolean(h.instance, &discard, 1, &no, 1), fmi3OK);
  EXPECT_EQ(h.step(0.2, 0.2), fmi3OK);
  EXPECT_DOUBLE_EQ(h.get("step_end_time"), 0.4);
  ASSERT_EQ(f.free_fmu_state(h.instance, &saved), fmi3OK);
  EXPECT_EQ(saved, nullptr);
}

TEST(Fmi3State, SerialisedStatesRoundTripAndForeignBytesAreRefused) {
  Fmi3Harness h(TELECOSIM_PROBE_FMI3_FMU);
  const auto& f = h.f();
  const fmi3ValueReference cmd = h.vr("cmd");
  const double one = 1;
  ASSERT_EQ(f.set_float64(h.instance, &cmd, 1, &one, 1), fmi3OK);
  h.initialise();
  for (int k = 0; k < 5; ++k) ASSERT_EQ(h.step(k * 0.1, 0.1), fmi3OK);
  fmi3FMUState state = nullptr;
  ASSERT_EQ(f.get_fmu_state(h.instance, &state), fmi3OK);
  std::size_t size = 0;
  ASSERT_EQ(f.serialized_fmu_state_size(h.instance, state, &size), fmi3OK);
  std::vector<fmi3Byte> bytes(size);
  ASSERT_EQ(f.serialize_fmu_state(h.instance, state, bytes.data(), size), fmi3OK);
  const double integral = h.get("integral");  // the probe's integral lives outside its variables
  for (int k = 5; k < 9; ++k) ASSERT_EQ(h.step(k * 0.1, 0.1), fmi3OK);
  fmi3FMUState restored = nullptr;
  ASSERT_EQ(f.deserialize_fmu_state(h.instance, bytes.data(), bytes.size(), &restored), fmi3OK);
  ASSERT_EQ(f.set_fmu_state(h.instance, restored), fmi3OK);
  EXPECT_DOUBLE_EQ(h.get("integral"), integral);
  ASSERT_EQ(h.step(0.5, 0.1), fmi3OK);
  EXPECT_DOUBLE_EQ(h.get("integral"), integral + 0.1);
  std::vector<fmi3Byte> garbage(bytes.size(), 0x5a);
  fmi3FMUState bad = nullptr;
  EXPECT_EQ(f.deserialize_fmu_state(h.instance, garbage.data(), garbage.size(), &bad), fmi3Error);
  EXPECT_TRUE(h.logged("not a telecosim FMU state"));
  f.free_fmu_state(h.instance, &state);
  f.free_fmu_state(h.instance, &restored);
}

TEST(Fmi3NullHandles, AreRejectedWithoutCrashing) {
  Fmi3Harness h(TELECOSIM_PROBE_FMI3_FMU);
  double v = 0;
  const fmi3ValueReference r = 1;
  EXPECT_EQ(h.f().get_float64(nullptr, &r, 1, &v, 1), fmi3Error);
  int not_an_instance = 0;
  EXPECT_EQ(h.f().do_step(&not_an_instance, 0, 1, fmi3False, nullptr, nullptr, nullptr, nullptr),
            fmi3Error);
  h.initialise();
  EXPECT_EQ(h.f().do_step(h.instance, 0, 0.1, fmi3False, nullptr, nullptr, nullptr, nullptr),
            fmi3Error);
  EXPECT_TRUE(h.logged("an output argument is NULL"));
  h.f().free_instance(nullptr);
}

// The importer holds both versions behind one Instance: the lag's exact
// zero-order-hold solution, and the FMI 2.0 build, bit for bit.
TEST(Fmi3Import, TheLagFollowsItsExactSolutionBitForBitWithTheFmi2Build) {
  auto run = [](const char* path) {
    Instance lag(Fmu::load(path), "lag");
    lag.set_real("tau_s", 0.5);
    lag.set_real("gain", 2.0);
    lag.setup_experiment(0.0, 5.0);
    lag.enter_initialization_mode();
    lag.exit_initialization_mode();
    std::vector<double> y;
    double t = 0;
    for (int k = 0; k < 100; ++k) {
      lag.set_real("u", std::sin(0.3 * k));
      EXPECT_EQ(lag.do_step(t, 0.05), fmi2OK);
      t += 0.05;
      y.push_back(lag.get_real("y"));
    }
    return y;
  };
  const std::vector<double> y2 = run(TELECOSIM_FIRST_ORDER_LAG_FMU);
  const std::vector<double> y3 = run(TELECOSIM_FIRST_ORDER_LAG_FMI3_FMU);
  ASSERT_EQ(y3.size(), y2.size());
  double y = 0;
  const double a = std::exp(-0.05 / 0.5);
  for (std::size_t k = 0; k < y3.size(); ++k) {
    EXPECT_EQ(y3[k], y2[k]) << k;
    y = a * y + (1 - a) * 2.0 * std::sin(0.3 * static_cast<double>(k));
    EXPECT_NEAR(y3[k], y, 1e-12) << k;
  }
}

TEST(Fmi3Import, ADiscardAndTheLastSuccessfulTimeReachTheMasterAsInFmi2) {
  Instance probe(Fmu::load(TELECOSIM_PROBE_FMI3_FMU), "probe");
  probe.setup_experiment(0.0);
  probe.enter_initialization_mode();
  probe.exit_initialization_mode();
  EXPECT_EQ(probe.do_step(0, 0.5), fmi2OK);
  probe.set_boolean(probe.value_reference("request_discard", fmi2::VariableType::kBoolean), true);
  EXPECT_EQ(probe.do_step(0.5, 0.5), fmi2Discard);
  EXPECT_DOUBLE_EQ(probe.last_successful_time(), 0.75);
}

TEST(Fmi3Import, ADamagedFmi3FmuIsNamedNotLoaded) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("telecosim-fmi3-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  {
    const auto fmu = Fmu::load(TELECOSIM_PROBE_FMI3_FMU);  // unpacked, removed with it
    fs::copy(fmu->root(), dir, fs::copy_options::recursive);
  }
  // The FMI 2.0 folder name is not the FMI 3.0 one.
  fs::rename(dir / "binaries" / "x86_64-linux", dir / "binaries" / "linux64");
  try {
    (void)Fmu::load(dir);
    FAIL() << "loaded";
  } catch (const fmu_import::FmuError& e) {
    EXPECT_THAT(e.what(), HasSubstr("expected binaries/x86_64-linux/probe.so"));
  }
  // A truncated binary in the right place.
  fs::rename(dir / "binaries" / "linux64", dir / "binaries" / "x86_64-linux");
  fs::resize_file(dir / "binaries" / "x86_64-linux" / "probe.so", 4096);
  try {
    (void)Fmu::load(dir);
    FAIL() << "loaded";
  } catch (const fmu_import::FmuError& e) {
    EXPECT_THAT(e.what(), HasSubstr("binaries/x86_64-linux/probe.so is not a shared library"));
  }
  fs::remove_all(dir);
}

TEST(Fmi3Import, ProcessIsolationRefusesFmi3WithTheReason) {
  try {
    (void)Fmu::load(TELECOSIM_PROBE_FMI3_FMU, {.isolation = fmu_import::Isolation::kProcess});
    FAIL() << "loaded";
  } catch (const fmu_import::FmuError& e) {
    EXPECT_THAT(e.what(), HasSubstr("isolation: process runs FMI 2.0 FMUs only"));
  }
}

}  // namespace
}  // namespace telecosim::test
