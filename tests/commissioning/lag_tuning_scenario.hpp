#pragma once
/// @file
/// A tuning problem with a known optimum, shared by the tuning and CLI tests:
/// a P loop on a first-order lag, scored by IAE + 0.3 x the command's total
/// variation (IAE falls and the total variation grows with K_p).

#include <filesystem>
#include <fstream>
#include <string>

namespace telecosim::test {

constexpr double kTau = 0.4, kStep = 0.3, kStepTime = 0.505, kH = 0.01, kStop = 6.0;
constexpr double kWeight = 0.3;  // on the command's total variation

/// The scenario file, with `tuning` appended.
inline std::filesystem::path lag_scenario(const std::string& name, const std::string& tuning) {
  const std::filesystem::path file = std::filesystem::temp_directory_path() / name;
  std::ofstream(file)
      << "simulation: {stop_time_s: 6, step_size_s: 0.01, order: [ref, plant, ctrl]}\n"
         "components:\n"
         "  ref:\n"
         "    fmu: " TELECOSIM_REFERENCE_FMU
         "\n"
         "    parameters: {signal.luff.kind: step, signal.luff.amplitude: 0.3,\n"
         "                 signal.luff.start_time_s: 0.505}\n"
         "  ctrl:\n"
         "    fmu: " TELECOSIM_JOINT_CONTROLLER_FMU
         "\n"
         "    parameters: {algorithm: pid, pid.ki.luff: 0, pid.kd.luff: 0}\n"
         "  plant:\n"
         "    fmu: " TELECOSIM_FIRST_ORDER_LAG_FMU
         "\n"
         "    parameters: {tau_s: 0.4}\n"
         "connections:\n"
         "  - ref.ref.luff -> ctrl.ref.luff\n"
         "  - ctrl.cmd.luff -> plant.u\n"
         "  - plant.y -> ctrl.q.luff\n"
         "metrics:\n"
         "  - {name: luff, reference: ref.ref.luff, measured: plant.y}\n"
      << tuning;
  return file;
}

inline const std::string kTuning =
    "tuning:\n"
    "  algorithm: pid\n"
    "  axes: [luff]\n"
    "  free: {kp: {low: 0.1, high: 3.0}}\n"
    "  objective:\n"
    "    weights: {iae: 1, total_variation: 0.3, limit_cycle: 0}\n"
    "    error_floor: 1.0\n"
    "  randomisation: {trials: 1, draw: [], shift: [], scale: {}}\n"
    "  optimiser: {generations: 15, population: 6, local_evaluations: 40}\n"
    "  held_out: {trials: 2}\n";

}  // namespace telecosim::test
