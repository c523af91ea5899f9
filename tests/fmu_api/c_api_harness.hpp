#pragma once
// Drives an FMU through its raw fmi2 C API (function pointers resolved by the
// importer's Fmu), capturing what it logs. Used where the test must make
// calls that the RAII Instance would never make (wrong states, bad pointers).

#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "telecosim/fmu/resource_uri.hpp"
#include "telecosim/fmu_import/fmu.hpp"
#include "telecosim/fmu_import/instance.hpp"

namespace telecosim::test {

class CApiHarness {
 public:
  explicit CApiHarness(const char* fmu_path, bool instantiate = true)
      : fmu_(fmu_import::Fmu::load(fmu_path)),
        callbacks_{&CApiHarness::logger, std::calloc, std::free, nullptr, this} {
    if (instantiate) c = make("instance", fmu_->description().guid.c_str());
  }
  CApiHarness(const CApiHarness&) = delete;
  CApiHarness& operator=(const CApiHarness&) = delete;
  ~CApiHarness() {
    if (c != nullptr) f().free_instance(c);
  }

  [[nodiscard]] fmi2Component make(const char* name, const char* guid, bool logging = false,
                                   std::string uri = "") {
    if (uri.empty()) uri = fmu::path_to_file_uri(fmu_->resources_directory());
    return f().instantiate(name, fmi2CoSimulation, guid, uri.c_str(), &callbacks_, fmi2False,
                           logging ? fmi2True : fmi2False);
  }

  [[nodiscard]] const fmu_import::Fmi2Functions& f() const { return fmu_->functions(); }
  [[nodiscard]] const fmu_import::Fmu& fmu() const { return *fmu_; }

  [[nodiscard]] fmi2ValueReference vr(std::string_view name) const {
    return fmu_->description().find(name)->value_reference;
  }

  /// Whether any logged message contains `needle`.
  [[nodiscard]] bool logged(std::string_view needle) const {
    for (const auto& r : records) {
      if (r.message.find(needle) != std::string::npos) return true;
    }
    return false;
  }

  [[nodiscard]] std::string all_messages() const {
    std::string all;
    for (const auto& r : records) all += "[" + r.category + "] " + r.message + "\n";
    return all;
  }

  fmi2Component c = nullptr;
  std::vector<fmu_import::LogRecord> records;

 private:
  static void logger(fmi2ComponentEnvironment env, fmi2String, fmi2Status status,
                     fmi2String category, fmi2String message, ...) {
    char buffer[2048];
    va_list args;
    va_start(args, message);
    std::vsnprintf(buffer, sizeof buffer, message, args);
    va_end(args);
    static_cast<CApiHarness*>(env)->records.push_back({status, category, buffer});
  }

  std::shared_ptr<const fmu_import::Fmu> fmu_;
  fmi2CallbackFunctions callbacks_;
};

}  // namespace telecosim::test
