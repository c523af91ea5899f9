#include "telecosim/fmu_import/error.hpp"

namespace telecosim::fmu_import {

const char* to_string(fmi2Status status) {
  switch (status) {
    case fmi2OK:
      return "fmi2OK";
    case fmi2Warning:
      return "fmi2Warning";
    case fmi2Discard:
      return "fmi2Discard";
    case fmi2Error:
      return "fmi2Error";
    case fmi2Fatal:
      return "fmi2Fatal";
    case fmi2Pending:
      return "fmi2Pending";
  }
  return "fmi2Status(?)";
}

}  // namespace telecosim::fmu_import
