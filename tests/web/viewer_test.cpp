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
#include <future>
#include <sstream>
#include <thread>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include "../master/master_test_util.hpp"
#include "telecosim/master/csv_table.hpp"
#include "telecosim/master/execution.hpp"
#include "telecosim/plant/robot_description.hpp"
#include "telecosim/view/live_server.hpp"
#include "telecosim/view/page.hpp"
// After Eigen (robot_description.hpp): httplib brings <resolv.h>, whose
// macro _res breaks Eigen's headers.
#include <httplib.h>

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

/// `telecosim ARGUMENTS` as a child: its output line by line.
class Cli {
 public:
  explicit Cli(const std::string& arguments) {
    pipe_ = ::popen((std::string(TELECOSIM_EXECUTABLE) + " " + arguments + " 2>&1").c_str(), "r");
  }
  ~Cli() {
    if (pipe_) (void)::pclose(pipe_);
  }
  /// Reads lines up to the address the run prints once it listens: the
  /// readiness signal (nothing is waited for by time).
  int port() {
    char line[512];
    while (std::fgets(line, sizeof line, pipe_)) {
      output_ += line;
      int port = 0;
      if (std::sscanf(line, "live view on http://127.0.0.1:%d/", &port) == 1) return port;
    }
    return -1;
  }
  /// The rest of the output and the exit status.
  int wait() {
    char buf[4096];
    std::size_t n = 0;
    while ((n = std::fread(buf, 1, sizeof buf, pipe_)) > 0) output_.append(buf, n);
    const int status = ::pclose(pipe_);
    pipe_ = nullptr;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  [[nodiscard]] const std::string& output() const { return output_; }

 private:
  FILE* pipe_ = nullptr;
  std::string output_;
};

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

TEST(ViewCommand, NamesTheFileAndLineOfACorruptRowAndWritesNoPage) {
  TempDir dir;
  const fs::path csv = dir.write("bad.csv", "time [s],plant.q.slew [rad]\n0,0.1\n0.01,abc\n");
  Cli view_run("view " + csv.string() + " -o " + (dir.path() / "bad.html").string());
  EXPECT_EQ(view_run.wait(), 1);
  EXPECT_THAT(view_run.output(),
              HasSubstr("bad.csv:3: column 'plant.q.slew': 'abc' is not a number"));
  EXPECT_FALSE(fs::exists(dir.path() / "bad.html"));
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
  // Drawn, not blank: in the screenshot, inside the machine's projected
  // bounding box, a good share of pixels differ from the background, some
  // are coloured (the machine's paint: the background and the grid are
  // grey) and their brightness is spread (a blank or one-colour picture
  // has none of these).
  const YAML::Node px = report["pixels"];
  EXPECT_GT(px["pixels"].as<double>(), 10000);
  EXPECT_GT(px["drawn_fraction"].as<double>(), 0.05) << px;
  EXPECT_GT(px["coloured_fraction"].as<double>(), 0.02) << px;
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

/// The Server-Sent Events of a stream, as (event, data) pairs.
std::vector<std::pair<std::string, std::string>> sse_events(const std::string& stream) {
  std::vector<std::pair<std::string, std::string>> events;
  std::string event, data;
  std::istringstream in(stream);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) {
      if (!event.empty()) events.emplace_back(event, data);
      event.clear();
      data.clear();
    } else if (line.rfind("event: ", 0) == 0) {
      event = line.substr(7);
    } else if (line.rfind("data: ", 0) == 0) {
      data += line.substr(6);
    }
  }
  return events;
}

std::string file_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(ViewLive, AViewerGetsEveryRowInOrderAndTheRunIsTheSameWithout) {
  TempDir dir;
  const std::string config = (fs::path(TELECOSIM_EXAMPLES_DIR) / "step_response.yaml").string();
  // The run starts once the viewer has asked for the page (--live-wait),
  // then goes at its own pace: the viewer watches while it goes.
  Cli run("run " + config + " --live 0 --live-wait --output " + (dir.path() / "live.csv").string());
  const int port = run.port();
  ASSERT_GT(port, 0) << run.output();
  // Asking for the stream is what starts the run (the page itself is
  // checked on a server of the test's own, below).
  httplib::Client client("127.0.0.1", port);
  client.set_read_timeout(60, 0);
  std::string stream;
  const auto events = client.Get("/events", [&](const char* data, std::size_t n) {
    stream.append(data, n);
    return true;
  });
  ASSERT_TRUE(events) << httplib::to_string(events.error());
  ASSERT_EQ(run.wait(), 0) << run.output();

  // Every row the run wrote reached the viewer once, in order, with the
  // file's values (both print doubles round-trip).
  const master::CsvTable file = master::read_csv(dir.path() / "live.csv");
  std::vector<std::vector<double>> rows;
  std::string last_state;
  for (const auto& [event, data] : sse_events(stream)) {
    if (event == "rows") {
      for (const YAML::Node& r : YAML::Load(data)) rows.push_back(r.as<std::vector<double>>());
    } else if (event == "status") {
      last_state = YAML::Load(data)["state"].as<std::string>();
      EXPECT_EQ(YAML::Load(data)["dropped"].as<int>(), 0);
    }
  }
  EXPECT_EQ(last_state, "finished");
  ASSERT_EQ(rows.size(), file.rows());
  for (std::size_t r = 0; r < rows.size(); ++r) {
    ASSERT_EQ(rows[r].size(), file.names.size());
    for (std::size_t c = 0; c < rows[r].size(); ++c) {
      ASSERT_EQ(rows[r][c], file.columns[c][r]) << "row " << r << " " << file.names[c];
    }
  }
  // The same run without a viewer writes the same file, byte for byte.
  Cli alone("run " + config + " --output " + (dir.path() / "alone.csv").string());
  ASSERT_EQ(alone.wait(), 0) << alone.output();
  EXPECT_EQ(file_text(dir.path() / "alone.csv"), file_text(dir.path() / "live.csv"));
}

TEST(ViewLive, AViewerThatStopsReadingCostsItsRowsNotTheRun) {
  TempDir dir;
  const std::string config = (fs::path(TELECOSIM_EXAMPLES_DIR) / "step_response.yaml").string();
  Cli run("run " + config + " --live 0 --live-wait --output " + (dir.path() / "live.csv").string());
  const int port = run.port();
  ASSERT_GT(port, 0) << run.output();
  // A client that asks for the stream and never reads a byte of it: a
  // stuck browser tab.
  const int stuck = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<std::uint16_t>(port));
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ASSERT_EQ(::connect(stuck, reinterpret_cast<sockaddr*>(&address), sizeof address), 0);
  const std::string request = "GET /events HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n";
  ASSERT_EQ(::send(stuck, request.data(), request.size(), 0), static_cast<ssize_t>(request.size()));
  ASSERT_EQ(run.wait(), 0) << run.output();
  ::close(stuck);
  Cli alone("run " + config + " --output " + (dir.path() / "alone.csv").string());
  ASSERT_EQ(alone.wait(), 0) << alone.output();
  EXPECT_EQ(file_text(dir.path() / "alone.csv"), file_text(dir.path() / "live.csv"));
}

TEST(ViewLive, AClientThatFallsBehindSkipsAheadAndSaysHowManyRowsItMissed) {
  LiveServer server("127.0.0.1", 0, machine(), "burst", /*max_lag_rows=*/1000);
  server.begin({"time", "plant.q.slew"}, {"s", "rad"});
  // The page: the live viewer, without rows.
  {
    httplib::Client client("127.0.0.1", server.port());
    const auto home = client.Get("/");
    ASSERT_TRUE(home) << httplib::to_string(home.error());
    EXPECT_EQ(home->status, 200);
    EXPECT_THAT(home->body, HasSubstr("\"live\":true"));
    EXPECT_EQ(home->body.find("\"columns\":"), std::string::npos);
  }
  std::promise<void> streaming;
  std::string stream;
  std::thread viewer([&] {
    httplib::Client client("127.0.0.1", server.port());
    client.set_read_timeout(60, 0);
    bool first = true;
    (void)client.Get("/events", [&](const char* data, std::size_t n) {
      stream.append(data, n);
      if (first) streaming.set_value();
      first = false;
      return true;
    });
  });
  const double q = 0.25;
  server.row(0.0, std::span(&q, 1), 0);
  streaming.get_future().wait();  // the stream is open: the first row arrived
  // 100 000 rows at once: far more than the client takes in one 50 ms turn.
  for (int k = 1; k < 100000; ++k) server.row(0.01 * k, std::span(&q, 1), 0);
  server.finish(true, "");
  viewer.join();
  std::vector<double> times;
  long dropped = -1;
  for (const auto& [event, data] : sse_events(stream)) {
    if (event == "rows") {
      for (const YAML::Node& r : YAML::Load(data)) times.push_back(r[0].as<double>());
    } else if (event == "status") {
      dropped = YAML::Load(data)["dropped"].as<long>();
    }
  }
  for (std::size_t k = 1; k < times.size(); ++k) ASSERT_GT(times[k], times[k - 1]) << k;
  EXPECT_GT(dropped, 0);
  EXPECT_EQ(static_cast<long>(times.size()) + dropped, 100000);
  EXPECT_EQ(times.back(), 0.01 * 99999);  // it caught up with the end
}

}  // namespace
}  // namespace telecosim::view
