#pragma once
/// @file
/// The twin's parameter file (plant/resources/telehandler.yaml) as
/// `telecosim identify` sees it: named numeric parameters that can be freed
/// with bounds, and the same file rewritten with new values, comments and
/// layout kept, so the result loads as the twin's `parameter_file`.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace telecosim::commissioning {

struct FreeParameter {
  std::string name;                 ///< "slew.valve_flow", "hydraulics.power_limit_W"
  std::optional<std::size_t> axis;  ///< controller::kAxes index; nullopt: the circuit's
  std::string key;                  ///< the file's key, with its unit ("valve_flow_m3_s")
  double prior = 0;                 ///< the file's value
  double lower = 0;
  double upper = 0;
  std::size_t line = 0;  ///< where the value is in the file (0-based line and column)
  std::size_t column = 0;
};

class TwinParameterFile {
 public:
  /// @throws std::runtime_error naming the file (cannot read, YAML syntax).
  explicit TwinParameterFile(const std::filesystem::path& file);

  [[nodiscard]] const std::filesystem::path& file() const { return file_; }

  /// Free parameters from a comma-separated spec. Each item is
  /// `AXIS.QUANTITY` (the quantity without its unit, e.g. slew.coulomb_friction),
  /// `*.QUANTITY` (every axis whose entry has it) or `hydraulics.KEY`,
  /// optionally `=LOWER:UPPER` in the parameter's unit; the default bounds
  /// are [prior / 2, 2 prior].
  /// @throws std::invalid_argument naming the item: unknown axis or
  ///         quantity, a quantity the axis's entry does not have, a
  ///         non-positive prior, bounds that do not hold the prior, a
  ///         parameter named twice.
  [[nodiscard]] std::vector<FreeParameter> parse_spec(const std::string& spec) const;

  /// The file's text with `values[i]` for `parameters[i]` (as parse_spec
  /// returned them). Thread-safe.
  [[nodiscard]] std::string text_with(const std::vector<FreeParameter>& parameters,
                                      const std::vector<double>& values) const;

 private:
  /// Fills `p`'s prior, line and column from the file; false if it has none.
  bool locate(FreeParameter& p) const;

  std::filesystem::path file_;
  std::vector<std::string> lines_;
  std::string text_;
};

}  // namespace telecosim::commissioning
