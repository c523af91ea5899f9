/// @file
/// The inputs CSV of `telecosim simulate`: any bytes give a table the
/// interpolation can use (checked here) or an error naming the file.

#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string_view>

#include "fuzz_input.hpp"
#include "telecosim/master/single_fmu.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = telecosim::fuzz::as_file(data, size, "inputs.csv");
  try {
    const telecosim::master::CsvTable t = telecosim::master::read_inputs_csv(file);
    // What read_inputs_csv promises.
    if (t.rows() == 0 || t.lines.size() != t.rows()) std::abort();
    const auto& time = t.column("time");
    for (const auto& column : t.columns) {
      if (column.size() != t.rows()) std::abort();
      for (double v : column)
        if (!std::isfinite(v)) std::abort();
    }
    for (std::size_t r = 1; r < time.size(); ++r)
      if (!(time[r] > time[r - 1])) std::abort();
  } catch (const std::exception& e) {
    if (std::string_view(e.what()).find("inputs.csv") == std::string_view::npos) std::abort();
  }
  return 0;
}
