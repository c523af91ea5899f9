#pragma once
/// @file
/// Everything that parameterises a joint controller, and the YAML gains file
/// that can set it.

#include <array>
#include <filesystem>
#include <string_view>
#include <utility>
#include <vector>

#include "telecosim/controller/axes.hpp"
#include "telecosim/controller/flow_sharing.hpp"
#include "telecosim/controller/fopid_p.hpp"
#include "telecosim/controller/pid.hpp"

namespace telecosim::controller {

/// kFullCommand: the full-command follower (full_command.hpp), the bound
/// tuned controllers are measured against, not a law to commission with.
enum class Algorithm { kPid, kFopidP, kFullCommand };
[[nodiscard]] std::string_view to_string(Algorithm algorithm);
/// @throws std::invalid_argument listing the valid names.
[[nodiscard]] Algorithm parse_algorithm(std::string_view name);

/// Per axis, the largest command magnitude one algorithm may give: the u_max
/// of eq. 9 as part of its gains (ros2_control's u_clamp). It narrows the
/// axis's [output_min, output_max] to [-u_max, u_max], never widens it.
/// Functions that move together share one pump: a clamped axis leaves flow
/// to the others (docs/controllers.md).
using CommandClamps = std::array<double, kAxisCount>;
inline constexpr CommandClamps kNoClamp{1, 1, 1, 1, 1, 1, 1};
static_assert(kAxisCount == 7, "kNoClamp lists one value per axis");

struct ControllerConfig {
  Algorithm algorithm = Algorithm::kFopidP;
  LoopSettings settings;
  std::array<PidGains, kAxisCount> pid{};
  std::array<FopidGains, kAxisCount> fopid{};
  CommandClamps pid_u_max = kNoClamp;
  CommandClamps fopid_u_max = kNoClamp;
  /// The pump's share-out among the commands (flow_sharing.hpp): one rated
  /// flow and one priority per axis; budget 0 = off.
  FlowSharing flow{0, std::vector<double>(kAxisCount, 0.0), std::vector<int>(kAxisCount, 1)};
};

/// [output_min, output_max] narrowed to [-u_max, u_max].
/// @throws std::invalid_argument for u_max <= 0 or not finite.
[[nodiscard]] std::pair<double, double> clamp_output_range(double output_min, double output_max,
                                                           double u_max);

/// Override `config` with a gains file:
///   algorithm: fopid_p                 # or pid
///   settings:                          # any LoopSettings field, by name
///     derivative_filter_time_constant_s: 0.02
///     anti_windup: back_calculation
///     fractional_method: oustaloup
///     memory_length: 1000
///   pid:
///     default: {kp: 1.0, ki: 3.0, kd: 0.0737}   # every axis
///     luff: {kp: 1.2}                            # one axis, after default
///     slew: {kp: 3, u_max: 0.5}                  # u_max: the command clamp
///     basket: {integral_dead_band: 0.002}        # the integrator's dead zone [rad]
///   fopid_p:
///     default: {kp: 5.98, ki: 4.38, kd: 0.088, lambda: 1.03, mu: 1.47, kpred: 0.5}
///   flow_sharing:                      # both algorithms
///     budget_m3_s: 3.333e-3            # 0 = off
///     axes:
///       extension: {priority: 2, rated_flow_m3_s: 2e-3}
/// Keys not given keep their value.
/// @throws std::runtime_error naming the file and line of an unknown key
///   (listing the valid ones), a value of the wrong type or out of range, or a
///   malformed file.
void apply_gains_file(const std::filesystem::path& file, ControllerConfig& config);

/// The same from gains YAML text; errors name `origin` as the file.
void apply_gains_text(const std::string& text, const std::filesystem::path& origin,
                      ControllerConfig& config);

}  // namespace telecosim::controller
