/// @file
/// What `telecosim identify` spends its time on: one open-loop replay of a
/// log through telehandler_twin.fmu (instantiation included), per second of
/// log. The log is a results CSV of an excitation scenario (default: run
/// examples/identification/luff.yaml first).
///   build/default/bench/identify_bench [LOG.csv] [--replays N]

#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>

#include "telecosim/commissioning/identification.hpp"

int main(int argc, char** argv) {
  namespace cm = telecosim::commissioning;
  std::string log_file = TELECOSIM_SOURCE_DIR "/results/identification/luff.csv";
  int replays = 10;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--replays") == 0 && i + 1 < argc) {
      replays = std::stoi(argv[++i]);
    } else {
      log_file = argv[i];
    }
  }
  try {
    const cm::MachineLog log = cm::read_machine_log(log_file);
    const auto twin = telecosim::fmu_import::Fmu::load(TELECOSIM_TELEHANDLER_TWIN_FMU);
    const std::filesystem::path parameters =
        TELECOSIM_SOURCE_DIR "/plant/resources/telehandler.yaml";
    (void)cm::replay_log(twin, log, parameters);  // warm the caches
    const auto start = std::chrono::steady_clock::now();
    for (int r = 0; r < replays; ++r) (void)cm::replay_log(twin, log, parameters);
    const double s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / replays;
    std::printf("%s: %zu rows, %.0f s of log: %.3f s per replay (%.0f x real time, %.2f us/row)\n",
                log_file.c_str(), log.rows(), log.duration_s(), s, log.duration_s() / s,
                1e6 * s / static_cast<double>(log.rows()));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "identify_bench: %s\n", e.what());
    return 1;
  }
  return 0;
}
