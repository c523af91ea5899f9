#pragma once
/// @file
/// Exceptions of the importer.

#include <stdexcept>
#include <string>

#include "fmi2/fmi2FunctionTypes.h"

namespace telecosim::fmu_import {

/// Loading failed (archive, XML, binary, symbol) or a call was misused. The
/// message names the file, line, symbol or variable at fault.
class FmuError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// An fmi2 function returned fmi2Error or fmi2Fatal (or an unexpected
/// fmi2Discard). The message names the function, the instance and the
/// FMU's last logged reason.
class FmiCallError : public FmuError {
 public:
  FmiCallError(const std::string& message, fmi2Status status)
      : FmuError(message), status_(status) {}
  [[nodiscard]] fmi2Status status() const { return status_; }

 private:
  fmi2Status status_;
};

[[nodiscard]] const char* to_string(fmi2Status status);

}  // namespace telecosim::fmu_import
