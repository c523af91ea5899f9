#include "telecosim/master/execution.hpp"

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <memory>
#include <set>
#include <thread>

#include "telecosim/fmu_import/error.hpp"
#include "telecosim/master/csv_recorder.hpp"
#include "telecosim/master/event_schedule.hpp"

namespace telecosim::master {
namespace {

using fmu_import::Instance;

/// Connections from one component into another, of one type, moved with one
/// get and one set call.
struct Transfer {
  std::size_t from = 0;
  std::size_t to = 0;
  VariableType type = VariableType::kReal;
  std::vector<fmi2ValueReference> from_vrs;
  std::vector<fmi2ValueReference> to_vrs;
  std::vector<double> reals;
  std::vector<int> ints;
};

struct EventTarget {
  std::size_t component;
  fmi2ValueReference vr;
  InputSignal signal;
  double last = 0;
  bool set_once = false;
};

struct RecordGroup {
  std::size_t component;
  VariableType type;
  std::vector<fmi2ValueReference> vrs;
  std::vector<std::size_t> columns;
};

class Runner {
 public:
  Runner(System& system, const RunOptions& options) : system_(system), options_(options) {
    const Config& c = system.config();
    start_ = c.start_time;
    step_ = c.step_size;
    steps_ = (c.stop_time - c.start_time).count() / step_.count();
    if ((c.stop_time - c.start_time).count() % step_.count() != 0) {
      report_.warnings.push_back(
          "stop time is not a whole number of steps after the start; the run "
          "ends at " +
          std::to_string(to_seconds(start_ + step_ * steps_)) + " s");
    }
    build_transfers();
    build_events();
    build_recording();
    build_bus_points();
  }

  RunReport run() {
    const auto wall_start = std::chrono::steady_clock::now();
    const auto pacing_start = now();
    try {
      initialise();
      record(start_);
      report_.initialisation_time_s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
      for (std::int64_t n = 0; n < steps_; ++n) {
        const SimDuration t = start_ + step_ * n;
        step(t, n);
        ++report_.steps;
        report_.end_time_s = to_seconds(t + step_);
        if ((n + 1) % system_.config().record.decimation == 0) record(t + step_);
        if (options_.real_time_factor) pace(pacing_start, t + step_);
        if (options_.stop != nullptr && options_.stop->load()) {
          report_.interrupted = true;
          break;
        }
      }
      for (Component& c : system_.components()) c.instance->terminate();
    } catch (const std::exception& e) {
      report_.ok = false;
      report_.error = e.what();
    }
    if (recorder_) {
      try {
        recorder_->close();
      } catch (const std::exception& e) {
        if (report_.ok) report_.error = e.what();
        report_.ok = false;
      }
      report_.rows = recorder_->rows();
    } else if (options_.table != nullptr && !options_.table->columns.empty()) {
      report_.rows = options_.table->rows();
    }
    report_.wall_time_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    return report_;
  }

 private:
  void build_transfers() {
    std::map<std::tuple<std::size_t, std::size_t, VariableType>, std::size_t> index;
    for (const Connection& c : system_.connections()) {
      const auto key = std::tuple{c.from.component, c.to.component, c.from.type};
      auto [it, fresh] = index.emplace(key, transfers_.size());
      if (fresh)
        transfers_.push_back({c.from.component, c.to.component, c.from.type, {}, {}, {}, {}});
      Transfer& t = transfers_[it->second];
      t.from_vrs.push_back(c.from.vr);
      t.to_vrs.push_back(c.to.vr);
    }
    inputs_of_.resize(system_.components().size());
    for (std::size_t i = 0; i < transfers_.size(); ++i) {
      Transfer& t = transfers_[i];
      t.reals.resize(t.from_vrs.size());
      t.ints.resize(t.from_vrs.size());
      inputs_of_[t.to].push_back(i);
    }
  }

  void build_events() {
    const Config& c = system_.config();
    std::map<std::pair<std::size_t, fmi2ValueReference>, std::vector<EventConfig>> by_target;
    std::map<std::pair<std::size_t, fmi2ValueReference>, double> base;
    for (std::size_t k = 0; k < c.events.size(); ++k) {
      const VariableRef& ref = system_.event_targets()[k];
      by_target[{ref.component, ref.vr}].push_back(c.events[k]);
      const auto* v = system_.components()[ref.component].fmu->description().find(
          ref.name.substr(ref.name.find('.') + 1));
      double start = v->start ? std::strtod(v->start->c_str(), nullptr) : 0.0;
      for (const Assignment& a : system_.components()[ref.component].assignments) {
        if (a.variable.vr == ref.vr && a.variable.type == VariableType::kReal) {
          start = std::get<double>(a.value);
        }
      }
      base[{ref.component, ref.vr}] = start;
    }
    for (const auto& [key, events] : by_target) {
      events_.push_back({key.first, key.second, InputSignal(base[key], events, start_, step_)});
    }
  }

  void build_recording() {
    const Config& c = system_.config();
    if (c.record.file.empty() && options_.table == nullptr && options_.observer == nullptr) return;
    std::vector<CsvRecorder::Column> columns;
    std::map<std::pair<std::size_t, VariableType>, std::size_t> group;
    for (const VariableRef& r : system_.recorded()) {
      if (r.type == VariableType::kString) continue;  // not numeric
      auto [it, fresh] = group.emplace(std::pair{r.component, r.type}, groups_.size());
      if (fresh) groups_.push_back({r.component, r.type, {}, {}});
      groups_[it->second].vrs.push_back(r.vr);
      groups_[it->second].columns.push_back(columns.size());
      columns.push_back({r.name, r.unit});
    }
    row_.resize(columns.size());
    if (!c.record.file.empty()) recorder_ = std::make_unique<CsvRecorder>(c.record.file, columns);
    if (CsvTable* t = options_.table) {
      *t = CsvTable{};
      t->names.push_back("time");
      t->units.push_back("s");
      for (const CsvRecorder::Column& column : columns) {
        t->names.push_back(column.name);
        t->units.push_back(column.unit);
      }
      t->columns.resize(t->names.size());
      const auto rows = static_cast<std::size_t>(steps_ / c.record.decimation + 1);
      for (std::vector<double>& column : t->columns) column.reserve(rows);
    }
    if (options_.observer != nullptr && options_.observer->columns) {
      std::vector<std::string> names{"time"}, units{"s"};
      for (const CsvRecorder::Column& column : columns) {
        names.push_back(column.name);
        units.push_back(column.unit);
      }
      options_.observer->columns(names, units);
    }
  }

  /// Each bus is served after the last of its components in the stepping
  /// order (Jacobi: after all), when all of them have reached the same time.
  void build_bus_points() {
    const auto& order = system_.order();
    bus_after_.resize(system_.components().size());
    for (std::size_t b = 0; b < system_.buses().size(); ++b) {
      std::size_t last = 0;
      for (const BusTerminalRef& t : system_.buses()[b].terminals) {
        on_bus_.insert(t.component);
        const auto at = static_cast<std::size_t>(
            std::find(order.begin(), order.end(), t.component) - order.begin());
        last = std::max(last, at);
      }
      bus_after_[order[last]].push_back(b);
    }
  }

  /// FMI-LS-BUS direct communication at one instant: in Event Mode, each
  /// terminal's Tx_Data (when its Tx_Clock ticked) goes to every other
  /// terminal's Rx_Data with Rx_Clock, then every member updates; repeated
  /// while anything was sent (answers within the instant), at most
  /// kMaxBusRounds times.
  void serve_bus(const Bus& bus, double t) {
    auto& components = system_.components();
    std::vector<std::vector<std::uint8_t>> incoming(bus.terminals.size());
    for (int round = 0;; ++round) {
      bool sent = false;
      for (auto& in : incoming) in.clear();
      for (std::size_t s = 0; s < bus.terminals.size(); ++s) {
        const BusTerminalRef& from = bus.terminals[s];
        Instance& i = *components[from.component].instance;
        if (!i.get_clock(from.tx_clock)) continue;
        const std::vector<std::uint8_t> data = i.get_binary(from.tx_data);
        sent = true;
        for (std::size_t d = 0; d < bus.terminals.size(); ++d) {
          if (d != s) incoming[d].insert(incoming[d].end(), data.begin(), data.end());
        }
      }
      bool again = sent;
      for (std::size_t d = 0; d < bus.terminals.size(); ++d) {
        const BusTerminalRef& to = bus.terminals[d];
        Instance& i = *components[to.component].instance;
        if (!incoming[d].empty()) {
          i.set_clock(to.rx_clock, true);
          i.set_binary(to.rx_data, incoming[d]);
        }
        again = i.update_discrete_states() || again;
      }
      if (!again) return;
      if (round + 1 == kMaxBusRounds) {
        throw std::runtime_error("at t = " + std::to_string(t) + " s: the bus at " +
                                 bus.origin.str() + " did not settle within " +
                                 std::to_string(kMaxBusRounds) +
                                 " exchanges: its terminals keep sending at the same instant");
      }
    }
  }

  /// The bus points due after component k stepped: Event Mode for the
  /// buses' members if one of them asked for it.
  void serve_buses_after(std::size_t k, double t) {
    auto& components = system_.components();
    for (std::size_t b : bus_after_[k]) {
      const Bus& bus = system_.buses()[b];
      const bool asked = std::any_of(
          bus.terminals.begin(), bus.terminals.end(),
          [&](const auto& m) { return components[m.component].instance->event_handling_needed(); });
      if (!asked) continue;
      std::set<std::size_t> members;
      for (const BusTerminalRef& m : bus.terminals) members.insert(m.component);
      for (std::size_t m : members) components[m].instance->enter_event_mode();
      serve_bus(bus, t);
      for (std::size_t m : members) components[m].instance->enter_step_mode();
    }
  }

  void initialise() {
    const Config& c = system_.config();
    for (Component& comp : system_.components()) {
      Instance& i = *comp.instance;
      i.setup_experiment(to_seconds(c.start_time), to_seconds(c.stop_time));
      for (const Assignment& a : comp.assignments) assign(i, a);
      i.enter_initialization_mode();
    }
    for (std::size_t k : system_.order()) move_inputs(k);
    for (Component& comp : system_.components()) comp.instance->exit_initialization_mode();
    // The bus members left initialisation in Event Mode: the buses' first
    // instant (bring-up exchanges), then Step Mode.
    for (const Bus& bus : system_.buses()) serve_bus(bus, to_seconds(c.start_time));
    for (std::size_t m : on_bus_) system_.components()[m].instance->enter_step_mode();
    if (options_.after_initialisation) options_.after_initialisation(system_);
    for (const std::string& w : system_.warnings()) report_.warnings.push_back(w);
  }

  static void assign(Instance& i, const Assignment& a) {
    std::visit(
        [&](const auto& v) {
          using T = std::decay_t<decltype(v)>;
          if constexpr (std::is_same_v<T, double>) i.set_real(a.variable.vr, v);
          if constexpr (std::is_same_v<T, int>) i.set_integer(a.variable.vr, v);
          if constexpr (std::is_same_v<T, bool>) i.set_boolean(a.variable.vr, v);
          if constexpr (std::is_same_v<T, std::string>) i.set_string(a.variable.vr, v);
        },
        a.value);
  }

  void read(Transfer& t) {
    const Instance& src = *system_.components()[t.from].instance;
    if (t.type == VariableType::kReal) {
      src.get_reals(t.from_vrs, t.reals);
    } else if (t.type == VariableType::kInteger) {
      src.get_integers(t.from_vrs, t.ints);
    } else if (t.type == VariableType::kBoolean) {
      src.get_booleans(t.from_vrs, t.ints);
    } else {
      throw std::runtime_error("String connections are not supported");
    }
  }

  void write(Transfer& t) {
    Instance& dst = *system_.components()[t.to].instance;
    if (t.type == VariableType::kReal) {
      dst.set_reals(t.to_vrs, t.reals);
    } else if (t.type == VariableType::kInteger) {
      dst.set_integers(t.to_vrs, t.ints);
    } else {
      dst.set_booleans(t.to_vrs, t.ints);
    }
  }

  void move_inputs(std::size_t component) {
    for (std::size_t k : inputs_of_[component]) {
      read(transfers_[k]);
      write(transfers_[k]);
    }
  }

  void apply_events(SimDuration t) {
    const double ts = to_seconds(t);
    const double h = to_seconds(step_);
    for (EventTarget& e : events_) {
      const double v = e.signal.step_value(ts, h);
      if (!e.set_once || v != e.last) {
        system_.components()[e.component].instance->set_real(e.vr, v);
        e.last = v;
        e.set_once = true;
      }
    }
  }

  void step(SimDuration t, std::int64_t /*n*/) {
    apply_events(t);
    const double ts = to_seconds(t);
    const double h = to_seconds(step_);
    auto& components = system_.components();
    if (system_.config().algorithm == Algorithm::kJacobi) {
      for (Transfer& tr : transfers_) read(tr);
      for (Transfer& tr : transfers_) write(tr);
      for (std::size_t k : system_.order()) do_step(components[k], ts, h);
      for (std::size_t k : system_.order()) serve_buses_after(k, ts + h);
    } else {
      for (std::size_t k : system_.order()) {
        move_inputs(k);
        do_step(components[k], ts, h);
        serve_buses_after(k, ts + h);
      }
    }
  }

  void do_step(Component& c, double t, double h) {
    fmi2Status status = fmi2OK;
    try {
      status = c.instance->do_step(t, h);
    } catch (const fmu_import::FmiCallError& e) {
      throw std::runtime_error("at t = " + std::to_string(t) + " s: " + e.what());
    }
    if (status == fmi2Discard) {
      throw std::runtime_error("component '" + c.name + "' discarded the step at t = " +
                               std::to_string(t) + " s: " + c.instance->last_problem());
    }
    if (status == fmi2Warning && report_.warnings.size() < 100) {
      report_.warnings.push_back("component '" + c.name + "' at t = " + std::to_string(t) +
                                 " s: " + c.instance->last_problem());
    }
  }

  void record(SimDuration t) {
    if (!recorder_ && options_.table == nullptr && options_.observer == nullptr) return;
    for (RecordGroup& g : groups_) {
      const Instance& i = *system_.components()[g.component].instance;
      if (g.type == VariableType::kReal) {
        scratch_.resize(g.vrs.size());
        i.get_reals(g.vrs, scratch_);
        for (std::size_t k = 0; k < g.vrs.size(); ++k) row_[g.columns[k]] = scratch_[k];
      } else {
        ints_.resize(g.vrs.size());
        if (g.type == VariableType::kInteger) {
          i.get_integers(g.vrs, ints_);
        } else {
          i.get_booleans(g.vrs, ints_);
        }
        for (std::size_t k = 0; k < g.vrs.size(); ++k) row_[g.columns[k]] = ints_[k];
      }
    }
    if (recorder_) recorder_->write_row(to_seconds(t), row_);
    report_.last_row_time_s = to_seconds(t);
    if (CsvTable* table = options_.table) {
      table->columns[0].push_back(to_seconds(t));
      for (std::size_t k = 0; k < row_.size(); ++k) table->columns[k + 1].push_back(row_[k]);
    }
    if (options_.observer != nullptr && options_.observer->row) {
      options_.observer->row(to_seconds(t), row_, report_.deadline_misses);
    }
  }

  [[nodiscard]] std::chrono::steady_clock::time_point now() const {
    return options_.clock != nullptr ? options_.clock->now() : std::chrono::steady_clock::now();
  }

  void sleep_until(std::chrono::steady_clock::time_point until) const {
    if (options_.clock != nullptr) {
      options_.clock->sleep_until(until);
      return;
    }
    const auto ns =
        std::chrono::duration_cast<std::chrono::nanoseconds>(until.time_since_epoch()).count();
    const timespec t{static_cast<time_t>(ns / 1'000'000'000),
                     static_cast<long>(ns % 1'000'000'000)};
    (void)clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &t, nullptr);  // steady_clock's clock
  }

  /// Waits until t (simulated, from the start) / factor of wall time has
  /// passed since `pacing_start`; a step already late counts a deadline miss.
  void pace(std::chrono::steady_clock::time_point pacing_start, SimDuration t) {
    const auto due =
        pacing_start +
        std::chrono::duration_cast<std::chrono::steady_clock::duration>(
            std::chrono::duration<double>(to_seconds(t - start_) / *options_.real_time_factor));
    if (now() > due) {
      ++report_.deadline_misses;
      return;
    }
    // clock_nanosleep returns early (EINTR) when a signal reaches this
    // thread; in slices of at most 20 ms, a stop set from another thread
    // is seen soon too.
    while (now() < due) {
      if (options_.stop != nullptr && options_.stop->load()) return;
      sleep_until(std::min(due, now() + std::chrono::milliseconds(20)));
    }
  }

  System& system_;
  const RunOptions& options_;
  SimDuration start_{0};
  SimDuration step_{0};
  std::int64_t steps_ = 0;
  std::vector<Transfer> transfers_;
  std::vector<std::vector<std::size_t>> inputs_of_;
  std::vector<EventTarget> events_;
  std::vector<RecordGroup> groups_;
  std::vector<double> row_;
  std::vector<double> scratch_;
  std::vector<int> ints_;
  std::unique_ptr<CsvRecorder> recorder_;
  RunReport report_;
  static constexpr int kMaxBusRounds = 1000;
  std::vector<std::vector<std::size_t>> bus_after_;  ///< per component: buses served after it
  std::set<std::size_t> on_bus_;                     ///< components with Event Mode
};

}  // namespace

RunReport run(System& system, const RunOptions& options) {
  Runner runner(system, options);
  return runner.run();
}

}  // namespace telecosim::master
