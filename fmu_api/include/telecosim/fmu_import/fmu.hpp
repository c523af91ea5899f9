#pragma once
/// @file
/// A loaded FMI 2.0 Co-Simulation FMU: unpacked archive, parsed description,
/// dlopen'ed binary and its resolved functions. Any FMI 2.0 CS FMU, ours or
/// a third party's.

#include <filesystem>
#include <memory>

#include "fmi2/fmi2FunctionTypes.h"
#include "telecosim/fmu_import/model_description.hpp"

namespace telecosim::fmu_import {

/// Addresses of the fmi2 functions of one binary. The common and
/// Co-Simulation lifecycle functions are always resolved; FMU-state and
/// serialisation functions only when the description declares the capability
/// (otherwise they are nullptr).
struct Fmi2Functions {
  fmi2GetTypesPlatformTYPE* get_types_platform = nullptr;
  fmi2GetVersionTYPE* get_version = nullptr;
  fmi2SetDebugLoggingTYPE* set_debug_logging = nullptr;
  fmi2InstantiateTYPE* instantiate = nullptr;
  fmi2FreeInstanceTYPE* free_instance = nullptr;
  fmi2SetupExperimentTYPE* setup_experiment = nullptr;
  fmi2EnterInitializationModeTYPE* enter_initialization_mode = nullptr;
  fmi2ExitInitializationModeTYPE* exit_initialization_mode = nullptr;
  fmi2TerminateTYPE* terminate = nullptr;
  fmi2ResetTYPE* reset = nullptr;
  fmi2GetRealTYPE* get_real = nullptr;
  fmi2GetIntegerTYPE* get_integer = nullptr;
  fmi2GetBooleanTYPE* get_boolean = nullptr;
  fmi2GetStringTYPE* get_string = nullptr;
  fmi2SetRealTYPE* set_real = nullptr;
  fmi2SetIntegerTYPE* set_integer = nullptr;
  fmi2SetBooleanTYPE* set_boolean = nullptr;
  fmi2SetStringTYPE* set_string = nullptr;
  fmi2DoStepTYPE* do_step = nullptr;
  fmi2CancelStepTYPE* cancel_step = nullptr;
  fmi2GetStatusTYPE* get_status = nullptr;
  fmi2GetRealStatusTYPE* get_real_status = nullptr;
  fmi2GetIntegerStatusTYPE* get_integer_status = nullptr;
  fmi2GetBooleanStatusTYPE* get_boolean_status = nullptr;
  fmi2GetStringStatusTYPE* get_string_status = nullptr;
  fmi2GetFMUstateTYPE* get_fmu_state = nullptr;
  fmi2SetFMUstateTYPE* set_fmu_state = nullptr;
  fmi2FreeFMUstateTYPE* free_fmu_state = nullptr;
  fmi2SerializedFMUstateSizeTYPE* serialized_fmu_state_size = nullptr;
  fmi2SerializeFMUstateTYPE* serialize_fmu_state = nullptr;
  fmi2DeSerializeFMUstateTYPE* deserialize_fmu_state = nullptr;
};

struct LoadOptions {
  /// Where a .fmu is unpacked (into a fresh private subdirectory that is
  /// removed with the Fmu). Empty = std::filesystem::temp_directory_path().
  std::filesystem::path unpack_root;
};

/// Owns the unpacked files and the library handle; shared by its instances
/// (each Instance keeps the Fmu alive). Not copyable or movable.
class Fmu {
 public:
  /// Load a `.fmu` archive or an already unpacked FMU directory.
  /// @throws FmuError naming the file, XML line or symbol at fault: missing or
  ///   malformed modelDescription.xml, a description that breaks the
  ///   standard's rules, an archive entry escaping the directory, a missing
  ///   `binaries/linux64/<modelIdentifier>.so`, a failing dlopen, a missing
  ///   function. Nothing is left in unpack_root on failure.
  [[nodiscard]] static std::shared_ptr<const Fmu> load(const std::filesystem::path& path,
                                                       const LoadOptions& options = {});

  Fmu(const Fmu&) = delete;
  Fmu& operator=(const Fmu&) = delete;
  ~Fmu();

  [[nodiscard]] const ModelDescription& description() const { return description_; }
  [[nodiscard]] const Fmi2Functions& functions() const { return functions_; }
  /// The FMU's root directory (unpacked or as given).
  [[nodiscard]] const std::filesystem::path& root() const { return root_; }
  /// `<root>/resources` (may not exist).
  [[nodiscard]] std::filesystem::path resources_directory() const { return root_ / "resources"; }
  /// The path given to load().
  [[nodiscard]] const std::filesystem::path& source() const { return source_; }

 private:
  Fmu() = default;

  std::filesystem::path source_;
  std::filesystem::path root_;
  std::filesystem::path unpacked_;  ///< non-empty if we own (and remove) root_
  ModelDescription description_;
  void* library_ = nullptr;
  Fmi2Functions functions_;
};

}  // namespace telecosim::fmu_import
