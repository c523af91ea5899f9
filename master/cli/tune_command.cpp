#include "tune_command.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "telecosim/commissioning/tuning.hpp"
#include "telecosim/controller/controller_config.hpp"
#include "telecosim/master/cluster.hpp"
#include "telecosim/master/yaml_reader.hpp"

namespace telecosim::cli {
namespace {

namespace fs = std::filesystem;
namespace cm = telecosim::commissioning;
using master::Cluster;

/// Top-level sections of a gains YAML: key -> its text with the comment
/// lines just above it, in file order.
std::vector<std::pair<std::string, std::string>> sections(const std::string& text) {
  std::vector<std::pair<std::string, std::string>> out;
  std::string pending;  // comments not yet attached
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    const bool top = !line.empty() && line[0] != ' ' && line[0] != '#';
    if (top) {
      out.emplace_back(line.substr(0, line.find(':')), pending + line + "\n");
      pending.clear();
    } else if (!line.empty() && line[0] == '#') {
      pending += line + "\n";
    } else if (!out.empty()) {
      out.back().second += line + "\n";
    }
  }
  return out;
}

std::string read_text(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Whether two `settings` or `flow_sharing` sections set the controller
/// alike, however each is written (key order, number format, comments).
bool same_meaning(const std::string& key, const std::string& a, const std::string& b) {
  controller::ControllerConfig x, y;
  controller::apply_gains_text(a, "the gains file's '" + key + "'", x);
  controller::apply_gains_text(b, "the tune's '" + key + "'", y);
  return key == "settings" ? x.settings == y.settings : x.flow == y.flow;
}

/// The gains file that the scenarios' controller loads, the tune's baseline.
std::optional<fs::path> baseline_gains_file(const cm::Tuner& tuner) {
  for (const master::ComponentConfig& c : tuner.scenarios().front().components) {
    if (c.name != tuner.config().controller) continue;
    for (const master::ParameterValue& p : c.parameters) {
      if (p.name == "gains_file" && !p.text.empty()) return fs::path(p.text);
    }
  }
  return std::nullopt;
}

}  // namespace

std::string merge_gains_sections(const std::string& existing, const std::string& update,
                                 bool keep_comments) {
  auto merged = sections(existing);
  for (const auto& [key, text] : sections(update)) {
    auto it =
        std::find_if(merged.begin(), merged.end(), [&](const auto& s) { return s.first == key; });
    if (it == merged.end()) {
      merged.emplace_back(key, text);
    } else if (key == "settings" || key == "flow_sharing") {
      if (!same_meaning(key, it->second, text)) {
        throw std::runtime_error("the gains file already has different '" + key + "'");
      }
    } else {
      std::string comments;
      if (keep_comments) {
        std::istringstream old(it->second);
        for (std::string line; std::getline(old, line) && line.starts_with("#");) {
          comments += line + "\n";
        }
      }
      it->second = comments + text;
    }
  }
  std::string out;
  for (const auto& [_, text] : merged) out += text;
  return out;
}

int tune_command(const TuneArguments& args) {
  const Cluster& cluster = Cluster::get();
  // The tuning section: from --tuning or the one config that has it, else
  // defaults.
  std::optional<fs::path> with_section;
  if (!args.tuning_file.empty()) {
    const YAML::Node root = master::load_yaml(args.tuning_file);
    if (!root.IsMap() || !root["tuning"]) {
      throw std::invalid_argument(args.tuning_file + ": no 'tuning' section (--tuning)");
    }
    with_section = args.tuning_file;
  }
  for (const std::string& c : args.configs) {
    const YAML::Node root = master::load_yaml(c);
    if (!root.IsMap() || !root["tuning"]) continue;
    if (with_section) {
      throw std::invalid_argument("both " + with_section->string() + " and " + c +
                                  " have a 'tuning' section; keep one");
    }
    with_section = c;
  }
  cm::TuningConfig config =
      cm::load_tuning_config(with_section.value_or(args.configs.front()), args.algorithm);
  if (args.seed) config.optimiser.seed = *args.seed;
  if (args.trials) config.randomisation.trials = *args.trials;
  if (args.held_out) config.held_out_trials = *args.held_out;
  if (args.generations) config.optimiser.generations = *args.generations;
  if (args.population) {
    config.optimiser.population = *args.population;
    const int minimum = cm::minimum_population(config.optimiser.global);
    if (*args.population < minimum) {
      throw std::invalid_argument("--population " + std::to_string(*args.population) + ": " +
                                  config.optimiser.global + " needs at least " +
                                  std::to_string(minimum));
    }
  }
  if (args.local_evaluations) config.optimiser.local_evaluations = *args.local_evaluations;
  config.overrides = args.assignments;
  const std::vector<fs::path> files(args.configs.begin(), args.configs.end());
  const auto wall_start = std::chrono::steady_clock::now();
  auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  };
  cm::Tuner tuner(files, config, args.jobs);
  const fs::path out_dir = args.output_dir;
  if (cluster.root()) fs::create_directories(out_dir);

  if (!args.evaluate.empty()) {
    std::vector<master::Variant> variants;
    std::stringstream list(args.evaluate);
    for (std::string v; std::getline(list, v, ',');) {
      if (!v.empty()) variants.push_back(master::Variant::parse(v));
    }
    const auto results = cm::evaluate_variants(tuner, variants);
    if (cluster.root()) {
      std::printf("%s", cm::held_out_report(tuner, results, false).c_str());
      std::ofstream(out_dir / "evaluation.md") << cm::held_out_report(tuner, results, true);
    }
    return 0;
  }

  const std::size_t dimension = tuner.variables().size();
  const int per_generation = config.optimiser.population;
  const int budget = cm::evaluation_budget(config.optimiser);
  std::set<std::string> free_axes;  // variables are "<algorithm>.<gain>.<axis>"
  for (const std::string& v : tuner.variables()) free_axes.insert(v.substr(v.rfind('.') + 1));
  if (cluster.root()) {
    std::fprintf(stderr,
                 "tune %s: %zu free gains on %zu axes, %zu scenarios x %d trials per candidate, "
                 "%d workers (%d threads x %d ranks); bound computed in %.1f s\n",
                 config.algorithm.c_str(), dimension, free_axes.size(), files.size(),
                 config.randomisation.trials, tuner.engine().workers(), tuner.engine().jobs(),
                 cluster.size(), elapsed());
  }
  const double start_s = elapsed();
  const cm::Minimum best = tuner.optimise([&](const cm::Evaluation& e) {
    if (!cluster.root()) return;
    const int n = e.index + 1;
    if (n % per_generation != 0 && n != budget) return;
    const double t = elapsed() - start_s;
    const double rate = n / t;
    std::fprintf(stderr,
                 "%s %4d  evaluations %5d/%d  best %.5g  %.1f evaluations/s (%.0f trials/s)  ETA "
                 "%.0f s\n",
                 e.phase == 0 ? "generation" : "local     ", n / per_generation, n, budget, e.best,
                 rate,
                 rate * static_cast<double>(tuner.scenarios().size()) * config.randomisation.trials,
                 std::max(0.0, (budget - n) / rate));
  });
  const std::vector<double> gains = tuner.from_unit(best.x);
  const double tune_s = elapsed() - start_s;
  const double baseline_objective = best.history.front().value;

  // Held-out check: the scenario's own gains vs the tuned ones, loaded from
  // the gains file written (so the file is what is tested).
  const fs::path gains_file = args.gains_out.empty()
                                  ? out_dir / ("gains_" + config.algorithm + ".yaml")
                                  : fs::path(args.gains_out);
  // A tune on top of the file it writes (some axes re-tuned) keeps the
  // record of how the gains it started from were made.
  const std::optional<fs::path> baseline = baseline_gains_file(tuner);
  const bool on_top = baseline && fs::exists(gains_file) && fs::exists(*baseline) &&
                      fs::equivalent(*baseline, gains_file);
  const fs::path baseline_copy = out_dir / ("baseline_" + config.algorithm + ".yaml");
  std::ostringstream header;
  // A FOPID-P started as the PID is a first tune of its section: its record
  // starts anew and its report's baseline is that PID.
  const bool from_pid = config.start_from_pid;
  header << (on_top && !from_pid
                 ? std::string("then re-tuned on top of them by:\n  ")
                 : "Tuned " + config.algorithm + " gains (telecosim tune; docs/tuning.md), " +
                       (from_pid ? "starting as the pid gains, " : "") + "produced by:\n  ")
         << args.command_line << "\n"
         << "objective (training, " << config.randomisation.trials
         << " trials): " << baseline_objective << " -> " << best.value << " in " << best.evaluations
         << " evaluations";
  if (cluster.root()) {
    std::string text = tuner.gains_yaml(gains, header.str());
    // The held-out check compares against the gains the tune started from:
    // when those are in the file about to be rewritten, keep a copy.
    if (on_top) {
      fs::copy_file(gains_file, baseline_copy, fs::copy_options::overwrite_existing);
    }
    if (fs::exists(gains_file)) {
      text = merge_gains_sections(read_text(gains_file), text, on_top && !from_pid);
    }
    if (gains_file.has_parent_path()) fs::create_directories(gains_file.parent_path());
    std::ofstream(gains_file) << text;
    std::ofstream conv(out_dir / ("convergence_" + config.algorithm + ".csv"));
    conv << "evaluation,phase,objective,best\n";
    for (const cm::Evaluation& e : best.history) {
      conv << e.index << "," << (e.phase == 0 ? "global" : "local") << "," << e.value << ","
           << e.best << "\n";
    }
  }
  // Every rank needs the file before the held-out runs read it.
  (void)cluster.all_gather("");
  const auto results = cm::evaluate_variants(
      tuner,
      {master::Variant{(from_pid ? "pid" : config.algorithm) + "@baseline",
                       from_pid ? "pid" : config.algorithm,
                       on_top ? fs::absolute(baseline_copy) : fs::path()},
       master::Variant{config.algorithm + "@tuned", config.algorithm, fs::absolute(gains_file)}});
  if (cluster.root()) {
    std::printf("%s gains: objective %.5g -> %.5g (%d evaluations, %.1f s, %.2f evaluations/s)\n",
                config.algorithm.c_str(), baseline_objective, best.value, best.evaluations, tune_s,
                best.evaluations / tune_s);
    for (std::size_t i = 0; i < dimension; ++i) {
      std::printf("  %-22s %12.6g -> %12.6g\n", tuner.variables()[i].c_str(), tuner.baseline()[i],
                  gains[i]);
    }
    std::printf("wrote %s\n\n%s", gains_file.c_str(),
                cm::held_out_report(tuner, results, false).c_str());
    std::ofstream report(out_dir / ("report_" + config.algorithm + ".md"));
    report << "# `telecosim tune` " << config.algorithm << "\n\n```\n"
           << args.command_line
           << "\n```\n\nObjective over the training trials: " << baseline_objective << " → "
           << best.value << " (" << best.evaluations << " evaluations, " << tune_s << " s).\n\n"
           << cm::held_out_report(tuner, results, true);
  }
  return 0;
}

}  // namespace telecosim::cli
