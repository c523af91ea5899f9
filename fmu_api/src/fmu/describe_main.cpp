/// @file
/// Build-time generator: writes the modelDescription.xml of the component it
/// is linked with (see cmake/TelecosimFmu.cmake).
/// Usage: describe [--fmi3 [--ls-bus DIR]] OUTPUT.xml (FMI 2.0 unless --fmi3).
/// --ls-bus also writes DIR/terminalsAndIcons/terminalsAndIcons.xml and the
/// FMI-LS-BUS manifest under DIR/extra; it is required exactly when the
/// component has a bus terminal, so the package and the table agree.

#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <string>
#include <string_view>

#include "telecosim/fmu/model_description_writer.hpp"
#include "telecosim/fmu/slave.hpp"

namespace {

void write_file(const std::filesystem::path& path, const std::string& text) {
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

}  // namespace

int main(int argc, char** argv) {
  bool fmi3 = false;
  std::string ls_bus_dir;
  std::string output;
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (arg == "--fmi3") {
      fmi3 = true;
    } else if (arg == "--ls-bus" && i + 1 < argc) {
      ls_bus_dir = argv[++i];
    } else if (output.empty() && !arg.starts_with("--")) {
      output = arg;
    } else {
      output.clear();
      break;
    }
  }
  if (output.empty() || (!ls_bus_dir.empty() && !fmi3)) {
    std::cerr << "usage: " << argv[0] << " [--fmi3 [--ls-bus DIR]] OUTPUT.xml\n";
    return 2;
  }
  try {
    namespace fmu = telecosim::fmu;
    const fmu::ModelInfo& info = fmu::model_info();
    const bool has_terminal = info.definition().bus_terminal.has_value();
    if (fmi3 && has_terminal != !ls_bus_dir.empty()) {
      throw std::runtime_error(has_terminal ? "the component has a bus terminal: package it with "
                                              "telecosim_add_fmu(... LS_BUS)"
                                            : "--ls-bus given, but the component has no bus "
                                              "terminal");
    }
    write_file(output, fmi3 ? fmu::write_model_description_fmi3(info.definition(), info.guid())
                            : fmu::write_model_description(info.definition(), info.guid()));
    if (!ls_bus_dir.empty()) {
      const std::filesystem::path dir = ls_bus_dir;
      write_file(dir / "terminalsAndIcons" / "terminalsAndIcons.xml",
                 fmu::write_terminals_and_icons(info.definition()));
      write_file(dir / "extra" / "org.fmi-standard.fmi-ls-bus" / "fmi-ls-manifest.xml",
                 fmu::write_ls_bus_manifest(info.definition()));
    }
  } catch (const std::exception& e) {
    std::cerr << argv[0] << ": " << e.what() << "\n";
    return 1;
  }
  return 0;
}
