#pragma once
/// @file
/// System Structure and Parameterization (SSP 1.0): our systems exported as
/// an `.ssp` archive for other tools, and `.ssp` systems (ours or anyone's)
/// read into the same Config a YAML file gives (docs/config.md, "SSP").

#include <filesystem>
#include <memory>
#include <optional>

#include "telecosim/master/config.hpp"

namespace telecosim::master {

/// An `.ssp` archive unpacked into a private directory, removed with it.
/// The FMUs and files of a Config read from it live there.
class SspPackage {
 public:
  /// @throws ConfigError naming the archive (not a zip, entries escaping).
  explicit SspPackage(const std::filesystem::path& ssp);
  SspPackage(const SspPackage&) = delete;
  SspPackage& operator=(const SspPackage&) = delete;
  ~SspPackage();

  [[nodiscard]] const std::filesystem::path& source() const { return source_; }
  [[nodiscard]] const std::filesystem::path& root() const { return root_; }

 private:
  std::filesystem::path source_;
  std::filesystem::path root_;
};

/// The system of `SystemStructure.ssd` in `package` as a Config: FMU
/// components, connections, parameter bindings (`.ssv` files or inline,
/// `.ssm` renames, prefixes; system-level bindings override component
/// ones), the default experiment, and our `org.telecosim.master`
/// annotation (step size, algorithm, order, events, recording, metrics)
/// when present. Every file is checked against the SSP 1.0.1 schemas'
/// structure and the standard's rules (unique names, references, kinds,
/// types, units). What we do not support (nested systems, signal
/// dictionaries, system connectors, transformations, unit conversion, ...)
/// is refused. `stop_time_s` replaces the default experiment's stop time.
/// @throws ConfigError "system.ssp/FILE:LINE: <element>: what".
[[nodiscard]] Config read_ssp(const SspPackage& package,
                              std::optional<double> stop_time_s = std::nullopt);

/// Export `config` as an SSP 1.0 archive: SystemStructure.ssd, the FMUs and
/// files its parameters name under resources/, one `.ssv` parameter set per
/// component, connectors typed from each FMU's modelDescription with units,
/// `*` connection patterns expanded, the default experiment, and the rest
/// of the config in the `org.telecosim.master` annotation (other tools
/// ignore it). @throws ConfigError as System does; FmuError writing it.
void write_ssp(const Config& config, const std::filesystem::path& ssp);

/// A YAML config or an `.ssp` system (by extension), the package kept in
/// `package` for as long as the Config is used.
[[nodiscard]] Config load_system_description(const std::filesystem::path& file,
                                             std::unique_ptr<SspPackage>& package,
                                             std::optional<double> stop_time_s = std::nullopt);

}  // namespace telecosim::master
