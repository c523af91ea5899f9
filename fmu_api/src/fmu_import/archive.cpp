#include "telecosim/fmu_import/archive.hpp"

#include <zip.h>

#include <cstdlib>
#include <fstream>
#include <memory>
#include <system_error>

#include "telecosim/fmu_import/error.hpp"

namespace telecosim::fmu_import {
namespace {

namespace fs = std::filesystem;

/// Largest total unpacked size accepted (a guard against zip bombs),
/// counted on the bytes written; most entries and deepest entry path.
constexpr std::uint64_t kMaxUnpackedBytes = 4ull << 30;
constexpr zip_int64_t kMaxEntries = 100'000;
constexpr std::ptrdiff_t kMaxDepth = 64;

/// True if an archive entry name stays inside the extraction directory.
bool is_safe_entry(std::string_view name) {
  if (name.empty() || name.front() == '/' || name.find('\\') != std::string_view::npos) {
    return false;
  }
  for (const fs::path& part : fs::path(name)) {
    if (part == "..") return false;
  }
  return true;
}

}  // namespace

fs::path make_private_directory(const fs::path& root, const std::string& prefix) {
  std::string pattern = (root / (prefix + "-XXXXXX")).string();
  if (mkdtemp(pattern.data()) == nullptr) {
    throw FmuError("cannot create a temporary directory in " + root.string() + ": " +
                   std::generic_category().message(errno));
  }
  return pattern;
}

void unzip(const fs::path& archive, const fs::path& into) {
  int error = 0;
  zip_t* zip = zip_open(archive.c_str(), ZIP_RDONLY, &error);
  if (zip == nullptr) {
    zip_error_t ze;
    zip_error_init_with_code(&ze, error);
    const std::string why = zip_error_strerror(&ze);
    zip_error_fini(&ze);
    throw FmuError(archive.string() + ": not a readable zip archive (" + why + ")");
  }
  std::unique_ptr<zip_t, decltype(&zip_discard)> guard(zip, &zip_discard);
  const zip_int64_t entries = zip_get_num_entries(zip, 0);
  if (entries > kMaxEntries) {
    throw FmuError(archive.string() + ": " + std::to_string(entries) + " entries, more than " +
                   std::to_string(kMaxEntries));
  }
  std::uint64_t total = 0;  // bytes actually written, not the sizes the archive claims
  std::vector<char> buffer(1 << 16);
  for (zip_int64_t i = 0; i < entries; ++i) {
    zip_stat_t st;
    if (zip_stat_index(zip, static_cast<zip_uint64_t>(i), 0, &st) != 0) {
      throw FmuError(archive.string() + ": cannot read entry " + std::to_string(i));
    }
    const std::string name = st.name;
    if (!is_safe_entry(name)) {
      throw FmuError(archive.string() + ": entry '" + name +
                     "' would be written outside the directory it unpacks to");
    }
    const fs::path relative(name);
    const auto depth = std::distance(relative.begin(), relative.end());
    if (depth > kMaxDepth) {
      throw FmuError(archive.string() + ": entry '" + name.substr(0, 80) + "...' is " +
                     std::to_string(depth) + " folders deep, more than " +
                     std::to_string(kMaxDepth));
    }
    const fs::path target = into / name;
    if (name.back() == '/') {
      fs::create_directories(target);
      continue;
    }
    fs::create_directories(target.parent_path());
    std::unique_ptr<zip_file_t, decltype(&zip_fclose)> file(
        zip_fopen_index(zip, static_cast<zip_uint64_t>(i), 0), &zip_fclose);
    if (!file) throw FmuError(archive.string() + ": cannot open entry '" + name + "'");
    std::ofstream out(target, std::ios::binary);
    zip_int64_t n = 0;
    std::uint64_t written = 0;
    while ((n = zip_fread(file.get(), buffer.data(), buffer.size())) > 0) {
      written += static_cast<std::uint64_t>(n);
      total += static_cast<std::uint64_t>(n);
      if (written > st.size) {
        throw FmuError(archive.string() + ": entry '" + name + "' inflates past its declared " +
                       std::to_string(st.size) + " bytes");
      }
      if (total > kMaxUnpackedBytes) {
        throw FmuError(archive.string() + ": unpacks to more than " +
                       std::to_string(kMaxUnpackedBytes >> 20) + " MiB");
      }
      out.write(buffer.data(), n);
    }
    if (n < 0 || !out) {
      throw FmuError(archive.string() + ": cannot extract entry '" + name + "' to " +
                     target.string() +
                     (n < 0 ? std::string(" (") + zip_file_strerror(file.get()) + ")" : ""));
    }
  }
}

std::optional<std::string> read_zip_entry(const fs::path& archive, const std::string& name) {
  int error = 0;
  zip_t* zip = zip_open(archive.c_str(), ZIP_RDONLY, &error);
  if (zip == nullptr) throw FmuError(archive.string() + ": not a readable zip archive");
  std::unique_ptr<zip_t, decltype(&zip_discard)> guard(zip, &zip_discard);
  zip_stat_t st;
  if (zip_stat(zip, name.c_str(), 0, &st) != 0) return std::nullopt;
  if (st.size > kMaxUnpackedBytes)
    throw FmuError(archive.string() + ": '" + name + "' is too large");
  std::unique_ptr<zip_file_t, decltype(&zip_fclose)> file(zip_fopen(zip, name.c_str(), 0),
                                                          &zip_fclose);
  if (!file) throw FmuError(archive.string() + ": cannot open entry '" + name + "'");
  std::string bytes;
  std::vector<char> buffer(1 << 16);
  zip_int64_t n = 0;
  while ((n = zip_fread(file.get(), buffer.data(), buffer.size())) > 0) {
    bytes.append(buffer.data(), static_cast<std::size_t>(n));
    if (bytes.size() > kMaxUnpackedBytes)
      throw FmuError(archive.string() + ": '" + name + "' is too large");
  }
  if (n < 0) throw FmuError(archive.string() + ": cannot read entry '" + name + "'");
  return bytes;
}

void write_zip(const fs::path& archive,
               const std::vector<std::pair<std::string, fs::path>>& entries) {
  int error = 0;
  zip_t* zip = zip_open(archive.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &error);
  if (zip == nullptr) {
    zip_error_t ze;
    zip_error_init_with_code(&ze, error);
    const std::string why = zip_error_strerror(&ze);
    zip_error_fini(&ze);
    throw FmuError(archive.string() + ": cannot create the archive (" + why + ")");
  }
  auto fail = [&](const std::string& what) {
    const std::string why = zip_strerror(zip);
    zip_discard(zip);
    throw FmuError(archive.string() + ": " + what + " (" + why + ")");
  };
  for (const auto& [name, file] : entries) {
    zip_source_t* source = zip_source_file(zip, file.c_str(), 0, -1);
    if (source == nullptr) fail("cannot read " + file.string());
    const zip_int64_t index = zip_file_add(zip, name.c_str(), source, ZIP_FL_ENC_UTF_8);
    if (index < 0) {
      zip_source_free(source);
      fail("cannot add entry '" + name + "'");
    }
    // Archives inside (FMUs) are compressed already: store them as they are.
    const bool archive_inside = fs::path(name).extension() == ".fmu" ||
                                fs::path(name).extension() == ".ssp" ||
                                fs::path(name).extension() == ".zip";
    if (archive_inside &&
        zip_set_file_compression(zip, static_cast<zip_uint64_t>(index), ZIP_CM_STORE, 0) != 0) {
      fail("cannot store entry '" + name + "'");
    }
  }
  if (zip_close(zip) != 0) fail("cannot write the archive");
}

}  // namespace telecosim::fmu_import
