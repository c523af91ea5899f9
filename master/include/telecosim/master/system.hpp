#pragma once
/// @file
/// A config turned into loaded FMUs, instances and resolved connections: what
/// `telecosim validate` checks and `telecosim run` steps.

#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "telecosim/fmu_import/instance.hpp"
#include "telecosim/master/config.hpp"

namespace telecosim::master {

using fmi2::VariableType;

/// One variable of one component.
struct VariableRef {
  std::size_t component = 0;
  fmi2ValueReference vr = 0;
  VariableType type = VariableType::kReal;
  std::string name;  ///< "component.variable"
  std::string unit;
};

struct Connection {
  VariableRef from;
  VariableRef to;
  Origin origin;
};

/// A parameter or start value with its typed value.
struct Assignment {
  VariableRef variable;
  std::variant<double, int, bool, std::string> value;
  Origin origin;
};

/// A bus terminal on a bus: its component and the value references of its
/// FMI-LS-BUS members.
struct BusTerminalRef {
  std::size_t component = 0;
  std::string name;  ///< "component.terminal"
  std::uint32_t rx_data = 0;
  std::uint32_t rx_clock = 0;
  std::uint32_t tx_data = 0;
  std::uint32_t tx_clock = 0;
};

struct Bus {
  std::vector<BusTerminalRef> terminals;
  Origin origin;
};

struct Component {
  std::string name;
  std::shared_ptr<const fmu_import::Fmu> fmu;
  std::unique_ptr<fmu_import::Instance> instance;
  std::vector<Assignment> assignments;
};

/// Loaded FMUs shared by several Systems (trials run side by side): one
/// unpack and dlopen per file for all of them. Thread-safe.
class FmuLibrary {
 public:
  /// @throws fmu_import::FmuError as fmu_import::Fmu::load.
  [[nodiscard]] std::shared_ptr<const fmu_import::Fmu> load(
      const std::filesystem::path& file,
      fmu_import::Isolation isolation = fmu_import::Isolation::kInProcess);

 private:
  std::mutex mutex_;
  std::map<std::pair<std::filesystem::path, fmu_import::Isolation>,
           std::shared_ptr<const fmu_import::Fmu>>
      loaded_;
};

/// Move-only: owns the instances (index handles everywhere else).
class System {
 public:
  /// Load every FMU, instantiate, and resolve parameters, connections (with
  /// '*' patterns), event targets, recorded variables and metrics signals.
  /// @throws ConfigError naming the file and line, with "did you mean" for
  ///   unknown components and variables: a pattern matching nothing or
  ///   patterns whose sets differ, a connection into a non-input or between
  ///   different types, an input connected twice, an event on a connected or
  ///   non-Real input, an unparseable parameter value, a bus terminal the
  ///   FMU does not have (or an FMI 2.0 FMU on a bus).
  /// FMUs come from `library` when given (else each System loads its own).
  explicit System(const Config& config, FmuLibrary* library = nullptr);

  System(System&&) = default;
  System& operator=(System&&) = default;

  [[nodiscard]] const Config& config() const { return config_; }
  [[nodiscard]] std::vector<Component>& components() { return components_; }
  [[nodiscard]] const std::vector<Component>& components() const { return components_; }
  [[nodiscard]] const std::vector<Connection>& connections() const { return connections_; }
  /// Stepping order for Gauss-Seidel (indices into components()).
  [[nodiscard]] const std::vector<std::size_t>& order() const { return order_; }
  /// Non-fatal findings (e.g. a feedback loop broken Jacobi-style).
  [[nodiscard]] const std::vector<std::string>& warnings() const { return warnings_; }
  [[nodiscard]] const std::vector<VariableRef>& event_targets() const { return event_targets_; }
  [[nodiscard]] const std::vector<VariableRef>& recorded() const { return recorded_; }
  /// The config's buses, their terminals resolved (their components run
  /// with FMI 3.0 Event Mode).
  [[nodiscard]] const std::vector<Bus>& buses() const { return buses_; }

  /// "component.variable" -> reference. @throws ConfigError at `origin`.
  [[nodiscard]] VariableRef resolve(const std::string& full_name, const Origin& origin) const;

 private:
  void resolve_connections();
  void resolve_buses();
  void compute_order();
  std::vector<VariableRef> expand(const std::string& pattern, const Origin& origin,
                                  bool outputs_only, std::vector<std::string>* captures) const;

  Config config_;
  std::vector<Component> components_;
  std::vector<Connection> connections_;
  std::vector<std::size_t> order_;
  std::vector<std::string> warnings_;
  std::vector<VariableRef> event_targets_;
  std::vector<VariableRef> recorded_;
  std::vector<Bus> buses_;
};

}  // namespace telecosim::master
