#include "telecosim/controller/controller_config.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>

namespace telecosim::controller {
namespace {

class GainsFile {
 public:
  explicit GainsFile(std::filesystem::path file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const YAML::Node& node, const std::string& why) const {
    throw std::runtime_error(file_.string() + ":" + std::to_string(node.Mark().line + 1) + ": " +
                             why);
  }

  template <typename T>
  T as(const YAML::Node& node, const std::string& key) const {
    try {
      return node.as<T>();
    } catch (const YAML::Exception&) {
      fail(node, "'" + key + "' has the wrong type");
    }
  }

  /// Apply each key of `map` with the setter of that name; unknown keys fail.
  void apply(const YAML::Node& map, const std::string& where,
             const std::map<std::string, std::function<void(const YAML::Node&)>>& setters) const {
    if (!map.IsMap()) fail(map, "'" + where + "' must be a mapping");
    for (const auto& entry : map) {
      const std::string key = entry.first.as<std::string>();
      const auto it = setters.find(key);
      if (it == setters.end()) {
        std::string valid;
        for (const auto& [name, _] : setters) valid += (valid.empty() ? "" : ", ") + name;
        fail(entry.first, "unknown key '" + key + "' in " + where + " (valid: " + valid + ")");
      }
      it->second(entry.second);
    }
  }

  /// `make_setters(axis)`: the setters of one axis's keys.
  template <typename Setters>
  void per_axis(const YAML::Node& section, const std::string& name, Setters make_setters) const {
    if (!section.IsMap()) fail(section, "'" + name + "' must be a mapping");
    // `default` first, then the axes, whatever the order in the file.
    if (const YAML::Node d = section["default"]) {
      for (std::size_t a = 0; a < kAxisCount; ++a) apply(d, name + ".default", make_setters(a));
    }
    for (const auto& entry : section) {
      const std::string key = entry.first.as<std::string>();
      if (key == "default") continue;
      const auto index = axis_index(key);
      if (!index) {
        fail(entry.first,
             "unknown axis '" + key + "' in " + name +
                 " (valid: default, slew, luff, extension, fork, basket, crane, winch)");
      }
      apply(entry.second, name + "." + key, make_setters(*index));
    }
  }

 private:
  std::filesystem::path file_;
};

}  // namespace

std::string_view to_string(Algorithm algorithm) {
  switch (algorithm) {
    case Algorithm::kPid:
      return "pid";
    case Algorithm::kFopidP:
      return "fopid_p";
    case Algorithm::kFullCommand:
      return "full_command";
  }
  return "pid";
}

Algorithm parse_algorithm(std::string_view name) {
  if (name == "pid") return Algorithm::kPid;
  if (name == "fopid_p") return Algorithm::kFopidP;
  if (name == "full_command") return Algorithm::kFullCommand;
  throw std::invalid_argument("unknown algorithm '" + std::string(name) +
                              "' (valid: pid, fopid_p, full_command)");
}

std::pair<double, double> clamp_output_range(double output_min, double output_max, double u_max) {
  if (!(u_max > 0) || !std::isfinite(u_max)) {
    throw std::invalid_argument("u_max must be > 0 and finite (got " + std::to_string(u_max) + ")");
  }
  return {std::max(output_min, -u_max), std::min(output_max, u_max)};
}

namespace {

void apply_gains(const YAML::Node& root, const std::filesystem::path& file,
                 ControllerConfig& config) {
  const GainsFile g(file);
  using Setter = std::function<void(const YAML::Node&)>;
  auto real = [&](double& target, const std::string& key) -> Setter {
    return [&g, &target, key](const YAML::Node& n) { target = g.as<double>(n, key); };
  };
  auto named = [&](auto& target, auto parse, const std::string& key) -> Setter {
    return [&g, &target, parse, key](const YAML::Node& n) {
      try {
        target = parse(g.as<std::string>(n, key));
      } catch (const std::invalid_argument& e) {
        g.fail(n, e.what());
      }
    };
  };
  auto clamp = [&](double& target) -> Setter {
    return [&g, &target](const YAML::Node& n) {
      const double u = g.as<double>(n, "u_max");
      if (!(u > 0) || !std::isfinite(u)) g.fail(n, "'u_max' must be > 0 and finite");
      target = u;
    };
  };
  auto band = [&](double& target) -> Setter {
    return [&g, &target](const YAML::Node& n) {
      const double d = g.as<double>(n, "integral_dead_band");
      if (!(d >= 0) || !std::isfinite(d)) g.fail(n, "'integral_dead_band' must be >= 0 and finite");
      target = d;
    };
  };
  LoopSettings& s = config.settings;
  g.apply(
      root, "the gains file",
      {
          {"algorithm", named(config.algorithm, parse_algorithm, "algorithm")},
          {"settings",
           [&](const YAML::Node& n) {
             g.apply(
                 n, "settings",
                 {
                     {"sample_period_s", real(s.sample_period_s, "sample_period_s")},
                     {"derivative_filter_time_constant_s",
                      real(s.derivative_filter_time_constant_s,
                           "derivative_filter_time_constant_s")},
                     {"anti_windup_gain_per_s",
                      real(s.anti_windup_gain_per_s, "anti_windup_gain_per_s")},
                     {"anti_windup", named(s.anti_windup, parse_anti_windup, "anti_windup")},
                     {"output_min", real(s.output_min, "output_min")},
                     {"output_max", real(s.output_max, "output_max")},
                     {"derivative_on_measurement",
                      [&](const YAML::Node& v) {
                        s.derivative_on_measurement = g.as<bool>(v, "derivative_on_measurement");
                      }},
                     {"prediction_horizon_s", real(s.prediction_horizon_s, "prediction_horizon_s")},
                     {"prediction_filter_time_constant_s",
                      real(s.prediction_filter_time_constant_s,
                           "prediction_filter_time_constant_s")},
                     {"fractional_method",
                      named(s.fractional.method, parse_fractional_method, "fractional_method")},
                     {"memory_length",
                      [&](const YAML::Node& v) {
                        const int n = g.as<int>(v, "memory_length");
                        if (n < 1) g.fail(v, "memory_length must be >= 1");
                        s.fractional.memory_length = static_cast<std::size_t>(n);
                      }},
                     {"oustaloup_band_low_rad_s",
                      real(s.fractional.oustaloup.low_rad_s, "oustaloup_band_low_rad_s")},
                     {"oustaloup_band_high_rad_s",
                      real(s.fractional.oustaloup.high_rad_s, "oustaloup_band_high_rad_s")},
                     {"oustaloup_order",
                      [&](const YAML::Node& v) {
                        s.fractional.oustaloup.order = g.as<int>(v, "oustaloup_order");
                      }},
                 });
           }},
          {"pid",
           [&](const YAML::Node& n) {
             g.per_axis(n, "pid", [&](std::size_t a) {
               PidGains& p = config.pid[a];
               return std::map<std::string, Setter>{
                   {"kp", real(p.kp, "kp")},
                   {"ki", real(p.ki, "ki")},
                   {"kd", real(p.kd, "kd")},
                   {"integral_dead_band", band(p.integral_dead_band)},
                   {"u_max", clamp(config.pid_u_max[a])}};
             });
           }},
          {"flow_sharing",
           [&](const YAML::Node& n) {
             FlowSharing& f = config.flow;
             g.apply(n, "flow_sharing",
                     {
                         {"budget_m3_s",
                          [&](const YAML::Node& v) {
                            const double b = g.as<double>(v, "budget_m3_s");
                            if (!(b >= 0) || !std::isfinite(b)) {
                              g.fail(v, "'budget_m3_s' must be >= 0 (0 = off)");
                            }
                            f.budget_m3_s = b;
                          }},
                         {"axes",
                          [&](const YAML::Node& axes) {
                            g.per_axis(axes, "flow_sharing.axes", [&](std::size_t a) {
                              return std::map<std::string, Setter>{
                                  {"priority",
                                   [&g, &f, a](const YAML::Node& v) {
                                     const int p = g.as<int>(v, "priority");
                                     if (p < 1)
                                       g.fail(v, "'priority' must be >= 1 (1 = served first)");
                                     f.priority[a] = p;
                                   }},
                                  {"rated_flow_m3_s", [&g, &f, a](const YAML::Node& v) {
                                     const double q = g.as<double>(v, "rated_flow_m3_s");
                                     if (!(q >= 0) || !std::isfinite(q)) {
                                       g.fail(v, "'rated_flow_m3_s' must be >= 0");
                                     }
                                     f.rated_flow_m3_s[a] = q;
                                   }}};
                            });
                          }},
                     });
           }},
          {"fopid_p",
           [&](const YAML::Node& n) {
             g.per_axis(n, "fopid_p", [&](std::size_t a) {
               FopidGains& f = config.fopid[a];
               return std::map<std::string, Setter>{
                   {"kp", real(f.kp, "kp")},
                   {"ki", real(f.ki, "ki")},
                   {"kd", real(f.kd, "kd")},
                   {"lambda", real(f.lambda, "lambda")},
                   {"mu", real(f.mu, "mu")},
                   {"kpred", real(f.kpred, "kpred")},
                   {"integral_dead_band", band(f.integral_dead_band)},
                   {"u_max", clamp(config.fopid_u_max[a])}};
             });
           }},
      });
}

YAML::Node parse(const std::filesystem::path& file, const auto& load) {
  try {
    return load();
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(file.string() + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
}

}  // namespace

void apply_gains_file(const std::filesystem::path& file, ControllerConfig& config) {
  if (!std::filesystem::exists(file))
    throw std::runtime_error(file.string() + ": no such gains file");
  apply_gains(parse(file, [&] { return YAML::LoadFile(file.string()); }), file, config);
}

void apply_gains_text(const std::string& text, const std::filesystem::path& origin,
                      ControllerConfig& config) {
  apply_gains(parse(origin, [&] { return YAML::Load(text); }), origin, config);
}

}  // namespace telecosim::controller
