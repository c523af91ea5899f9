#include "telecosim/commissioning/tuning.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <set>
#include <sstream>
#include <stdexcept>

#include "telecosim/commissioning/exact_number.hpp"
#include "telecosim/commissioning/sampling.hpp"
#include "telecosim/master/metrics.hpp"
#include "telecosim/master/system.hpp"

namespace telecosim::commissioning {
namespace {

using master::Config;
using master::CsvTable;
using master::RunReport;

constexpr std::size_t kValuesPerAxis = 6;

std::string number(double v) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

/// The controller's settings a gains file can carry (`settings:` keys).
const std::set<std::string> kSettings{"derivative_filter_time_constant_s",
                                      "anti_windup_gain_per_s",
                                      "anti_windup",
                                      "derivative_on_measurement",
                                      "prediction_horizon_s",
                                      "prediction_filter_time_constant_s",
                                      "fractional_method",
                                      "memory_length",
                                      "oustaloup_band_low_rad_s",
                                      "oustaloup_band_high_rad_s",
                                      "oustaloup_order"};

/// Start values are written as the FMU's XML has them ("1.0"), read-backs
/// as %.17g ("1"): equal if equal as numbers, else as text.
bool same_value(const std::string& a, const std::string& b) {
  char* end_a = nullptr;
  char* end_b = nullptr;
  const double x = std::strtod(a.c_str(), &end_a), y = std::strtod(b.c_str(), &end_b);
  if (!a.empty() && !b.empty() && *end_a == '\0' && *end_b == '\0') return x == y;
  return a == b;
}

/// The metrics up to `metrics_until_s` (the scenario's own stop time); the
/// hold-window RMS at the end of the run (which may hold on beyond it).
AxisOutcome axis_outcome(const CsvTable& table, const std::string& controller,
                         const std::string& axis, double hold_window_s, double metrics_until_s) {
  AxisOutcome o;
  if (table.rows() < 2) return o;
  const auto& time = table.column("time");
  const auto& q = table.column(controller + ".q." + axis);
  const auto rows = static_cast<std::size_t>(
      std::upper_bound(time.begin(), time.end(), metrics_until_s + 1e-9) - time.begin());
  if (rows < 2) return o;
  auto prefix = [&](const std::string& name) {
    return std::span<const double>(table.column(name)).first(rows);
  };
  master::MetricsInput in;
  in.time_s = prefix("time");
  in.reference = prefix(controller + ".ref." + axis);
  in.measured = prefix(controller + ".q." + axis);
  in.command = prefix(controller + ".cmd." + axis);
  in.saturated = prefix(controller + ".saturated." + axis);
  const master::Metrics m = master::compute_metrics(in);
  o.iae = m.iae;
  o.overshoot_percent = m.overshoot_percent.value_or(0);
  o.settling_time_s = m.settling_time_s.value_or(0);
  o.total_variation = m.total_variation.value_or(0);
  o.saturated_fraction = m.saturated_fraction.value_or(0);
  const double from = time.back() - hold_window_s;
  double sum = 0, squares = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < time.size(); ++i) {
    if (time[i] < from) continue;
    sum += q[i];
    ++n;
  }
  const double mean = n ? sum / static_cast<double>(n) : 0;
  for (std::size_t i = 0; i < time.size(); ++i) {
    if (time[i] >= from) squares += (q[i] - mean) * (q[i] - mean);
  }
  o.limit_cycle_rms = n ? std::sqrt(squares / static_cast<double>(n)) : 0;
  return o;
}

RunOutcome unpack(const master::TrialOutcome& t, std::size_t axes) {
  RunOutcome r{t.ok, t.error, t.end_time_s, std::vector<AxisOutcome>(axes)};
  if (t.values.size() != axes * kValuesPerAxis) return r;
  for (std::size_t a = 0; a < axes; ++a) {
    const double* v = t.values.data() + a * kValuesPerAxis;
    r.axes[a] = {v[0], v[1], v[2], v[3], v[4], v[5]};
  }
  return r;
}

double duration_s(const Config& c) { return master::to_seconds(c.stop_time - c.start_time); }

/// What a variable is set to in a config, else its FMU's start value.
double configured_value(const Config& c, const std::string& name, master::FmuLibrary& fmus,
                        const master::Origin& origin) {
  const std::size_t dot = name.find('.');
  const std::string component = name.substr(0, dot), variable = name.substr(dot + 1);
  for (const master::ComponentConfig& comp : c.components) {
    if (comp.name != component) continue;
    for (const master::ParameterValue& p : comp.parameters) {
      if (p.name == variable) return std::stod(p.text);
    }
    const auto* v = fmus.load(comp.fmu)->description().find(variable);
    if (v == nullptr || !v->start) {
      throw master::ConfigError(origin,
                                c.file.string() + ": '" + name +
                                    "' has no value to shift (no such variable or no start)");
    }
    return std::stod(*v->start);
  }
  throw master::ConfigError(origin, c.file.string() + ": no component '" + component +
                                        "' for the shift of '" + name + "'");
}

}  // namespace

Tuner::Tuner(const std::vector<std::filesystem::path>& files, TuningConfig config, int jobs)
    : config_(std::move(config)),
      engine_(
          [&] {
            if (files.empty()) throw std::invalid_argument("tune: no scenario configs");
            std::vector<Config> scenarios;
            for (const auto& f : files) {
              Config c = master::load_config(f);
              for (const std::string& o : config_.overrides) master::apply_override(c, o);
              if (c.metrics.empty()) {
                throw std::runtime_error(c.file.string() +
                                         ": a tuned scenario needs a 'metrics' section (its "
                                         "scored axes)");
              }
              c.record.variables.clear();
              for (const std::string& a : config_.axes) {
                for (const char* signal : {".ref.", ".q.", ".cmd.", ".saturated."}) {
                  c.record.variables.push_back(config_.controller + signal + a);
                }
              }
              scenarios.push_back(std::move(c));
            }
            return scenarios;
          }(),
          [this](std::size_t scenario, const Config&, const CsvTable& table, const RunReport&) {
            const double until = master::to_seconds(engine_.scenarios()[scenario].stop_time);
            std::vector<double> values;
            for (const std::string& a : config_.axes) {
              const AxisOutcome o =
                  axis_outcome(table, config_.controller, a, config_.hold_window_s, until);
              values.insert(values.end(),
                            {o.iae, o.overshoot_percent, o.settling_time_s, o.total_variation,
                             o.saturated_fraction, o.limit_cycle_rms});
            }
            return values;
          },
          jobs) {
  const std::vector<Config>& scenarios = engine_.scenarios();
  // The scored axes: those of each scenario's metrics entries that are tuned.
  for (const Config& c : scenarios) {
    std::vector<std::size_t> scored;
    for (const master::MetricsConfig& m : c.metrics) {
      const std::string axis = m.measured.substr(m.measured.rfind('.') + 1);
      const auto it = std::find(config_.axes.begin(), config_.axes.end(), axis);
      if (it != config_.axes.end())
        scored.push_back(static_cast<std::size_t>(it - config_.axes.begin()));
    }
    scored_axes_.push_back(scored);
  }

  // Baseline: the controller's every parameter after initialisation (its
  // gains file applied), read through FMI.
  {
    Config probe = scenarios[0];
    probe.stop_time = probe.start_time + probe.step_size;
    probe.record.file.clear();
    master::System system(probe);
    master::RunOptions options;
    options.after_initialisation = [&](master::System& s) {
      for (master::Component& comp : s.components()) {
        if (comp.name != config_.controller) continue;
        for (const auto& v : comp.fmu->description().variables) {
          if (v.causality != fmi2::Causality::kParameter) continue;
          std::string text;
          switch (v.type) {
            case master::VariableType::kReal:
              text = number(comp.instance->get_real(v.name));
              break;
            case master::VariableType::kInteger: {
              int value = 0;
              comp.instance->get_integers(std::span(&v.value_reference, 1), std::span(&value, 1));
              text = std::to_string(value);
              break;
            }
            case master::VariableType::kBoolean: {
              int value = 0;
              comp.instance->get_booleans(std::span(&v.value_reference, 1), std::span(&value, 1));
              text = value ? "true" : "false";
              break;
            }
            case master::VariableType::kString:
              text = comp.instance->get_string(v.value_reference);
              break;
          }
          controller_settings_[v.name] = text;
          if (v.start) controller_starts_[v.name] = *v.start;
        }
      }
    };
    const RunReport report = master::run(system, options);
    if (!report.ok) throw std::runtime_error(probe.file.string() + ": " + report.error);
    if (controller_settings_.empty()) {
      throw std::runtime_error(probe.file.string() + ": no component '" + config_.controller +
                               "' (tuning.controller)");
    }
  }
  if (config_.start_from_pid) {
    // The FOPID-P with lambda = mu = 1 and K_pred = 0 is the PID of the same
    // K_p, K_i, K_d, u_max and dead band: every axis starts as the
    // controller's PID.
    for (auto& [name, value] : controller_settings_) {
      if (!name.starts_with("fopid.")) continue;
      const std::size_t dot = name.find('.', 6);
      const std::string gain = name.substr(6, dot - 6);
      if (gain == "lambda" || gain == "mu") {
        value = "1";
      } else if (gain == "kpred") {
        value = "0";
      } else {
        value = controller_settings_.at("pid." + name.substr(6));
      }
    }
  }
  for (const std::string& a : config_.axes) {
    for (const auto& [gain, bounds] : config_.free) {
      if (!bounds.axes.empty() &&
          std::find(bounds.axes.begin(), bounds.axes.end(), a) == bounds.axes.end()) {
        continue;
      }
      const std::string v = gain_variable(config_.algorithm, gain, a);
      const auto it = controller_settings_.find(v);
      if (it == controller_settings_.end()) {
        throw std::runtime_error("controller '" + config_.controller + "' has no parameter '" + v +
                                 "'");
      }
      variables_.push_back(v);
      bounds_.push_back(bounds);
      baseline_.push_back(std::stod(it->second));
    }
  }

  // The draws: the same for every candidate (common random numbers).
  master::FmuLibrary fmus;
  const Randomisation& rd = config_.randomisation;
  auto draw = [&](Sampling sampling, unsigned seed, int count) {
    const auto points =
        unit_samples(sampling, seed, count, rd.draws.size() + rd.scales.size() + rd.shifts.size());
    std::vector<DrawOverrides> draws;
    for (int k = 0; k < count; ++k) {
      auto u = points[static_cast<std::size_t>(k)].begin();
      auto uniform = [&](double low, double high) { return on_range(*u++, low, high); };
      std::vector<std::string> common;
      for (const Draw& d : rd.draws) {
        const double value = uniform(d.low, d.high);
        for (const std::string& v : d.variables) common.push_back(v + "=" + number(value));
      }
      for (const auto& [name, spread] : rd.scales) {
        common.push_back(config_.plant + ".scale." + name + "=" +
                         number(uniform(1 - spread, 1 + spread)));
      }
      std::vector<double> shifts;
      for (const Shift& s : rd.shifts) shifts.push_back(uniform(s.low, s.high));
      DrawOverrides per_scenario;
      for (const Config& c : scenarios) {
        std::vector<std::string> o = common;
        for (std::size_t i = 0; i < shifts.size(); ++i) {
          const Shift& s = rd.shifts[i];
          for (const std::string& v : s.variables) {
            o.push_back(v + "=" + number(configured_value(c, v, fmus, s.origin) + shifts[i]));
          }
        }
        per_scenario.push_back(std::move(o));
      }
      draws.push_back(std::move(per_scenario));
    }
    return draws;
  };
  training_ = draw(rd.sampling, rd.seed, rd.trials);
  // Held-out trials stay independent draws: an unbiased sample of what the
  // machine may be, whatever the training's design.
  testing_ = draw(Sampling::kIndependent, config_.held_out_seed, config_.held_out_trials);

  // The full-command follower (controller algorithm full_command): full
  // valve toward the set point, stopped there; driving again beyond the band.
  bound_overrides_ = {config_.controller + ".algorithm=full_command",
                      config_.controller + ".gains_file="};
  for (const std::string& a : config_.axes) {
    bound_overrides_.push_back(config_.controller + ".tolerance." + a + "=" +
                               number(config_.bound_band));
    bound_overrides_.push_back(config_.controller + ".slew_rate_per_s." + a + "=0");
  }
  training_bound_ = run_draws(training_, bound_overrides_, config_.hold_on_s);
  held_out_bound_ = run_draws(testing_, bound_overrides_, config_.sustain_s);
}

std::vector<double> Tuner::to_unit(const std::vector<double>& gains) const {
  std::vector<double> u;
  for (std::size_t i = 0; i < bounds_.size(); ++i) {
    const GainBounds& b = bounds_[i];
    const double g = std::clamp(gains.at(i), b.low, b.high);
    u.push_back(b.log ? std::log10(g / b.low) / std::log10(b.high / b.low)
                      : (g - b.low) / (b.high - b.low));
  }
  return u;
}

std::vector<double> Tuner::from_unit(const std::vector<double>& unit) const {
  std::vector<double> g;
  for (std::size_t i = 0; i < bounds_.size(); ++i) {
    const GainBounds& b = bounds_[i];
    const double u = std::clamp(unit.at(i), 0.0, 1.0);
    g.push_back(b.log ? b.low * std::pow(b.high / b.low, u) : b.low + u * (b.high - b.low));
  }
  return g;
}

std::vector<std::string> Tuner::gain_overrides(const std::vector<double>& gains) const {
  if (gains.size() != variables_.size()) {
    throw std::invalid_argument("tune: " + std::to_string(gains.size()) + " gains for " +
                                std::to_string(variables_.size()) + " free variables");
  }
  std::vector<std::string> o{config_.controller + ".gains_file=",
                             config_.controller + ".algorithm=" + config_.algorithm};
  for (const auto& [name, value] : controller_settings_) {
    if (name == "gains_file" || name == "algorithm") continue;
    o.push_back(config_.controller + "." + name + "=" + value);
  }
  for (std::size_t i = 0; i < gains.size(); ++i) {
    o.push_back(config_.controller + "." + variables_[i] + "=" + number(gains[i]));
  }
  return o;
}

std::vector<std::vector<RunOutcome>> Tuner::run_draws(const std::vector<DrawOverrides>& draws,
                                                      const std::vector<std::string>& overrides,
                                                      double hold_on_s) {
  const std::size_t n = engine_.scenarios().size(), K = draws.size();
  std::vector<master::Trial> trials;
  for (std::size_t s = 0; s < n; ++s) {
    for (std::size_t k = 0; k < K; ++k) {
      master::Trial t{s, draws[k][s], {}, {}};
      if (hold_on_s > 0) {
        t.stop_time_s = master::to_seconds(engine_.scenarios()[s].stop_time) + hold_on_s;
      }
      t.overrides.insert(t.overrides.end(), overrides.begin(), overrides.end());
      trials.push_back(std::move(t));
    }
  }
  const auto outcomes = engine_.run(trials);
  std::vector<std::vector<RunOutcome>> runs(n);
  for (std::size_t i = 0; i < outcomes.size(); ++i) {
    runs[i / K].push_back(unpack(outcomes[i], config_.axes.size()));
  }
  return runs;
}

double Tuner::trial_objective(std::size_t k,
                              const std::vector<std::vector<RunOutcome>>& runs) const {
  const ObjectiveWeights& w = config_.weights;
  double j = 0;
  for (std::size_t s = 0; s < runs.size(); ++s) {
    const RunOutcome& r = runs[s][k];
    const double T = duration_s(engine_.scenarios()[s]);
    if (!r.ok) {
      j += config_.failure_penalty * (2 - std::clamp(r.end_time_s / T, 0.0, 1.0));
      continue;
    }
    const RunOutcome& bound = training_bound_[s][k];
    if (w.scenario_iae != 0) {
      double iae = 0, bound_iae = 0;
      for (std::size_t a : scored_axes_[s]) {
        iae += r.axes[a].iae;
        bound_iae += bound.ok ? bound.axes[a].iae : 0.0;
      }
      const double floor = config_.error_floor * T * static_cast<double>(scored_axes_[s].size());
      if (!scored_axes_[s].empty()) j += w.scenario_iae * iae / std::max(bound_iae, floor);
    }
    for (std::size_t a = 0; a < r.axes.size(); ++a) {
      const AxisOutcome& o = r.axes[a];
      const double normaliser =
          std::max(bound.ok ? bound.axes[a].iae : 0.0, config_.error_floor * T);
      j += w.iae * o.iae / normaliser + w.overshoot * o.overshoot_percent / 100 +
           w.settling_time * o.settling_time_s / T + w.total_variation * o.total_variation / T +
           w.saturated_fraction * o.saturated_fraction +
           w.limit_cycle * o.limit_cycle_rms / config_.limit_cycle_threshold;
      if (w.bound_excess != 0 &&
          std::find(scored_axes_[s].begin(), scored_axes_[s].end(), a) != scored_axes_[s].end()) {
        j += w.bound_excess * std::max(0.0, o.iae / normaliser - config_.bound_ratio);
      }
    }
  }
  return j;
}

std::vector<double> Tuner::trial_objectives(const std::vector<double>& gains) {
  const auto runs = run_draws(training_, gain_overrides(gains), config_.hold_on_s);
  std::vector<double> j;
  for (std::size_t k = 0; k < training_.size(); ++k) j.push_back(trial_objective(k, runs));
  return j;
}

double Tuner::objective(const std::vector<double>& gains) {
  std::vector<double> j = trial_objectives(gains);
  const Randomisation& r = config_.randomisation;
  const double mean = std::accumulate(j.begin(), j.end(), 0.0) / static_cast<double>(j.size());
  switch (r.risk) {
    case Risk::kMean:
      return mean;
    case Risk::kMeanPlusStd: {
      double squares = 0;
      for (double x : j) squares += (x - mean) * (x - mean);
      const double sd = j.size() > 1 ? std::sqrt(squares / static_cast<double>(j.size() - 1)) : 0;
      return mean + r.risk_k * sd;
    }
    case Risk::kCvar: {
      std::sort(j.begin(), j.end(), std::greater<>());
      const auto worst = static_cast<std::size_t>(
          std::max(1.0, std::ceil(r.cvar_alpha * static_cast<double>(j.size()))));
      return std::accumulate(j.begin(), j.begin() + static_cast<long>(worst), 0.0) /
             static_cast<double>(worst);
    }
  }
  return mean;
}

Minimum Tuner::optimise(const std::function<void(const Evaluation&)>& progress) {
  const Objective f = [this](const std::vector<double>& u) { return objective(from_unit(u)); };
  return minimise(f, to_unit(baseline_), config_.optimiser, progress);
}

std::vector<std::vector<RunOutcome>> Tuner::held_out(const std::vector<std::string>& overrides) {
  return run_draws(testing_, overrides, config_.sustain_s);
}

std::string Tuner::gains_yaml(const std::vector<double>& gains, const std::string& header) const {
  std::map<std::string, double> tuned;
  for (std::size_t i = 0; i < gains.size(); ++i) tuned[variables_.at(i)] = gains[i];
  std::ostringstream out;
  std::istringstream lines(header);
  for (std::string line; std::getline(lines, line);) out << "# " << line << "\n";
  const std::vector<std::string> names =
      config_.algorithm == "pid"
          ? std::vector<std::string>{"kp", "ki", "kd", "u_max", "integral_dead_band"}
          : std::vector<std::string>{"kp", "ki",    "kd",    "lambda",
                                     "mu", "kpred", "u_max", "integral_dead_band"};
  out << config_.algorithm << ":\n";
  for (const char* axis : {"slew", "luff", "extension", "fork", "basket", "crane", "winch"}) {
    out << "  " << axis << ": {";
    for (std::size_t g = 0; g < names.size(); ++g) {
      const std::string v = gain_variable(config_.algorithm, names[g], axis);
      const auto t = tuned.find(v);
      const double value = t != tuned.end() ? t->second : std::stod(controller_settings_.at(v));
      // An unclamped axis (u_max = 1, the valve's range) says nothing.
      // Nor one without a dead band.
      if (names[g] == "u_max" && t == tuned.end() && value == 1) continue;
      if (names[g] == "integral_dead_band" && t == tuned.end() && value == 0) continue;
      out << (g ? ", " : "") << names[g] << ": " << exact_number(value);
    }
    out << "}\n";
  }
  std::string settings;
  for (const std::string& key : kSettings) {
    if (const std::string* value = changed_setting(key))
      settings += "  " + key + ": " + *value + "\n";
  }
  if (!settings.empty()) out << "settings:\n" << settings;
  out << flow_sharing_yaml();
  return out.str();
}

const std::string* Tuner::changed_setting(const std::string& name) const {
  const auto value = controller_settings_.find(name);
  const auto start = controller_starts_.find(name);
  if (value == controller_settings_.end()) return nullptr;
  if (start != controller_starts_.end() && same_value(start->second, value->second)) return nullptr;
  return &value->second;
}

std::string Tuner::flow_sharing_yaml() const {
  // Written when the tune ran with flow sharing (--set or the gains file it
  // started from): the shared pump is part of the controller that transfers.
  const std::string* budget = changed_setting("flow_budget_m3_s");
  if (budget == nullptr) return "";
  std::string out =
      "flow_sharing:\n  budget_m3_s: " + exact_number(std::stod(*budget)) + "\n  axes:\n";
  for (const char* axis : {"slew", "luff", "extension", "fork", "basket", "crane", "winch"}) {
    std::string keys;
    const std::string priority = std::string("flow_priority.") + axis;
    const std::string flow = std::string("rated_flow_m3_s.") + axis;
    if (const std::string* p = changed_setting(priority)) keys += "priority: " + *p;
    if (const std::string* q = changed_setting(flow))
      keys += (keys.empty() ? "" : ", ") + ("rated_flow_m3_s: " + exact_number(std::stod(*q)));
    if (!keys.empty()) out += "    " + std::string(axis) + ": {" + keys + "}\n";
  }
  return out;
}

}  // namespace telecosim::commissioning
