/// @file
/// The YAML config loader: any text gives a Config or a ConfigError naming
/// the file, never a crash, a hang or another exception type.

#include <cstdlib>
#include <string_view>

#include "fuzz_input.hpp"
#include "telecosim/master/config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using telecosim::master::ConfigError;
  const auto file = telecosim::fuzz::as_file(data, size, "config.yaml");
  try {
    telecosim::master::Config config = telecosim::master::load_config(file);
    // An override as a user would give it, from the config's own names.
    if (!config.components.empty())
      telecosim::master::apply_override(config, config.components.front().name + ".x=1");
  } catch (const ConfigError& e) {
    if (std::string_view(e.what()).find("config.yaml") == std::string_view::npos) std::abort();
  }
  return 0;
}
