#pragma once
/// @file
/// `telecosim tune`: options and the command (commissioning/ does the work).

#include <optional>
#include <string>
#include <vector>

namespace telecosim::cli {

struct TuneArguments {
  std::vector<std::string> configs;
  std::string tuning_file;  ///< a YAML whose `tuning:` section is used instead of a config's
  std::optional<std::string> algorithm;
  int jobs = 0;
  std::optional<unsigned> seed;
  std::optional<int> trials;
  std::optional<int> held_out;
  std::optional<int> generations;
  std::optional<int> population;
  std::optional<int> local_evaluations;
  std::string output_dir = "results/tune";
  std::string gains_out;                 ///< default <output_dir>/gains_<algorithm>.yaml
  std::string evaluate;                  ///< comma-separated variants: evaluate only
  std::vector<std::string> assignments;  ///< --set comp.var=value, in every scenario
  std::string command_line;
};

/// @return the process exit code.
int tune_command(const TuneArguments& args);

/// Replace (or add) the top-level sections of `update` in `existing` (gains
/// YAML text), keeping every other section with the comment lines above it.
/// With `keep_comments`, a replaced section keeps its own comment lines too,
/// and `update`'s follow them.
/// A `settings` or `flow_sharing` section that both hold stays as `existing`
/// writes it.
/// @throws std::runtime_error if both hold one that sets the controller
///   differently.
[[nodiscard]] std::string merge_gains_sections(const std::string& existing,
                                               const std::string& update,
                                               bool keep_comments = false);

}  // namespace telecosim::cli
