#pragma once
// One FMI 3.0 FMU driven through its raw C API (the table the importer
// resolves with dlsym), with what it logs captured: for the tests of the
// framework's FMI 3.0 build and of the bus terminals.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "telecosim/fmu_import/fmu.hpp"

namespace telecosim::test {

struct Message {
  fmi3Status status;
  std::string category;
  std::string text;
};

/// Drives one FMI 3.0 FMU through its C API, capturing what it logs.
class Fmi3Harness {
 public:
  explicit Fmi3Harness(const char* path, bool event_mode = false)
      : fmu_(fmu_import::Fmu::load(path)) {
    EXPECT_EQ(fmu_->description().fmi_major_version, 3);
    instance = make("instance", token().c_str(), event_mode);
  }
  Fmi3Harness(const Fmi3Harness&) = delete;
  Fmi3Harness& operator=(const Fmi3Harness&) = delete;
  ~Fmi3Harness() {
    if (instance != nullptr) f().free_instance(instance);
  }

  fmi3Instance make(const char* name, const char* instantiation_token, bool event_mode = false) {
    const std::string resources = fmu_->resources_directory().string() + "/";
    event_mode_used = event_mode;
    return f().instantiate_co_simulation(name, instantiation_token, resources.c_str(), fmi3False,
                                         fmi3False, event_mode, fmi3False, nullptr, 0, this, &log,
                                         nullptr);
  }
  [[nodiscard]] const fmu_import::Fmi3Functions& f() const { return fmu_->fmi3_functions(); }
  [[nodiscard]] const fmu_import::ModelDescription& md() const { return fmu_->description(); }
  [[nodiscard]] std::string token() const { return md().guid; }
  [[nodiscard]] fmi3ValueReference vr(const char* name) const {
    if (const auto* v = md().find(name)) return v->value_reference;
    for (const auto& u : md().unexchanged) {  // Binary, Clock
      if (u.name == name) return u.value_reference;
    }
    ADD_FAILURE() << "no variable " << name;
    return 0;
  }
  [[nodiscard]] bool logged(const std::string& needle) const {
    for (const Message& m : messages) {
      if (m.text.find(needle) != std::string::npos) return true;
    }
    return false;
  }
  void initialise(double stop_time = 10) {
    ASSERT_EQ(f().enter_initialization_mode(instance, fmi3False, 0, 0.0, fmi3True, stop_time),
              fmi3OK);
    ASSERT_EQ(f().exit_initialization_mode(instance), fmi3OK);
  }
  fmi3Status step(double t, double h) {
    fmi3Boolean event = fmi3True, terminate = fmi3True, early = fmi3True;
    last_successful_time = -1;
    const fmi3Status s =
        f().do_step(instance, t, h, fmi3False, &event, &terminate, &early, &last_successful_time);
    event_handling_needed = event;
    if (s <= fmi3Discard) {
      if (!event_mode_used) {
        EXPECT_FALSE(event);  // never without Event Mode
      }
      EXPECT_FALSE(early);  // never without earlyReturnAllowed
      EXPECT_FALSE(terminate);
    }
    return s;
  }
  double get(const char* name) {
    const fmi3ValueReference r = vr(name);
    double v = std::nan("");
    EXPECT_EQ(f().get_float64(instance, &r, 1, &v, 1), fmi3OK);
    return v;
  }

  fmi3Instance instance = nullptr;
  std::vector<Message> messages;
  double last_successful_time = 0;
  bool event_mode_used = false;        ///< of the last make()
  bool event_handling_needed = false;  ///< of the last step()

 private:
  static void log(fmi3InstanceEnvironment env, fmi3Status status, fmi3String category,
                  fmi3String message) {
    static_cast<Fmi3Harness*>(env)->messages.push_back({status, category, message});
  }
  std::shared_ptr<const fmu_import::Fmu> fmu_;
};

}  // namespace telecosim::test
