#pragma once
/// @file
/// Everything that parameterises a joint controller, and the YAML gains file
/// that can set it.

#include <array>
#include <filesystem>
#include <string_view>

#include "telecosim/controller/axes.hpp"
#include "telecosim/controller/fopid_p.hpp"
#include "telecosim/controller/pid.hpp"

namespace telecosim::controller {

/// kFullCommand: the full-command follower (full_command.hpp), the bound
/// tuned controllers are measured against, not a law to commission with.
enum class Algorithm { kPid, kFopidP, kFullCommand };
[[nodiscard]] std::string_view to_string(Algorithm algorithm);
/// @throws std::invalid_argument listing the valid names.
[[nodiscard]] Algorithm parse_algorithm(std::string_view name);

struct ControllerConfig {
  Algorithm algorithm = Algorithm::kFopidP;
  LoopSettings settings;
  std::array<PidGains, kAxisCount> pid{};
  std::array<FopidGains, kAxisCount> fopid{};
};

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
///   fopid_p:
///     default: {kp: 5.98, ki: 4.38, kd: 0.088, lambda: 1.03, mu: 1.47, kpred: 0.5}
/// Keys not given keep their value.
/// @throws std::runtime_error naming the file and line of an unknown key
///   (listing the valid ones), a value of the wrong type, or a malformed file.
void apply_gains_file(const std::filesystem::path& file, ControllerConfig& config);

}  // namespace telecosim::controller
