#include "telecosim/commissioning/identification.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>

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
  const fs::path d =
      fs::temp_directory_path() / ("telecosim-identification-test-" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

/// This process's scratch directory goes when its tests are done.
class RemoveScratch : public ::testing::Environment {
 public:
  void TearDown() override { fs::remove_all(scratch()); }
};
[[maybe_unused]] ::testing::Environment* const kRemoveScratch =
    ::testing::AddGlobalTestEnvironment(new RemoveScratch);

/// Run an excitation scenario on the twin (optionally with another parameter
/// file) and return its log file.
fs::path make_log(const std::string& scenario, const fs::path& out,
                  const std::optional<fs::path>& parameter_file = {},
                  std::optional<double> stop_time_s = {},
                  const std::vector<std::string>& overrides = {}) {
  ms::Config config = ms::load_config(kSource / "examples/identification" / scenario);
  for (auto& c : config.components) {
    if (c.name == "ref") c.fmu = TELECOSIM_REFERENCE_FMU;
    if (c.name == "ctrl") c.fmu = TELECOSIM_JOINT_CONTROLLER_FMU;
    if (c.name == "plant") c.fmu = TELECOSIM_TELEHANDLER_TWIN_FMU;
  }
  if (parameter_file)
    ms::apply_override(config, "plant.parameter_file=" + parameter_file->string());
  if (stop_time_s) config.stop_time = ms::from_seconds(*stop_time_s);
  for (const std::string& o : overrides) ms::apply_override(config, o);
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
  // Under the sanitizers (a Debug build, 60x slower) the first 12 s: the
  // initial state and the big step; else all of it, the payload included.
  const std::optional<double> stop =
      std::getenv("TELECOSIM_SHORT_TESTS") ? std::optional<double>(12.0) : std::nullopt;
  const fs::path log_file = make_log("luff.yaml", scratch() / "luff_default.csv", {}, stop);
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

void write_text(const fs::path& file, const std::string& text) { std::ofstream(file) << text; }

/// The error of reading `csv` as a log (empty if it reads).
std::string log_error(const std::string& csv, const cm::ColumnMap& map = {},
                      std::optional<double> minimum = {}) {
  const fs::path f = scratch() / "bad.csv";
  write_text(f, csv);
  try {
    (void)cm::read_machine_log(f, map, minimum);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(MachineLog, BadLogsNameFileLineAndColumn) {
  const std::string header = "time [s],plant.q.luff [rad],ctrl.cmd.luff [1]\n";
  EXPECT_EQ(log_error(header + "0,0.3,0\n0.01,0.3,0.1\n"), "");
  EXPECT_THAT(log_error("t,plant.q.luff,ctrl.cmd.luff\n0,0.3,0\n0.01,0.3,0\n"),
              testing::HasSubstr("bad.csv: no time column"));
  EXPECT_THAT(log_error("time,plant.q.luff\n0,0.3\n0.01,0.3\n"),
              testing::HasSubstr("q.luff is logged but cmd.luff is not"));
  EXPECT_THAT(log_error(header + "0,0.3,0\n0.01,nan,0\n"),
              testing::HasSubstr("bad.csv:3: column 'plant.q.luff': nan is not finite"));
  EXPECT_THAT(log_error(header + "0,0.3,0\n0.01,abc,0\n"),
              testing::HasSubstr("bad.csv:3: column 'plant.q.luff': 'abc' is not a number"));
  EXPECT_THAT(log_error(header + "0,0.3,0\n0.01,0.3,0\n0.005,0.3,0\n"),
              testing::HasSubstr("bad.csv:4: time 0.005000 s does not increase"));
  EXPECT_THAT(log_error(header + "0,0.3,0\n0.01,0.3,0\n0.03,0.3,0\n"),
              testing::HasSubstr("bad.csv:4: time step 0.020000 s differs from the first"));
  EXPECT_THAT(log_error(header + "0,0.3,0\n"), testing::HasSubstr("needs at least two rows"));
  EXPECT_THAT(log_error(header + "0,0.3,0\n0.01,0.3,0\n", {}, 12.0),
              testing::HasSubstr("bad.csv:3: the log ends at 0.010000 s, shorter than its "
                                 "excitation (12.000000 s)"));
  EXPECT_THAT(log_error("time [s],plant.q.luff [deg],ctrl.cmd.luff\n0,17,0\n0.01,17,0\n"),
              testing::HasSubstr("column 'plant.q.luff' is in deg, the twin's q.luff is in rad"));
  EXPECT_THAT(log_error("time,a.q.luff,b.q.luff,ctrl.cmd.luff\n0,0.3,0.3,0\n0.01,0.3,0.3,0\n"),
              testing::HasSubstr("columns 'a.q.luff' and 'b.q.luff' both match q.luff"));
  EXPECT_THAT(log_error("time,plant.q.luff,ctrl.cmd.luff\n0,0.3\n"),
              testing::HasSubstr("bad.csv:2: expected 3 values"));
}

TEST(MachineLog, AColumnMapConvertsAForeignLog) {
  // A logger in ms and degrees with its own names; the map's unit is checked
  // against the header's.
  const fs::path map_file = scratch() / "map.yaml";
  write_text(map_file,
             "time: {column: t, scale: 0.001, unit: ms}\n"
             "q.luff: {column: boom, scale: 0.017453292519943295, unit: deg}\n"
             "cmd.luff: {column: valve, scale: 0.01}\n");
  const cm::ColumnMap map = cm::load_column_map(map_file);
  const fs::path f = scratch() / "foreign.csv";
  write_text(f, "t [ms],boom [deg],valve [%]\n0,18,0\n10,18,50\n20,18.5,-100\n");
  const cm::MachineLog log = cm::read_machine_log(f, map);
  EXPECT_DOUBLE_EQ(log.step_s, 0.01);
  EXPECT_DOUBLE_EQ(log.q[1][2], 18.5 * 3.14159265358979323846 / 180);
  EXPECT_DOUBLE_EQ(log.cmd[1][1], 0.5);
  EXPECT_DOUBLE_EQ(log.cmd[1][2], -1.0);
  write_text(f, "t [s],boom [deg],valve\n0,18,0\n10,18,50\n");
  EXPECT_THAT(log_error("t [s],boom [deg],valve\n0,18,0\n10,18,50\n", map),
              testing::HasSubstr("column 't' is in s but " + map_file.string() + " says ms"));
  write_text(map_file, "q.lufff: boom\n");
  EXPECT_THROW((void)cm::load_column_map(map_file), std::exception);
}

TEST(TwinParameterFile, FreesNamedParametersAndRewritesOnlyTheirValues) {
  const cm::TwinParameterFile file(kBase);
  const auto p = file.parse_spec(
      "luff.valve_flow, *.backlash_half_gap=0.001:0.01, "
      "extension.coulomb_friction, hydraulics.power_limit_W");
  ASSERT_EQ(p.size(), 5u);  // slew and basket have a backlash
  EXPECT_EQ(p[0].key, "valve_flow_m3_s");
  EXPECT_DOUBLE_EQ(p[0].prior, 3.0e-3);
  EXPECT_DOUBLE_EQ(p[0].lower, 1.5e-3);
  EXPECT_EQ(p[1].name, "slew.backlash_half_gap");
  EXPECT_EQ(p[2].name, "basket.backlash_half_gap");
  EXPECT_DOUBLE_EQ(p[2].upper, 0.01);
  EXPECT_EQ(p[3].key, "coulomb_friction_N");  // a prismatic axis
  EXPECT_EQ(p[4].key, "power_limit_W");
  // Every other line is kept, comments included.
  const std::string text = file.text_with(p, {3.5e-3, 0.0025, 0.004, 4100, 38000});
  std::ifstream in(kBase);
  std::stringstream original;
  original << in.rdbuf();
  std::istringstream a(original.str()), b(text);
  int changed = 0;
  for (std::string x, y; std::getline(a, x) && std::getline(b, y);) {
    if (x != y) {
      ++changed;
      if (const std::size_t c = x.find('#'); c != std::string::npos) {
        EXPECT_TRUE(y.ends_with(x.substr(c))) << y;  // the comment stays
      }
    }
  }
  EXPECT_EQ(changed, 5);
  EXPECT_NE(text.find("    valve_flow_m3_s: 0.0035            # 180 L/min"), std::string::npos);
  for (const char* bad : {"luff.valvee_flow", "boom.valve_flow", "luff.backlash_half_gap",
                          "luff.valve_flow=0.004:0.005", "luff.valve_flow,luff.valve_flow",
                          "valve_flow", "fork.stribeck_speed"}) {
    EXPECT_THROW((void)file.parse_spec(bad), std::invalid_argument) << bad;
  }
}

/// A copy of the default parameter file with some luff values scaled.
fs::path hidden_parameters(const std::vector<std::pair<std::string, double>>& factors) {
  const cm::TwinParameterFile base(kBase);
  std::string spec;
  for (const auto& [name, _] : factors) spec += (spec.empty() ? "" : ",") + name;
  const auto p = base.parse_spec(spec);
  std::vector<double> values;
  for (std::size_t i = 0; i < p.size(); ++i) values.push_back(p[i].prior * factors[i].second);
  const fs::path out = scratch() / "hidden.yaml";
  write_text(out, base.text_with(p, values));
  return out;
}

/// Add Gaussian noise to a log's q.<axis> column (the sensor on top of the
/// encoder's quantisation).
void add_noise(const fs::path& file, const std::string& axis, double sigma) {
  ms::CsvTable t = ms::read_csv(file);
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0, sigma);
  for (double& v : t.columns[t.index("plant.q." + axis)]) v += noise(rng);
  std::ofstream out(file);
  out.precision(17);
  for (std::size_t c = 0; c < t.names.size(); ++c) {
    out << (c ? "," : "") << t.names[c] << (t.units[c].empty() ? "" : " [" + t.units[c] + "]");
  }
  out << "\n";
  for (std::size_t k = 0; k < t.rows(); ++k) {
    for (std::size_t c = 0; c < t.names.size(); ++c) out << (c ? "," : "") << t.columns[c][k];
    out << "\n";
  }
}

TEST(Identification, RecoversTheHiddenSpeedAndFlagsWhatTheLogCannotTell) {
  // Ground truth: the log comes from a twin whose luff differs from the
  // prior file by +20 % valve flow, -25 % stiffness and -20 % Coulomb
  // friction (the free parameters), read by its 1e-4 rad encoder plus
  // 2e-4 rad of sensor noise.
  // Under the sanitizers (60x slower): the speed alone, from the first 8 s
  // (the big step), with a short search.
  const bool short_run = std::getenv("TELECOSIM_SHORT_TESTS") != nullptr;
  std::vector<std::pair<std::string, double>> hidden_factors{{"luff.valve_flow", 1.2}};
  if (!short_run) {
    hidden_factors.push_back({"luff.stiffness", 0.75});
    hidden_factors.push_back({"luff.coulomb_friction", 0.8});
  }
  const fs::path hidden = hidden_parameters(hidden_factors);
  const std::optional<double> stop = short_run ? std::optional<double>(8.0) : std::nullopt;
  const fs::path fit_log = make_log("luff.yaml", scratch() / "fit.csv", hidden, stop);
  add_noise(fit_log, "luff", 2e-4);
  // Held out: the whole sequence 0.05 rad higher (the gains file would
  // override a loop gain given as a parameter), so other commands.
  const fs::path held_log =
      make_log("luff.yaml", scratch() / "held.csv", hidden, stop, {"ref.signal.luff.offset=0.05"});
  cm::IdentificationOptions options;
  options.twin_fmu = TELECOSIM_TELEHANDLER_TWIN_FMU;
  options.jobs = 2;
  options.presearch = short_run ? 0 : 8;
  options.starts = short_run ? 1 : 2;
  options.max_iterations = short_run ? 5 : 30;
  const cm::TwinParameterFile base(kBase);
  std::vector<std::string> names;
  std::string spec;
  for (const auto& [name, _] : hidden_factors) {
    names.push_back(name);
    spec += (spec.empty() ? "" : ",") + name;
  }
  const std::vector<double> truth{3.0e-3 * 1.2, 2.0e8 * 0.75, 20000 * 0.8};
  cm::Identifier identifier(base, base.parse_spec(spec), {cm::read_machine_log(fit_log)},
                            {cm::read_machine_log(held_log)}, options);
  const cm::IdentificationResult r = identifier.run();
  ASSERT_EQ(r.parameters.size(), names.size());
  // The speed: identified, to what the log can tell: a speed over a stroke
  // read by a 1e-4 rad encoder is known to about a count over the stroke
  // (the 2e-4 rad of white noise averages out over the samples); three of
  // those.
  const ms::CsvTable logged = ms::read_csv(fit_log);
  const auto& q = logged.column("plant.q.luff");
  const double stroke =
      *std::max_element(q.begin(), q.end()) - *std::min_element(q.begin(), q.end());
  EXPECT_TRUE(r.parameters[0].identified) << r.parameters[0].note;
  EXPECT_LE(std::abs(std::log(r.parameters[0].value / truth[0])), 3 * 1e-4 / stroke) << stroke;
  // Honesty: whatever is called identified is within 3 sigma of the truth
  // (sigma with the cost's roughness: without it, stiffness and friction
  // came out 10 sigma off), and within the 5 % a user asks for; whatever is
  // not keeps its prior.
  for (std::size_t i = 0; i < r.parameters.size(); ++i) {
    const auto& p = r.parameters[i];
    if (p.identified) {
      EXPECT_LE(std::abs(std::log(p.value / truth[i])), 3 * p.relative_error) << names[i];
      EXPECT_LE(std::abs(std::log(p.value / truth[i])), 0.05) << names[i];
    } else {
      EXPECT_EQ(p.value, p.parameter.prior) << names[i];
    }
  }
  // The identified twin explains the held-out log at least 5x better.
  for (const cm::AxisFit& f : r.fits) {
    EXPECT_EQ(f.axis, 1u);
    EXPECT_LT(f.nrmse_after * 5, f.nrmse_before) << f.log << (f.held_out ? " held out" : "");
  }
}

}  // namespace
