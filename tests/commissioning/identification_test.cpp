#include "telecosim/commissioning/identification.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <unistd.h>

#include "telecosim/master/config.hpp"
#include "telecosim/master/csv_table.hpp"
#include "telecosim/master/execution.hpp"
#include "telecosim/master/system.hpp"

namespace {

namespace fs = std::filesystem;
namespace cm = telecosim::commissioning;
namespace ms = telecosim::master;
using telecosim::controller::kAxes;

const fs::path kSource = TELECOSIM_SOURCE_DIR;
const fs::path kBase = kSource / "plant/resources/telehandler.yaml";

fs::path scratch() {
  const fs::path d = fs::temp_directory_path() /
                     ("telecosim-identification-test-" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

/// Run an excitation scenario on the twin (optionally with another parameter
/// file) and return its log file.
fs::path make_log(const std::string& scenario, const fs::path& out,
                  const std::optional<fs::path>& parameter_file = {},
                  std::optional<double> stop_time_s = {}) {
  ms::Config config = ms::load_config(kSource / "examples/identification" / scenario);
  for (auto& c : config.components) {
    if (c.name == "ref") c.fmu = TELECOSIM_REFERENCE_FMU;
    if (c.name == "ctrl") c.fmu = TELECOSIM_JOINT_CONTROLLER_FMU;
    if (c.name == "plant") c.fmu = TELECOSIM_TELEHANDLER_TWIN_FMU;
  }
  if (parameter_file) ms::apply_override(config, "plant.parameter_file=" + parameter_file->string());
  if (stop_time_s) config.stop_time = ms::from_seconds(*stop_time_s);
  config.record.file = out;
  ms::System system(config);
  const ms::RunReport report = ms::run(system);
  EXPECT_TRUE(report.ok) << report.error;
  return out;
}

std::shared_ptr<const telecosim::fmu_import::Fmu> twin() {
  static auto fmu = telecosim::fmu_import::Fmu::load(TELECOSIM_TELEHANDLER_TWIN_FMU);
  return fmu;
}

TEST(Replay, ReproducesTheTwinsOwnLogExactly) {
  // Independent expectation: the closed-loop run recorded what the twin read
  // on its encoders; replaying the same commands open loop into the same
  // twin must read the same, bit for bit, on every row (alignment of
  // commands, initial state and payload events).
  const fs::path log_file = make_log("luff.yaml", scratch() / "luff_default.csv");
  const cm::MachineLog log = cm::read_machine_log(log_file);
  const cm::Replay r = cm::replay_log(twin(), log, kBase);
  for (std::size_t a = 0; a < kAxes.size(); ++a) {
    if (log.q[a].empty()) continue;
    ASSERT_EQ(r.q_encoder[a].size(), log.rows());
    for (std::size_t k = 0; k < log.rows(); ++k) {
      ASSERT_EQ(r.q_encoder[a][k], log.q[a][k]) << kAxes[a].name << " at t = " << log.time_s[k];
    }
  }
}

}  // namespace
