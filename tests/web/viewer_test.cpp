// The browser view: how a page finds the machine in a run's columns, what
// it refuses, and a real browser (headless Chromium driven by
// puppeteer-core, web/test/check_page.mjs) showing the step-response run:
// its scene's joint values are the CSV's and its boom tip is where forward
// kinematics of our own URDF reader puts it.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "../master/master_test_util.hpp"
#include "telecosim/master/csv_table.hpp"
#include "telecosim/master/execution.hpp"
#include "telecosim/plant/robot_description.hpp"
#include "telecosim/view/page.hpp"

namespace telecosim::view {
namespace {

namespace fs = std::filesystem;
using test::TempDir;
using ::testing::HasSubstr;

Machine machine() {
  return machine_from_twin(TELECOSIM_TELEHANDLER_URDF, TELECOSIM_TELEHANDLER_PARAMETERS);
}

/// A results table with the given header and one row of zeros.
RunTable table(const std::vector<std::string>& names) {
  RunTable r{"t.csv", "t.csv", {}};
  r.table.names = names;
  r.table.units.assign(names.size(), "");
  r.table.columns.assign(names.size(), std::vector<double>{0.0});
  r.table.lines = {2};
  return r;
}

/// The step-response example with the URDF joints recorded too.
fs::path run_step_response(const TempDir& dir, const std::vector<std::string>& variables) {
  master::Config config =
      master::load_config(fs::path(TELECOSIM_EXAMPLES_DIR) / "step_response.yaml");
  config.record.file = dir.path() / "step_response.csv";
  config.record.variables = variables;
  master::System system(config);
  const master::RunReport report = master::run(system);
  EXPECT_TRUE(report.ok) << report.error;
  return config.record.file;
}

std::string run_command(const std::string& command) {
  std::string out;
  FILE* p = ::popen(command.c_str(), "r");
  if (!p) return out;
  char buf[4096];
  std::size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  const int status = ::pclose(p);
  EXPECT_EQ(status, 0) << command << "\n" << out;
  return out;
}

/// What the browser reports for `page` at `times` (see check_page.mjs).
YAML::Node browse(const fs::path& page, const std::vector<double>& times, const fs::path& png) {
  std::ostringstream t;
  t.precision(17);
  t << '[';
  for (std::size_t k = 0; k < times.size(); ++k) t << (k ? "," : "") << times[k];
  t << ']';
  const std::string out =
      run_command(std::string(TELECOSIM_NODE) + " " + TELECOSIM_CHECK_PAGE + " '" + page.string() +
                  "' '" + t.str() + "' '" + png.string() + "' 2>&1");
  return YAML::Load(out);  // JSON is YAML
}

TEST(ViewLayout, AxisColumnsStandInForTheJointsTheTelescopeSharingTheExtension) {
  const RunLayout l = layout(table({"time", "plant.q.slew", "plant.q.extension", "ref.ref.slew",
                                    "ctrl.cmd.slew", "ctrl.saturated.slew"}),
                             machine());
  ASSERT_EQ(l.pose.at("base_to_cylinder_joint").size(), 1u);
  EXPECT_EQ(l.pose.at("base_to_cylinder_joint")[0].column, "plant.q.slew");
  EXPECT_EQ(l.pose.at("base_to_cylinder_joint")[0].factor, 1.0);
  for (const char* stage :
       {"arm_link1_to_arm2_joint", "arm_link2_to_arm3_joint", "arm_link3_to_arm4_joint"}) {
    EXPECT_EQ(l.pose.at(stage)[0].column, "plant.q.extension");
    EXPECT_DOUBLE_EQ(l.pose.at(stage)[0].factor, 1.0 / 3);
  }
  EXPECT_EQ(l.pose.count("cylinder_to_arm1_joint"), 0u);  // no luff column: stays at 0
  EXPECT_EQ(l.ref_pose.at("base_to_cylinder_joint")[0].column, "ref.ref.slew");
  ASSERT_EQ(l.axes.size(), 2u);
  EXPECT_EQ(l.axes[0].name, "slew");
  EXPECT_EQ(l.axes[0].cmd, "ctrl.cmd.slew");
  EXPECT_EQ(l.axes[0].saturated, "ctrl.saturated.slew");
  EXPECT_EQ(l.axes[0].link, "cylinder_link");
  EXPECT_EQ(l.axes[1].ref, "");
}

TEST(ViewLayout, JointColumnsAreUsedAsTheyAreAndMustMatchTheUrdf) {
  std::vector<std::string> names{"time"};
  for (const char* j :
       {"base_to_cylinder_joint", "cylinder_to_arm1_joint", "arm_link1_to_arm2_joint",
        "arm_link2_to_arm3_joint", "arm_link3_to_arm4_joint", "arm_link4_to_armFork_joint",
        "basket_link_to_armFork_joint", "basket_crane_link_to_basket_link",
        "winch_link_to_basket_crane_link"})
    names.push_back(std::string("plant.joint.") + j);
  names.push_back("plant.joint.payload_swing_x");
  names.push_back("plant.joint.payload_swing_y");
  const RunLayout l = layout(table(names), machine());
  EXPECT_EQ(l.pose.size(), 9u);
  EXPECT_EQ(l.pose.at("arm_link2_to_arm3_joint")[0].column, "plant.joint.arm_link2_to_arm3_joint");
  EXPECT_EQ(l.swing[0], "plant.joint.payload_swing_x");

  std::vector<std::string> foreign = names;
  foreign.push_back("plant.joint.tail_gate_joint");
  try {
    (void)layout(table(foreign), machine());
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("t.csv: column 'plant.joint.tail_gate_joint' is joint "
                                    "'tail_gate_joint', which"));
    EXPECT_THAT(e.what(), HasSubstr("telehandler.urdf does not have"));
  }
  std::vector<std::string> short_of_one = names;
  short_of_one.erase(short_of_one.begin() + 3);
  try {
    (void)layout(table(short_of_one), machine());
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("t.csv: no column 'joint.arm_link1_to_arm2_joint'"));
  }
}

TEST(ViewLayout, ARunWithNeitherJointNorAxisColumnsSaysWhatIsMissing) {
  try {
    (void)layout(table({"time", "a.y", "a.u"}), machine());
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("t.csv: no joint columns"));
    EXPECT_THAT(e.what(), HasSubstr("record plant.joint.* or plant.q.*"));
  }
}

TEST(ViewPage, IsOnePageWithTheBundleAndNoScriptEndInsideIt) {
  const std::string html = page({table({"time", "plant.q.slew"})}, machine(), "t </script> t");
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_GT(bundle().size(), 100000u);  // three.js and all
  // Two script elements end: the data and the bundle; the title's "</" is escaped.
  std::size_t ends = 0;
  for (std::size_t at = html.find("</script"); at != std::string::npos;
       at = html.find("</script", at + 1))
    ++ends;
  EXPECT_EQ(ends, 2u);
  EXPECT_THAT(html, HasSubstr("t <\\/script> t"));
  EXPECT_EQ(html.find("src=\"http"), std::string::npos);  // nothing from the network
}

TEST(ViewBrowser, TheSceneShowsTheRunsJointsAndTheTipWhereKinematicsPutsIt) {
  TempDir dir;
  const fs::path csv = run_step_response(
      dir, {"ref.ref.*", "plant.q.*", "plant.joint.*", "ctrl.cmd.*", "ctrl.saturated.*"});
  const master::CsvTable t = master::read_csv(csv);
  const Machine m = machine();
  const fs::path html = dir.path() / "step_response.html";
  std::ofstream(html) << page({RunTable{"step_response.csv", csv, t}}, m, "step response");
  // Sample times of the run (the page holds each row until the next), the
  // step at 1 s and the end among them.
  const std::vector<std::size_t> rows{0, 100, 137, 450, 1200};
  std::vector<double> times;
  for (std::size_t r : rows) times.push_back(t.column("time")[r]);
  const YAML::Node report = browse(html, times, dir.path() / "step.png");
  ASSERT_TRUE(report["errors"]) << report;
  EXPECT_EQ(report["errors"].size(), 0u) << report["errors"];

  const plant::RobotDescription robot = plant::load_urdf(m.urdf);
  const std::size_t tip = *robot.find_link("armFork_link");
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const YAML::Node s = report["states"][k];
    ASSERT_EQ(s["row"].as<std::size_t>(), rows[k]);
    std::vector<double> q(robot.joints.size(), 0.0);
    for (std::size_t j = 0; j < robot.joints.size(); ++j) {
      if (!robot.is_movable(robot.joints[j])) continue;
      const std::string& name = robot.joints[j].name;
      q[j] = t.column("plant.joint." + name)[rows[k]];
      // The page carries float64 exactly and prints it round-trip: equal.
      EXPECT_EQ(s["joints"][name].as<double>(), q[j]) << name << " at row " << rows[k];
    }
    // three.js composes the same transforms in double precision (quaternions
    // from urdf-loader): equal to rounding, 1e-9 m over a 20 m machine.
    const Eigen::Vector3d p = robot.link_poses(q)[tip].translation();
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(s["tip"][i].as<double>(), p[i], 1e-9) << "row " << rows[k] << " axis " << i;
    }
    EXPECT_TRUE(s["ghost_visible"].as<bool>());
  }
  // The step moved the boom: the tip at the end is not where it started.
  EXPECT_GT(std::abs(report["states"][4]["tip"][1].as<double>() -
                     report["states"][0]["tip"][1].as<double>()),
            1.0);
  // Drawn, not blank: inside the machine's projected bounding box a good
  // share of pixels differ from the background, with a spread of shades
  // (a blank or one-colour canvas has neither).
  const YAML::Node px = report["pixels"];
  EXPECT_GT(px["pixels"].as<double>(), 10000);
  EXPECT_GT(px["drawn_fraction"].as<double>(), 0.05) << px;
  EXPECT_GT(px["luma_std"].as<double>(), 5.0) << px;
  EXPECT_GT(fs::file_size(dir.path() / "step.png"), 10000u);
}

TEST(ViewBrowser, AxisColumnsAloneDriveTheScene) {
  TempDir dir;
  const fs::path csv = run_step_response(dir, {"ref.ref.*", "plant.q.*"});
  const master::CsvTable t = master::read_csv(csv);
  const fs::path html = dir.path() / "axes.html";
  std::ofstream(html) << page({RunTable{"axes.csv", csv, t}}, machine(), "axes only");
  const YAML::Node report = browse(html, {t.column("time")[600]}, "");
  EXPECT_EQ(report["errors"].size(), 0u) << report["errors"];
  const YAML::Node j = report["states"][0]["joints"];
  EXPECT_EQ(j["base_to_cylinder_joint"].as<double>(), t.column("plant.q.slew")[600]);
  EXPECT_DOUBLE_EQ(j["arm_link2_to_arm3_joint"].as<double>(),
                   t.column("plant.q.extension")[600] / 3);
}

}  // namespace
}  // namespace telecosim::view
