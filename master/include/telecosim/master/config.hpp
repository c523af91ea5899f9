#pragma once
/// @file
/// The YAML description of one co-simulation run (schema in docs/config.md).

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "telecosim/fmu_import/fmu.hpp"
#include "telecosim/master/sim_time.hpp"

namespace telecosim::master {

/// Where something was written, for messages ("file:line").
struct Origin {
  std::filesystem::path file;
  std::size_t line = 0;
  /// "file:line", or "file" alone where no line applies (line 0).
  [[nodiscard]] std::string str() const {
    return line == 0 ? file.string() : file.string() + ":" + std::to_string(line);
  }
};

/// A configuration error: the message starts with "file:line: ".
class ConfigError : public std::runtime_error {
 public:
  ConfigError(const Origin& origin, const std::string& what)
      : std::runtime_error(origin.str() + ": " + what) {}
};

enum class Algorithm { kGaussSeidel, kJacobi };

struct ParameterValue {
  std::string name;
  std::string text;  ///< YAML scalar text, typed when the FMU is known
  Origin origin;
};

struct ComponentConfig {
  std::string name;
  std::filesystem::path fmu;  ///< absolute
  std::vector<ParameterValue> parameters;
  /// `isolation: process` runs the FMU in a host process of its own.
  fmu_import::Isolation isolation = fmu_import::Isolation::kInProcess;
  double call_timeout_s = 60;  ///< under process isolation, per fmi2 call
  Origin origin;
};

struct ConnectionConfig {
  std::string from;  ///< "component.variable", may contain '*'
  std::string to;
  Origin origin;
};

/// A timed change of an input: set (a step), ramp (to a value over a
/// duration) or impulse (a rectangular pulse of given amplitude and width).
struct EventConfig {
  enum class Kind { kSet, kRamp, kImpulse };
  Kind kind = Kind::kSet;
  std::string variable;  ///< "component.variable"
  SimDuration time{0};
  double value = 0;         ///< set: the value; ramp: the final value; impulse: amplitude
  SimDuration duration{0};  ///< ramp duration / impulse width
  Origin origin;
};

/// An FMI-LS-BUS bus in direct communication (no bus simulation FMU): the
/// bus terminals it joins, each "component.terminal". What one terminal
/// sends, every other receives, at the bus point after the last of them
/// stepped (docs/config.md, "buses").
struct BusConfig {
  std::vector<std::string> terminals;
  Origin origin;
};

struct RecordConfig {
  std::filesystem::path file;          ///< empty: no recording
  std::vector<std::string> variables;  ///< patterns; empty = every output
  int decimation = 1;
  Origin origin;
};

struct MetricsConfig {
  std::string name;
  std::string reference;
  std::string measured;
  std::string command;    ///< optional
  std::string saturated;  ///< optional
  double settling_band = 0.02;
  Origin origin;
};

/// Optional `comparison` section: how `telecosim compare` labels this
/// scenario and the paper's normalised values to print beside ours.
struct ComparisonConfig {
  std::string title;
  std::string controller = "ctrl";      ///< the component whose `algorithm` is switched
  std::map<std::string, double> paper;  ///< algorithm -> the paper's Table 2 value
};

struct Config {
  std::filesystem::path file;
  SimDuration start_time{0};
  SimDuration stop_time{0};
  SimDuration step_size{0};
  Algorithm algorithm = Algorithm::kGaussSeidel;
  std::vector<std::string> order;  ///< optional Gauss-Seidel order
  Origin simulation_origin;
  std::vector<ComponentConfig> components;
  std::vector<ConnectionConfig> connections;
  std::vector<EventConfig> events;
  std::vector<BusConfig> buses;
  RecordConfig record;
  std::vector<MetricsConfig> metrics;
  ComparisonConfig comparison;
};

/// Read and check a config file: YAML syntax, known keys (unknown ones are
/// errors listing the valid keys), types, step > 0, stop > start, unique
/// component names. Paths resolve relative to the file; ${VAR} and $VAR in
/// strings expand from the environment (an unset variable is an error).
/// Nothing is loaded: FMU files are only checked to exist.
/// @throws ConfigError naming file and line.
[[nodiscard]] Config load_config(const std::filesystem::path& file);

/// Apply `--set comp.var=value` to the parameters.
/// @throws std::invalid_argument for a malformed assignment or unknown component.
void apply_override(Config& config, const std::string& assignment);

}  // namespace telecosim::master
