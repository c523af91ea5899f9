// Every fmi2 function in every reachable state of the Co-Simulation state
// machine. The expected table is transcribed from the FMI 2.0 standard
// (section 4.2.4), independently of the masks in fmi2_functions.cpp.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <functional>
#include <map>

#include "c_api_harness.hpp"

namespace telecosim::test {
namespace {

using ::testing::HasSubstr;

enum class S {
  kInstantiated,
  kInitializationMode,
  kStepComplete,
  kStepFailed,
  kTerminated,
  kError
};

const char* name(S s) {
  switch (s) {
    case S::kInstantiated:
      return "instantiated";
    case S::kInitializationMode:
      return "initializationMode";
    case S::kStepComplete:
      return "stepComplete";
    case S::kStepFailed:
      return "stepFailed";
    case S::kTerminated:
      return "terminated";
    case S::kError:
      return "error";
  }
  return "";
}

/// Bring a fresh probe instance into state `s` through legal calls only
/// (kError through one illegal call).
void enter(CApiHarness& h, S s) {
  const auto& f = h.f();
  if (s == S::kError) {
    ASSERT_EQ(f.exit_initialization_mode(h.c), fmi2Error);
    return;
  }
  if (s == S::kInstantiated) return;
  ASSERT_EQ(f.setup_experiment(h.c, fmi2False, 0, 0.0, fmi2False, 0), fmi2OK);
  ASSERT_EQ(f.enter_initialization_mode(h.c), fmi2OK);
  if (s == S::kInitializationMode) return;
  ASSERT_EQ(f.exit_initialization_mode(h.c), fmi2OK);
  if (s == S::kStepComplete) return;
  if (s == S::kStepFailed) {
    const fmi2ValueReference vr = h.vr("request_discard");
    const fmi2Boolean yes = fmi2True;
    ASSERT_EQ(f.set_boolean(h.c, &vr, 1, &yes), fmi2OK);
    ASSERT_EQ(f.do_step(h.c, 0.0, 0.1, fmi2True), fmi2Discard);
    return;
  }
  ASSERT_EQ(f.terminate(h.c), fmi2OK);
}

struct Call {
  const char* function;
  std::function<fmi2Status(CApiHarness&)> invoke;
  std::set<S> allowed;
  fmi2Status when_allowed = fmi2OK;
};

std::vector<Call> calls() {
  const std::set<S> all{S::kInstantiated, S::kInitializationMode, S::kStepComplete,
                        S::kStepFailed,   S::kTerminated,         S::kError};
  const std::set<S> getters{S::kInitializationMode, S::kStepComplete, S::kStepFailed,
                            S::kTerminated, S::kError};
  const std::set<S> status{S::kStepComplete, S::kStepFailed, S::kTerminated};
  return {
      {"fmi2SetDebugLogging",
       [](CApiHarness& h) { return h.f().set_debug_logging(h.c, fmi2True, 0, nullptr); }, all},
      {"fmi2SetupExperiment",
       [](CApiHarness& h) { return h.f().setup_experiment(h.c, fmi2False, 0, 0.0, fmi2False, 0); },
       {S::kInstantiated}},
      {"fmi2EnterInitializationMode",
       [](CApiHarness& h) { return h.f().enter_initialization_mode(h.c); },
       {S::kInstantiated}},
      {"fmi2ExitInitializationMode",
       [](CApiHarness& h) { return h.f().exit_initialization_mode(h.c); },
       {S::kInitializationMode}},
      {"fmi2Terminate",
       [](CApiHarness& h) { return h.f().terminate(h.c); },
       {S::kStepComplete, S::kStepFailed}},
      {"fmi2Reset", [](CApiHarness& h) { return h.f().reset(h.c); }, all},
      {"fmi2GetReal",
       [](CApiHarness& h) {
         fmi2ValueReference vr = h.vr("y.0");
         double v;
         return h.f().get_real(h.c, &vr, 1, &v);
       },
       getters},
      {"fmi2SetReal",
       [](CApiHarness& h) {
         fmi2ValueReference vr = h.vr("u.0");
         double v = 1;
         return h.f().set_real(h.c, &vr, 1, &v);
       },
       {S::kInstantiated, S::kInitializationMode, S::kStepComplete}},
      {"fmi2GetFMUstate",
       [](CApiHarness& h) {
         fmi2FMUstate s = nullptr;
         const fmi2Status st = h.f().get_fmu_state(h.c, &s);
         if (s != nullptr) h.f().free_fmu_state(h.c, &s);
         return st;
       },
       all},
      {"fmi2DoStep",
       [](CApiHarness& h) { return h.f().do_step(h.c, 0.0, 0.1, fmi2True); },
       {S::kStepComplete}},
      {"fmi2CancelStep", [](CApiHarness& h) { return h.f().cancel_step(h.c); }, {}},
      {"fmi2GetRealStatus",
       [](CApiHarness& h) {
         double t;
         return h.f().get_real_status(h.c, fmi2LastSuccessfulTime, &t);
       },
       status},
      {"fmi2GetBooleanStatus",
       [](CApiHarness& h) {
         fmi2Boolean b;
         return h.f().get_boolean_status(h.c, fmi2Terminated, &b);
       },
       status},
      // The slave cannot report on asynchronous steps: fmi2Discard, per the standard.
      {"fmi2GetStatus",
       [](CApiHarness& h) {
         fmi2Status s;
         return h.f().get_status(h.c, fmi2DoStepStatus, &s);
       },
       status, fmi2Discard},
  };
}

class StateMachine : public ::testing::TestWithParam<S> {};

TEST_P(StateMachine, EachFunctionGivesTheStandardsAnswer) {
  const S state = GetParam();
  for (const Call& call : calls()) {
    CApiHarness h(TELECOSIM_PROBE_FMU);
    enter(h, state);
    h.records.clear();
    const fmi2Status got = call.invoke(h);
    if (call.allowed.contains(state)) {
      EXPECT_EQ(got, call.when_allowed) << call.function << " in " << name(state) << "\n"
                                        << h.all_messages();
    } else {
      EXPECT_EQ(got, fmi2Error) << call.function << " in " << name(state);
      EXPECT_TRUE(h.logged(std::string(call.function) + ": illegal call in state " + name(state)))
          << call.function << " in " << name(state) << " logged:\n"
          << h.all_messages();
    }
  }
}

INSTANTIATE_TEST_SUITE_P(AllStates, StateMachine,
                         ::testing::Values(S::kInstantiated, S::kInitializationMode,
                                           S::kStepComplete, S::kStepFailed, S::kTerminated,
                                           S::kError),
                         [](const auto& info) { return std::string(name(info.param)); });

TEST(StateMachineTransitions, ErrorIsStickyUntilReset) {
  CApiHarness h(TELECOSIM_PROBE_FMU);
  enter(h, S::kStepComplete);
  fmi2ValueReference vr = h.vr("u.0");
  double v = std::nan("");
  EXPECT_EQ(h.f().set_real(h.c, &vr, 1, &v), fmi2Error);
  // Now in Error: stepping is refused, getters still answer.
  EXPECT_EQ(h.f().do_step(h.c, 0.0, 0.1, fmi2True), fmi2Error);
  EXPECT_TRUE(h.logged("fmi2DoStep: illegal call in state error"));
  double y = -1;
  vr = h.vr("y.0");
  EXPECT_EQ(h.f().get_real(h.c, &vr, 1, &y), fmi2OK);
  // Reset leads back to instantiated, where the whole sequence works again.
  EXPECT_EQ(h.f().reset(h.c), fmi2OK);
  enter(h, S::kStepComplete);
  EXPECT_EQ(h.f().do_step(h.c, 0.0, 0.1, fmi2True), fmi2OK);
}

TEST(StateMachineTransitions, ExceptionsInAComponentBecomeErrorWithTheMessage) {
  CApiHarness h(TELECOSIM_PROBE_FMU);
  enter(h, S::kStepComplete);
  const fmi2ValueReference vr = h.vr("request_throw");
  const fmi2Boolean yes = fmi2True;
  ASSERT_EQ(h.f().set_boolean(h.c, &vr, 1, &yes), fmi2OK);
  EXPECT_EQ(h.f().do_step(h.c, 0.0, 0.1, fmi2True), fmi2Error);
  EXPECT_TRUE(h.logged("fmi2DoStep: probe: failure requested by input")) << h.all_messages();
  EXPECT_EQ(h.records.back().status, fmi2Error);
  EXPECT_EQ(h.records.back().category, "logStatusError");
}

TEST(StateMachineTransitions, DiscardReportsTheLastSuccessfulTime) {
  CApiHarness h(TELECOSIM_PROBE_FMU);
  enter(h, S::kStepComplete);
  ASSERT_EQ(h.f().do_step(h.c, 0.0, 0.1, fmi2True), fmi2OK);
  const fmi2ValueReference vr = h.vr("request_discard");
  const fmi2Boolean yes = fmi2True;
  ASSERT_EQ(h.f().set_boolean(h.c, &vr, 1, &yes), fmi2OK);
  ASSERT_EQ(h.f().do_step(h.c, 0.1, 0.1, fmi2True), fmi2Discard);
  double t = 0;
  ASSERT_EQ(h.f().get_real_status(h.c, fmi2LastSuccessfulTime, &t), fmi2OK);
  EXPECT_DOUBLE_EQ(t, 0.15);  // the probe computes half of the step
  EXPECT_TRUE(h.logged("fmi2DoStep: step discarded at 0.15")) << h.all_messages();
  EXPECT_TRUE(h.logged("discard requested"));
}

TEST(StateMachineTransitions, DoStepChecksTheCommunicationPoint) {
  CApiHarness h(TELECOSIM_PROBE_FMU);
  enter(h, S::kStepComplete);
  EXPECT_EQ(h.f().do_step(h.c, 0.5, 0.1, fmi2True), fmi2Error);
  EXPECT_TRUE(h.logged("expected currentCommunicationPoint = 0, got 0.5")) << h.all_messages();
  CApiHarness g(TELECOSIM_PROBE_FMU);
  enter(g, S::kStepComplete);
  EXPECT_EQ(g.f().do_step(g.c, 0.0, 0.0, fmi2True), fmi2Error);
  EXPECT_TRUE(g.logged("communicationStepSize must be finite and > 0"));
}

TEST(StateMachineTransitions, StopTimeIsEnforced) {
  CApiHarness h(TELECOSIM_PROBE_FMU);
  ASSERT_EQ(h.f().setup_experiment(h.c, fmi2False, 0, 0.0, fmi2True, 0.15), fmi2OK);
  ASSERT_EQ(h.f().enter_initialization_mode(h.c), fmi2OK);
  ASSERT_EQ(h.f().exit_initialization_mode(h.c), fmi2OK);
  EXPECT_EQ(h.f().do_step(h.c, 0.0, 0.1, fmi2True), fmi2OK);
  EXPECT_EQ(h.f().do_step(h.c, 0.1, 0.1, fmi2True), fmi2Error);
  EXPECT_TRUE(h.logged("passes stopTime 0.15"));
}

TEST(Instantiate, WrongGuidGivesNullWithAReason) {
  CApiHarness h(TELECOSIM_PROBE_FMU, false);
  EXPECT_EQ(h.make("x", "{00000000-0000-0000-0000-000000000000}"), nullptr);
  EXPECT_TRUE(h.logged("fmi2Instantiate: GUID mismatch")) << h.all_messages();
}

TEST(Instantiate, WrongTypeEmptyNameAndBadResourceUriGiveNull) {
  CApiHarness h(TELECOSIM_PROBE_FMU, false);
  const std::string guid = h.fmu().description().guid;
  EXPECT_EQ(h.make("", guid.c_str()), nullptr);
  EXPECT_TRUE(h.logged("instanceName is NULL or empty"));
  fmi2CallbackFunctions none{nullptr, nullptr, nullptr, nullptr, nullptr};
  EXPECT_EQ(h.f().instantiate("x", fmi2ModelExchange, guid.c_str(), "", &none, 0, 0), nullptr);
  EXPECT_EQ(h.f().instantiate("x", fmi2CoSimulation, guid.c_str(), "http://x/", &none, 0, 0),
            nullptr);
  EXPECT_EQ(h.f().instantiate("x", fmi2CoSimulation, guid.c_str(), "", nullptr, 0, 0), nullptr);
}

TEST(Instantiate, TheComponentReceivesTheDecodedResourcePath) {
  CApiHarness h(TELECOSIM_PROBE_FMU, false);
  h.c = h.make("x", h.fmu().description().guid.c_str(), false,
               "file:///opt/my%20fmus/caf%C3%A9/resources");
  ASSERT_NE(h.c, nullptr) << h.all_messages();
  ASSERT_EQ(h.f().setup_experiment(h.c, fmi2False, 0, 0.0, fmi2False, 0), fmi2OK);
  ASSERT_EQ(h.f().enter_initialization_mode(h.c), fmi2OK);
  const fmi2ValueReference vr = h.vr("resource_directory");
  fmi2String path = nullptr;
  ASSERT_EQ(h.f().get_string(h.c, &vr, 1, &path), fmi2OK);
  EXPECT_STREQ(path, "/opt/my fmus/caf\xC3\xA9/resources");
}

TEST(Instantiate, TwoInstancesAreIndependent) {
  CApiHarness h(TELECOSIM_PROBE_FMU);
  fmi2Component other = h.make("other", h.fmu().description().guid.c_str());
  ASSERT_NE(other, nullptr);
  const auto& f = h.f();
  for (fmi2Component c : {h.c, other}) {
    ASSERT_EQ(f.setup_experiment(c, fmi2False, 0, 0.0, fmi2False, 0), fmi2OK);
    ASSERT_EQ(f.enter_initialization_mode(c), fmi2OK);
    ASSERT_EQ(f.exit_initialization_mode(c), fmi2OK);
  }
  const fmi2ValueReference cmd = h.vr("cmd");
  const fmi2ValueReference integral = h.vr("integral");
  const double a = 0.5;
  const double b = -0.25;
  ASSERT_EQ(f.set_real(h.c, &cmd, 1, &a), fmi2OK);
  ASSERT_EQ(f.set_real(other, &cmd, 1, &b), fmi2OK);
  for (int n = 0; n < 10; ++n) {
    ASSERT_EQ(f.do_step(h.c, n * 0.1, 0.1, fmi2True), fmi2OK);
  }
  ASSERT_EQ(f.do_step(other, 0.0, 0.1, fmi2True), fmi2OK);
  double ia = 0;
  double ib = 0;
  f.get_real(h.c, &integral, 1, &ia);
  f.get_real(other, &integral, 1, &ib);
  EXPECT_NEAR(ia, 0.5 * 1.0, 1e-12);    // 10 steps of 0.1 at 0.5
  EXPECT_NEAR(ib, -0.25 * 0.1, 1e-15);  // 1 step of 0.1 at -0.25
  // An error in one instance leaves the other stepping.
  EXPECT_EQ(f.exit_initialization_mode(other), fmi2Error);
  EXPECT_EQ(f.do_step(h.c, 1.0, 0.1, fmi2True), fmi2OK);
  f.free_instance(other);
}

TEST(Logging, CategoriesGateDebugMessagesButNeverErrors) {
  CApiHarness h(TELECOSIM_PROBE_FMU);
  enter(h, S::kInstantiated);
  // logCalls is off: a call leaves no trace.
  ASSERT_EQ(h.f().setup_experiment(h.c, fmi2False, 0, 0.0, fmi2False, 0), fmi2OK);
  EXPECT_TRUE(h.records.empty());
  const fmi2String categories[] = {"logCalls"};
  ASSERT_EQ(h.f().set_debug_logging(h.c, fmi2True, 1, categories), fmi2OK);
  ASSERT_EQ(h.f().enter_initialization_mode(h.c), fmi2OK);
  EXPECT_TRUE(h.logged("fmi2EnterInitializationMode"));
  const fmi2String unknown[] = {"logNoSuchThing"};
  EXPECT_EQ(h.f().set_debug_logging(h.c, fmi2True, 1, unknown), fmi2Warning);
  EXPECT_TRUE(h.logged("unknown log category 'logNoSuchThing'"));
  ASSERT_EQ(h.f().set_debug_logging(h.c, fmi2False, 0, nullptr), fmi2OK);
  h.records.clear();
  EXPECT_EQ(h.f().do_step(h.c, 0.0, 0.1, fmi2True), fmi2Error);  // still initializationMode
  EXPECT_TRUE(h.logged("illegal call"));                         // errors pass with logging off
}

TEST(NullHandles, AreRejectedWithoutCrashing) {
  CApiHarness h(TELECOSIM_PROBE_FMU, false);
  EXPECT_EQ(h.f().do_step(nullptr, 0, 0.1, fmi2True), fmi2Error);
  EXPECT_EQ(h.f().terminate(nullptr), fmi2Error);
  h.f().free_instance(nullptr);
  int not_an_instance[16] = {};
  EXPECT_EQ(h.f().reset(not_an_instance), fmi2Error);
}

}  // namespace
}  // namespace telecosim::test
