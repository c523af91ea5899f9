/// @file
/// The browser view's costs:
/// - writing the page of the 600 s pick-and-place at 100 Hz (60 001 rows)
///   with every variable a viewer would show (ref, q, qd, joints, commands,
///   saturation flags): time (median of 5) and size;
/// - what a live viewer attached costs the run: the step-response run (the
///   twin and both controllers, a row every step) with a LiveServer and a
///   client reading its stream, against the same run without, interleaved,
///   medians of 7. Target: <= 5 %.
///
///   build/default/bench/view_bench

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <thread>
#include <vector>

#include "telecosim/master/csv_table.hpp"
#include "telecosim/master/execution.hpp"
#include "telecosim/view/live_server.hpp"
#include "telecosim/view/page.hpp"
// After the others: httplib brings <resolv.h>, whose _res macro breaks Eigen.
#include <httplib.h>

namespace {

namespace fs = std::filesystem;
using namespace telecosim;

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

master::Config example(const std::string& name, const fs::path& csv) {
  master::Config config = master::load_config(fs::path(TELECOSIM_EXAMPLES_DIR) / name);
  config.record.file = csv;
  config.record.decimation = 1;
  config.record.variables = {
      "ref.ref.*",  "plant.q.*",        "plant.qd.*",           "plant.joint.*",
      "ctrl.cmd.*", "ctrl.saturated.*", "plant.payload_mass_kg"};
  config.metrics.clear();
  return config;
}

/// Wall time of one step-response run, with or without a live viewer.
double timed_run(const fs::path& dir, const view::Machine& machine, bool live) {
  master::Config config = example("step_response.yaml", dir / "step.csv");
  config.stop_time = master::from_seconds(120.0);  // 12 000 steps
  master::System system(config);
  master::RunOptions options;
  std::unique_ptr<view::LiveServer> server;
  std::thread client;
  master::RunOptions::RowObserver observer;
  if (live) {
    server = std::make_unique<view::LiveServer>("127.0.0.1", 0, machine, "bench");
    observer.columns = [&](const std::vector<std::string>& n, const std::vector<std::string>& u) {
      server->begin(n, u);
    };
    observer.row = [&](double t, std::span<const double> v, long misses) {
      server->row(t, v, misses);
    };
    options.observer = &observer;
    client = std::thread([port = server->port()] {
      httplib::Client c("127.0.0.1", port);
      c.set_read_timeout(120, 0);
      std::size_t bytes = 0;
      (void)c.Get("/events", [&](const char*, std::size_t n) {
        bytes += n;
        return true;
      });
    });
  }
  const auto start = std::chrono::steady_clock::now();
  const master::RunReport report = master::run(system, options);
  const double wall = seconds_since(start);
  if (!report.ok) throw std::runtime_error(report.error);
  if (server) {
    server->finish(true, "");
    client.join();
  }
  return wall;
}

}  // namespace

int main() {
  const fs::path dir =
      fs::temp_directory_path() / ("telecosim-view-bench-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const view::Machine machine =
      view::machine_from_twin(TELECOSIM_TELEHANDLER_URDF, TELECOSIM_TELEHANDLER_PARAMETERS);
  {
    master::Config config = example("pick_and_place.yaml", dir / "pick.csv");
    master::System system(config);
    const master::RunReport report = master::run(system);
    if (!report.ok) throw std::runtime_error(report.error);
    const master::CsvTable table = master::read_csv(dir / "pick.csv");
    std::vector<double> times;
    std::size_t size = 0;
    for (int k = 0; k < 5; ++k) {
      const auto start = std::chrono::steady_clock::now();
      const std::string html =
          view::page({view::RunTable{"pick_and_place.csv", dir / "pick.csv", table}}, machine,
                     "pick and place");
      std::ofstream(dir / "pick.html", std::ios::binary) << html;
      times.push_back(seconds_since(start));
      size = html.size();
    }
    std::printf(
        "page of the 600 s pick-and-place: %zu rows x %zu columns, %.1f MB, written in "
        "%.0f ms (median of 5; the CSV is %.1f MB)\n",
        table.rows(), table.names.size(), static_cast<double>(size) / 1e6, 1e3 * median(times),
        static_cast<double>(fs::file_size(dir / "pick.csv")) / 1e6);
  }
  std::vector<double> alone, watched;
  for (int k = 0; k < 7; ++k) {
    alone.push_back(timed_run(dir, machine, false));
    watched.push_back(timed_run(dir, machine, true));
  }
  const double a = median(alone), w = median(watched);
  std::printf(
      "step response, 120 s (12 000 steps, a row each): %.3f s alone, %.3f s with a live "
      "viewer reading: %+.1f %% (medians of 7, interleaved)\n",
      a, w, 100 * (w - a) / a);
  fs::remove_all(dir);
}
