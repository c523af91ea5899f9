#pragma once
/// @file
/// Zip archives (FMUs, SSPs) and private scratch directories, on libzip.

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace telecosim::fmu_import {

/// A new directory only we can use under `root` ("<root>/<prefix>-XXXXXX").
/// @throws FmuError naming root.
[[nodiscard]] std::filesystem::path make_private_directory(const std::filesystem::path& root,
                                                           const std::string& prefix);

/// Unpack `archive` into the directory `into`. An entry that would land
/// outside it (absolute, `..`, backslashes) and more than 4 GiB in total are
/// refused. @throws FmuError naming the archive and the entry.
void unzip(const std::filesystem::path& archive, const std::filesystem::path& into);

/// The bytes of the entry `name` of `archive` (nullopt if there is none),
/// without unpacking anything else. @throws FmuError naming the archive.
[[nodiscard]] std::optional<std::string> read_zip_entry(const std::filesystem::path& archive,
                                                        const std::string& name);

/// Write a zip archive of `entries` (name inside the archive, file on disk),
/// in the order given: deflated, except archives (.fmu, .ssp, .zip), stored. @throws FmuError
/// naming the archive.
void write_zip(const std::filesystem::path& archive,
               const std::vector<std::pair<std::string, std::filesystem::path>>& entries);

}  // namespace telecosim::fmu_import
