#pragma once
/// @file
/// `telecosim identify`: options and the command (commissioning/ does the work).

#include <optional>
#include <string>
#include <vector>

namespace telecosim::cli {

struct IdentifyArguments {
  std::vector<std::string> logs;
  std::vector<std::string> held_out;
  std::vector<std::string> excitations;  ///< per log (fitting, then held-out): its scenario
  std::string params;                    ///< spec; empty = the default set on the excited axes
  std::string base;                      ///< prior parameter file
  std::string twin_fmu;
  std::string columns;  ///< column map (YAML), empty = none
  bool joint = false;
  int jobs = 0;
  std::optional<int> presearch;
  std::optional<int> starts;
  std::optional<int> iterations;
  std::optional<int> sweeps;
  std::optional<double> max_relative_error;
  std::optional<double> robust_scale;
  std::optional<double> horizon;
  std::optional<double> step;
  std::optional<unsigned> seed;
  std::string output_dir = "results/identify";
  std::string parameters_out;  ///< default <output_dir>/twin_identified.yaml
  std::string command_line;
};

/// The parameters identified when --params is not given (on the axes the
/// logs excite): speed, stiffnesses, friction levels, backlash.
inline constexpr const char* kDefaultIdentifySpec =
    "*.valve_flow,*.hydraulic_stiffness,*.stiffness,*.static_friction,*.coulomb_friction,"
    "*.viscous_friction,*.stribeck_speed,*.backlash_half_gap";

/// @return the process exit code.
int identify_command(const IdentifyArguments& args);

}  // namespace telecosim::cli
