/// @file
/// Build-time generator: writes the modelDescription.xml of the component it
/// is linked with (see cmake/TelecosimFmu.cmake). Usage: describe OUTPUT.xml

#include <cstdio>
#include <exception>
#include <fstream>
#include <iostream>

#include "telecosim/fmu/model_description_writer.hpp"
#include "telecosim/fmu/slave.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: " << argv[0] << " OUTPUT.xml\n";
    return 2;
  }
  try {
    const telecosim::fmu::ModelInfo& info = telecosim::fmu::model_info();
    std::ofstream out(argv[1], std::ios::binary);
    out << telecosim::fmu::write_model_description(info.definition(), info.guid());
    out.close();
    if (!out) {
      std::cerr << argv[0] << ": cannot write " << argv[1] << "\n";
      return 1;
    }
  } catch (const std::exception& e) {
    std::cerr << argv[0] << ": " << e.what() << "\n";
    return 1;
  }
  return 0;
}
