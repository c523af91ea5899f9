#pragma once
/// @file
/// Streams results to CSV: a header with units, then one row per recorded
/// step. Numbers are formatted with std::to_chars (shortest round-trip) into
/// a buffer written in large blocks, so memory does not grow with the run.

#include <cstdio>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace telecosim::master {

class CsvRecorder {
 public:
  struct Column {
    std::string name;
    std::string unit;
  };

  /// Open `file` (truncating) and write the header `time [s],name [unit],...`.
  /// @throws std::runtime_error naming the file if it cannot be opened.
  CsvRecorder(const std::filesystem::path& file, const std::vector<Column>& columns);
  CsvRecorder(const CsvRecorder&) = delete;
  CsvRecorder& operator=(const CsvRecorder&) = delete;
  ~CsvRecorder();

  /// Append one row. @pre values.size() == number of columns.
  void write_row(double time_s, std::span<const double> values);
  /// Push buffered rows to the file. @throws std::runtime_error naming the
  /// file when the system refuses them (a full disk): never a silent loss.
  void flush();
  /// Flush and close (also done, without throwing, on destruction).
  /// @throws std::runtime_error as flush, or when closing fails.
  void close();
  [[nodiscard]] std::size_t rows() const { return rows_; }

 private:
  void append(double value);
  void write(const char* data, std::size_t size);
  std::FILE* file_ = nullptr;
  std::filesystem::path path_;
  std::vector<char> buffer_;
  std::size_t used_ = 0;
  std::size_t rows_ = 0;
};

}  // namespace telecosim::master
