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
  std::fwrite(header.data(), 1, header.size(), file_);
}

CsvRecorder::~CsvRecorder() {
  flush();
  if (file_ != nullptr) std::fclose(file_);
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
  if (used_ > 0) std::fwrite(buffer_.data(), 1, used_, file_);
  used_ = 0;
  std::fflush(file_);
}

}  // namespace telecosim::master
