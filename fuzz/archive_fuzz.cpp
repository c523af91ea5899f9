/// @file
/// Zip extraction as FMUs and SSPs use it: any bytes are unpacked inside the
/// target directory or refused with an FmuError, never written outside it.

#include <cstdlib>
#include <filesystem>

#include "fuzz_input.hpp"
#include "telecosim/fmu_import/archive.hpp"
#include "telecosim/fmu_import/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fs = std::filesystem;
  const fs::path& work = telecosim::fuzz::work_directory();
  const auto zip = telecosim::fuzz::as_file(data, size, "input.zip");
  const fs::path into = work / "unpacked";
  fs::remove_all(into);
  fs::create_directory(into);
  try {
    telecosim::fmu_import::unzip(zip, into);
  } catch (const telecosim::fmu_import::FmuError&) {
  }
  // Nothing but the input and the target directory may exist afterwards.
  for (const auto& e : fs::directory_iterator(work)) {
    if (e.path() != zip && e.path() != into) std::abort();
  }
  fs::remove_all(into);
  return 0;
}
