#pragma once
/// @file
/// Reads a numeric CSV (as written by CsvRecorder, or a user's input file).

#include <filesystem>
#include <string>
#include <vector>

namespace telecosim::master {

struct CsvTable {
  std::vector<std::string> names;  ///< header names without " [unit]"
  std::vector<std::string> units;
  std::vector<std::vector<double>> columns;
  std::vector<std::size_t> lines;  ///< the file's line number of each row (1-based)

  /// Index of a column by name (with or without its unit).
  /// @throws std::invalid_argument naming the column, with "did you mean".
  [[nodiscard]] std::size_t index(const std::string& name) const;
  [[nodiscard]] const std::vector<double>& column(const std::string& name) const {
    return columns[index(name)];
  }
  [[nodiscard]] std::size_t rows() const { return columns.empty() ? 0 : columns[0].size(); }
};

/// @throws std::runtime_error naming the file and line of a malformed row.
[[nodiscard]] CsvTable read_csv(const std::filesystem::path& file);

}  // namespace telecosim::master
