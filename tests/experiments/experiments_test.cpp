// The examples of the paper's experiments run on the twin, and their results
// have the properties the experiments are about (not numbers copied from a
// run). TELECOSIM_SHORT_TESTS=1 (the asan preset) shortens the long ones.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>

#include "../text_file_util.hpp"
#include "telecosim/master/csv_table.hpp"
#include "telecosim/master/execution.hpp"

namespace telecosim::master {
namespace {

namespace fs = std::filesystem;

bool short_tests() {
  const char* v = std::getenv("TELECOSIM_SHORT_TESTS");
  return v != nullptr && std::string(v) == "1";
}

CsvTable run_example(const std::string& name, const std::string& algorithm, double stop_s,
                     const std::vector<std::string>& overrides = {}) {
  Config config = load_config(fs::path(TELECOSIM_EXAMPLES_DIR) / name);
  apply_override(config, "ctrl.algorithm=" + algorithm);
  for (const std::string& o : overrides) apply_override(config, o);
  config.stop_time = from_seconds(stop_s);
  config.record.file =
      fs::temp_directory_path() / ("telecosim-exp-" + std::to_string(::getpid()) + "-" + algorithm +
                                   "-" + std::to_string(overrides.size()) + name + ".csv");
  config.record.variables = {"ref.ref.*", "plant.q.*"};
  config.record.decimation = 1;
  config.metrics.clear();
  System system(config);
  const RunReport report = run(system);
  EXPECT_TRUE(report.ok) << report.error;
  CsvTable table = read_csv(config.record.file);
  fs::remove(config.record.file);
  return table;
}

/// max |ref - q| of `axis` over times in [from, to].
double worst_error(const CsvTable& t, const std::string& axis, double from, double to) {
  const auto& time = t.column("time");
  const auto& r = t.column("ref.ref." + axis);
  const auto& q = t.column("plant.q." + axis);
  double worst = 0;
  for (std::size_t k = 0; k < time.size(); ++k) {
    if (time[k] >= from && time[k] <= to) worst = std::max(worst, std::abs(r[k] - q[k]));
  }
  return worst;
}

class Experiments : public ::testing::TestWithParam<std::string> {};

TEST_P(Experiments, StepResponsesAreStableAndSettleNearTheSetPoint) {
  // Steps at 1 s: slew 0.2 rad, luff 0.1 rad, extension 1 m, fork 0.1 rad.
  const double stop = short_tests() ? 20.0 : 40.0;
  const CsvTable t = run_example("step_response.yaml", GetParam(), stop);
  for (const auto& [axis, step] : std::vector<std::pair<std::string, double>>{
           {"slew", 0.2}, {"luff", 0.1}, {"extension", 1.0}, {"fork", 0.1}}) {
    // Bounded: never more than twice the step away (no divergence).
    EXPECT_LT(worst_error(t, axis, 0, stop), 2 * step) << axis;
    if (!short_tests()) {
      // In the last 5 s within 30 % of the step: a limit cycle (backlash)
      // or a slow integral tail is allowed, divergence is not.
      EXPECT_LT(worst_error(t, axis, stop - 5, stop), 0.3 * step) << axis;
    }
  }
}

TEST_P(Experiments, TheDisturbanceIsRejected) {
  // Impulse on the luff at 2 s for 0.3 s; holding 0.3 rad.
  const CsvTable t = run_example("disturbance.yaml", GetParam(), 30.0);
  const double peak = worst_error(t, "luff", 2.0, 4.0);
  EXPECT_GT(peak, 1e-3);  // it does hit
  // The error is still falling 23 s later; the FOPID-P has it back under
  // 30 % of its peak. (The Table 1 PID is lightly damped on the slow luff and
  // on the load-sensing hydraulics takes longer, docs/experiments.md.)
  if (std::string(GetParam()) == "fopid_p") {
    EXPECT_LT(worst_error(t, "luff", 25.0, 30.0), 0.3 * peak);
  }
  EXPECT_LT(worst_error(t, "luff", 25.0, 30.0), worst_error(t, "luff", 8.0, 12.0));
}

TEST_P(Experiments, PickAndPlaceReachesEveryWaypoint) {
  // The waypoints of trajectories/pick_and_place.yaml that end a hold: at
  // each, every axis is close to the point during the hold that follows.
  struct Hold {
    double from, to;
  };
  std::vector<Hold> holds{{40, 90}, {200, 290}, {370, 430}, {500, 530}, {580, 600}};
  const double stop = short_tests() ? 300.0 : 600.0;
  const CsvTable t = run_example("pick_and_place.yaml", GetParam(), stop);
  const std::vector<std::pair<std::string, double>> axes{{"slew", 0.05},     {"luff", 0.05},
                                                         {"extension", 0.1}, {"fork", 0.05},
                                                         {"basket", 0.05},   {"winch", 0.1}};
  for (const Hold& h : holds) {
    if (h.to > stop) continue;
    for (const auto& [axis, tolerance] : axes) {
      // Within the tolerance somewhere in the hold window (the trajectory's
      // segment ends at h.from; the axis has until h.to to get there).
      const auto& time = t.column("time");
      const auto& r = t.column("ref.ref." + axis);
      const auto& q = t.column("plant.q." + axis);
      double best = 1e9;
      for (std::size_t k = 0; k < time.size(); ++k) {
        if (time[k] >= h.from && time[k] <= h.to) best = std::min(best, std::abs(r[k] - q[k]));
      }
      EXPECT_LT(best, tolerance) << axis << " in [" << h.from << ", " << h.to << "]";
    }
  }
}

/// The shipped twin parameters with `integration: reference` (Simbody's own
/// realisation every physics step), in a temporary file.
fs::path reference_parameters() {
  const fs::path path =
      fs::temp_directory_path() / ("telecosim-reference-" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(path) << test::with_line_replaced(TELECOSIM_TELEHANDLER_PARAMETERS,
                                                  "integration: fast", "integration: reference");
  return path;
}

bool has(const CsvTable& t, const std::string& name) {
  return std::find(t.names.begin(), t.names.end(), name) != t.names.end();
}

/// IAE summed over the recorded axes.
double iae(const CsvTable& t) {
  double sum = 0;
  const auto& time = t.column("time");
  for (const char* axis : {"slew", "luff", "extension", "fork", "basket", "crane", "winch"}) {
    if (!has(t, std::string("plant.q.") + axis)) continue;
    const auto& r = t.column(std::string("ref.ref.") + axis);
    const auto& q = t.column(std::string("plant.q.") + axis);
    for (std::size_t k = 1; k < time.size(); ++k) {
      sum += std::abs(r[k] - q[k]) * (time[k] - time[k - 1]);
    }
  }
  return sum;
}

TEST_P(Experiments, TheFastTwinAgreesWithTheReferenceIntegration) {
  // Encoder counts of telehandler.yaml.
  const std::map<std::string, double> counts{
      {"slew", 9.587e-5},   {"luff", 1e-4},  {"extension", 1e-3}, {"fork", 1e-4},
      {"basket", 1.534e-3}, {"crane", 1e-4}, {"winch", 1e-3}};
  const fs::path reference = reference_parameters();
  const std::string use_reference = "plant.parameter_file=" + reference.string();
  // Table 2's scenarios, whole, on the axes each one moves and scores. The
  // loops see the same int8 drive and encoder counts; the held mass matrix
  // moves a reading by a count now and then and the loop carries it on:
  // measured at most 10 counts (the fork, FOPID-P step response), and the
  // IAE within 0.3 %. (Axes a scenario only holds drift further, up to 47
  // counts of the slew in the disturbance run: the phase of a backlash
  // limit cycle follows any difference, docs/performance.md.)
  struct Scenario {
    std::string file;
    double stop;
    std::vector<std::string> axes;
  };
  for (const Scenario& sc :
       std::vector<Scenario>{{"step_response.yaml", 12.0, {"slew", "luff", "extension", "fork"}},
                             {"disturbance.yaml", 30.0, {"luff"}},
                             {"variable_setpoint.yaml", 25.0, {"luff", "extension"}}}) {
    const CsvTable fast = run_example(sc.file, GetParam(), sc.stop);
    const CsvTable ref = run_example(sc.file, GetParam(), sc.stop, {use_reference});
    ASSERT_EQ(fast.rows(), ref.rows());
    for (const std::string& axis : sc.axes) {
      const auto& x = fast.column("plant.q." + axis);
      const auto& y = ref.column("plant.q." + axis);
      double worst = 0;
      for (std::size_t k = 0; k < x.size(); ++k) worst = std::max(worst, std::abs(x[k] - y[k]));
      EXPECT_LE(worst, 12 * counts.at(axis)) << sc.file << " " << axis;
    }
    EXPECT_NEAR(iae(fast), iae(ref), 0.01 * iae(ref)) << sc.file;
  }
  // The 600 s pick-and-place: a difference at the rounding level (the fast
  // path with a fresh mass matrix every step, whose equations are Simbody's
  // to 1e-10, diverges as much) grows through the int8 drive and stick-slip
  // into millimetres after a minute, so compare what the run is for: its
  // IAE (measured within 2 %).
  if (!short_tests()) {
    const CsvTable fast = run_example("pick_and_place.yaml", GetParam(), 600.0);
    const CsvTable ref = run_example("pick_and_place.yaml", GetParam(), 600.0, {use_reference});
    EXPECT_NEAR(iae(fast), iae(ref), 0.03 * iae(ref));
  }
  fs::remove(reference);
}

INSTANTIATE_TEST_SUITE_P(BothControllers, Experiments, ::testing::Values("pid", "fopid_p"));

}  // namespace
}  // namespace telecosim::master
