#include "telecosim/commissioning/tuning_config.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "telecosim/master/yaml_reader.hpp"

namespace telecosim::commissioning {
namespace {

using master::ConfigError;
using master::Reader;

const std::set<std::string> kPidGains{"kp", "ki", "kd", "u_max", "integral_dead_band"};
const std::set<std::string> kFopidGains{"kp", "ki",    "kd",    "lambda",
                                        "mu", "kpred", "u_max", "integral_dead_band"};
const std::set<std::string> kAxisNames{"slew",   "luff",  "extension", "fork",
                                       "basket", "crane", "winch"};

std::string list(const std::set<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

std::vector<std::string> names(const Reader& r, const YAML::Node& node, const std::string& what) {
  std::vector<std::string> out;
  if (node.IsScalar()) return {r.text(node, what)};
  if (!node.IsSequence() || node.size() == 0)
    r.fail(node, "'" + what + "' must be a non-empty list");
  for (const YAML::Node& n : node) out.push_back(r.text(n, what));
  return out;
}

int positive_int(const Reader& r, const YAML::Node& node, const std::string& what) {
  const double v = r.number(node, what);
  if (v < 1 || v != std::floor(v) || v > 1e9)
    r.fail(node, "'" + what + "' must be an integer >= 1");
  return static_cast<int>(v);
}

/// {variables: [...], low: L, high: H} with low <= high.
template <typename T>
T range(const Reader& r, const YAML::Node& node, const std::string& what) {
  r.keys(node, what, {"variables", "low", "high"});
  for (const char* key : {"variables", "low", "high"}) {
    if (!node[key]) r.fail(node, "'" + what + "' needs '" + key + "'");
  }
  T t;
  t.variables = names(r, node["variables"], "variables");
  for (const std::string& v : t.variables) {
    if (v.find('.') == std::string::npos)
      r.fail(node["variables"], "'" + v + "' is not component.variable");
  }
  t.low = r.number(node["low"], "low");
  t.high = r.number(node["high"], "high");
  if (!(t.low <= t.high)) r.fail(node, "'" + what + "': low must be <= high");
  t.origin = r.at(node);
  return t;
}

}  // namespace

std::map<std::string, GainBounds> default_free_gains(const std::string& algorithm) {
  std::map<std::string, GainBounds> f{
      {"kp", {0.05, 100, true}}, {"ki", {0.1, 100, true}}, {"kd", {1e-4, 10, true}}};
  if (algorithm == "fopid_p") {
    f["lambda"] = {0.5, 1.5, false};
    f["mu"] = {0.5, 1.5, false};
    f["kpred"] = {0, 3, false};
  }
  return f;
}

int minimum_population(const std::string& global) { return global == "sade" ? 7 : 5; }

std::string gain_variable(const std::string& algorithm, const std::string& gain,
                          const std::string& axis) {
  return (algorithm == "pid" ? "pid." : "fopid.") + gain + "." + axis;
}

TuningConfig load_tuning_config(const std::filesystem::path& path,
                                const std::optional<std::string>& algorithm) {
  const std::filesystem::path file = std::filesystem::absolute(path).lexically_normal();
  const YAML::Node root = master::load_yaml(file);
  const Reader r(file);
  TuningConfig c;
  c.file = file;
  const YAML::Node t = root.IsMap() ? root["tuning"] : YAML::Node(YAML::NodeType::Undefined);
  if (t) {
    r.keys(t, "tuning",
           {"controller", "plant", "algorithm", "axes", "free", "free_axes", "start", "objective",
            "randomisation", "optimiser", "held_out"});
  }
  auto get = [&](const char* key) { return t ? t[key] : YAML::Node(YAML::NodeType::Undefined); };
  if (const YAML::Node n = get("controller")) c.controller = r.text(n, "controller");
  if (const YAML::Node n = get("plant")) c.plant = r.text(n, "plant");
  if (const YAML::Node n = get("algorithm")) c.algorithm = r.text(n, "algorithm");
  if (algorithm) c.algorithm = *algorithm;
  if (c.algorithm != "pid" && c.algorithm != "fopid_p") {
    if (const YAML::Node n = get("algorithm"); n && !algorithm) {
      r.fail(n, "unknown algorithm '" + c.algorithm + "' (valid: pid, fopid_p)");
    }
    throw ConfigError({file, 0}, "unknown algorithm '" + c.algorithm + "' (valid: pid, fopid_p)");
  }
  c.axes = {"slew", "luff", "extension", "fork", "basket", "winch"};
  if (const YAML::Node n = get("axes")) {
    c.axes = names(r, n, "axes");
    for (const std::string& a : c.axes) {
      if (!kAxisNames.contains(a))
        r.fail(n, "unknown axis '" + a + "' (valid: " + list(kAxisNames) + ")");
    }
  }
  const std::set<std::string>& gains = c.algorithm == "pid" ? kPidGains : kFopidGains;
  if (const YAML::Node n = get("free")) {
    if (!n.IsMap() || n.size() == 0) r.fail(n, "'free' must map gains to bounds");
    for (const auto& entry : n) {
      const std::string gain = entry.first.as<std::string>();
      if (!gains.contains(gain)) {
        r.fail(entry.first,
               "unknown " + c.algorithm + " gain '" + gain + "' (valid: " + list(gains) + ")");
      }
      const YAML::Node& b = entry.second;
      r.keys(b, "free." + gain, {"low", "high", "scale", "axes"});
      if (!b["low"] || !b["high"]) r.fail(b, "'free." + gain + "' needs low and high");
      GainBounds g{r.number(b["low"], "low"), r.number(b["high"], "high"), true};
      if (const YAML::Node s = b["scale"]) {
        const std::string scale = r.text(s, "scale");
        if (scale != "log" && scale != "linear") r.fail(s, "scale must be log or linear");
        g.log = scale == "log";
      }
      if (!(g.low < g.high)) r.fail(b, "'free." + gain + "': low must be < high (empty range)");
      if (g.log && g.low <= 0) r.fail(b, "'free." + gain + "': log scale needs low > 0");
      if (const YAML::Node a = b["axes"]) {
        g.axes = names(r, a, "free." + gain + ".axes");
        for (const std::string& axis : g.axes) {
          if (std::find(c.axes.begin(), c.axes.end(), axis) == c.axes.end()) {
            r.fail(a, "'free." + gain + "': axis '" + axis + "' is not tuned (tuning.axes)");
          }
        }
      }
      c.free[gain] = g;
    }
  } else {
    c.free = default_free_gains(c.algorithm);
  }
  if (const YAML::Node n = get("free_axes")) {
    if (get("free"))
      r.fail(n,
             "'free_axes' is for the default free gains; with 'free', give each gain its 'axes'");
    const std::vector<std::string> axes = names(r, n, "free_axes");
    for (const std::string& axis : axes) {
      if (std::find(c.axes.begin(), c.axes.end(), axis) == c.axes.end()) {
        r.fail(n, "'free_axes': axis '" + axis + "' is not tuned (tuning.axes)");
      }
    }
    for (auto& [_, g] : c.free) g.axes = axes;
  }
  if (const YAML::Node n = get("start")) {
    const std::string start = r.text(n, "start");
    if (start != "controller" && start != "pid") {
      r.fail(n, "unknown start '" + start + "' (valid: controller, pid)");
    }
    if (start == "pid" && c.algorithm != "fopid_p") {
      r.fail(n, "'start: pid' is for tuning the fopid_p (this tune is " + c.algorithm + ")");
    }
    c.start_from_pid = start == "pid";
  }
  if (const YAML::Node o = get("objective")) {
    r.keys(o, "objective",
           {"weights", "hold_window_s", "limit_cycle_threshold", "error_floor", "bound_band",
            "bound_ratio", "sustain_s", "hold_on_s", "failure_penalty"});
    if (const YAML::Node w = o["weights"]) {
      r.keys(w, "objective.weights",
             {"iae", "overshoot", "settling_time", "total_variation", "saturated_fraction",
              "limit_cycle", "scenario_iae", "bound_excess"});
      ObjectiveWeights& ow = c.weights;
      for (auto [key, target] :
           {std::pair{"iae", &ow.iae}, std::pair{"overshoot", &ow.overshoot},
            std::pair{"settling_time", &ow.settling_time},
            std::pair{"total_variation", &ow.total_variation},
            std::pair{"saturated_fraction", &ow.saturated_fraction},
            std::pair{"limit_cycle", &ow.limit_cycle}, std::pair{"scenario_iae", &ow.scenario_iae},
            std::pair{"bound_excess", &ow.bound_excess}}) {
        if (const YAML::Node v = w[key]) {
          *target = r.number(v, key);
          if (*target < 0) r.fail(v, std::string("weight '") + key + "' must be >= 0");
        }
      }
    }
    for (auto [key, target] :
         {std::pair{"hold_window_s", &c.hold_window_s},
          std::pair{"limit_cycle_threshold", &c.limit_cycle_threshold},
          std::pair{"error_floor", &c.error_floor}, std::pair{"bound_band", &c.bound_band},
          std::pair{"bound_ratio", &c.bound_ratio}, std::pair{"sustain_s", &c.sustain_s},
          std::pair{"hold_on_s", &c.hold_on_s}, std::pair{"failure_penalty", &c.failure_penalty}}) {
      if (const YAML::Node v = o[key]) {
        *target = r.number(v, key);
        if (*target <= 0) r.fail(v, std::string("'") + key + "' must be > 0");
      }
    }
  }
  Randomisation& rd = c.randomisation;
  rd.draws = {{{c.plant + ".payload_mass_kg"}, 0, 1000, {file, 0}}};
  rd.shifts = {
      {{c.plant + ".initial.luff", "ref.signal.luff.offset"}, -0.05, 0.05, {file, 0}},
      {{c.plant + ".initial.extension", "ref.signal.extension.offset"}, -0.5, 0.5, {file, 0}}};
  rd.scales = {{"friction", 0.3}, {"backlash", 0.5}, {"stiffness", 0.2}, {"valve_flow", 0.1}};
  if (const YAML::Node n = get("randomisation")) {
    r.keys(
        n, "randomisation",
        {"trials", "seed", "sampling", "draw", "shift", "scale", "risk", "risk_k", "cvar_alpha"});
    if (const YAML::Node v = n["trials"]) rd.trials = positive_int(r, v, "trials");
    if (const YAML::Node v = n["seed"]) rd.seed = static_cast<unsigned>(positive_int(r, v, "seed"));
    if (const YAML::Node v = n["sampling"]) {
      rd.sampling = r.choice<Sampling>(v, "sampling",
                                       {{"independent", Sampling::kIndependent},
                                        {"latin_hypercube", Sampling::kLatinHypercube}});
    }
    if (const YAML::Node v = n["draw"]) {
      rd.draws.clear();
      if (!v.IsSequence()) r.fail(v, "'draw' must be a list");
      for (const YAML::Node& d : v) rd.draws.push_back(range<Draw>(r, d, "draw"));
    }
    if (const YAML::Node v = n["shift"]) {
      rd.shifts.clear();
      if (!v.IsSequence()) r.fail(v, "'shift' must be a list");
      for (const YAML::Node& d : v) rd.shifts.push_back(range<Shift>(r, d, "shift"));
    }
    if (const YAML::Node v = n["scale"]) {
      r.keys(v, "randomisation.scale", {"friction", "backlash", "stiffness", "valve_flow"});
      rd.scales.clear();
      for (const auto& e : v) {
        const double x = r.number(e.second, "scale");
        if (!(x >= 0 && x < 1)) r.fail(e.second, "a scale spread must be in [0, 1)");
        rd.scales[e.first.as<std::string>()] = x;
      }
    }
    if (const YAML::Node v = n["risk"]) {
      rd.risk = r.choice<Risk>(
          v, "risk",
          {{"mean", Risk::kMean}, {"mean_std", Risk::kMeanPlusStd}, {"cvar", Risk::kCvar}},
          "risk measure");
    }
    if (const YAML::Node v = n["risk_k"]) rd.risk_k = r.number(v, "risk_k");
    if (const YAML::Node v = n["cvar_alpha"]) {
      rd.cvar_alpha = r.number(v, "cvar_alpha");
      if (!(rd.cvar_alpha > 0 && rd.cvar_alpha <= 1)) r.fail(v, "cvar_alpha must be in (0, 1]");
    }
  }
  OptimiserSettings& op = c.optimiser;
  if (const YAML::Node n = get("optimiser")) {
    r.keys(n, "optimiser",
           {"global", "generations", "population", "sigma", "local", "local_evaluations", "seed"});
    if (const YAML::Node v = n["global"]) {
      op.global = r.text(v, "global");
      const std::set<std::string> valid{"cmaes", "xnes", "pso", "sade", "none"};
      if (!valid.contains(op.global))
        r.fail(v, "unknown global optimiser '" + op.global + "' (valid: " + list(valid) + ")");
    }
    if (const YAML::Node v = n["local"]) {
      op.local = r.text(v, "local");
      const std::set<std::string> valid{"bobyqa", "sbplx", "cobyla", "neldermead", "none"};
      if (!valid.contains(op.local))
        r.fail(v, "unknown local optimiser '" + op.local + "' (valid: " + list(valid) + ")");
    }
    if (const YAML::Node v = n["generations"]) op.generations = positive_int(r, v, "generations");
    if (const YAML::Node v = n["population"]) {
      op.population = positive_int(r, v, "population");
      if (op.population < minimum_population(op.global)) {
        r.fail(v, op.global +
                      " needs a population >= " + std::to_string(minimum_population(op.global)));
      }
    }
    if (const YAML::Node v = n["sigma"]) {
      op.sigma = r.number(v, "sigma");
      if (!(op.sigma > 0 && op.sigma <= 1)) r.fail(v, "sigma must be in (0, 1]");
    }
    if (const YAML::Node v = n["local_evaluations"])
      op.local_evaluations = positive_int(r, v, "local_evaluations");
    if (const YAML::Node v = n["seed"]) op.seed = static_cast<unsigned>(positive_int(r, v, "seed"));
  }
  if (const YAML::Node n = get("held_out")) {
    r.keys(n, "held_out", {"trials", "seed"});
    if (const YAML::Node v = n["trials"]) c.held_out_trials = positive_int(r, v, "trials");
    if (const YAML::Node v = n["seed"])
      c.held_out_seed = static_cast<unsigned>(positive_int(r, v, "seed"));
  }
  if (c.held_out_seed == rd.seed) {
    throw ConfigError({file, t ? static_cast<std::size_t>(t.Mark().line) + 1 : 0},
                      "held_out.seed equals randomisation.seed: held-out trials must be new draws");
  }
  return c;
}

}  // namespace telecosim::commissioning
