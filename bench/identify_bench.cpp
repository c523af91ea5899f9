/// @file
/// What `telecosim identify` spends its time on: one open-loop replay of a
/// log through telehandler_twin.fmu (instantiation included), per second of
/// log; with --params, a whole identification from the logs (its replays and
/// wall time, on every core). The logs are results CSVs of excitation
/// scenarios (default: run examples/identification/luff.yaml first;
/// scripts/commission.sh writes all seven through the CAN component).
///   build/default/bench/identify_bench [LOG.csv...] [--replays N] [--params SPEC]
///   e.g. identify_bench results/commission/logs/*.csv
///        --params '*.valve_flow,*.stiffness,*.coulomb_friction'

#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "telecosim/commissioning/identification.hpp"

int main(int argc, char** argv) {
  namespace cm = telecosim::commissioning;
  std::vector<std::string> log_files;
  std::string spec;
  int replays = 10;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--replays") == 0 && i + 1 < argc) {
      replays = std::stoi(argv[++i]);
    } else if (std::strcmp(argv[i], "--params") == 0 && i + 1 < argc) {
      spec = argv[++i];
    } else {
      log_files.emplace_back(argv[i]);
    }
  }
  if (log_files.empty())
    log_files.emplace_back(TELECOSIM_SOURCE_DIR "/results/identification/luff.csv");
  try {
    const std::filesystem::path parameters =
        TELECOSIM_SOURCE_DIR "/plant/resources/telehandler.yaml";
    std::vector<cm::MachineLog> logs;
    for (const auto& f : log_files) logs.push_back(cm::read_machine_log(f));
    const cm::MachineLog& log = logs.front();
    const auto twin = telecosim::fmu_import::Fmu::load(TELECOSIM_TELEHANDLER_TWIN_FMU);
    (void)cm::replay_log(twin, log, parameters);  // warm the caches
    const auto start = std::chrono::steady_clock::now();
    for (int r = 0; r < replays; ++r) (void)cm::replay_log(twin, log, parameters);
    const double s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / replays;
    std::printf("%s: %zu rows, %.0f s of log: %.3f s per replay (%.0f x real time, %.2f us/row)\n",
                log_files.front().c_str(), log.rows(), log.duration_s(), s, log.duration_s() / s,
                1e6 * s / static_cast<double>(log.rows()));
    if (!spec.empty()) {
      double seconds_of_log = 0;
      for (const auto& l : logs) seconds_of_log += l.duration_s();
      const cm::TwinParameterFile base(parameters);
      cm::IdentificationOptions options;
      options.twin_fmu = TELECOSIM_TELEHANDLER_TWIN_FMU;
      cm::Identifier identifier(base, base.parse_spec(spec), std::move(logs), {}, options);
      const cm::IdentificationResult r = identifier.run();
      std::size_t identified = 0;
      for (const auto& p : r.parameters) identified += p.identified ? 1 : 0;
      std::printf(
          "identify %s from %zu log(s), %.0f s of log: %zu replays in %.1f s (%zu of %zu "
          "identified)\n",
          spec.c_str(), log_files.size(), seconds_of_log, r.replays, r.wall_s, identified,
          r.parameters.size());
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "identify_bench: %s\n", e.what());
    return 1;
  }
  return 0;
}
