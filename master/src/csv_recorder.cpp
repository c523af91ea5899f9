#include "telecosim/master/csv_recorder.hpp"

#include <charconv>
#include <cstring>
#include <stdexcept>

namespace telecosim::master {
namespace {
constexpr std::size_t kBufferBytes = 1 << 16;
}

CsvRecorder::CsvRecorder(const std::filesystem::path& file, const std::vector<Column>& columns)
    : path_(file), buffer_(kBufferBytes + 4096) {
  if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path());
  file_ = std::fopen(file.c_str(), "w");
  if (file_ == nullptr) {
    throw std::runtime_error(file.string() + ": cannot open for writing: " + std::strerror(errno));
  }
  std::string header = "time [s]";
  for (const Column& c : columns) {
    header += "," + c.name;
    if (!c.unit.empty()) header += " [" + c.unit + "]";
  }
  header += "\n";
  if (header.size() <= buffer_.size()) {
    std::memcpy(buffer_.data(), header.data(), header.size());
    used_ = header.size();
  } else {
    write(header.data(), header.size());
  }
}

CsvRecorder::~CsvRecorder() {
  try {
    close();
  } catch (const std::exception&) {
    // Reported by the run's own flush and close; a destructor must not throw.
  }
}

void CsvRecorder::write(const char* data, std::size_t size) {
  if (std::fwrite(data, 1, size, file_) != size) {
    throw std::runtime_error(path_.string() +
                             ": cannot write the results: " + std::strerror(errno));
  }
}

void CsvRecorder::close() {
  if (file_ == nullptr) return;
  std::FILE* f = file_;
  try {
    flush();
  } catch (...) {
    file_ = nullptr;
    std::fclose(f);
    throw;
  }
  file_ = nullptr;
  if (std::fclose(f) != 0) {
    throw std::runtime_error(path_.string() +
                             ": cannot write the results: " + std::strerror(errno));
  }
}

void CsvRecorder::append(double value) {
  const auto [end, ec] =
      std::to_chars(buffer_.data() + used_, buffer_.data() + buffer_.size(), value);
  used_ = ec == std::errc{} ? static_cast<std::size_t>(end - buffer_.data()) : used_;
}

void CsvRecorder::write_row(double time_s, std::span<const double> values) {
  // A row can need up to 25 bytes a value: make room first.
  if (used_ + 25 * (values.size() + 1) + 1 > buffer_.size()) {
    flush();
    if (25 * (values.size() + 1) + 1 > buffer_.size()) buffer_.resize(25 * (values.size() + 1) + 1);
  }
  append(time_s);
  for (double v : values) {
    buffer_[used_++] = ',';
    append(v);
  }
  buffer_[used_++] = '\n';
  ++rows_;
  if (used_ >= kBufferBytes) flush();
}

void CsvRecorder::flush() {
  if (file_ == nullptr) return;
  const std::size_t n = used_;
  used_ = 0;
  if (n > 0) write(buffer_.data(), n);
  if (std::fflush(file_) != 0) {
    throw std::runtime_error(path_.string() +
                             ": cannot write the results: " + std::strerror(errno));
  }
}

}  // namespace telecosim::master
