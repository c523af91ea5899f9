#include "telecosim/master/trial_engine.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <thread>

#include "telecosim/master/cluster.hpp"

namespace telecosim::master {
namespace {

// Outcomes cross ranks as bytes: index, ok, end time, error, values.
void put(std::string& out, const void* data, std::size_t size) {
  out.append(static_cast<const char*>(data), size);
}

template <typename T>
T take(const std::string& in, std::size_t& at) {
  if (at + sizeof(T) > in.size()) throw std::runtime_error("trial engine: truncated outcome");
  T value;
  std::memcpy(&value, in.data() + at, sizeof(T));
  at += sizeof(T);
  return value;
}

void encode(std::string& out, std::uint64_t index, const TrialOutcome& o) {
  const std::uint8_t ok = o.ok ? 1 : 0;
  const std::uint64_t error_size = o.error.size(), values = o.values.size();
  put(out, &index, sizeof index);
  put(out, &ok, sizeof ok);
  put(out, &o.end_time_s, sizeof o.end_time_s);
  put(out, &error_size, sizeof error_size);
  out += o.error;
  put(out, &values, sizeof values);
  put(out, o.values.data(), values * sizeof(double));
}

}  // namespace

TrialEngine::TrialEngine(std::vector<Config> scenarios, TrialReducer reducer, int jobs)
    : scenarios_(std::move(scenarios)), reducer_(std::move(reducer)) {
  if (jobs < 0) throw std::invalid_argument("--jobs must be >= 0 (0 = every core)");
  jobs_ = jobs > 0 ? jobs : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  for (Config& c : scenarios_) c.record.file.clear();
}

int TrialEngine::workers() const { return jobs_ * Cluster::get().size(); }

TrialOutcome TrialEngine::run_one(const Trial& trial) {
  TrialOutcome outcome;
  try {
    if (trial.scenario >= scenarios_.size()) {
      throw std::invalid_argument("trial names scenario " + std::to_string(trial.scenario) +
                                  " of " + std::to_string(scenarios_.size()));
    }
    Config config = scenarios_[trial.scenario];
    for (const std::string& o : trial.overrides) apply_override(config, o);
    config.record.file = trial.results_file;
    if (trial.stop_time_s) {
      config.stop_time = from_seconds(*trial.stop_time_s);
      if (config.stop_time <= config.start_time) {
        throw std::invalid_argument("trial stop time " + std::to_string(*trial.stop_time_s) +
                                    " s is not after the start");
      }
    }
    System system(config, &fmus_);
    CsvTable table;
    RunOptions options;
    options.table = &table;
    const RunReport report = master::run(system, options);
    outcome.ok = report.ok;
    outcome.error = report.error;
    outcome.end_time_s = report.end_time_s;
    outcome.values = reducer_(trial.scenario, config, table, report);
  } catch (const std::exception& e) {
    outcome.ok = false;
    outcome.error = e.what();
  }
  return outcome;
}

std::vector<TrialOutcome> distribute(std::size_t count, int jobs,
                                     const std::function<TrialOutcome(std::size_t)>& task) {
  const Cluster& cluster = Cluster::get();
  // Round-robin over ranks; within a rank, threads take the next task.
  std::vector<std::size_t> mine;
  for (std::size_t i = static_cast<std::size_t>(cluster.rank()); i < count;
       i += static_cast<std::size_t>(cluster.size())) {
    mine.push_back(i);
  }
  std::vector<TrialOutcome> outcomes(count);
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t k = next++; k < mine.size(); k = next++) {
      try {
        outcomes[mine[k]] = task(mine[k]);
      } catch (const std::exception& e) {
        outcomes[mine[k]] = TrialOutcome{false, e.what(), 0, {}};
      }
    }
  };
  if (jobs < 0) throw std::invalid_argument("--jobs must be >= 0 (0 = every core)");
  if (jobs == 0) jobs = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  const int threads = std::min<int>(jobs, static_cast<int>(mine.size()));
  if (threads <= 1) {
    work();
  } else {
    std::vector<std::jthread> pool;
    for (int t = 0; t < threads; ++t) pool.emplace_back(work);
  }
  if (cluster.size() == 1) return outcomes;
  std::string bytes;
  for (std::size_t i : mine) encode(bytes, i, outcomes[i]);
  for (const std::string& part : cluster.all_gather(bytes)) {
    std::size_t at = 0;
    while (at < part.size()) {
      const auto index = take<std::uint64_t>(part, at);
      if (index >= outcomes.size()) throw std::runtime_error("trial engine: bad outcome index");
      TrialOutcome& o = outcomes[index];
      o.ok = take<std::uint8_t>(part, at) != 0;
      o.end_time_s = take<double>(part, at);
      const auto error_size = take<std::uint64_t>(part, at);
      if (at + error_size > part.size())
        throw std::runtime_error("trial engine: truncated outcome");
      o.error = part.substr(at, error_size);
      at += error_size;
      o.values.resize(take<std::uint64_t>(part, at));
      for (double& v : o.values) v = take<double>(part, at);
    }
  }
  return outcomes;
}

std::vector<TrialOutcome> TrialEngine::run(const std::vector<Trial>& trials) {
  std::vector<TrialOutcome> outcomes =
      distribute(trials.size(), jobs_, [&](std::size_t i) { return run_one(trials[i]); });
  trials_run_ += trials.size();
  return outcomes;
}

}  // namespace telecosim::master
