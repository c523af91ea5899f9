/// @file
/// The modelDescription.xml parser and the standard's rule checks: any text
/// gives a description (then a list of problems) or an FmuError naming the
/// entry, never a crash.

#include <cstdlib>
#include <string_view>

#include "telecosim/fmu_import/error.hpp"
#include "telecosim/fmu_import/model_description.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view xml(reinterpret_cast<const char*>(data), size);
  try {
    const auto md =
        telecosim::fmu_import::parse_model_description(xml, "x.fmu/modelDescription.xml");
    (void)telecosim::fmu_import::check_model_description(md);
    for (const auto& v : md.variables) (void)md.find(v.name);
  } catch (const telecosim::fmu_import::FmuError& e) {
    if (std::string_view(e.what()).find("modelDescription.xml") == std::string_view::npos)
      std::abort();
  }
  return 0;
}
