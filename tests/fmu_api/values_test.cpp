// Value access through the C API: value references, types, the per-state
// rules of which variables may be set (FMI 2.0 section 4.2.4), and the
// documented handling of bad values (non-finite: rejected; out of [min, max]:
// clamped with fmi2Warning).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "c_api_harness.hpp"

namespace telecosim::test {
namespace {

class Values : public ::testing::Test {
 protected:
  void initialise() {
    ASSERT_EQ(h.f().setup_experiment(h.c, fmi2False, 0, 0.0, fmi2False, 0), fmi2OK);
    ASSERT_EQ(h.f().enter_initialization_mode(h.c), fmi2OK);
    ASSERT_EQ(h.f().exit_initialization_mode(h.c), fmi2OK);
  }
  fmi2Status set_real(const char* name, double value) {
    const fmi2ValueReference vr = h.vr(name);
    return h.f().set_real(h.c, &vr, 1, &value);
  }
  double get_real(const char* name) {
    const fmi2ValueReference vr = h.vr(name);
    double value = -12345;
    EXPECT_EQ(h.f().get_real(h.c, &vr, 1, &value), fmi2OK) << h.all_messages();
    return value;
  }
  CApiHarness h{TELECOSIM_PROBE_FMU};
};

TEST_F(Values, StartValuesAreVisibleAfterInitialisation) {
  initialise();
  EXPECT_EQ(get_real("fixed_param"), 3.0);
  EXPECT_EQ(get_real("calculated"), 6.0);  // computed in exit initialisation
  fmi2String label = nullptr;
  const fmi2ValueReference vr = h.vr("label");
  ASSERT_EQ(h.f().get_string(h.c, &vr, 1, &label), fmi2OK);
  EXPECT_STREQ(label, "probe");
}

TEST_F(Values, UnknownValueReferenceIsAnErrorNamingIt) {
  initialise();
  const fmi2ValueReference vr = 9999;
  double v = 0;
  EXPECT_EQ(h.f().get_real(h.c, &vr, 1, &v), fmi2Error);
  EXPECT_TRUE(h.logged("fmi2GetReal: no Real variable has value reference 9999"));
}

TEST_F(Values, AReferenceOfAnotherTypeIsRejected) {
  initialise();
  // vr 100 is the Real `cmd`; there is no Integer 100.
  const fmi2ValueReference vr = h.vr("cmd");
  int v = 0;
  EXPECT_EQ(h.f().get_integer(h.c, &vr, 1, &v), fmi2Error);
  EXPECT_TRUE(h.logged("no Integer variable has value reference 100"));
}

TEST_F(Values, NonFiniteRealIsRejectedAndThePreviousValueKept) {
  initialise();
  ASSERT_EQ(set_real("cmd", 0.25), fmi2OK);
  EXPECT_EQ(set_real("cmd", std::nan("")), fmi2Error);
  EXPECT_TRUE(h.logged("fmi2SetReal: variable 'cmd': value nan rejected (not finite)"));
  EXPECT_EQ(get_real("cmd"), 0.25);
  ASSERT_EQ(h.f().reset(h.c), fmi2OK);
  initialise();
  EXPECT_EQ(set_real("u.3", INFINITY), fmi2Error);
}

TEST_F(Values, OutOfRangeIsClampedWithAWarning) {
  initialise();
  EXPECT_EQ(set_real("cmd", 1.5), fmi2Warning);
  EXPECT_TRUE(h.logged("variable 'cmd': value 1.5 is outside [-1, 1], clamped to 1"));
  EXPECT_EQ(get_real("cmd"), 1.0);
  EXPECT_EQ(set_real("cmd", -7), fmi2Warning);
  EXPECT_EQ(get_real("cmd"), -1.0);
  EXPECT_EQ(h.records.back().status, fmi2Warning);
  EXPECT_EQ(h.records.back().category, "logStatusWarning");
  // A warning does not end the simulation.
  EXPECT_EQ(h.f().do_step(h.c, 0.0, 0.5, fmi2True), fmi2OK);
  EXPECT_DOUBLE_EQ(get_real("integral"), -0.5);
}

TEST_F(Values, IntegerRangeToo) {
  const fmi2ValueReference vr = h.vr("int_limit");
  const int too_big = 11;
  EXPECT_EQ(h.f().set_integer(h.c, &vr, 1, &too_big), fmi2Warning);
  initialise();
  int v = 0;
  ASSERT_EQ(h.f().get_integer(h.c, &vr, 1, &v), fmi2OK);
  EXPECT_EQ(v, 10);
}

TEST_F(Values, FixedParameterCanBeSetBeforeButNotAfterInitialisation) {
  EXPECT_EQ(set_real("fixed_param", 4.0), fmi2OK);  // instantiated
  ASSERT_EQ(h.f().enter_initialization_mode(h.c), fmi2OK);
  EXPECT_EQ(set_real("fixed_param", 5.0), fmi2OK);  // initializationMode, initial=exact
  ASSERT_EQ(h.f().exit_initialization_mode(h.c), fmi2OK);
  EXPECT_EQ(get_real("calculated"), 10.0);
  EXPECT_EQ(set_real("fixed_param", 6.0), fmi2Error);  // stepComplete
  EXPECT_TRUE(
      h.logged("variable 'fixed_param' (causality=parameter, variability=fixed) cannot be "
               "set in state stepComplete"));
}

TEST_F(Values, TunableParameterAndInputsCanBeSetWhileStepping) {
  initialise();
  EXPECT_EQ(set_real("tunable_gain", 2.0), fmi2OK);
  EXPECT_EQ(set_real("cmd", 0.5), fmi2OK);
  ASSERT_EQ(h.f().do_step(h.c, 0.0, 1.0, fmi2True), fmi2OK);
  EXPECT_DOUBLE_EQ(get_real("integral"), 1.0);
}

TEST_F(Values, OutputsAndCalculatedParametersCannotBeSet) {
  initialise();
  EXPECT_EQ(set_real("y.0", 1.0), fmi2Error);
  ASSERT_EQ(h.f().reset(h.c), fmi2OK);
  EXPECT_EQ(set_real("calculated", 1.0), fmi2Error);
  EXPECT_TRUE(h.logged("variable 'calculated' (causality=calculatedParameter"));
}

TEST_F(Values, VectorsAndBooleansAndStrings) {
  std::vector<fmi2ValueReference> u(32);
  std::vector<fmi2ValueReference> y(32);
  std::vector<double> in(32);
  for (int i = 0; i < 32; ++i) {
    u[i] = h.vr("u." + std::to_string(i));
    y[i] = h.vr("y." + std::to_string(i));
    in[i] = i * 0.5 - 3;
  }
  initialise();
  ASSERT_EQ(h.f().set_real(h.c, u.data(), u.size(), in.data()), fmi2OK);
  ASSERT_EQ(h.f().do_step(h.c, 0.0, 0.1, fmi2True), fmi2OK);
  std::vector<double> out(32);
  ASSERT_EQ(h.f().get_real(h.c, y.data(), y.size(), out.data()), fmi2OK);
  EXPECT_EQ(out, in);
  const fmi2ValueReference flag = h.vr("flag");
  fmi2Boolean b = fmi2False;
  ASSERT_EQ(h.f().get_boolean(h.c, &flag, 1, &b), fmi2OK);
  EXPECT_EQ(b, fmi2True);  // toggled once
  // Strings: the fixed parameter cannot change now, and NULL is refused.
  const fmi2ValueReference label = h.vr("label");
  const fmi2String text = "x";
  EXPECT_EQ(h.f().set_string(h.c, &label, 1, &text), fmi2Error);
}

TEST_F(Values, NullArraysAreRejected) {
  initialise();
  EXPECT_EQ(h.f().get_real(h.c, nullptr, 1, nullptr), fmi2Error);
  EXPECT_TRUE(h.logged("fmi2GetReal: vr or value is NULL with nvr > 0"));
  ASSERT_EQ(h.f().reset(h.c), fmi2OK);
  const fmi2ValueReference label = h.vr("label");
  const fmi2String null_text = nullptr;
  EXPECT_EQ(h.f().set_string(h.c, &label, 1, &null_text), fmi2Error);
  EXPECT_TRUE(h.logged("variable 'label': value is NULL"));
}

}  // namespace
}  // namespace telecosim::test
