#pragma once
/// @file
/// Helpers shared by the fuzz targets: the input as a file, for the readers
/// that take a path (their error messages name it).

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace telecosim::fuzz {

/// A private directory for this process, removed at exit.
inline const std::filesystem::path& work_directory() {
  static const std::filesystem::path dir = [] {
    std::string pattern =
        (std::filesystem::temp_directory_path() / "telecosim-fuzz-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) std::abort();
    static const std::string keep = pattern;
    std::atexit([] { std::filesystem::remove_all(keep); });
    return std::filesystem::path(pattern);
  }();
  return dir;
}

/// Write the input to `work_directory()/name` and return its path.
inline std::filesystem::path as_file(const std::uint8_t* data, std::size_t size,
                                     const std::string& name) {
  const auto path = work_directory() / name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  if (!out) std::abort();
  return path;
}

}  // namespace telecosim::fuzz
