// The examples of the paper's experiments run on the twin, and their results
// have the properties the experiments are about (not numbers copied from a
// run). TELECOSIM_SHORT_TESTS=1 (the asan preset) shortens the long ones.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <ranges>

#include <yaml-cpp/yaml.h>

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

/// `builds`: component -> another FMU file for it (an FMI 3.0 build).
CsvTable run_example(const std::string& name, const std::string& algorithm, double stop_s,
                     const std::vector<std::string>& overrides = {},
                     const std::map<std::string, std::string>& builds = {}) {
  Config config = load_config(fs::path(TELECOSIM_EXAMPLES_DIR) / name);
  for (ComponentConfig& c : config.components) {
    if (builds.contains(c.name)) c.fmu = builds.at(c.name);
  }
  apply_override(config, "ctrl.algorithm=" + algorithm);
  for (const std::string& o : overrides) apply_override(config, o);
  config.stop_time = from_seconds(stop_s);
  config.record.file =
      fs::temp_directory_path() /
      ("telecosim-exp-" + std::to_string(::getpid()) + "-" + algorithm + "-" +
       std::to_string(overrides.size()) + "-" + std::to_string(builds.size()) + name + ".csv");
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

/// A gains file with kp = 30, ki = 60 on every axis for both laws: a sustained
/// limit cycle on the twin (backlash and friction), the mutant each property
/// test must reject.
fs::path mutant_gains() {
  const fs::path path =
      fs::temp_directory_path() / ("telecosim-mutant-" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(path)
      << "pid:\n  default: {kp: 30, ki: 60, kd: 0.0737}\n"
         "fopid_p:\n  default: {kp: 30, ki: 60, kd: 0.088, lambda: 1.03, mu: 1.47}\n";
  return path;
}

/// What the step responses of step_response.yaml break, as readable lines.
/// Steps at 1 s: slew +0.2 rad, luff +0.1 rad, extension +1 m, fork -0.1 rad.
std::vector<std::string> step_violations(const CsvTable& t, const std::string& algorithm,
                                         double stop) {
  std::vector<std::string> out;
  for (const auto& [axis, signed_step] : std::vector<std::pair<std::string, double>>{
           {"slew", 0.2}, {"luff", 0.1}, {"extension", 1.0}, {"fork", -0.1}}) {
    const double step = std::abs(signed_step);
    // Overshoot below 100 %: the response of a stable, damped loop (zeta > 0)
    // never swings to the mirror of its start; a limit cycle or divergence can.
    const auto& time = t.column("time");
    const auto& r = t.column("ref.ref." + axis);
    const auto& q = t.column("plant.q." + axis);
    double overshoot = 0;
    for (std::size_t k = 0; k < time.size(); ++k) {
      if (time[k] > 1.0) overshoot = std::max(overshoot, (q[k] - r[k]) * signed_step / step);
    }
    if (overshoot >= step)
      out.push_back(axis + ": overshoot " + std::to_string(100 * overshoot / step) + " %");
    const double late = worst_error(t, axis, stop - 5, stop) / step;
    if (algorithm == "fopid_p") {
      // Settled: inside the 2 % band (the metrics' settling band) at the end.
      if (late > 0.02) out.push_back(axis + ": " + std::to_string(100 * late) + " % at the end");
    } else {
      // The Table 1 PID is lightly damped on the twin (docs/experiments.md):
      // its ringing must die out, halving at least every 20 s (a time
      // constant of 29 s at most); a sustained limit cycle does not.
      const double earlier = worst_error(t, axis, stop - 25, stop - 20) / step;
      if (late > 0.5 * earlier + 0.02)
        out.push_back(axis + ": " + std::to_string(100 * late) + " % at the end after " +
                      std::to_string(100 * earlier) + " % 20 s earlier");
    }
  }
  return out;
}

TEST_P(Experiments, StepResponsesAreStableAndSettleNearTheSetPoint) {
  const double stop = short_tests() ? 30.0 : 40.0;
  const auto broken =
      step_violations(run_example("step_response.yaml", GetParam(), stop), GetParam(), stop);
  EXPECT_TRUE(broken.empty()) << ::testing::PrintToString(broken);
  // The mutant gains break it.
  const fs::path mutant = mutant_gains();
  const CsvTable m =
      run_example("step_response.yaml", GetParam(), stop, {"ctrl.gains_file=" + mutant.string()});
  fs::remove(mutant);
  EXPECT_FALSE(step_violations(m, GetParam(), stop).empty());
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

/// Where each axis of trajectories/pick_and_place.yaml holds still: from one
/// waypoint to the next with the same position, merged, per axis.
std::map<std::string, std::vector<std::pair<double, double>>> pick_and_place_holds() {
  const YAML::Node traj =
      YAML::LoadFile(std::string(TELECOSIM_EXAMPLES_DIR) + "/trajectories/pick_and_place.yaml");
  std::map<std::string, std::vector<std::pair<double, double>>> holds;
  const YAML::Node axes = traj["axes"];
  const YAML::Node points = traj["points"];
  for (std::size_t i = 0; i < axes.size(); ++i) {
    auto& h = holds[axes[i].as<std::string>()];
    for (std::size_t k = 0; k + 1 < points.size(); ++k) {
      const double t0 = points[k]["time_from_start_s"].as<double>();
      const double t1 = points[k + 1]["time_from_start_s"].as<double>();
      if (points[k]["positions"][i].as<double>() != points[k + 1]["positions"][i].as<double>())
        continue;
      if (!h.empty() && h.back().second == t0) {
        h.back().second = t1;
      } else {
        h.emplace_back(t0, t1);
      }
    }
  }
  return holds;
}

/// The holds of the pick-and-place where an axis strays past the budget.
std::vector<std::string> pick_and_place_violations(const CsvTable& t, double stop) {
  // Budget: 0.05 rad on the rotations (5 cm at a metre: a panel's placement
  // tolerance on the facade), 0.05 m on extension and winch, over the whole
  // hold after 10 s to arrive (the cubic segments end at rest; the slowest
  // loop, the luff's, settles in 5 of its 2 s time constants).
  constexpr double kBudget = 0.05, kArrival = 10.0;
  std::vector<std::string> out;
  for (const auto& [axis, holds] : pick_and_place_holds()) {
    for (const auto& [from, to] : holds) {
      if (to - from <= kArrival || from + kArrival >= stop) continue;
      const double worst = worst_error(t, axis, from + kArrival, std::min(to, stop));
      if (worst > kBudget) {
        out.push_back(axis + " strays " + std::to_string(worst) + " in the hold [" +
                      std::to_string(from) + ", " + std::to_string(to) + "] s");
      }
    }
  }
  return out;
}

TEST_P(Experiments, PickAndPlaceHoldsEveryWaypoint) {
  const double stop = short_tests() ? 300.0 : 600.0;
  const auto holds = pick_and_place_holds();
  ASSERT_EQ(holds.at("slew").size(), 3u);  // [0, 20], [90, 340], [430, 530] s
  const auto broken =
      pick_and_place_violations(run_example("pick_and_place.yaml", GetParam(), stop), stop);
  EXPECT_TRUE(broken.empty()) << ::testing::PrintToString(broken);
  const fs::path mutant = mutant_gains();
  const CsvTable m =
      run_example("pick_and_place.yaml", GetParam(), stop, {"ctrl.gains_file=" + mutant.string()});
  fs::remove(mutant);
  EXPECT_FALSE(pick_and_place_violations(m, stop).empty());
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

/// IAE of one axis, or summed over the recorded axes ("").
double iae(const CsvTable& t, const std::string& only = "") {
  double sum = 0;
  const auto& time = t.column("time");
  for (const char* axis : {"slew", "luff", "extension", "fork", "basket", "crane", "winch"}) {
    if (!has(t, std::string("plant.q.") + axis) || (!only.empty() && only != axis)) continue;
    const auto& r = t.column(std::string("ref.ref.") + axis);
    const auto& q = t.column(std::string("plant.q.") + axis);
    for (std::size_t k = 1; k < time.size(); ++k) {
      sum += std::abs(r[k] - q[k]) * (time[k] - time[k - 1]);
    }
  }
  return sum;
}

/// |IAE(PID) - IAE(FOPID-P)| of a scenario on the fast twin: the effect the
/// paper's comparison measures.
double law_difference(const std::string& file, double stop) {
  return std::abs(iae(run_example(file, "pid", stop)) - iae(run_example(file, "fopid_p", stop)));
}

TEST_P(Experiments, TheFastTwinAgreesWithTheReferenceIntegration) {
  const fs::path reference = reference_parameters();
  const std::string use_reference = "plant.parameter_file=" + reference.string();
  // Table 2's scenarios, whole, on the axes each one moves and scores. What
  // the experiment measures is the IAE of one law against the other: the
  // integration may move it by a tenth of that difference at most, on each
  // scored axis and in total, so that no comparison of the paper changes.
  // (Positions are not compared sample by sample: the loops see the same
  // int8 drive and encoder counts, and one reading a count apart, which the
  // held mass matrix causes now and then, is carried on by the loop.)
  struct Scenario {
    std::string file;
    double stop;
    std::vector<std::string> axes;
  };
  for (const Scenario& sc :
       std::vector<Scenario>{{"step_response.yaml", 12.0, {"slew", "luff", "extension", "fork"}},
                             {"disturbance.yaml", 30.0, {"luff"}},
                             {"variable_setpoint.yaml", 25.0, {"luff", "extension"}}}) {
    const CsvTable pid = run_example(sc.file, "pid", sc.stop);
    const CsvTable fopid_p = run_example(sc.file, "fopid_p", sc.stop);
    const CsvTable& fast = GetParam() == "pid" ? pid : fopid_p;
    const CsvTable ref = run_example(sc.file, GetParam(), sc.stop, {use_reference});
    ASSERT_EQ(fast.rows(), ref.rows());
    for (const std::string& axis : sc.axes) {
      const double laws = std::abs(iae(pid, axis) - iae(fopid_p, axis));
      EXPECT_NEAR(iae(fast, axis), iae(ref, axis), 0.1 * laws) << sc.file << " " << axis;
    }
    EXPECT_NEAR(iae(fast), iae(ref), 0.1 * std::abs(iae(pid) - iae(fopid_p))) << sc.file;
  }
  // The 600 s pick-and-place: a difference at the rounding level (the fast
  // path with a fresh mass matrix every step, whose equations are Simbody's
  // to 1e-10, diverges as much) grows through the int8 drive and stick-slip
  // into millimetres after a minute, so compare what the run is for: its
  // IAE, within a tenth of the difference between the laws as above.
  if (!short_tests()) {
    const CsvTable fast = run_example("pick_and_place.yaml", GetParam(), 600.0);
    const CsvTable ref = run_example("pick_and_place.yaml", GetParam(), 600.0, {use_reference});
    EXPECT_NEAR(iae(fast), iae(ref), 0.1 * law_difference("pick_and_place.yaml", 600.0));
  }
  fs::remove(reference);
}

/// Per joint-space axis, the RMS of q about its mean over the last `window_s`.
std::map<std::string, double> final_rms(const CsvTable& t, double window_s) {
  const auto& time = t.column("time");
  std::map<std::string, double> out;
  for (const std::string& name : t.names) {
    if (!name.starts_with("plant.q.")) continue;
    const auto& q = t.column(name);
    double sum = 0, squares = 0;
    int n = 0;
    for (std::size_t k = 0; k < time.size(); ++k) {
      if (time[k] < time.back() - window_s) continue;
      sum += q[k];
      ++n;
    }
    const double mean = sum / n;
    for (std::size_t k = 0; k < time.size(); ++k) {
      if (time[k] >= time.back() - window_s) squares += (q[k] - mean) * (q[k] - mean);
    }
    out[name.substr(8)] = std::sqrt(squares / n);
  }
  return out;
}

// The shipped tuned gains (examples/gains/tuned.yaml) sustain no limit cycle
// (docs/tuning.md): 30 s after the step response, with no panel and with
// 1000 kg on the hook, every axis moves by less than 1 mrad / 1 mm RMS over
// the last 3 s, with no discount for what the machine does alone. The gains
// of a one-stage tune failed it on the basket (PID: stiction hunting, 2.5
// mrad with no panel and 7.9 mrad with 1000 kg; FOPID-P: 2.0 mrad with
// 1000 kg).
TEST_P(Experiments, TheShippedTunedGainsSustainNoLimitCycle) {
  const double stop = 42;  // the scenario's 12 s and 30 s of hold
  const std::string tuned =
      "ctrl.gains_file=" + (fs::path(TELECOSIM_EXAMPLES_DIR) / "gains/tuned.yaml").string();
  for (const std::string payload : {"0", "1000"}) {
    const auto rms = final_rms(run_example("step_response.yaml", GetParam(), stop,
                                           {tuned, "plant.payload_mass_kg=" + payload}),
                               3.0);
    ASSERT_EQ(rms.size(), 7u);
    for (const auto& [axis, value] : rms)
      EXPECT_LT(value, 1e-3) << axis << ", " << payload << " kg";
  }
  // The mutant gains cycle.
  const fs::path mutant = mutant_gains();
  const auto cycling = final_rms(
      run_example("step_response.yaml", GetParam(), stop, {"ctrl.gains_file=" + mutant.string()}),
      3.0);
  fs::remove(mutant);
  EXPECT_GT(std::ranges::max(cycling | std::views::values), 1e-3);
}

// Flow sharing by priority (examples/gains/flow_sharing.yaml, the Table 1
// gains): the slew and the extension are served before the fork and the
// luff, so in the step response, where the four ask 476 L/min of a 200 L/min
// pump, the extension is faster and the luff slower than with the valves'
// proportional sharing.
TEST_P(Experiments, FlowSharingGivesTheExtensionThePumpAndTheLuffWaits) {
  const double stop = 12;
  const std::string shared =
      "ctrl.gains_file=" + (fs::path(TELECOSIM_EXAMPLES_DIR) / "gains/flow_sharing.yaml").string();
  const CsvTable valves = run_example("step_response.yaml", GetParam(), stop);
  const CsvTable ecu = run_example("step_response.yaml", GetParam(), stop, {shared});
  // Measured: PID extension 2.71 -> 2.53, sum 4.66 -> 4.41; FOPID-P 2.66 ->
  // 2.05, 3.60 -> 2.89 (the Table 1 PID's commands are rarely full). The
  // luff waits: it is further from its set point 0.5 s and 1 s after the
  // step. Its integral does not wind while it waits (Pid::track), so its IAE
  // changes little (PID 0.61 -> 0.53, FOPID-P 0.37 -> 0.38).
  EXPECT_LT(iae(ecu, "extension"), 0.95 * iae(valves, "extension"));
  for (double t : {1.5, 2.0})
    EXPECT_GT(worst_error(ecu, "luff", t, t), worst_error(valves, "luff", t, t)) << t;
  EXPECT_LT(iae(ecu), iae(valves));
}

// Each component's FMI 3.0 build (same variable table, other C API) gives
// the FMI 2.0 run to the last bit, alone and mixed with FMI 2.0 components.
TEST_P(Experiments, TheFmi3BuildsGiveTheFmi2RunBitForBit) {
  const double stop = short_tests() ? 2.0 : 6.0;
  const CsvTable fmi2 = run_example("step_response.yaml", GetParam(), stop);
  auto with = [&](const std::map<std::string, std::string>& builds) {
    return run_example("step_response.yaml", GetParam(), stop, {}, builds);
  };
  const CsvTable all3 = with({{"plant", TELECOSIM_TELEHANDLER_TWIN_FMI3_FMU},
                              {"ctrl", TELECOSIM_JOINT_CONTROLLER_FMI3_FMU},
                              {"ref", TELECOSIM_REFERENCE_FMI3_FMU}});
  const CsvTable mixed = with({{"plant", TELECOSIM_TELEHANDLER_TWIN_FMI3_FMU}});
  for (const CsvTable* t : {&all3, &mixed}) {
    ASSERT_EQ(t->names, fmi2.names);
    ASSERT_EQ(t->rows(), fmi2.rows());
    for (const std::string& name : fmi2.names) {
      EXPECT_EQ(t->column(name), fmi2.column(name)) << name;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(BothControllers, Experiments, ::testing::Values("pid", "fopid_p"));

}  // namespace
}  // namespace telecosim::master
